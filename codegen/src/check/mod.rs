//! Checks: every rule a URDF must satisfy to be modelled exactly, each a small `check_*` function that says
//! what the rule is and why. [`check`] runs them in turn and collects every violation before failing. What
//! passes is a tree whose moving joints form one serial chain, with physical inertial data and annotations
//! on links that move, that [`crate::chain`] turns into bodies without any further check: every refusal of
//! the generator is here.
//!
//! - `tree`: names, joints, the root, reachability, the serial chain, the number of joints;
//! - `inertial`: origins and inertial data (finite, of a robot's size, physical);
//! - `annotation`: the `<time_varying>` annotations.

mod annotation;
mod inertial;
mod tree;

use std::collections::HashMap;

use crate::diag::{Diagnostics, Errors};
use crate::urdf::Urdf;

pub use inertial::{symmetric_eigenvalues, tensor_problem, Accepted, TensorProblem, POINT_EXTENT};

/// Most moving joints accepted. The generated code grows faster than n (C and the regressor about as n²),
/// and past this neither generation nor a release build keeps its budget (3 s; 60 s and 1.5 GB): at 30
/// joints `tvdyn generate` takes 3.9–4.2 s and the release build 85 s (BENCHMARKS.md §4), so the input is
/// refused up front instead of loading rustc for minutes.
pub const MAX_DOF: usize = 24;

/// Largest magnitude accepted for a length, an angle, a mass or a moment of inertia. URDF is in SI units: a
/// value beyond 10⁶ m, rad, kg or kg·m² is a unit error or a typo, and the model multiplies several of them
/// (m·l²·l², …), which would overflow to an infinite or NaN constant in the generated code. With every
/// input within it, whatever a chain composes stays finite: a rotation is orthonormal, so the composed
/// translations of the ≤ 4 MB a URDF may hold (about 10⁴ links) stay below 10¹¹ m, lumped masses below 10¹¹
/// kg and inertias below 10³³ kg·m², and the model's products of them far below the range of a double.
pub const MAX_MAGNITUDE: f64 = 1e6;

/// A URDF that passed every check, with its tree resolved.
#[derive(Debug)]
pub struct Checked<'a> {
    /// The input.
    pub urdf: &'a Urdf,
    /// Index of the root link.
    pub root: usize,
    /// For each link, the index of the joint whose child it is (None for the root).
    pub parent_joint: Vec<Option<usize>>,
    /// For each link, the joints whose parent it is, in file order.
    pub child_joints: Vec<Vec<usize>>,
    /// Link index by name.
    pub link_index: HashMap<&'a str, usize>,
    /// For each link, its annotation (index into `urdf.annotations`).
    pub annotation: Vec<Option<usize>>,
    /// The inertial data `accept_inertia` took as written, in file order.
    pub accepted_inertia: Vec<AcceptedInertia>,
}

/// A link's inertial data taken as written by `accept_inertia` ([`check_accepting`]).
#[derive(Clone, Debug, PartialEq)]
pub struct AcceptedInertia {
    /// The link.
    pub link: String,
    /// The line of its `<inertia>`.
    pub line: u32,
    /// What no body has, though it cannot make M indefinite.
    pub accepted: Accepted,
}

impl std::fmt::Display for AcceptedInertia {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "link {:?} (line {}): {}",
            self.link, self.line, self.accepted
        )
    }
}

/// The tree of links and joints as far as the joints could be resolved.
#[derive(Debug)]
struct Tree {
    /// For each link, the joint whose child it is.
    parent_joint: Vec<Option<usize>>,
    /// For each link, the joints whose parent it is, in file order.
    child_joints: Vec<Vec<usize>>,
}

/// Runs every check.
pub fn check(urdf: &Urdf) -> Result<Checked<'_>, Diagnostics> {
    check_accepting(urdf, &[])
}

/// Runs every check, taking the inertial data of the links named in `accept_inertia` as written where they
/// are positive semi-definite but no body's (a massless body's inertia, a tensor past the triangle
/// inequality: each body adds J_bᵀ I_b J_b ⪰ 0 to M all the same); a name that is no link, or whose data
/// need no such statement, is refused, so that the statement cannot outlive the file it was made of.
pub fn check_accepting<'a>(
    urdf: &'a Urdf,
    accept_inertia: &[String],
) -> Result<Checked<'a>, Diagnostics> {
    let mut errors = Errors::new(urdf.file.clone());
    let link_index = tree::check_unique_names(urdf, &mut errors);
    if !tree::check_has_links(urdf, &mut errors) {
        return Err(errors.fail());
    }
    let tree = tree::check_joints_connect_links(urdf, &link_index, &mut errors);
    check_each_joint(urdf, &mut errors);
    let roots = tree::check_one_root(urdf, &link_index, &tree, &mut errors);
    let root = roots.first().copied().unwrap_or(0);
    let single_root = roots.len() == 1;
    if single_root {
        tree::check_reachable(urdf, &link_index, &tree, root, &mut errors);
    }
    // The chain's shape is only meaningful for a tree.
    if errors.is_ok() {
        tree::check_serial(urdf, &link_index, &tree, root, &mut errors);
        tree::check_joint_count(urdf, &mut errors);
    }
    let base = match single_root {
        true => tree::fixed_to_root(urdf, &link_index, &tree, root),
        false => vec![false; urdf.links.len()],
    };
    let accepted_inertia = check_each_inertial(urdf, &base, accept_inertia, &mut errors);
    inertial::check_accepted_links_exist(&mut errors, urdf, accept_inertia);
    let annotation =
        annotation::check_annotations(urdf, &link_index, single_root.then_some(root), &mut errors);
    // Where an annotated link hangs is only meaningful once the tree is sound.
    if errors.is_ok() {
        annotation::check_annotated_links_move(
            urdf,
            &link_index,
            &tree,
            &annotation,
            root,
            &mut errors,
        );
    }
    errors.finish()?;
    Ok(Checked {
        urdf,
        root,
        parent_joint: tree.parent_joint,
        child_joints: tree.child_joints,
        link_index,
        annotation,
        accepted_inertia,
    })
}

/// The rules of a joint alone: its type, its axis, its origin's numbers.
fn check_each_joint(urdf: &Urdf, errors: &mut Errors) {
    for joint in &urdf.joints {
        tree::check_joint_kind(joint, errors);
        tree::check_axis(joint, errors);
        tree::check_limit(joint, errors);
        inertial::check_origin(errors, &joint.origin, &format!("joint \"{}\"", joint.name));
    }
}

/// Each link's inertial data: a body's rules where the link moves (waived for `accept_inertia`'s links
/// where the data cannot make M indefinite, and listed), numbers alone where it is fixed to the base
/// (`base`), and an `accept_inertia` that names a link with nothing to accept refused.
fn check_each_inertial(
    urdf: &Urdf,
    base: &[bool],
    accept_inertia: &[String],
    errors: &mut Errors,
) -> Vec<AcceptedInertia> {
    let mut accepted_inertia = Vec::new();
    for (link, &fixed) in urdf.links.iter().zip(base) {
        let accept = accept_inertia.contains(&link.name);
        match (&link.inertial, fixed) {
            (Some(inertial), false) => {
                if let Some(accepted) =
                    inertial::check_inertial(errors, &link.name, inertial, accept)
                {
                    accepted_inertia.push(AcceptedInertia {
                        link: link.name.clone(),
                        line: inertial.inertia_pos.line,
                        accepted,
                    });
                }
            }
            (Some(inertial), true) => {
                inertial::check_base_inertial(errors, &link.name, inertial);
                if accept {
                    inertial::refuse_accepted_on_base(errors, &link.name, inertial);
                }
            }
            (None, _) if accept => inertial::refuse_accepted_without_inertial(errors, link),
            (None, _) => {}
        }
    }
    accepted_inertia
}

#[cfg(test)]
mod tests {
    use super::*;

    fn errors(body: &str) -> String {
        let text = format!("<robot name=\"r\">\n{body}\n</robot>");
        let urdf = crate::urdf::parse("r.urdf", &text).unwrap();
        match check(&urdf) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    }

    const INERTIAL: &str = r#"<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>"#;

    fn joint(name: &str, kind: &str, parent: &str, child: &str) -> String {
        format!(
            r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><axis xyz="0 0 1"/></joint>"#
        )
    }

    #[test]
    fn each_rule_names_the_element() {
        let l = |n: &str| format!(r#"<link name="{n}">{INERTIAL}</link>"#);
        let ok = format!("{}{}{}", l("a"), l("b"), joint("j", "revolute", "a", "b"));
        assert_eq!(errors(&ok), "");
        let cases: Vec<(String, &str)> = vec![
            (
                format!("{}{}{}", l("a"), l("a"), joint("j", "revolute", "a", "a")),
                "link \"a\" is defined twice",
            ),
            (
                format!("{}{}{}", l("a"), l("b"), joint("j", "revolute", "a", "c")),
                "unknown child link \"c\"",
            ),
            (
                format!("{}{}{}", l("a"), l("b"), l("c")) + &joint("j", "revolute", "a", "b"),
                "second root",
            ),
            (
                format!(
                    "{}{}{}{}",
                    l("a"),
                    l("b"),
                    joint("j", "revolute", "a", "b"),
                    joint("k", "revolute", "b", "a")
                ),
                "no root link",
            ),
            (
                format!(
                    "{}{}{}{}{}",
                    l("a"),
                    l("b"),
                    l("c"),
                    joint("j", "revolute", "a", "b"),
                    joint("k", "prismatic", "a", "c")
                ),
                "moving branch at link \"a\"",
            ),
            (
                format!("{}{}{}", l("a"), l("b"), joint("j", "floating", "a", "b")),
                "joint \"j\" is floating",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    l("b"),
                    joint("j", "revolute", "a", "b").replace("0 0 1", "0 0 0")
                ),
                "a zero axis",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><inertial><mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "<mass> of link \"b\" is -1",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3"/></inertial></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "violates the triangle inequality",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="2" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "not positive semi-definite",
            ),
            (
                format!(
                    "{}{}{}{}",
                    l("a"),
                    l("b"),
                    joint("j", "revolute", "a", "b"),
                    r#"<time_varying link="zz" mass="true"/>"#
                ),
                "names an unknown link \"zz\"",
            ),
            (
                format!(
                    "{}{}{}",
                    l("a"),
                    r#"<link name="b"><time_varying mass="true"/></link>"#,
                    joint("j", "revolute", "a", "b")
                ),
                "has no <inertial>",
            ),
        ];
        for (body, want) in cases {
            let e = errors(&body);
            assert!(e.starts_with("r.urdf:"), "{e}");
            assert!(e.contains(want), "{want:?} not in {e:?}");
        }
    }

    /// The base (the root and what is fixed to it) never moves: whether its inertial data describe a body
    /// does not matter, and real URDFs (Bullet's KUKA iiwa) give it a zero mass with a tensor; the same data
    /// on a link that moves are refused, and non-finite values are refused anywhere.
    #[test]
    fn the_bases_inertial_data_need_only_be_numbers() {
        let massless_tensor = r#"<inertial><mass value="0"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/></inertial>"#;
        let triangle = r#"<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3"/></inertial>"#;
        let link = |n: &str, inertial: &str| format!(r#"<link name="{n}">{inertial}</link>"#);
        // root a, fixed to it f (and, through f, g), then the moving joint j to b.
        let robot = |a: &str, f: &str, g: &str, b: &str| {
            [
                link("a", a),
                link("f", f),
                link("g", g),
                link("b", b),
                joint("af", "fixed", "a", "f"),
                joint("fg", "fixed", "f", "g"),
                joint("j", "revolute", "g", "b"),
            ]
            .concat()
        };
        assert_eq!(
            errors(&robot(massless_tensor, triangle, massless_tensor, INERTIAL)),
            ""
        );
        let moving = errors(&robot(INERTIAL, INERTIAL, INERTIAL, massless_tensor));
        assert!(
            moving.contains("link \"b\" has zero mass but a non-zero <inertia>"),
            "{moving}"
        );
        let moving = errors(&robot(INERTIAL, INERTIAL, INERTIAL, triangle));
        assert!(
            moving.contains("<inertia> of link \"b\" violates the triangle inequality"),
            "{moving}"
        );
        let nan = INERTIAL.replace(r#"mass value="1""#, r#"mass value="NaN""#);
        let e = errors(&robot(&nan, INERTIAL, INERTIAL, INERTIAL));
        assert!(e.contains("<mass> of link \"a\" is NaN"), "{e}");
        let inf = INERTIAL.replace(r#"izz="1""#, r#"izz="inf""#);
        let e = errors(&robot(INERTIAL, &inf, INERTIAL, INERTIAL));
        assert!(e.contains("<inertia> of link \"f\""), "{e}");
    }

    /// `accept_inertia` waives the two rules that say no body has a tensor (the triangle inequality, a
    /// massless body's inertia) and records what it took; every other rule still holds on the named link,
    /// and a name that is no link, or whose data need no such statement, is refused.
    #[test]
    fn accept_inertia_takes_what_no_body_has_and_refuses_the_rest() {
        let inertial = |m: &str, izz: &str, ixy: &str| {
            format!(
                r#"<inertial><mass value="{m}"/><inertia ixx="1" ixy="{ixy}" ixz="0" iyy="1" iyz="0" izz="{izz}"/></inertial>"#
            )
        };
        let robot = |b: &str, c: &str| {
            let text = format!(
                "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\">{b}</link>\n<link name=\"c\">{c}</link>\n{}\n{}\n</robot>",
                joint("j", "revolute", "a", "b"),
                joint("k", "revolute", "b", "c")
            );
            crate::urdf::parse("r.urdf", &text).unwrap()
        };
        let names = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let triangle = inertial("1", "3", "0");
        let massless = inertial("0", "1", "0");
        let urdf = robot(&triangle, &massless);
        let refused = check(&urdf).unwrap_err().to_string();
        assert!(refused.contains("r.urdf:3:"), "{refused}");
        assert!(
            refused
                .contains("`accept_inertia = [\"b\"]` (`--accept-inertia b`) takes it as written"),
            "{refused}"
        );
        assert!(refused.contains("`accept_inertia = [\"c\"]`"), "{refused}");
        let checked = check_accepting(&urdf, &names(&["c", "b"])).unwrap();
        let taken: Vec<(String, u32, Accepted)> = checked
            .accepted_inertia
            .iter()
            .map(|a| (a.link.clone(), a.line, a.accepted))
            .collect();
        assert_eq!(
            taken,
            [
                (
                    "b".to_string(),
                    3,
                    Accepted {
                        moments: [1.0, 1.0, 3.0],
                        massless: false,
                        past_triangle: true
                    }
                ),
                (
                    "c".to_string(),
                    4,
                    Accepted {
                        moments: [1.0, 1.0, 1.0],
                        massless: true,
                        past_triangle: false
                    }
                ),
            ]
        );
        assert!(checked.accepted_inertia[0]
            .to_string()
            .contains("past the triangle inequality by 50.0 %"));
        let rod = Accepted {
            moments: [0.0, 0.0, 3e-6],
            massless: false,
            past_triangle: true,
        }
        .to_string();
        assert!(
            rod.ends_with("past the triangle inequality with the two smaller zero"),
            "{rod}"
        );
        // Accepting one leaves the other refused.
        let e = check_accepting(&urdf, &names(&["b"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("link \"c\" has zero mass") && !e.contains("link \"b\""),
            "{e}"
        );
        let cases = [
            (robot(&inertial("1", "1", "2"), ""), names(&["b"]), "not positive semi-definite: principal moments -1.000000e0, 1.000000e0, 3.000000e0 (`accept_inertia` takes a tensor past the triangle inequality, not a negative moment"),
            (robot(&inertial("0", "1", "2"), ""), names(&["b"]), "<inertia> of link \"b\" is not positive semi-definite"),
            (robot(&inertial("1", "1", "0"), ""), names(&["b"]), "r.urdf:3:43: accept_inertia names link \"b\", whose <inertia> is a body's (mass 1, principal moments 1.000000e0, 1.000000e0, 1.000000e0): nothing to accept"),
            (robot(&inertial("0", "0", "0").replace("ixx=\"1\"", "ixx=\"0\"").replace("iyy=\"1\"", "iyy=\"0\""), ""), names(&["b"]), "accept_inertia names link \"b\", whose <inertia> is a body's (mass 0,"),
            (robot(&triangle, ""), names(&["b", "cc"]), "r.urdf:1:1: accept_inertia: robot \"r\" has no link \"cc\""),
            (robot(&triangle, ""), names(&["b", "c"]), "r.urdf:4:1: accept_inertia names link \"c\", which has no <inertial>: nothing to accept"),
            (robot(&triangle, ""), names(&["b", "a"]), "accept_inertia names link \"a\", which has no <inertial>"),
        ];
        for (urdf, accept, want) in cases {
            let e = check_accepting(&urdf, &accept).unwrap_err().to_string();
            assert!(e.contains(want), "{want:?} not in {e:?}");
        }
        // A massless link past the triangle inequality breaks both rules, and both are listed.
        let both = robot(&inertial("0", "3", "0"), "");
        let checked = check_accepting(&both, &names(&["b"])).unwrap();
        assert_eq!(
            checked.accepted_inertia[0].to_string(),
            "link \"b\" (line 3): zero mass with principal moments 1.000000e0 + 1.000000e0 < 3.000000e0, past the triangle inequality by 50.0 %"
        );
        // Where accepting cannot help (a massless tensor with a negative moment), the refusal does not offer it.
        let e = check(&robot(&inertial("0", "1", "2"), ""))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("nor is this one positive semi-definite") && !e.contains("accept_inertia"),
            "{e}"
        );
        // A link fixed to the base enters no term: naming it accepts nothing.
        let text = format!(
            "<robot name=\"r\"><link name=\"a\"/><link name=\"f\">{triangle}</link><link name=\"b\">{}</link>{}{}</robot>",
            inertial("1", "1", "0"),
            joint("af", "fixed", "a", "f"),
            joint("j", "revolute", "f", "b")
        );
        let urdf = crate::urdf::parse("r.urdf", &text).unwrap();
        assert!(check(&urdf).is_ok());
        let e = check_accepting(&urdf, &names(&["f"]))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("accept_inertia names link \"f\", which is fixed to the base"),
            "{e}"
        );
    }
}
