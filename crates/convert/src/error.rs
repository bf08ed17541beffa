//! The one error type of the converter.

/// Everything that can stop a conversion or an encoding generation.
///
/// Problems with single glyphs never stop a conversion: they are listed in the
/// [`Report`](crate::Report) as skipped glyphs with their reasons.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The input has no bytes at all.
    #[error("the file is empty")]
    Empty,
    /// The bytes are not a font format the converter reads.
    #[error("not a font the converter reads ({found}); expected TrueType (.ttf), OpenType (.otf), a collection (.ttc/.otc) or Type 1 (.pfa/.pfb/.t1)")]
    UnknownFormat {
        /// What the bytes look like, e.g. "WOFF2 web font" or "text starting with 'hello'".
        found: String,
    },
    /// The bytes start like a supported font but could not be read.
    #[error("malformed {format} font: {detail}")]
    Malformed {
        /// The detected format, e.g. "TrueType".
        format: &'static str,
        /// What went wrong.
        detail: String,
    },
    /// `--index` is beyond the fonts of a collection.
    #[error("font index {index} is out of range: the file holds {count} font(s)")]
    IndexOutOfRange {
        /// Requested index.
        index: u32,
        /// Number of fonts in the file.
        count: u32,
    },
    /// A variation setting names no axis of the font, or the font is not variable.
    #[error("variation: {0}")]
    Variation(String),
    /// A selection (`--unicodes`, `--glyphs`, `--rename`) is malformed.
    #[error("selection: {0}")]
    Selection(String),
    /// An AFM metrics file could not be read.
    #[error("AFM line {line}: {detail}")]
    Afm {
        /// 1-based line number.
        line: usize,
        /// What went wrong.
        detail: String,
    },
    /// The requested encoding needs something the inputs lack.
    #[error("encoding: {0}")]
    Encoding(String),
    /// Nothing would be written: the selection matched no glyph.
    #[error("no glyph selected: {0}")]
    NothingSelected(String),
    /// The format crate refused the result (a bug: names and numbers are checked before).
    #[error(transparent)]
    Ppf(#[from] prismtext_ppf::Error),
}
