//! URDF input: the XML text parsed into an internal model that remembers where each piece came from.
//!
//! Parsing is lenient about meaning (a negative mass or a NaN is recorded as written; [`crate::check`]
//! judges it) and strict about form (a value that is not a number, a missing required attribute). Every
//! error is collected before failing.
//!
//! The one extension to URDF is the annotation of a link whose mass and inertia change in time:
//! `<time_varying mass="true" inertia="true"/>` inside `<link>`, or `<time_varying link="name" .../>`
//! directly inside `<robot>`. Other tools ignore unknown elements, so the file stays a valid URDF; for the
//! same reason a misspelt or misplaced element that would silently drop data is refused, naming the near
//! miss (`near_miss`), while elements of other XML namespaces (tool extensions) are ignored.
//!
//! Positions cost a binary search (`xml::LineIndex`), so parsing is linear in the size of the file.

pub mod near_miss;
mod parser;
mod xml;

use crate::diag::{Diagnostics, Errors, Pos};
use parser::Parser;
use xml::LineIndex;

pub use xml::pos_of_offset;

/// A parsed URDF.
#[derive(Clone, Debug, PartialEq)]
pub struct Urdf {
    /// The file name used in messages.
    pub file: String,
    /// `<robot name>`.
    pub robot: String,
    /// Where `<robot>` starts.
    pub robot_pos: Pos,
    /// The links, in file order.
    pub links: Vec<Link>,
    /// The joints, in file order.
    pub joints: Vec<Joint>,
    /// The time-varying annotations, in file order.
    pub annotations: Vec<Annotation>,
}

/// `<link>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    /// `name`.
    pub name: String,
    /// Where it starts.
    pub pos: Pos,
    /// `<inertial>`, if any.
    pub inertial: Option<Inertial>,
}

/// `<inertial>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Inertial {
    /// Where it starts.
    pub pos: Pos,
    /// `<origin>`: the centre of mass and the frame of the inertia tensor, in the link frame.
    pub origin: Origin,
    /// `<mass value>`.
    pub mass: f64,
    /// Where `<mass>` is (or `<inertial>` if it is missing).
    pub mass_pos: Pos,
    /// `<inertia>`: ixx, ixy, ixz, iyy, iyz, izz about the centre of mass.
    pub inertia: [f64; 6],
    /// Where `<inertia>` is (or `<inertial>` if it is missing).
    pub inertia_pos: Pos,
}

/// `<origin xyz rpy>`; identity if absent.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Origin {
    /// Translation.
    pub xyz: [f64; 3],
    /// Roll, pitch, yaw (fixed axes x, y, z).
    pub rpy: [f64; 3],
    /// Where it is (or its parent element if absent).
    pub pos: Pos,
}

/// The `type` of a joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// `revolute`.
    Revolute,
    /// `continuous`.
    Continuous,
    /// `prismatic`.
    Prismatic,
    /// `fixed`.
    Fixed,
    /// `floating`.
    Floating,
    /// `planar`.
    Planar,
}

impl JointKind {
    /// The URDF spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Continuous => "continuous",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
            JointKind::Floating => "floating",
            JointKind::Planar => "planar",
        }
    }
}

/// `<limit lower upper effort velocity>` of a joint, each attribute as written (`None` where left out).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// `lower`: the travel's lower end, rad or m.
    pub lower: Option<f64>,
    /// `upper`: the travel's upper end.
    pub upper: Option<f64>,
    /// `effort`: the largest torque or force, N·m or N.
    pub effort: Option<f64>,
    /// `velocity`: the largest speed, rad/s or m/s.
    pub velocity: Option<f64>,
    /// Where `<limit>` is.
    pub pos: Pos,
}

/// `<joint>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// `name`.
    pub name: String,
    /// Where it starts.
    pub pos: Pos,
    /// `type`.
    pub kind: JointKind,
    /// `<parent link>` and where it is.
    pub parent: (String, Pos),
    /// `<child link>` and where it is.
    pub child: (String, Pos),
    /// `<origin>`: the joint frame in the parent link frame.
    pub origin: Origin,
    /// `<axis xyz>` as written (default 1 0 0) and where it is.
    pub axis: ([f64; 3], Pos),
    /// `<mimic>`, if present.
    pub mimic: Option<Mimic>,
    /// `<limit>`, if present: no term depends on it; `lock` checks a coordinate against its travel, and the
    /// generated model carries it (`JOINT_LIMITS`).
    pub limit: Option<Limit>,
    /// Where `lock` made the joint fixed ([`crate::lock`]): its type before and the coordinate it is held
    /// at, rad or m, so that its fixed transform is the `<origin>` followed by that motion. `None` as
    /// parsed.
    pub held: Option<(JointKind, f64)>,
}

/// `<mimic joint>`: the joint follows another one's coordinate (a gripper's second finger, a parallelogram).
#[derive(Clone, Debug, PartialEq)]
pub struct Mimic {
    /// The joint followed, as written (`None` if the attribute is missing).
    pub joint: Option<String>,
    /// `multiplier` and `offset` (defaults 1 and 0): q = multiplier · q_followed + offset. NaN where one is
    /// not a number; read only where `lock` holds the joint followed ([`crate::lock`]), which says so.
    pub multiplier: f64,
    /// See `multiplier`.
    pub offset: f64,
    /// Where `<mimic>` is.
    pub pos: Pos,
}

/// `<time_varying>`: the link's mass and/or inertia tensor (about its fixed centre of mass) vary in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Annotation {
    /// The annotated link.
    pub link: String,
    /// Where the annotation is.
    pub pos: Pos,
    /// `mass`.
    pub mass: bool,
    /// `inertia`.
    pub inertia: bool,
    /// `flux`: how the matter joins and leaves the link (default `at_rest`), and where it says so.
    pub flux: (FluxKind, Pos),
    /// `port="x y z"`: where a jet crosses the link's boundary, in the link frame, m; and where it is.
    pub port: Option<([f64; 3], Pos)>,
    /// `velocity="ux uy uz"`: the jet's velocity relative to the link, in the link frame, m/s.
    pub velocity: Option<([f64; 3], Pos)>,
}

/// `flux="…"` of an annotation: how the matter that changes a link's mass joins and leaves it. Lagrange's
/// equations with m(t) in the kinetic energy (the thesis) hold for matter that joins or leaves at rest in the
/// world; the generalised Meshchersky equation adds Σ ṁ (∂r/∂q)ᵀ w for matter crossing with absolute
/// velocity w, which cancels a comoving link's mass-rate term and adds a jet's thrust.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FluxKind {
    /// `at_rest`: the matter is at rest in the world as it joins or leaves (a vessel filled from a fixed hose,
    /// drained into a fixed tank). The thesis' model, and the default.
    AtRest,
    /// `comoving`: it joins or leaves moving with the link (a leak, a drip): no force.
    Comoving,
    /// `jet`: it crosses at `port` with `velocity` relative to the link (a spout, a nozzle): a thrust.
    Jet,
}

impl FluxKind {
    /// Every kind, by its attribute value.
    pub const ALL: [(&'static str, FluxKind); 3] = [
        ("at_rest", FluxKind::AtRest),
        ("comoving", FluxKind::Comoving),
        ("jet", FluxKind::Jet),
    ];

    /// Its attribute value.
    pub fn as_str(self) -> &'static str {
        FluxKind::ALL
            .iter()
            .find(|(_, k)| *k == self)
            .map_or("at_rest", |(s, _)| s)
    }
}

/// Deepest nesting of elements accepted.
pub const MAX_DEPTH: usize = 256;

/// Largest URDF accepted, in bytes: four times the largest CAD export we have seen (4 MB, 13,000 parts to
/// lump, parsed and generated in about a third of a second), and small enough that the derive cannot stall
/// rustc; a file of typical URDF reaches `xml::NODES_LIMIT` at about this size too.
pub const MAX_BYTES: usize = 16 << 20;

/// Parses URDF text; `file` names it in messages.
pub fn parse(file: &str, text: &str) -> Result<Urdf, Diagnostics> {
    // A byte-order mark is no character of the first line as an editor shows it: columns there count
    // from after it (roxmltree's and the line index's would be one too high).
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut errors = Errors::new(file);
    if text.len() > MAX_BYTES {
        errors.error(
            Pos { line: 1, col: 1 },
            format!(
                "the file is {} bytes; the limit is {} MiB ({MAX_BYTES} bytes)",
                text.len(),
                MAX_BYTES >> 20
            ),
        );
        return Err(errors.fail());
    }
    // roxmltree recurses once per level of nesting: a deep enough file would overflow the stack (of rustc,
    // in the derive). A URDF nests a handful of levels.
    if let Some(offset) = xml::scan_tags(text, MAX_DEPTH).too_deep {
        errors.error(
            pos_of_offset(text, offset),
            format!("elements nested more than {MAX_DEPTH} deep; a URDF needs a few levels"),
        );
        return Err(errors.fail());
    }
    let e = match roxmltree::Document::parse_with_options(text, xml::parsing_options()) {
        Ok(doc) => return read(file, &doc, LineIndex::new(text), errors),
        Err(e) => e,
    };
    // A namespace prefix used undeclared (Gazebo's, in old ROS descriptions) is declared and the parse
    // redone, its positions those of the file as written.
    // Where the file has another XML error too, that one is reported, at its place in the file as written
    // (not the prefix, which TinyXML and urdfdom accept).
    let (pos, message) = match xml::declare_prefixes(text, &e) {
        Some(declared) => {
            match roxmltree::Document::parse_with_options(&declared.text, xml::parsing_options()) {
                Ok(doc) => return read(file, &doc, LineIndex::skipping(text, &declared), errors),
                Err(other) => xml::declared_error(text, &declared, &other),
            }
        }
        None => xml::xml_error(text, &e),
    };
    errors.error(pos, message);
    Err(errors.fail())
}

/// Reads the robot of a parsed document, every error collected.
fn read(
    file: &str,
    doc: &roxmltree::Document<'_>,
    lines: LineIndex<'_>,
    errors: Errors,
) -> Result<Urdf, Diagnostics> {
    let mut parser = Parser { doc, lines, errors };
    let urdf = parser.robot(file);
    parser.errors.finish()?;
    Ok(urdf)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO: &str = r#"<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <link name="a">
    <inertial><origin xyz="0.1 0 0" rpy="0 0 0.5"/><mass value="2"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <time_varying mass="true" inertia="false"/>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"#;

    #[test]
    fn parses_with_positions() {
        let u = parse("two.urdf", TWO).unwrap();
        assert_eq!(u.robot, "two");
        assert_eq!(u.links.len(), 2);
        let a = &u.links[1];
        assert_eq!(a.pos, Pos { line: 4, col: 3 });
        let i = a.inertial.as_ref().unwrap();
        assert_eq!(i.mass, 2.0);
        assert_eq!(i.origin.rpy, [0.0, 0.0, 0.5]);
        assert_eq!(
            u.annotations,
            vec![Annotation {
                link: "a".into(),
                pos: Pos { line: 7, col: 5 },
                mass: true,
                inertia: false,
                flux: (FluxKind::AtRest, Pos { line: 7, col: 5 }),
                port: None,
                velocity: None,
            }]
        );
        assert_eq!(u.joints[0].axis.0, [0.0, 0.0, 1.0]);
        assert_eq!(u.joints[0].kind, JointKind::Revolute);
    }

    #[test]
    fn malformed_xml_names_position() {
        let e = parse(
            "bad.urdf",
            "<robot name=\"x\">\n  <link name=\"a\">\n</robot>",
        )
        .unwrap_err();
        let msg = e.to_string();
        assert!(msg.starts_with("bad.urdf:3:"), "{msg}");
        assert!(msg.contains("malformed xml"), "{msg}");
    }

    #[test]
    fn deep_nesting_is_refused_before_the_xml_parser_recurses() {
        let d = 100_000;
        let text = format!(
            "<robot name=\"r\">\n{}{}</robot>",
            "<a>".repeat(d),
            "</a>".repeat(d)
        );
        let e = parse("deep.urdf", &text).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("deep.urdf:2:{}: elements nested more than {MAX_DEPTH} deep; a URDF needs a few levels", 3 * MAX_DEPTH - 2)
        );
        // Tags inside a comment or CDATA do not count.
        let text = format!(
            "<robot name=\"r\"><!-- {} --><![CDATA[{}]]><link name=\"a\"/></robot>",
            "<b>".repeat(d),
            "<c>".repeat(d)
        );
        assert!(parse("ok.urdf", &text).is_ok());
    }

    #[test]
    fn a_file_past_the_node_limit_says_which_limit_at_a_real_position() {
        // 2 nodes (a text run and an element) every 5 bytes: well-formed, within the size limit, past the
        // node limit.
        let pairs = 600_000;
        let text = format!("<robot name=\"r\">{}</robot>", "x<a/>".repeat(pairs));
        assert!(text.len() < MAX_BYTES);
        let e = parse("big.urdf", &text).unwrap_err();
        let d = e.first();
        assert!(
            d.message
                .contains(&format!("more than {} XML nodes", xml::NODES_LIMIT)),
            "{d}"
        );
        // The document node and <robot> come first, then text/element pairs: the node past the limit
        // starts 5 bytes a pair into the text.
        let n = xml::NODES_LIMIT as usize;
        let col = 16 + (n - 2) / 2 * 5 + 1 + n % 2;
        assert_eq!(
            d.pos,
            Pos {
                line: 1,
                col: col as u32
            },
            "{d}"
        );
    }

    #[test]
    fn a_file_past_the_size_limit_says_so_before_parsing() {
        let text = format!(
            "<robot name=\"r\"><!-- {} --></robot>",
            " ".repeat(MAX_BYTES)
        );
        let e = parse("huge.urdf", &text).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "huge.urdf:1:1: the file is {} bytes; the limit is 16 MiB (16777216 bytes)",
                text.len()
            )
        );
    }

    /// An editor does not count a byte-order mark as a column: the errors on line 1 of a file saved with
    /// one are where they are without it, the XML parser's and the checks' alike.
    #[test]
    fn a_byte_order_mark_is_not_a_column() {
        for body in [
            r#"<robot><link name="a"/></robot>"#,
            r#"<robot name="r"><link name="a"><inertial><mass value="x"/></inertial></link></robot>"#,
            r#"<robot name="r"><link name="a"/><link name=></robot>"#,
        ] {
            let plain = parse("r.urdf", body).unwrap_err().to_string();
            let marked = parse("r.urdf", &format!("\u{feff}{body}"))
                .unwrap_err()
                .to_string();
            assert_eq!(marked, plain);
            assert!(plain.starts_with("r.urdf:1:"), "{plain}");
        }
        assert!(parse(
            "r.urdf",
            "\u{feff}<robot name=\"r\"><link name=\"a\"/></robot>"
        )
        .is_ok());
    }

    #[test]
    fn positions_are_those_of_a_scan_from_the_start() {
        // Multi-byte characters, long lines and many lines: the line index agrees with a plain count.
        let mut text = String::new();
        for i in 0..3000 {
            text += &format!("<!-- é{i} ü -->{}\n", "x".repeat(i % 1500));
        }
        let index = xml::LineIndex::new(&text);
        for offset in (0..text.len()).step_by(997).chain([text.len()]) {
            let mut o = offset;
            while !text.is_char_boundary(o) {
                o -= 1;
            }
            let before = &text[..o];
            let line = before.matches('\n').count() + 1;
            let col = before[before.rfind('\n').map_or(0, |i| i + 1)..]
                .chars()
                .count()
                + 1;
            assert_eq!(
                index.pos(offset),
                Pos {
                    line: line as u32,
                    col: col as u32
                },
                "{offset}"
            );
        }
    }

    #[test]
    fn collects_every_error() {
        let text = r#"<robot name="x"><link name="a"><inertial><mass value="heavy"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j" type="screw"><parent link="a"/><child link="b"/></joint>
<link name="b"><time_varying mass="yes"/></link></robot>"#;
        let e = parse("x.urdf", text).unwrap_err();
        assert_eq!(e.0.len(), 3, "{e}");
        assert!(e.0[0].message.contains("\"heavy\" is not a number"));
        assert!(e.0[1].message.contains("type \"screw\""));
        assert!(e.0[2].message.contains("mass=\"yes\""));
    }

    /// Gazebo's prefixes written undeclared, as old ROS descriptions do, are declared and their elements
    /// ignored as every tool's extension is: the robot is the one without them, and an error after them,
    /// on the root's line or below, is at its place in the file as written.
    #[test]
    fn undeclared_prefixes_are_declared_and_positions_kept() {
        let gazebo = r#"<?xml version="1.0"?>
<!-- a <comment> first -->
<robot name="fetch"><link name="base"/>
  <gazebo reference="base"><sensor:camera name="c"><controller:gazebo_ros_camera/></sensor:camera></gazebo>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <sensor:ray/></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
</robot>"#;
        let plain = r#"<?xml version="1.0"?>
<!-- a <comment> first -->
<robot name="fetch"><link name="base"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
</robot>"#;
        let (a, b) = (
            parse("f.urdf", gazebo).unwrap(),
            parse("f.urdf", plain).unwrap(),
        );
        assert_eq!(a.joints[0].axis.0, b.joints[0].axis.0);
        assert_eq!((a.links.len(), a.joints.len()), (2, 1));
        assert_eq!(a.joints[0].pos, Pos { line: 7, col: 3 });
        let bad = gazebo
            .replace(
                r#"<link name="base"/>"#,
                r#"<link name="base"><inertial><mass value="x"/></inertial></link>"#,
            )
            .replace(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 q"/>"#);
        let e = parse("f.urdf", &bad).unwrap_err().to_string();
        let col = bad.lines().nth(2).unwrap().find("value=").unwrap() + 1;
        assert!(e.contains(&format!("f.urdf:3:{col}: ")), "{e}");
        let col = bad.lines().nth(6).unwrap().find("xyz=\"0 0 q").unwrap() + 1;
        assert!(e.contains(&format!("f.urdf:7:{col}: ")), "{e}");
        let unclosed = gazebo.replace("</sensor:camera>", "");
        let e = parse("f.urdf", &unclosed).unwrap_err().to_string();
        assert!(
            e.starts_with("f.urdf:4:"),
            "the error of the file as written: {e}"
        );
        // Another XML error beside the prefixes is that error, at its place, not the prefix's: on a line
        // below the root's, and on the root's line after the declarations' insertion.
        let typo = gazebo.replace("</link>\n  <joint", "</lnk>\n  <joint");
        let e = parse("f.urdf", &typo).unwrap_err().to_string();
        let col = typo.lines().nth(5).unwrap().find("</lnk>").unwrap() + 1;
        assert!(
            e.contains(&format!("f.urdf:6:{col}: ")) && e.contains("'lnk'"),
            "{e}"
        );
        let on_root = gazebo.replace(r#"<link name="base"/>"#, r#"<link name="base" x=1/>"#);
        let e = parse("f.urdf", &on_root).unwrap_err().to_string();
        let col = on_root.lines().nth(2).unwrap().find("x=1").unwrap() + 3;
        assert!(e.contains(&format!("f.urdf:3:{col}: ")), "{e}");
    }

    /// Redundant data that other readers take is accepted where it agrees with what it repeats, and
    /// refused where it does not: `<axis rpy="0 0 0">`, and the lower entries of a symmetric `<inertia>`.
    #[test]
    fn a_zero_axis_rpy_and_equal_lower_entries_are_accepted_others_refused() {
        let robot = |axis: &str, inertia: &str| {
            format!(
                r#"<robot name="r"><link name="base"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0.1" ixz="0" iyy="1" iyz="0" izz="1" {inertia}/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 1 0" {axis}/></joint>
</robot>"#
            )
        };
        let plain = parse("r.urdf", &robot("", "")).unwrap();
        let redundant = parse(
            "r.urdf",
            &robot(r#"rpy="0 0 0""#, r#"iyx="0.1" izx="0" izy="0""#),
        );
        assert_eq!(redundant.unwrap(), plain);
        let text = robot(r#"rpy="0 0 1.57""#, r#"iyx="0.2" izy="x""#);
        let e = parse("r.urdf", &text).unwrap_err().to_string();
        let col = |what: &str| {
            text.lines()
                .find(|l| l.contains(what))
                .unwrap()
                .find(what)
                .unwrap()
                + 1
        };
        for want in [
            format!("r.urdf:3:{}: <axis> of joint \"j\" has rpy=\"0 0 1.57\", which no URDF reader applies to an axis; write the direction it means in xyz", col("rpy=")),
            format!("r.urdf:2:{}: <inertia> of link \"a\": iyx=\"0.2\" is not ixy=\"0.1\"; the tensor is symmetric", col("iyx=")),
            format!("r.urdf:2:{}: <inertia> of link \"a\": izy=\"x\": \"x\" is not a number", col("izy=")),
        ] {
            assert!(e.contains(&want), "{want}\nnot in\n{e}");
        }
        // A NaN lower entry is not its twin either (a comparison with NaN is never within a tolerance).
        let nan = robot(r#"rpy="0 0 0""#, r#"iyx="nan""#);
        let e = parse("r.urdf", &nan).unwrap_err().to_string();
        assert!(e.contains("iyx=\"NaN\" is not ixy=\"0.1\""), "{e}");
    }

    /// An attribute of another namespace on `<time_varying>` belongs to another tool, as on every element:
    /// ignored, whatever its local name (before, `x:foo` was refused as an unknown "foo" and `x:inertia`
    /// passed the check but was not read).
    #[test]
    fn a_namespaced_annotation_attribute_belongs_to_another_tool() {
        let robot = |extra: &str| {
            format!(
                r#"<robot name="r" xmlns:x="urn:x"><link name="base"/>
<link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial><time_varying mass="true"{extra}/></link>
<joint name="j" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint></robot>"#
            )
        };
        let plain = parse("r.urdf", &robot("")).unwrap();
        for extra in [r#" x:foo="1""#, r#" x:inertia="true""#] {
            assert_eq!(parse("r.urdf", &robot(extra)).unwrap(), plain, "{extra}");
        }
        let e = parse("r.urdf", &robot(r#" foo="1""#))
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown attribute \"foo\""), "{e}");
    }
}
