//! The one error type of this crate.

use std::fmt;
use std::path::PathBuf;

/// A position in a source text: 1-based line and column (columns count characters), plus the
/// byte offset.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Location {
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters.
    pub column: u32,
    /// 0-based byte offset.
    pub offset: usize,
}

impl Location {
    /// Computes the line and column of a byte offset in `src`.
    pub fn of_offset(src: &str, offset: usize) -> Location {
        let offset = offset.min(src.len());
        let before = &src.as_bytes()[..offset];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |p| p + 1);
        let column = String::from_utf8_lossy(&before[line_start..])
            .chars()
            .count()
            + 1;
        Location {
            line: line as u32,
            column: column as u32,
            offset,
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// What went wrong while parsing, with what was expected and what was found.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum ParseErrorKind {
    /// A token of the wrong kind: `expected` describes what the grammar wanted.
    Expected {
        /// What the reader wanted here, e.g. "a number of contours".
        expected: String,
        /// What it found instead (a quoted token or "end of file").
        found: String,
    },
    /// A glyph name after `/` was empty.
    EmptyName,
    /// A number was `nan`, `inf` or overflowed to infinity.
    NonFinite(String),
    /// A record letter other than `l` or `c`.
    UnknownRecord(String),
    /// A declared count is larger than the format allows (e.g. negative or > 2^31).
    BadCount(String),
    /// The file ended inside a glyph: `expected` what the declared counts still required.
    Truncated {
        /// What the declared counts still required.
        expected: String,
    },
    /// A string literal with a bad escape or without its closing quote.
    BadString(String),
    /// An extension keyword appeared twice where only one is allowed.
    Duplicate(String),
    /// The records do not match a declared count (too few or too many).
    CountMismatch(String),
}

impl ParseErrorKind {
    /// Stable diagnostic code, e.g. `E0001`.
    pub fn code(&self) -> &'static str {
        match self {
            ParseErrorKind::Expected { .. } => "E0001",
            ParseErrorKind::Truncated { .. } => "E0002",
            ParseErrorKind::CountMismatch(_) => "E0003",
            ParseErrorKind::UnknownRecord(_) => "E0004",
            ParseErrorKind::NonFinite(_) => "E0005",
            ParseErrorKind::EmptyName => "E0006",
            ParseErrorKind::BadCount(_) => "E0007",
            ParseErrorKind::BadString(_) => "E0008",
            ParseErrorKind::Duplicate(_) => "E0009",
        }
    }
}

impl fmt::Display for ParseErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParseErrorKind::Expected { expected, found } => {
                write!(f, "expected {expected}, found {found}")
            }
            ParseErrorKind::EmptyName => write!(f, "empty glyph name after '/'"),
            ParseErrorKind::NonFinite(t) => {
                write!(f, "expected a finite number, found '{t}'")
            }
            ParseErrorKind::UnknownRecord(t) => write!(
                f,
                "unknown record '{t}': expected 'l x y' (segment) or 'c x0 y0 x1 y1 x2 y2' (cubic)"
            ),
            ParseErrorKind::BadCount(t) => write!(f, "bad count {t}"),
            ParseErrorKind::Truncated { expected } => {
                write!(f, "file ends too early: expected {expected}")
            }
            ParseErrorKind::BadString(m) => write!(f, "bad string: {m}"),
            ParseErrorKind::Duplicate(k) => write!(f, "'{k}' given twice"),
            ParseErrorKind::CountMismatch(m) => write!(f, "{m}"),
        }
    }
}

/// A parse error at a location in a named (or unnamed) source.
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    /// File name, when known.
    pub file: Option<PathBuf>,
    /// Where the problem is.
    pub location: Location,
    /// Length in bytes of the offending token (at least 1 for display).
    pub len: usize,
    /// What went wrong.
    pub kind: ParseErrorKind,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}:", file.display())?;
        }
        write!(f, "{}: {}", self.location, self.kind)
    }
}

impl std::error::Error for ParseError {}

/// Every error of the format library.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The text is not a valid `.ppf` / `.ppe` file.
    #[error(transparent)]
    Parse(#[from] Box<ParseError>),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// An input is not a regular file (a device, a FIFO, a directory): reading it could hang
    /// or never end.
    #[error("{}: not a regular file", path.display())]
    NotAFile {
        /// The path.
        path: PathBuf,
    },
    /// An input is larger than [`crate::MAX_INPUT_BYTES`].
    #[error("{}: {size} bytes, more than the {limit} bytes an input may have", path.display())]
    TooLarge {
        /// The file.
        path: PathBuf,
        /// Its size (at least), bytes.
        size: u64,
        /// The limit, bytes.
        limit: u64,
    },
    /// A file is not UTF-8 text.
    #[error("{}: not UTF-8 text (invalid byte at offset {offset})", path.display())]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// Byte offset of the first invalid byte.
        offset: usize,
    },
    /// A glyph name that cannot be written (empty, white space, `/` or `#`).
    #[error("glyph name {0:?} cannot be written: names must be non-empty, without white space, '/' or '#'")]
    InvalidName(String),
    /// A NaN or infinite value in a glyph to be written.
    #[error("glyph '{glyph}': non-finite value {value} cannot be written")]
    NonFinite {
        /// The glyph.
        glyph: String,
        /// The value.
        value: f64,
    },
    /// An encoding code that is neither a byte nor a Unicode scalar value (a surrogate or beyond
    /// U+10FFFF).
    #[error("code {0} cannot be written: codes are bytes or Unicode scalar values")]
    InvalidCode(u32),
    /// A kerning pair whose left glyph is not in the font (kerning is stored with that glyph).
    #[error("kerning pair {left} {right}: the font has no glyph '{left}'")]
    KernWithoutGlyph {
        /// Left glyph name.
        left: String,
        /// Right glyph name.
        right: String,
    },
}

/// Line starts of a text, for turning many byte offsets into line and column quickly.
#[derive(Clone, Debug)]
pub struct LineIndex {
    starts: Vec<usize>,
}

impl LineIndex {
    /// Indexes `src`.
    pub fn new(src: &str) -> Self {
        let mut starts = vec![0];
        starts.extend(
            src.bytes()
                .enumerate()
                .filter(|(_, b)| *b == b'\n')
                .map(|(i, _)| i + 1),
        );
        LineIndex { starts }
    }

    /// Location of a byte offset (clamped to the text).
    pub fn location(&self, src: &str, offset: usize) -> Location {
        let offset = offset.min(src.len());
        let line = self.starts.partition_point(|&s| s <= offset) - 1;
        let start = self.starts[line];
        let column = String::from_utf8_lossy(&src.as_bytes()[start..offset])
            .chars()
            .count()
            + 1;
        Location {
            line: line as u32 + 1,
            column: column as u32,
            offset,
        }
    }

    /// Byte range of the (1-based) line, without its line break.
    pub fn line_range(&self, src: &str, line: u32) -> std::ops::Range<usize> {
        let i = (line.max(1) - 1) as usize;
        let start = self.starts.get(i).copied().unwrap_or(src.len());
        let mut end = self
            .starts
            .get(i + 1)
            .map_or(src.len(), |&e| e.saturating_sub(1));
        if end > start && src.as_bytes().get(end - 1) == Some(&b'\r') {
            end -= 1;
        }
        start..end.max(start)
    }
}
