//! The crate's error type.

use std::fmt;
use std::path::PathBuf;

use crate::model::Location;

/// Why a scene could not be read. Every variant names a file position.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The text does not follow the format: `scene.sff:14:3: expected 3 numbers for Eye, found 'x'`.
    #[error("{location}: {message}")]
    Syntax {
        /// Where the problem was found.
        location: Location,
        /// What was expected and what was found, one line.
        message: String,
    },
    /// A field is missing or is not what the format wants here:
    /// `scene.sff:2:4: expected 3 numbers for Eye, found 'x'`.
    #[error("{location}: expected {expected}, found {found}{}", note_suffix(notes))]
    Expected {
        /// Where: the offending token, or the end of the line where the field was missing.
        location: Location,
        /// What the format wants, e.g. "3 numbers for Eye".
        expected: String,
        /// What is there instead.
        found: Found,
        /// Why the reader may have got here, when it can tell.
        notes: Vec<Note>,
    },
    /// A file could not be read: the scene itself (location line 0) or a data file it names.
    /// The message names the file; the cause (`source`) says why.
    #[error("{location}: cannot read {what} '{}'", path.display())]
    Io {
        /// The record that names the file (line 0, column 0 for the scene file itself).
        location: Location,
        /// What the file is for ("scene", "polygon data", "text commands", ...).
        what: &'static str,
        /// The path that was tried last.
        path: PathBuf,
        /// The underlying error, with every place tried when there were several.
        #[source]
        source: std::io::Error,
    },
}

impl Error {
    /// The position the error refers to.
    pub fn location(&self) -> &Location {
        match self {
            Error::Syntax { location, .. }
            | Error::Expected { location, .. }
            | Error::Io { location, .. } => location,
        }
    }

    /// Adds a hint to a syntax error (other errors are returned as they are).
    pub(crate) fn with_note(self, note: Note) -> Error {
        match self {
            Error::Syntax { location, message } => Error::Syntax {
                location,
                message: format!("{message}; note: {note}"),
            },
            Error::Expected {
                location,
                expected,
                found,
                mut notes,
            } => {
                notes.push(note);
                Error::Expected {
                    location,
                    expected,
                    found,
                    notes,
                }
            }
            e => e,
        }
    }

    /// The message followed by its causes, each after ": " (what a report prints in full).
    pub fn with_sources(&self) -> String {
        let mut out = self.to_string();
        let mut cause = std::error::Error::source(self);
        while let Some(c) = cause {
            out.push_str(": ");
            out.push_str(&c.to_string());
            cause = c.source();
        }
        out
    }
}

fn note_suffix(notes: &[Note]) -> String {
    notes.iter().map(|n| format!("; note: {n}")).collect()
}

/// What the reader found where a field was expected.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Found {
    /// A token of the line (its first 24 characters, `…` when longer).
    Token(String),
    /// Nothing more on the line; the next token is on a later line (`None`: the file ends).
    EndOfLine {
        /// The next token (shortened like [`Found::Token`]) and its line.
        next: Option<(String, u32)>,
    },
    /// The end of the text.
    EndOfFile,
}

impl fmt::Display for Found {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Found::Token(t) => write!(f, "'{t}'"),
            Found::EndOfLine {
                next: Some((t, line)),
            } => write!(f, "end of line (next: '{t}' on line {line})"),
            Found::EndOfLine { next: None } => write!(f, "end of line (the file ends)"),
            Found::EndOfFile => write!(f, "end of file"),
        }
    }
}

/// A hint added to a syntax error about the layout that probably caused it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Note {
    /// The failing list record follows a line of spaces, which does not end a list.
    WhiteSpaceLine {
        /// That line.
        line: u32,
    },
    /// The failing object record follows a text block that a white-space line ended.
    TextBlockEnded {
        /// The white-space line.
        line: u32,
    },
}

impl fmt::Display for Note {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Note::WhiteSpaceLine { line } => write!(
                f,
                "line {line} holds only white space, which does not end a list (make it empty)"
            ),
            Note::TextBlockEnded { line } => write!(
                f,
                "the white-space line {line} ended the text block before it, so the Objects \
                 list goes on (end it with another empty line)"
            ),
        }
    }
}
