//! The elements of a URDF, one method each, with the position of every piece.

use super::near_miss::near_miss;
use super::xml::{is_non_finite_word, LineIndex};
use super::{Annotation, FluxKind, Inertial, Joint, JointKind, Limit, Link, Mimic, Origin, Urdf};
use crate::diag::{Errors, Pos};

/// Where `node` is, for a message: `joint "j"`, `the <inertial> of link "a"`, `<visual>`.
fn place_of(node: XmlNode<'_, '_>) -> String {
    let parent = node.parent_element();
    let owner = node
        .ancestors()
        .skip(1)
        .find(|a| matches!(a.tag_name().name(), "link" | "joint") && a.attribute("name").is_some());
    let named = |e: XmlNode<'_, '_>| {
        format!(
            "{} \"{}\"",
            e.tag_name().name(),
            e.attribute("name").unwrap_or_default()
        )
    };
    match (parent, owner) {
        (Some(p), Some(o)) if p == o => named(o),
        (Some(p), Some(o)) => format!("the <{}> of {}", p.tag_name().name(), named(o)),
        (Some(p), None) => format!("<{}>", p.tag_name().name()),
        (None, _) => "the document".to_string(),
    }
}

/// The parse of one document into [`Urdf`], collecting every error.
pub(super) struct Parser<'a, 'input> {
    pub(super) doc: &'a roxmltree::Document<'input>,
    pub(super) lines: LineIndex<'input>,
    pub(super) errors: Errors,
}

type XmlNode<'a, 'input> = roxmltree::Node<'a, 'input>;

/// The elements a URDF reader reads inside each element, and ours, `<time_varying>`.
const ROBOT_CHILDREN: &[&str] = &[
    "link",
    "joint",
    "material",
    "transmission",
    "gazebo",
    "time_varying",
];
const LINK_CHILDREN: &[&str] = &["inertial", "visual", "collision", "time_varying"];
/// The attributes of `<time_varying>` (`link` only directly inside `<robot>`).
/// The attributes of `<inertia>`, in the order of [`crate::urdf::Inertial::inertia`].
const MOMENTS: [&str; 6] = ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"];
/// The tensor's lower entries, which some exporters write too (MATLAB's, the Robotiq FT 300's file), each
/// with its twin among [`MOMENTS`].
const TRANSPOSED: [(&str, &str); 3] = [("iyx", "ixy"), ("izx", "ixz"), ("izy", "iyz")];
/// What `<inertia>` may carry: the six moments and, where they equal their twins, the lower entries.
const INERTIA_ATTRIBUTES: [&str; 9] = [
    "ixx", "ixy", "ixz", "iyy", "iyz", "izz", "iyx", "izx", "izy",
];

const ANNOTATION_ATTRIBUTES: &[&str] = &["mass", "inertia", "flux", "port", "velocity", "link"];
const INERTIAL_CHILDREN: &[&str] = &["origin", "mass", "inertia"];
const JOINT_CHILDREN: &[&str] = &[
    "parent",
    "child",
    "origin",
    "axis",
    "limit",
    "dynamics",
    "calibration",
    "mimic",
    "safety_controller",
];

impl<'a, 'input> Parser<'a, 'input> {
    fn pos(&self, node: XmlNode<'a, 'input>) -> Pos {
        self.lines.pos(node.range().start)
    }

    /// Where attribute `name` of `node` starts (or the node, if it has no such attribute).
    fn attr_pos(&self, node: XmlNode<'a, 'input>, name: &str) -> Pos {
        let at = node
            .attributes()
            .find(|a| a.name() == name)
            .map_or(node.range().start, |a| a.range().start);
        self.lines.pos(at)
    }

    /// The child elements of `node` in the URDF's namespace (the root's, none in practice): an element of
    /// another namespace (`<sim:link>`, `<drake:joint>`) is a tool's extension, not URDF, and is ignored.
    fn elements(&self, node: XmlNode<'a, 'input>) -> impl Iterator<Item = XmlNode<'a, 'input>> {
        let ns = self.doc.root_element().tag_name().namespace();
        node.children()
            .filter(move |n| n.is_element() && n.tag_name().namespace() == ns)
    }

    /// The child elements of `node` named `tag`, in the URDF's namespace.
    fn named(
        &self,
        node: XmlNode<'a, 'input>,
        tag: &'static str,
    ) -> impl Iterator<Item = XmlNode<'a, 'input>> {
        self.elements(node)
            .filter(move |n| n.tag_name().name() == tag)
    }

    /// Refuses the children of `node` that are near misses of the elements a reader reads there (`known`),
    /// which would otherwise be ignored and drop what they hold; `what` names `node` in the message. Returns
    /// the elements that were nearly given, so that the caller does not also report them missing.
    fn near_misses(
        &mut self,
        node: XmlNode<'a, 'input>,
        known: &[&'static str],
        what: &str,
    ) -> Vec<&'static str> {
        self.near_misses_except(node, known, &[], what)
    }

    /// [`Self::near_misses`], leaving alone the children named in `except` (reported otherwise).
    fn near_misses_except(
        &mut self,
        node: XmlNode<'a, 'input>,
        known: &[&'static str],
        except: &[&str],
        what: &str,
    ) -> Vec<&'static str> {
        let mut meant = Vec::new();
        let slips: Vec<(XmlNode<'a, 'input>, &'static str)> = self
            .elements(node)
            .filter(|c| !except.contains(&c.tag_name().name()))
            .filter_map(|c| near_miss(c.tag_name().name(), known).map(|k| (c, k)))
            .collect();
        for (child, k) in slips {
            let p = self.pos(child);
            let found = child.tag_name().name();
            self.errors.error(
                p,
                format!("{what} has an element <{found}>, which URDF readers ignore; did you mean <{k}>?"),
            );
            meant.push(k);
        }
        meant
    }

    /// `<time_varying>` (or a near miss of it) anywhere but directly inside `<link>` or `<robot>` is ignored
    /// by every reader, and the link it was meant for would silently keep its nominal mass.
    fn misplaced_annotations(&mut self) {
        let root = self.doc.root_element();
        let ns = root.tag_name().namespace();
        let misplaced: Vec<XmlNode<'a, 'input>> = root
            .descendants()
            .filter(|n| n.is_element() && n.tag_name().namespace() == ns)
            .filter(|n| {
                let name = n.tag_name().name();
                name == "time_varying" || near_miss(name, &["time_varying"]).is_some()
            })
            .filter(|n| {
                let parent = n.parent_element().map(|p| p.tag_name().name());
                !matches!(parent, Some("link" | "robot")) && *n != root
            })
            .collect();
        for node in misplaced {
            let p = self.pos(node);
            let found = node.tag_name().name();
            let message = format!(
                "<{found}> inside {} is ignored there; did you mean <time_varying> inside <link>?",
                place_of(node)
            );
            self.errors.error(p, message);
        }
    }

    pub(super) fn robot(&mut self, file: &str) -> Urdf {
        let root = self.doc.root_element();
        let mut urdf = Urdf {
            file: file.to_string(),
            robot: String::new(),
            robot_pos: self.pos(root),
            links: Vec::new(),
            joints: Vec::new(),
            annotations: Vec::new(),
        };
        if root.tag_name().name() != "robot" {
            self.errors.error(
                urdf.robot_pos,
                format!(
                    "expected the root element <robot>, found <{}>",
                    root.tag_name().name()
                ),
            );
            return urdf;
        }
        if let Some(name) = self.name(root, "robot") {
            urdf.robot = name;
        }
        self.near_misses(root, ROBOT_CHILDREN, "<robot>");
        self.misplaced_annotations();
        let children: Vec<_> = self.elements(root).collect();
        for child in children {
            match child.tag_name().name() {
                "link" => {
                    if let Some((link, annotations)) = self.link(child) {
                        urdf.links.push(link);
                        urdf.annotations.extend(annotations);
                    }
                }
                "joint" => {
                    if let Some(joint) = self.joint(child) {
                        urdf.joints.push(joint);
                    }
                }
                "time_varying" => {
                    let pos = self.pos(child);
                    match child.attribute("link") {
                        Some(link) => {
                            if let Some(a) = self.annotation(child, link.to_string()) {
                                urdf.annotations.push(a);
                            }
                        }
                        None => self.errors.error(
                            pos,
                            "<time_varying> directly inside <robot> needs a link attribute naming the annotated link",
                        ),
                    }
                }
                "robot" => {
                    let pos = self.pos(child);
                    self.errors.error(
                        pos,
                        "a second <robot> element inside <robot>; a URDF describes one robot",
                    );
                }
                // <material>, <transmission>, <gazebo>, ...: not dynamics.
                _ => {}
            }
        }
        urdf
    }

    /// Refuses attributes other than `allowed` on an element whose data enter the model: a misspelt `rpy`
    /// or `izz` would otherwise be silently replaced by its default. Namespaced attributes (tool
    /// extensions) are left alone.
    fn known_attributes(&mut self, node: XmlNode<'a, 'input>, allowed: &[&str], what: &str) {
        for a in node.attributes() {
            if a.namespace().is_none() && !allowed.contains(&a.name()) {
                let p = self.attr_pos(node, a.name());
                self.errors.error(
                    p,
                    format!(
                        "{what} has an unknown attribute \"{}\"; expected {}",
                        a.name(),
                        allowed.join(", ")
                    ),
                );
            }
        }
    }

    fn name(&mut self, node: XmlNode<'a, 'input>, what: &str) -> Option<String> {
        match node.attribute("name") {
            Some(name) if !name.trim().is_empty() => Some(name.to_string()),
            Some(_) => {
                let pos = self.pos(node);
                self.errors
                    .error(pos, format!("<{what}> has an empty name"));
                None
            }
            None => {
                let pos = self.pos(node);
                self.errors
                    .error(pos, format!("<{what}> has no name attribute"));
                None
            }
        }
    }

    fn link(&mut self, node: XmlNode<'a, 'input>) -> Option<(Link, Vec<Annotation>)> {
        let name = self.name(node, "link")?;
        let pos = self.pos(node);
        let mut inertial = None;
        let mut annotations = Vec::new();
        // <mass> and <inertia> directly inside a link have a message of their own.
        self.near_misses_except(
            node,
            LINK_CHILDREN,
            &["mass", "inertia"],
            &format!("link \"{name}\""),
        );
        let children: Vec<_> = self.elements(node).collect();
        for child in children {
            match child.tag_name().name() {
                "inertial" => {
                    if inertial.is_some() {
                        let p = self.pos(child);
                        self.errors
                            .error(p, format!("link \"{name}\" has a second <inertial>"));
                    } else {
                        inertial = self.inertial(&name, child);
                    }
                }
                "time_varying" => {
                    let target = child.attribute("link").unwrap_or(&name).to_string();
                    if target != name {
                        let p = self.attr_pos(child, "link");
                        self.errors.error(
                            p,
                            format!(
                                "<time_varying link=\"{target}\"> inside link \"{name}\": inside a link the \
                                 annotation applies to that link; omit the attribute"
                            ),
                        );
                        continue;
                    }
                    annotations.extend(self.annotation(child, name.clone()));
                }
                // A common slip that would silently leave the link massless.
                tag @ ("mass" | "inertia") => {
                    let p = self.pos(child);
                    self.errors.error(
                        p,
                        format!(
                            "<{tag}> directly inside link \"{name}\"; it belongs inside <inertial>"
                        ),
                    );
                }
                _ => {}
            }
        }
        Some((
            Link {
                name,
                pos,
                inertial,
            },
            annotations,
        ))
    }

    fn annotation(&mut self, node: XmlNode<'a, 'input>, link: String) -> Option<Annotation> {
        let pos = self.pos(node);
        let ok = self.annotation_is_attributes(node, &link);
        let mass = self.annotation_flag(node, "mass", &link);
        let inertia = self.annotation_flag(node, "inertia", &link);
        let flux = self.flux(node, &link);
        let what = format!("<time_varying> of link \"{link}\"");
        let mut located = |key: &str| -> Result<Option<([f64; 3], Pos)>, ()> {
            node.attribute(key)
                .map(|_| {
                    let at = self.attr_pos(node, key);
                    self.numbers::<3>(node, key, &what)
                        .map(|v| (v, at))
                        .ok_or(())
                })
                .transpose()
        };
        let (port, velocity) = (located("port"), located("velocity"));
        match (mass, inertia, flux, port, velocity) {
            (Some(mass), Some(inertia), Some(flux), Ok(port), Ok(velocity)) if ok => {
                Some(Annotation {
                    link,
                    pos,
                    mass,
                    inertia,
                    flux,
                    port,
                    velocity,
                })
            }
            _ => None,
        }
    }

    /// `<time_varying>`'s settings are its attributes, each a known one: a child element, or an attribute
    /// misspelt, would be silently ignored. Whether it is so.
    fn annotation_is_attributes(&mut self, node: XmlNode<'a, 'input>, link: &str) -> bool {
        let mut ok = true;
        for child in node.children().filter(|n| n.is_element()) {
            let p = self.pos(child);
            self.errors.error(
                p,
                format!(
                    "<time_varying> of link \"{link}\" has a child element <{}>, which nothing reads; its settings are attributes (mass=\"true\", inertia=\"true\")",
                    child.tag_name().name()
                ),
            );
            ok = false;
        }
        // An attribute of another namespace belongs to another tool, as everywhere (`known_attributes`).
        for a in node.attributes().filter(|a| a.namespace().is_none()) {
            if !ANNOTATION_ATTRIBUTES.contains(&a.name()) {
                let p = self.attr_pos(node, a.name());
                let hint = match near_miss(a.name(), ANNOTATION_ATTRIBUTES) {
                    Some(meant) => format!("did you mean {meant}?"),
                    None => "expected mass, inertia, flux, port or velocity".into(),
                };
                self.errors.error(
                    p,
                    format!(
                        "<time_varying> of link \"{link}\" has an unknown attribute \"{}\"; {hint}",
                        a.name()
                    ),
                );
                ok = false;
            }
        }
        ok
    }

    /// `mass` or `inertia`: `"true"` or `"false"` (default false); `None` after reporting anything else.
    fn annotation_flag(
        &mut self,
        node: XmlNode<'a, 'input>,
        key: &str,
        link: &str,
    ) -> Option<bool> {
        match node.attribute(key) {
            None => Some(false),
            Some("true") => Some(true),
            Some("false") => Some(false),
            Some(other) => {
                let at = node
                    .attributes()
                    .find(|a| a.name() == key)
                    .map_or(node.range().start, |a| a.range().start);
                let p = self.lines.pos(at);
                self.errors.error(
                    p,
                    format!("<time_varying> of link \"{link}\": {key}=\"{other}\", expected \"true\" or \"false\""),
                );
                None
            }
        }
    }

    /// `flux="at_rest|comoving|jet"` (default `at_rest`) and where it is.
    fn flux(&mut self, node: XmlNode<'a, 'input>, link: &str) -> Option<(FluxKind, Pos)> {
        let Some(value) = node.attribute("flux") else {
            return Some((FluxKind::AtRest, self.pos(node)));
        };
        let at = self.attr_pos(node, "flux");
        if let Some(&(_, kind)) = FluxKind::ALL.iter().find(|(name, _)| *name == value) {
            return Some((kind, at));
        }
        let names: Vec<&'static str> = FluxKind::ALL.iter().map(|(name, _)| *name).collect();
        let hint = match near_miss(value, &names) {
            Some(meant) => format!("; did you mean \"{meant}\"?"),
            None => String::new(),
        };
        self.errors.error(
            at,
            format!("<time_varying> of link \"{link}\": flux=\"{value}\", expected \"at_rest\", \"comoving\" or \"jet\"{hint}"),
        );
        None
    }

    fn numbers<const K: usize>(
        &mut self,
        node: XmlNode<'a, 'input>,
        key: &str,
        what: &str,
    ) -> Option<[f64; K]> {
        let text = node.attribute(key)?;
        let pos = self.attr_pos(node, key);
        let parts: Vec<&str> = text.split_whitespace().collect();
        if parts.len() != K {
            // `xyz="0,0.1,0"` is the usual slip: URDF separates numbers by spaces.
            let commas = text.split(',').count() == K && parts.len() < K;
            let hint = if commas {
                "; URDF separates numbers by spaces, not commas"
            } else {
                ""
            };
            self.errors.error(
                pos,
                format!(
                    "{what}: {key}=\"{text}\" has {} numbers, expected {K}{hint}",
                    parts.len()
                ),
            );
            return None;
        }
        let mut out = [0.0; K];
        for (o, p) in out.iter_mut().zip(&parts) {
            match p.parse::<f64>() {
                // "1e400" reads as infinity: say so, rather than report an infinity nobody wrote.
                Ok(x) if !x.is_finite() && !is_non_finite_word(p) => {
                    self.errors.error(
                        pos,
                        format!(
                            "{what}: {key}=\"{text}\": \"{p}\" is out of the range of a double"
                        ),
                    );
                    return None;
                }
                Ok(x) => *o = x,
                Err(_) => {
                    self.errors.error(
                        pos,
                        format!("{what}: {key}=\"{text}\": \"{p}\" is not a number"),
                    );
                    return None;
                }
            }
        }
        Some(out)
    }

    /// The number `key` of `node`, an element whose attributes are `known`.
    fn number(
        &mut self,
        node: XmlNode<'a, 'input>,
        key: &str,
        known: &[&str],
        what: &str,
    ) -> Option<f64> {
        if node.attribute(key).is_none() {
            let pos = self.pos(node);
            // The attributes it has that it should not, so that a slip (`iyx` for `iyz`) shows beside the
            // name it missed.
            let strays: Vec<String> = node
                .attributes()
                .filter(|a| !known.contains(&a.name()))
                .map(|a| format!("\"{}\"", a.name()))
                .collect();
            let instead = match strays.as_slice() {
                [] => String::new(),
                [one] => format!(
                    "; {one} is not one of its attributes ({})",
                    known.join(", ")
                ),
                _ => format!(
                    "; {} are not among its attributes ({})",
                    strays.join(", "),
                    known.join(", ")
                ),
            };
            self.errors
                .error(pos, format!("{what} has no {key} attribute{instead}"));
            return None;
        }
        self.numbers::<1>(node, key, what).map(|[x]| x)
    }

    fn origin(&mut self, parent: XmlNode<'a, 'input>, what: &str) -> Origin {
        let mut origin = Origin {
            pos: self.pos(parent),
            ..Origin::default()
        };
        let nodes: Vec<_> = self.named(parent, "origin").collect();
        if let Some(extra) = nodes.get(1) {
            let p = self.pos(*extra);
            self.errors
                .error(p, format!("{what} has a second <origin>"));
        }
        if let Some(&node) = nodes.first() {
            origin.pos = self.pos(node);
            let label = format!("<origin> of {what}");
            self.known_attributes(node, &["xyz", "rpy"], &label);
            if let Some(xyz) = self.numbers::<3>(node, "xyz", &label) {
                origin.xyz = xyz;
            }
            if let Some(rpy) = self.numbers::<3>(node, "rpy", &label) {
                origin.rpy = rpy;
            }
        }
        origin
    }

    fn inertial(&mut self, link: &str, node: XmlNode<'a, 'input>) -> Option<Inertial> {
        let pos = self.pos(node);
        let what = format!("link \"{link}\"");
        let origin = self.origin(node, &format!("the <inertial> of {what}"));
        let meant = self.near_misses(
            node,
            INERTIAL_CHILDREN,
            &format!("the <inertial> of {what}"),
        );
        let mass_node = self.named(node, "mass").next();
        let inertia_node = self.named(node, "inertia").next();
        for tag in ["mass", "inertia"] {
            if let Some(second) = self.named(node, tag).nth(1) {
                let p = self.pos(second);
                self.errors
                    .error(p, format!("the <inertial> of {what} has a second <{tag}>"));
            }
        }
        if let Some(m) = mass_node {
            self.known_attributes(m, &["value"], &format!("<mass> of {what}"));
        }
        if let Some(i) = inertia_node {
            self.known_attributes(i, &INERTIA_ATTRIBUTES, &format!("<inertia> of {what}"));
        }
        let (mass, mass_pos) = match mass_node {
            Some(m) => (
                self.number(m, "value", &["value"], &format!("<mass> of {what}"))?,
                self.attr_pos(m, "value"),
            ),
            None => {
                if !meant.contains(&"mass") {
                    self.errors
                        .error(pos, format!("the <inertial> of {what} has no <mass>"));
                }
                return None;
            }
        };
        let (inertia, inertia_pos) = match inertia_node {
            Some(i) => (
                self.moments(i, &format!("<inertia> of {what}"))?,
                self.pos(i),
            ),
            None => {
                if !meant.contains(&"inertia") {
                    self.errors
                        .error(pos, format!("the <inertial> of {what} has no <inertia>"));
                }
                return None;
            }
        };
        Some(Inertial {
            pos,
            origin,
            mass,
            mass_pos,
            inertia,
            inertia_pos,
        })
    }

    /// The six moments of `<inertia>`, each reported where it is missing or not a number: `None` if any is.
    /// A lower entry written too (`iyx`) must be its twin (`ixy`): the tensor is symmetric, and a file whose
    /// two differ states two tensors (`transposed_twins`).
    fn moments(&mut self, node: XmlNode<'a, 'input>, label: &str) -> Option<[f64; 6]> {
        let values = MOMENTS.map(|key| self.number(node, key, &MOMENTS, label));
        let values = values
            .iter()
            .all(Option::is_some)
            .then(|| values.map(Option::unwrap_or_default))?;
        self.transposed_twins(node, &values, label)
            .then_some(values)
    }

    /// Whether each lower entry `<inertia>` writes equals its twin among `moments` (to 1e-9 of the largest
    /// moment); an error at each that does not, or is not a number.
    fn transposed_twins(
        &mut self,
        node: XmlNode<'a, 'input>,
        moments: &[f64; 6],
        label: &str,
    ) -> bool {
        let scale = moments.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut same = true;
        for (lower, twin) in TRANSPOSED {
            if node.attribute(lower).is_none() {
                continue;
            }
            let Some([value]) = self.numbers::<1>(node, lower, label) else {
                same = false;
                continue;
            };
            let expected = moments[MOMENTS.iter().position(|m| *m == twin).unwrap_or(0)];
            // A NaN is within nothing, so it differs too.
            let within = (value - expected).abs() <= 1e-9 * scale;
            if !within {
                let p = self.attr_pos(node, lower);
                self.errors.error(
                    p,
                    format!(
                        "{label}: {lower}=\"{value}\" is not {twin}=\"{expected}\"; the tensor is symmetric, so a lower entry, where written, must equal its twin"
                    ),
                );
                same = false;
            }
        }
        same
    }

    /// `<axis rpy>`, which no URDF reader applies (urdfdom ignores it; some exporters write `rpy="0 0 0"`):
    /// accepted where it is zero, which says nothing, and refused elsewhere, where a reader would silently
    /// turn the axis the file means into the one its `xyz` says.
    fn axis_rpy(&mut self, node: XmlNode<'a, 'input>, what: &str) {
        let Some(text) = node.attribute("rpy") else {
            return;
        };
        if let Some(rpy) = self.numbers::<3>(node, "rpy", what) {
            if rpy.iter().any(|&x| x != 0.0) {
                let p = self.attr_pos(node, "rpy");
                self.errors.error(
                    p,
                    format!(
                        "{what} has rpy=\"{text}\", which no URDF reader applies to an axis; write the direction it means in xyz"
                    ),
                );
            }
        }
    }

    fn joint(&mut self, node: XmlNode<'a, 'input>) -> Option<Joint> {
        let name = self.name(node, "joint")?;
        let pos = self.pos(node);
        let what = format!("joint \"{name}\"");
        let kind = self.joint_kind(node, &what, pos)?;
        let meant = self.near_misses(node, JOINT_CHILDREN, &what);
        let parent = self.link_ref(node, "parent", &what, &meant);
        let child = self.link_ref(node, "child", &what, &meant);
        let origin = self.origin(node, &what);
        // urdfdom reads <axis> only for a joint that moves along one: a fixed or floating joint's is not
        // read (an `<axis/>` without xyz there is valid URDF), and theirs stays the default.
        let axis = match kind {
            JointKind::Fixed | JointKind::Floating => ([1.0, 0.0, 0.0], pos),
            _ => self.joint_axis(node, &what, pos)?,
        };
        let mimic = self.named(node, "mimic").next().map(|m| self.mimic(m));
        let limit = self
            .named(node, "limit")
            .next()
            .map(|l| self.limit(l, &what));
        Some(Joint {
            name,
            pos,
            kind,
            limit,
            parent: parent?,
            child: child?,
            origin,
            axis,
            mimic,
            held: None,
        })
    }

    /// `<limit>`: each of its numbers as written, an attribute that is not a number refused (a NaN by the
    /// checks).
    fn limit(&mut self, node: XmlNode<'a, 'input>, what: &str) -> Limit {
        let label = format!("<limit> of {what}");
        Limit {
            lower: self.numbers::<1>(node, "lower", &label).map(|[x]| x),
            upper: self.numbers::<1>(node, "upper", &label).map(|[x]| x),
            effort: self.numbers::<1>(node, "effort", &label).map(|[x]| x),
            velocity: self.numbers::<1>(node, "velocity", &label).map(|[x]| x),
            pos: self.pos(node),
        }
    }

    /// The joint's `type`, one of URDF's six.
    fn joint_kind(&mut self, node: XmlNode<'a, 'input>, what: &str, pos: Pos) -> Option<JointKind> {
        let kind = match node.attribute("type") {
            Some("revolute") => JointKind::Revolute,
            Some("continuous") => JointKind::Continuous,
            Some("prismatic") => JointKind::Prismatic,
            Some("fixed") => JointKind::Fixed,
            Some("floating") => JointKind::Floating,
            Some("planar") => JointKind::Planar,
            Some(other) => {
                let p = self.attr_pos(node, "type");
                self.errors.error(
                    p,
                    format!(
                        "{what} has type \"{other}\", expected revolute, continuous, prismatic or fixed (URDF's floating and planar are refused too: they have more than one coordinate)"
                    ),
                );
                return None;
            }
            None => {
                self.errors
                    .error(pos, format!("{what} has no type attribute"));
                return None;
            }
        };
        Some(kind)
    }

    /// The joint's `<axis xyz>` and where it is written (the joint's position where it is not: URDF's
    /// default, x); one `<axis>` at most.
    fn joint_axis(
        &mut self,
        node: XmlNode<'a, 'input>,
        what: &str,
        pos: Pos,
    ) -> Option<([f64; 3], Pos)> {
        if let Some(second) = self.named(node, "axis").nth(1) {
            let p = self.pos(second);
            self.errors.error(p, format!("{what} has a second <axis>"));
        }
        let Some(a) = self.named(node, "axis").next() else {
            return Some(([1.0, 0.0, 0.0], pos));
        };
        let p = self.pos(a);
        let of = format!("<axis> of {what}");
        self.known_attributes(a, &["xyz", "rpy"], &of);
        self.axis_rpy(a, &of);
        if a.attribute("xyz").is_none() {
            self.errors.error(p, format!("{of} has no xyz attribute"));
            return None;
        }
        Some((self.numbers::<3>(a, "xyz", &of)?, p))
    }

    /// A `<mimic>`: its joint, and its multiplier and offset (URDF's defaults 1 and 0 where absent, NaN
    /// where not a number, for the lock to refuse by name).
    fn mimic(&self, m: XmlNode<'a, 'input>) -> Mimic {
        let number = |key, default| {
            m.attribute(key)
                .map_or(Some(default), |v| v.trim().parse::<f64>().ok())
                .unwrap_or(f64::NAN)
        };
        Mimic {
            joint: m.attribute("joint").map(str::to_owned),
            multiplier: number("multiplier", 1.0),
            offset: number("offset", 0.0),
            pos: self.pos(m),
        }
    }

    fn link_ref(
        &mut self,
        node: XmlNode<'a, 'input>,
        tag: &'static str,
        what: &str,
        meant: &[&str],
    ) -> Option<(String, Pos)> {
        let elements: Vec<_> = self.named(node, tag).collect();
        match elements.as_slice() {
            [] => {
                if !meant.contains(&tag) {
                    let p = self.pos(node);
                    self.errors.error(p, format!("{what} has no <{tag}>"));
                }
                None
            }
            [e, rest @ ..] => {
                if let Some(extra) = rest.first() {
                    let p = self.pos(*extra);
                    self.errors.error(p, format!("{what} has a second <{tag}>"));
                }
                let p = self.pos(*e);
                match e.attribute("link") {
                    Some(l) if !l.trim().is_empty() => Some((l.to_string(), p)),
                    _ => {
                        self.errors
                            .error(p, format!("<{tag}> of {what} has no link attribute"));
                        None
                    }
                }
            }
        }
    }
}
