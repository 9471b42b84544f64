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

/// One error in an input.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}:{}:{}: {message}", pos.line, pos.col)]
pub struct Diagnostic {
    /// The file, as the user named it.
    pub file: String,
    /// Where in it.
    pub pos: Pos,
    /// What is wrong: lowercase, naming the element.
    pub message: String,
}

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

/// Collects diagnostics for one file.
#[derive(Debug)]
pub struct Sink {
    file: String,
    errors: Vec<Diagnostic>,
}

impl Sink {
    /// A sink for `file`.
    pub fn new(file: impl Into<String>) -> Self {
        Sink {
            file: file.into(),
            errors: Vec::new(),
        }
    }

    /// The file name used in messages.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// Records an error at `pos`.
    pub fn error(&mut self, pos: Pos, message: impl Into<String>) {
        self.errors.push(Diagnostic {
            file: self.file.clone(),
            pos,
            message: message.into(),
        });
    }

    /// Whether nothing was recorded.
    pub fn is_ok(&self) -> bool {
        self.errors.is_empty()
    }

    /// `Ok(value)` if nothing was recorded, else every error sorted by position.
    pub fn finish<T>(mut self, value: T) -> Result<T, Diagnostics> {
        if self.errors.is_empty() {
            Ok(value)
        } else {
            self.errors.sort_by_key(|d| d.pos);
            self.errors.dedup();
            Err(Diagnostics(self.errors))
        }
    }
}
