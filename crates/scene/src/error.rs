//! The crate's error type.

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
            Error::Syntax { location, .. } | Error::Io { location, .. } => location,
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
