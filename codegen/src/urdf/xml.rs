//! XML around the parser: positions of offsets in linear time overall, the parser's options and limits, and
//! XML errors reworded for the user of a URDF.

use crate::diag::Pos;

/// Most XML nodes accepted (elements, text runs, comments): far above any real arm, and a bound on the
/// memory a file can make the parser use.
pub(super) const NODES_LIMIT: u32 = 1 << 20;

/// The options every parse uses: no DTD (entities could expand without bound), the node limit.
pub(super) fn parsing_options() -> roxmltree::ParsingOptions {
    roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: NODES_LIMIT,
    }
}

/// Byte offsets to line and column, built once per file: a position costs a binary search and a count of
/// at most [`LineIndex::STRIDE`] bytes, however long the file or its lines (a minified URDF is one line).
#[derive(Debug)]
pub(super) struct LineIndex<'t> {
    text: &'t str,
    /// Byte offset of the start of each line.
    line_starts: Vec<usize>,
    /// The number of characters before every `STRIDE`-th byte offset (on a character boundary at or
    /// before it): `(offset, chars)`.
    checkpoints: Vec<(usize, usize)>,
    /// Bytes inserted into the text the offsets are of, `(at, len)`, which positions skip: the namespace
    /// declarations of [`declare_prefixes`].
    inserted: Option<(usize, usize)>,
}

impl<'t> LineIndex<'t> {
    const STRIDE: usize = 1024;

    /// The index of `text`.
    pub(super) fn new(text: &'t str) -> Self {
        let mut line_starts = vec![0];
        let mut checkpoints = vec![(0, 0)];
        let mut next = Self::STRIDE;
        for (chars, (i, c)) in text.char_indices().enumerate() {
            if i >= next {
                checkpoints.push((i, chars));
                next = i + Self::STRIDE;
            }
            if c == '\n' {
                line_starts.push(i + 1);
            }
        }
        LineIndex {
            text,
            line_starts,
            checkpoints,
            inserted: None,
        }
    }

    /// The index of `text`, for offsets into the text with `declared`'s bytes inserted: a position is the
    /// one in `text` (an offset inside the insertion, the place it was inserted at).
    pub(super) fn skipping(text: &'t str, declared: &Declared) -> Self {
        LineIndex {
            inserted: Some((declared.at, declared.text.len() - text.len())),
            ..Self::new(text)
        }
    }

    /// Characters before byte `offset`.
    fn chars_before(&self, offset: usize) -> usize {
        let k = self.checkpoints.partition_point(|&(o, _)| o <= offset) - 1;
        let (o, chars) = self.checkpoints[k];
        chars + self.text[o..offset].chars().count()
    }

    /// The position of byte `offset` (clamped into the text, and back to a character boundary).
    pub(super) fn pos(&self, offset: usize) -> Pos {
        let offset = match self.inserted {
            Some((at, len)) if offset >= at + len => offset - len,
            Some((at, _)) if offset >= at => at,
            _ => offset,
        };
        let mut offset = offset.min(self.text.len());
        while !self.text.is_char_boundary(offset) {
            offset -= 1;
        }
        let line = self.line_starts.partition_point(|&s| s <= offset);
        let start = self.line_starts[line - 1];
        let col = self.chars_before(offset) - self.chars_before(start);
        Pos {
            line: u32::try_from(line).unwrap_or(u32::MAX),
            col: u32::try_from(col + 1).unwrap_or(u32::MAX),
        }
    }
}

/// A text with namespace prefixes declared that it uses without declaring them.
#[derive(Debug)]
pub(super) struct Declared {
    /// The text, declarations inserted.
    pub(super) text: String,
    /// Where they were inserted: after the root element's name.
    pub(super) at: usize,
}

/// Most prefixes declared for a file, each found by a parse of its own.
const MAX_DECLARED: usize = 16;

/// `text` with every namespace prefix it uses undeclared declared on its root element (as
/// `urn:tvdyn:undeclared:PREFIX`), where `error`, the parse's, is such a prefix; `None` where it is another
/// error or the root is not found. Old ROS descriptions write Gazebo's `<sensor:camera>` and
/// `<controller:gazebo_ros_camera>` without declaring them (the Fetch, the PR2): TinyXML, under urdfdom,
/// reads them; a namespace-aware parser refuses the file. Declared, those elements are in a namespace of
/// their own, which the URDF reader ignores as it ignores every tool's extension (`Parser::elements`), and
/// nothing the robot is made of changes.
pub(super) fn declare_prefixes(text: &str, error: &roxmltree::Error) -> Option<Declared> {
    let roxmltree::Error::UnknownNamespace(first, _) = error else {
        return None;
    };
    let at = root_name_end(text)?;
    let mut prefixes = vec![first.clone()];
    for _ in 0..MAX_DECLARED {
        let declarations: String = prefixes
            .iter()
            .map(|p| format!(" xmlns:{p}=\"urn:tvdyn:undeclared:{p}\""))
            .collect();
        let declared = Declared {
            text: format!("{}{declarations}{}", &text[..at], &text[at..]),
            at,
        };
        match roxmltree::Document::parse_with_options(&declared.text, parsing_options()) {
            Err(roxmltree::Error::UnknownNamespace(next, _)) if !prefixes.contains(&next) => {
                prefixes.push(next)
            }
            _ => return Some(declared),
        }
    }
    None
}

/// [`xml_error`] of the parse of `declared`, placed in `text` as written: the declarations were inserted
/// on the root element's line (ASCII, one byte a character), so a column past them there moves back by
/// their length, and every other position is the same.
pub(super) fn declared_error(
    text: &str,
    declared: &Declared,
    e: &roxmltree::Error,
) -> (Pos, String) {
    let (pos, message) = xml_error(&declared.text, e);
    let root = pos_of_offset(text, declared.at);
    let inserted = u32::try_from(declared.text.len() - text.len()).unwrap_or(u32::MAX);
    let pos = if pos.line == root.line && pos.col > root.col {
        Pos {
            col: pos.col.saturating_sub(inserted).max(root.col),
            ..pos
        }
    } else {
        pos
    };
    (pos, message)
}

/// The byte offset just after the root element's name: past the prolog's declaration, processing
/// instructions and comments, the first `<` that opens an element.
fn root_name_end(text: &str) -> Option<usize> {
    let mut rest = 0;
    loop {
        let open = rest + text[rest..].find('<')?;
        let after = &text[open + 1..];
        if let Some(comment) = after.strip_prefix("!--") {
            rest = open + 4 + comment.find("-->")? + 3;
        } else if after.starts_with('?') || after.starts_with('!') {
            rest = open + 1 + after.find('>')? + 1;
        } else {
            let name = after
                .find(|c: char| c.is_whitespace() || c == '>' || c == '/')
                .unwrap_or(after.len());
            return (name > 0).then_some(open + 1 + name);
        }
    }
}

/// The position and message of an XML error. roxmltree places some errors at 1:1 (a DTD, the end of the
/// stream) and words others for XML experts; the common ones are reworded for the user of a URDF.
pub(super) fn xml_error(text: &str, e: &roxmltree::Error) -> (Pos, String) {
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
        roxmltree::Error::NodesLimitReached => (
            pos_of_offset(text, nth_node_offset(text, NODES_LIMIT as usize)),
            format!(
                "malformed xml: more than {NODES_LIMIT} XML nodes (elements, text runs, comments), the limit that keeps parsing bounded; the file is not a URDF of a robot"
            ),
        ),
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
            // roxmltree quotes the offending character as is; `Errors::error` keeps the message on one line.
            strip_position(&format!("malformed xml: {e}")),
        ),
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
        roxmltree::Document::parse_with_options(&text[..o], parsing_options()).is_ok()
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
pub(super) struct Scan<'t> {
    /// The elements open where the scan stopped: name and offset.
    pub(super) open: Vec<(&'t str, usize)>,
    /// Where an element opened more than `limit` deep, if one did (the scan stops there).
    pub(super) too_deep: Option<usize>,
}

/// A best-effort scan of the tags of `text`, which need not be well-formed: skips comments, processing
/// instructions, CDATA and declarations, and quoted attribute values; stops at the first element opened
/// more than `limit` deep.
pub(super) fn scan_tags(text: &str, limit: usize) -> Scan<'_> {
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
            match tag_end(rest) {
                Some(j) => {
                    let tag = &rest[1..j];
                    if let Some(closing) = tag.strip_prefix('/') {
                        let name = closing.trim();
                        if let Some(k) = open.iter().rposition(|(n, _)| *n == name) {
                            open.truncate(k);
                        }
                    } else if !tag.ends_with('/') {
                        open.push((&tag[..tag_name_len(tag)], start));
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
                    open.push((&tag[..tag_name_len(tag)], start));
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

/// Where the tag that `rest` starts with ends: its `>` outside quotes, if the text has one.
fn tag_end(rest: &str) -> Option<usize> {
    let mut quote = None;
    for (j, c) in rest.char_indices().skip(1) {
        match (quote, c) {
            (None, '"' | '\'') => quote = Some(c),
            (Some(q), c) if c == q => quote = None,
            (None, '>') => return Some(j),
            _ => {}
        }
    }
    None
}

/// The length of a tag's name, up to the first space, `/` or `>`.
fn tag_name_len(tag: &str) -> usize {
    tag.find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(tag.len())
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

/// The position of byte `offset` of `text` (for the errors found before an index exists: one scan).
pub fn pos_of_offset(text: &str, offset: usize) -> Pos {
    LineIndex::new(text).pos(offset)
}

/// Where the `n`-th XML node starts, counting as roxmltree does: the document, then every element, text
/// run, comment and processing instruction in order (best effort, for the position of a node-limit error).
fn nth_node_offset(text: &str, n: usize) -> usize {
    let mut count = 1; // the document node
    let mut i = 0;
    let bytes = text.as_bytes();
    while i < bytes.len() {
        if bytes[i] == b'<' {
            let rest = &text[i..];
            let end = if rest.starts_with("<!--") {
                rest.find("-->").map(|e| e + 3)
            } else if rest.starts_with("<![CDATA[") {
                rest.find("]]>").map(|e| e + 3)
            } else {
                rest.find('>').map(|e| e + 1)
            };
            let counts = !rest.starts_with("</")
                && !rest.starts_with("<!DOCTYPE")
                && !rest.starts_with("<?xml ");
            if counts {
                count += 1;
                if count > n {
                    return i;
                }
            }
            i += end.unwrap_or(rest.len());
        } else {
            // a text run up to the next tag
            count += 1;
            if count > n {
                return i;
            }
            i += text[i..].find('<').unwrap_or(text.len() - i);
        }
    }
    text.len()
}

/// Whether `word` spells a NaN or an infinity (which [`crate::check`] refuses where they are not allowed).
pub(super) fn is_non_finite_word(word: &str) -> bool {
    let w = word.trim_start_matches(['+', '-']).to_ascii_lowercase();
    matches!(w.as_str(), "inf" | "infinity" | "nan")
}
