//! URDF input: the XML text parsed into an internal model that remembers where each piece came from.
//!
//! Parsing is lenient about meaning (a negative mass or a NaN is recorded as written; [`crate::check`]
//! judges it) and strict about form (a value that is not a number, a missing required attribute). Every
//! error is collected before failing.
//!
//! The one extension to URDF is the annotation of a link whose mass and inertia change in time:
//! `<time_varying mass="true" inertia="true"/>` inside `<link>`, or `<time_varying link="name" .../>`
//! directly inside `<robot>`. Other tools ignore unknown elements, so the file stays a valid URDF.

use crate::diag::{Diagnostics, Errors, Pos};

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
    /// Where `<mimic>` is, if present.
    pub mimic: Option<Pos>,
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
}

/// Deepest nesting of elements accepted.
pub const MAX_DEPTH: usize = 256;

/// Largest URDF accepted, in bytes: far above any real arm, and small enough that parsing stays quick.
pub const MAX_BYTES: usize = 4 << 20;

/// Parses URDF text; `file` names it in messages.
pub fn parse(file: &str, text: &str) -> Result<Urdf, Diagnostics> {
    let mut errors = Errors::new(file);
    if text.len() > MAX_BYTES {
        errors.error(
            Pos { line: 1, col: 1 },
            format!("file is {} bytes; the limit is {MAX_BYTES}", text.len()),
        );
        return Err(errors.fail());
    }
    // roxmltree recurses once per level of nesting: a deep enough file would overflow the stack (of rustc,
    // in the derive). A URDF nests a handful of levels.
    if let Some(offset) = scan_tags(text, MAX_DEPTH).too_deep {
        errors.error(
            pos_of_offset(text, offset),
            format!("elements nested more than {MAX_DEPTH} deep; a URDF needs a few levels"),
        );
        return Err(errors.fail());
    }
    let options = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: 1 << 20,
    };
    let doc = match roxmltree::Document::parse_with_options(text, options) {
        Ok(doc) => doc,
        Err(e) => {
            let (pos, message) = xml_error(text, &e);
            errors.error(pos, message);
            return Err(errors.fail());
        }
    };
    let mut parser = Parser { doc: &doc, errors };
    let urdf = parser.robot(file);
    parser.errors.finish()?;
    Ok(urdf)
}

/// The position and message of an XML error. roxmltree places some errors at 1:1 (a DTD, the end of the
/// stream) and words others for XML experts; the common ones are reworded for the user of a URDF.
fn xml_error(text: &str, e: &roxmltree::Error) -> (Pos, String) {
    let at = |p: roxmltree::TextPos| Pos {
        line: p.row,
        col: p.col,
    };
    match e {
        // Entities can expand without bound ("billion laughs") and a URDF needs none.
        roxmltree::Error::DtdDetected => {
            let offset = text.find("<!DOCTYPE").unwrap_or(0);
            (
                pos_of_offset(text, offset),
                "malformed xml: a <!DOCTYPE> declaration; DTDs and entities are not allowed in a URDF".into(),
            )
        }
        roxmltree::Error::UnexpectedEndOfStream => {
            let message = match unclosed_element(text) {
                Some((name, p)) => format!(
                    "malformed xml: the file ends inside <{name}> (opened at {}:{}); is it truncated?",
                    p.line, p.col
                ),
                None => "malformed xml: the file ends in the middle of the document; is it truncated?".into(),
            };
            (pos_of_offset(text, text.len()), message)
        }
        roxmltree::Error::NoRootNode => (
            Pos { line: 1, col: 1 },
            "malformed xml: no root element; expected <robot name=\"...\">".into(),
        ),
        roxmltree::Error::UnknownToken(p) if after_root(text, at(*p)) => (
            at(*p),
            "malformed xml: content after the end of the root element; a URDF has one <robot> element".into(),
        ),
        _ => (
            at(e.pos()),
            // roxmltree quotes the offending character as is: a newline would break the one-line message.
            strip_position(&format!("malformed xml: {e}"))
                .chars()
                .flat_map(|c| {
                    let escaped: Vec<char> = if c.is_control() {
                        c.escape_default().collect()
                    } else {
                        vec![c]
                    };
                    escaped
                })
                .collect(),
        ),
    }
}

/// The position of byte `offset` of `text`.
pub fn pos_of_offset(text: &str, offset: usize) -> Pos {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    Pos {
        line: u32::try_from(before.matches('\n').count() + 1).unwrap_or(u32::MAX),
        col: u32::try_from(before[line_start..].chars().count() + 1).unwrap_or(u32::MAX),
    }
}

/// The byte offset of `pos` in `text`, if it is in it.
fn offset_of_pos(text: &str, pos: Pos) -> Option<usize> {
    let line_start = if pos.line <= 1 {
        0
    } else {
        text.match_indices('\n').nth(pos.line as usize - 2)?.0 + 1
    };
    let line = &text[line_start..];
    let col = line
        .char_indices()
        .nth(pos.col.saturating_sub(1) as usize)
        .map_or(line.len(), |(i, _)| i);
    Some(line_start + col)
}

/// Whether the text before `pos` is a complete document, so that the error at `pos` is trailing content.
fn after_root(text: &str, pos: Pos) -> bool {
    offset_of_pos(text, pos).is_some_and(|o| {
        let options = roxmltree::ParsingOptions {
            allow_dtd: false,
            nodes_limit: 1 << 20,
        };
        roxmltree::Document::parse_with_options(&text[..o], options).is_ok()
    })
}

/// The innermost element still open at the end of `text`.
fn unclosed_element(text: &str) -> Option<(String, Pos)> {
    scan_tags(text, usize::MAX)
        .open
        .pop()
        .filter(|(name, _)| !name.is_empty())
        .map(|(name, o)| (name.to_string(), pos_of_offset(text, o)))
}

/// What [`scan_tags`] found.
struct Scan<'t> {
    /// The elements open where the scan stopped: name and offset.
    open: Vec<(&'t str, usize)>,
    /// Where an element opened more than `limit` deep, if one did (the scan stops there).
    too_deep: Option<usize>,
}

/// A best-effort scan of the tags of `text`, which need not be well-formed: skips comments, processing
/// instructions, CDATA and declarations, and quoted attribute values; stops at the first element opened
/// more than `limit` deep.
fn scan_tags(text: &str, limit: usize) -> Scan<'_> {
    let mut open: Vec<(&str, usize)> = Vec::new();
    let mut i = 0;
    while let Some(k) = text[i..].find('<') {
        let start = i + k;
        let rest = &text[start..];
        let skip_to = |end: &str| rest.find(end).map(|e| start + e + end.len());
        let next = if rest.starts_with("<!--") {
            skip_to("-->")
        } else if rest.starts_with("<![CDATA[") {
            skip_to("]]>")
        } else if rest.starts_with("<?") {
            skip_to("?>")
        } else if rest.starts_with("<!") {
            skip_to(">")
        } else {
            // A tag: find its end outside quotes.
            let mut quote = None;
            let mut end = None;
            for (j, c) in rest.char_indices().skip(1) {
                match (quote, c) {
                    (None, '"' | '\'') => quote = Some(c),
                    (Some(q), c) if c == q => quote = None,
                    (None, '>') => {
                        end = Some(j);
                        break;
                    }
                    _ => {}
                }
            }
            let name_of = |t: &'_ str| -> usize {
                t.find(|c: char| c.is_whitespace() || c == '/' || c == '>')
                    .unwrap_or(t.len())
            };
            match end {
                Some(j) => {
                    let tag = &rest[1..j];
                    if let Some(closing) = tag.strip_prefix('/') {
                        let name = closing.trim();
                        if let Some(k) = open.iter().rposition(|(n, _)| *n == name) {
                            open.truncate(k);
                        }
                    } else if !tag.ends_with('/') {
                        open.push((&tag[..name_of(tag)], start));
                        if open.len() > limit {
                            return Scan {
                                open,
                                too_deep: Some(start),
                            };
                        }
                    }
                    Some(start + j + 1)
                }
                None => {
                    // The file ends inside this tag.
                    let tag = &rest[1..];
                    open.push((&tag[..name_of(tag)], start));
                    None
                }
            }
        };
        match next {
            Some(n) => i = n,
            None => break,
        }
    }
    Scan {
        open,
        too_deep: None,
    }
}

/// roxmltree appends "at 3:5" to its messages; the diagnostic already starts with the position.
fn strip_position(message: &str) -> String {
    match message.rfind(" at ") {
        Some(i)
            if message[i + 4..]
                .chars()
                .all(|c| c.is_ascii_digit() || c == ':') =>
        {
            message[..i].to_string()
        }
        _ => message.to_string(),
    }
}

/// Whether `word` spells a NaN or an infinity (which [`crate::check`] refuses where they are not allowed).
fn is_non_finite_word(word: &str) -> bool {
    let w = word.trim_start_matches(['+', '-']).to_ascii_lowercase();
    matches!(w.as_str(), "inf" | "infinity" | "nan")
}

/// Where attribute `name` of `node` starts (or the node, if it has no such attribute).
fn attribute_pos(doc: &roxmltree::Document<'_>, node: XmlNode<'_, '_>, name: &str) -> Pos {
    let at = node
        .attributes()
        .find(|a| a.name() == name)
        .map_or(node.range().start, |a| a.range().start);
    let p = doc.text_pos_at(at);
    Pos {
        line: p.row,
        col: p.col,
    }
}

struct Parser<'a, 'input> {
    doc: &'a roxmltree::Document<'input>,
    errors: Errors,
}

type XmlNode<'a, 'input> = roxmltree::Node<'a, 'input>;

impl<'a, 'input> Parser<'a, 'input> {
    fn pos(&self, node: XmlNode<'a, 'input>) -> Pos {
        let p = self.doc.text_pos_at(node.range().start);
        Pos {
            line: p.row,
            col: p.col,
        }
    }

    fn attr_pos(&self, node: XmlNode<'a, 'input>, name: &str) -> Pos {
        attribute_pos(self.doc, node, name)
    }

    fn robot(&mut self, file: &str) -> Urdf {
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
        match root.attribute("name") {
            Some(name) if !name.trim().is_empty() => urdf.robot = name.to_string(),
            _ => self
                .errors
                .error(urdf.robot_pos, "<robot> has no name attribute"),
        }
        for child in root.children().filter(|n| n.is_element()) {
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
        for child in node.children().filter(|n| n.is_element()) {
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
        let mut ok = true;
        for a in node.attributes() {
            if !matches!(a.name(), "mass" | "inertia" | "link") {
                let p = self.attr_pos(node, a.name());
                self.errors.error(
                    p,
                    format!(
                        "<time_varying> of link \"{link}\" has an unknown attribute \"{}\"; expected mass and/or inertia",
                        a.name()
                    ),
                );
                ok = false;
            }
        }
        let doc = self.doc;
        let flag = |key: &str, errors: &mut Errors| -> Option<bool> {
            match node.attribute(key) {
                None => Some(false),
                Some("true") => Some(true),
                Some("false") => Some(false),
                Some(other) => {
                    let p = attribute_pos(doc, node, key);
                    errors.error(
                        p,
                        format!("<time_varying> of link \"{link}\": {key}=\"{other}\", expected \"true\" or \"false\""),
                    );
                    None
                }
            }
        };
        let mass = flag("mass", &mut self.errors);
        let inertia = flag("inertia", &mut self.errors);
        match (mass, inertia) {
            (Some(mass), Some(inertia)) if ok => Some(Annotation {
                link,
                pos,
                mass,
                inertia,
            }),
            _ => None,
        }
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
            self.errors.error(
                pos,
                format!(
                    "{what}: {key}=\"{text}\" has {} numbers, expected {K}",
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

    fn number(&mut self, node: XmlNode<'a, 'input>, key: &str, what: &str) -> Option<f64> {
        if node.attribute(key).is_none() {
            let pos = self.pos(node);
            self.errors
                .error(pos, format!("{what} has no {key} attribute"));
            return None;
        }
        self.numbers::<1>(node, key, what).map(|[x]| x)
    }

    fn origin(&mut self, parent: XmlNode<'a, 'input>, what: &str) -> Origin {
        let mut origin = Origin {
            pos: self.pos(parent),
            ..Origin::default()
        };
        let nodes: Vec<_> = parent
            .children()
            .filter(|n| n.has_tag_name("origin"))
            .collect();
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
        let mass_node = node.children().find(|n| n.has_tag_name("mass"));
        let inertia_node = node.children().find(|n| n.has_tag_name("inertia"));
        for tag in ["mass", "inertia"] {
            if let Some(second) = node.children().filter(|n| n.has_tag_name(tag)).nth(1) {
                let p = self.pos(second);
                self.errors
                    .error(p, format!("the <inertial> of {what} has a second <{tag}>"));
            }
        }
        if let Some(m) = mass_node {
            self.known_attributes(m, &["value"], &format!("<mass> of {what}"));
        }
        if let Some(i) = inertia_node {
            self.known_attributes(
                i,
                &["ixx", "ixy", "ixz", "iyy", "iyz", "izz"],
                &format!("<inertia> of {what}"),
            );
        }
        let (mass, mass_pos) = match mass_node {
            Some(m) => (
                self.number(m, "value", &format!("<mass> of {what}"))?,
                self.attr_pos(m, "value"),
            ),
            None => {
                self.errors
                    .error(pos, format!("the <inertial> of {what} has no <mass>"));
                return None;
            }
        };
        let (inertia, inertia_pos) = match inertia_node {
            Some(i) => {
                let label = format!("<inertia> of {what}");
                let mut out = [0.0; 6];
                let mut ok = true;
                for (k, key) in ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]
                    .iter()
                    .enumerate()
                {
                    match self.number(i, key, &label) {
                        Some(x) => out[k] = x,
                        None => ok = false,
                    }
                }
                if !ok {
                    return None;
                }
                (out, self.pos(i))
            }
            None => {
                self.errors
                    .error(pos, format!("the <inertial> of {what} has no <inertia>"));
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

    fn joint(&mut self, node: XmlNode<'a, 'input>) -> Option<Joint> {
        let name = self.name(node, "joint")?;
        let pos = self.pos(node);
        let what = format!("joint \"{name}\"");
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
                        "{what} has type \"{other}\", expected revolute, continuous, prismatic, fixed, floating or planar"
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
        let parent = self.link_ref(node, "parent", &what);
        let child = self.link_ref(node, "child", &what);
        let origin = self.origin(node, &what);
        if let Some(second) = node.children().filter(|n| n.has_tag_name("axis")).nth(1) {
            let p = self.pos(second);
            self.errors.error(p, format!("{what} has a second <axis>"));
        }
        let axis = match node.children().find(|n| n.has_tag_name("axis")) {
            Some(a) => {
                let p = self.pos(a);
                self.known_attributes(a, &["xyz"], &format!("<axis> of {what}"));
                match a.attribute("xyz") {
                    Some(_) => (
                        self.numbers::<3>(a, "xyz", &format!("<axis> of {what}"))?,
                        p,
                    ),
                    None => {
                        self.errors
                            .error(p, format!("<axis> of {what} has no xyz attribute"));
                        return None;
                    }
                }
            }
            None => ([1.0, 0.0, 0.0], pos),
        };
        let mimic = node
            .children()
            .find(|n| n.has_tag_name("mimic"))
            .map(|m| self.pos(m));
        Some(Joint {
            name,
            pos,
            kind,
            parent: parent?,
            child: child?,
            origin,
            axis,
            mimic,
        })
    }

    fn link_ref(
        &mut self,
        node: XmlNode<'a, 'input>,
        tag: &str,
        what: &str,
    ) -> Option<(String, Pos)> {
        let elements: Vec<_> = node.children().filter(|n| n.has_tag_name(tag)).collect();
        match elements.as_slice() {
            [] => {
                let p = self.pos(node);
                self.errors.error(p, format!("{what} has no <{tag}>"));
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
                inertia: false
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
}
