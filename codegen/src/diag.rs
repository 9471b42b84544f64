//! Diagnostics: every error names the file, the line and column of the element, the element, and what was
//! expected and found. Stages collect all their errors before failing.

use std::fmt;

/// A position in the URDF text (1-based).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Pos {
    /// Line, from 1.
    pub line: u32,
    /// Column, from 1.
    pub col: u32,
}

/// One error in an input, displayed as `file:line:col: message`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// The file, as the user named it.
    pub file: String,
    /// Where in it.
    pub pos: Pos,
    /// What is wrong: lowercase, naming the element.
    pub message: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}",
            self.file, self.pos.line, self.pos.col, self.message
        )
    }
}

impl std::error::Error for Diagnostic {}

/// All errors found in an input, in the order of the file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

impl Diagnostics {
    /// The first error (there is always one).
    pub fn first(&self) -> &Diagnostic {
        &self.0[0]
    }
}

/// Collects the diagnostics of one file, so that a stage reports every error it finds, not just the first.
///
/// A collector must be consumed by [`Errors::finish`] (at the end of a stage) or [`Errors::fail`] (when the
/// stage cannot go on): dropping it unconsumed would lose what it holds. Like serde_derive's `Ctxt`, it
/// panics when dropped unconsumed in a debug build, so that a path that forgets to report is caught by the
/// first test that takes it, whatever the input.
#[derive(Debug)]
#[must_use = "report the errors with `finish()` or `fail()`"]
pub struct Errors {
    file: String,
    errors: Vec<Diagnostic>,
    consumed: bool,
}

impl Errors {
    /// A collector for `file`.
    pub fn new(file: impl Into<String>) -> Self {
        Errors {
            file: file.into(),
            errors: Vec::new(),
            consumed: false,
        }
    }

    /// The file name used in messages.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Records an error at `pos`. A message is one line: what it quotes from the input (a name with a
    /// newline) is escaped by [`one_line`].
    pub fn error(&mut self, pos: Pos, message: impl Into<String>) {
        let message = one_line(&message.into());
        self.errors.push(Diagnostic {
            file: self.file.clone(),
            pos,
            message,
        });
    }

    /// Whether nothing was recorded.
    pub fn is_ok(&self) -> bool {
        self.errors.is_empty()
    }

    /// The end of a stage: `Ok` if nothing was recorded, else every error sorted by position.
    pub fn finish(mut self) -> Result<(), Diagnostics> {
        self.consumed = true;
        if self.errors.is_empty() {
            Ok(())
        } else {
            Err(self.take())
        }
    }

    /// A stage that cannot go on: every error recorded so far, sorted by position. Called after recording
    /// at least one; should none have been, the result says so as an internal error rather than being empty.
    pub fn fail(mut self) -> Diagnostics {
        self.consumed = true;
        if self.errors.is_empty() {
            self.error(
                Pos { line: 1, col: 1 },
                "internal error: a stage failed without saying why; please report it",
            );
        }
        self.take()
    }

    fn take(&mut self) -> Diagnostics {
        let mut errors = std::mem::take(&mut self.errors);
        errors.sort_by_key(|d| d.pos);
        errors.dedup();
        Diagnostics(errors)
    }
}

impl Drop for Errors {
    fn drop(&mut self) {
        if cfg!(debug_assertions) && !self.consumed && !std::thread::panicking() {
            panic!(
                "an error collector for {} was dropped without finish() or fail(); {} error(s) would be lost",
                self.file,
                self.errors.len()
            );
        }
    }
}

/// `s` on one line: control characters (a newline would end a message, or a `//` comment of generated code
/// and make the rest code) and the Unicode line and paragraph separators escaped as in a Rust string
/// literal, everything else as it is.
pub fn one_line(s: &str) -> String {
    if !s.chars().any(breaks_line) {
        return s.to_string();
    }
    s.chars()
        .flat_map(|c| {
            let escaped: Vec<char> = if breaks_line(c) {
                c.escape_default().collect()
            } else {
                vec![c]
            };
            escaped
        })
        .collect()
}

/// A number for a message, exact: as Rust writes it where that is short (`0.3`, `-1`, `100`), in scientific
/// notation where it is not, since Rust's `Display` of `f64` never uses an exponent and writes 1e300 in 301
/// digits. Not rounded, so that a refusal never reads "3 is outside … from -3 to 3".
pub fn number(x: f64) -> String {
    let plain = x.to_string();
    if plain.len() <= 20 {
        plain
    } else {
        format!("{x:e}")
    }
}

fn breaks_line(c: char) -> bool {
    c.is_control() || c == '\u{2028}' || c == '\u{2029}'
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_at_any_magnitude() {
        assert_eq!(number(0.3), "0.3");
        assert_eq!(number(-1.0), "-1");
        assert_eq!(number(100.0), "100");
        assert_eq!(number(1e300), "1e300");
        assert_eq!(number(-2.5e-320), "-2.5e-320");
        assert_eq!(number(f64::NAN), "NaN");
        assert_eq!(number(3.0000000000001), "3.0000000000001");
        assert_eq!(number(1e-300), "1e-300");
    }

    #[test]
    fn errors_come_sorted_and_once() {
        let mut e = Errors::new("a.urdf");
        e.error(Pos { line: 3, col: 1 }, "late");
        e.error(Pos { line: 1, col: 2 }, "early");
        e.error(Pos { line: 3, col: 1 }, "late");
        let d = e.finish().unwrap_err();
        assert_eq!(d.to_string(), "a.urdf:1:2: early\na.urdf:3:1: late");
        assert!(Errors::new("b.urdf").finish().is_ok());
    }

    #[test]
    #[cfg(debug_assertions)]
    #[should_panic(expected = "dropped without finish() or fail()")]
    fn a_collector_dropped_unreported_panics_in_debug() {
        let mut e = Errors::new("a.urdf");
        e.error(Pos { line: 1, col: 1 }, "lost");
        drop(e);
    }

    #[test]
    fn fail_without_an_error_is_an_internal_error() {
        let d = Errors::new("a.urdf").fail();
        assert!(d.first().message.starts_with("internal error"), "{d}");
    }
}
