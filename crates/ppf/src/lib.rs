//! The `.ppf` prism font and `.ppe` encoding formats of RTrace text, extended.
//!
//! This crate holds the data model ([`Font`], [`Glyph`], [`Contour`], [`Element`],
//! [`Encoding`]), readers that accept every file the original RTrace 8.4.2 reads, a canonical
//! writer, and a validator ([`validate`]) whose diagnostics carry file positions.
//!
//! # The `.ppf` format
//!
//! ```text
//! /NAME            a glyph: '/' and a name running to the next white space
//! NCONTOURS
//! NELEMENTS        per contour, followed by that many records:
//! l x y            a segment starting at (x, y)
//! c x0 y0 x1 y1 x2 y2   a cubic starting at (x0, y0) with controls (x1, y1), (x2, y2)
//! ```
//! Every record ends where the next record of its contour starts; the last ends at the first
//! record's start. Tokens are separated by any white space; `#` starts a comment to the end of
//! the line (an extension: the original has none). Numbers are C reals (`.5`, `-1e-5`); `nan`
//! and `inf` are refused.
//!
//! # Extensions
//!
//! The original reader looks a glyph up by name and, once it has read the glyph's records, stops;
//! for other glyphs it skips every character up to the next `/`. So text after a glyph's last
//! record that contains no `/` is invisible to it. The extensions live exactly there, one keyword
//! per line, its arguments on the same line:
//!
//! ```text
//! /A
//! 1
//! 3
//! l 0 0
//! l 0.3 0.7
//! l 0.6 0
//! advance 0.684          advance width, em units
//! unicode U+0041         code points this glyph represents (one or more)
//! kern V -0.074 W -0.05  pair kerning: when V follows A, move the pen by -0.074 em
//! ```
//!
//! Font-level metadata sits in a pseudo-glyph `/.fontinfo` with zero contours, written first:
//!
//! ```text
//! /.fontinfo
//! 0
//! family "DejaVu Sans"      strings in double quotes; escapes \\ \" \xHH ('/' is written \x2f)
//! style "Book"
//! source "DejaVuSans.ttf 2.37"
//! units-per-em 2048         of the source font; coordinates are already divided by it
//! ascender 0.928            em units
//! descender -0.236
//! line-gap 0
//! fill nonzero              evenodd (default, the original's rule) or nonzero
//! ```
//!
//! The original never asks for `.fontinfo`, and would draw nothing if it did.
//!
//! # The `.ppe` format
//!
//! One `CODE/NAME` per line. We trim white space around the name (the original keeps it: the
//! validator warns), accept `#` comment lines and blank lines, and a last line without newline.
//! Codes are bytes in legacy files, Unicode scalar values in ours.

mod error;
mod lex;
mod model;
pub mod parse;
pub mod validate;
pub mod write;

use std::path::Path;

pub use error::{Error, LineIndex, Location, ParseError, ParseErrorKind};
pub use model::{
    Contour, Element, Encoding, EncodingEntry, FillRule, Font, FontInfo, Glyph, KernPair, Segment,
};
pub use parse::{index_ppf, parse_outline, parse_ppe, parse_ppf, FontIndex, OutlineRef};
pub use validate::{HUGE_OUTLINE_EM, TINY_OUTLINE_EM};
pub use write::{write_ppe, write_ppf};

/// The largest input file read (fonts, encodings, AFM files): 256 MiB. The largest fonts in
/// use (CJK collections) are a fraction of it.
pub const MAX_INPUT_BYTES: u64 = 256 << 20;

/// Reads an input file whole: only a regular file of at most [`MAX_INPUT_BYTES`] (a device such
/// as `/dev/zero`, a FIFO or a growing file is refused, never read without end).
pub fn read_input(path: &Path) -> Result<Vec<u8>, Error> {
    use std::io::Read;
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(Error::NotAFile {
            path: path.to_path_buf(),
        });
    }
    let too_large = |size| Error::TooLarge {
        path: path.to_path_buf(),
        size,
        limit: MAX_INPUT_BYTES,
    };
    if meta.len() > MAX_INPUT_BYTES {
        return Err(too_large(meta.len()));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path)
        .map_err(io)?
        .take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

/// Reads a file as UTF-8 text ([`read_input`]), with typed errors naming the file.
pub fn read_text(path: &Path) -> Result<String, Error> {
    let bytes = read_input(path)?;
    String::from_utf8(bytes).map_err(|e| Error::NotUtf8 {
        path: path.to_path_buf(),
        offset: e.utf8_error().valid_up_to(),
    })
}

fn with_file(mut e: Box<ParseError>, path: &Path) -> Error {
    e.file = Some(path.to_path_buf());
    Error::Parse(e)
}

/// Reads and parses a `.ppf` file.
pub fn read_ppf(path: &Path) -> Result<Font, Error> {
    let text = read_text(path)?;
    parse_ppf(&text).map_err(|e| with_file(e, path))
}

/// Reads a `.ppf` file's index (see [`FontIndex`]) and returns it with the file's text, which
/// [`parse_outline`] needs.
pub fn read_ppf_index(path: &Path) -> Result<(String, FontIndex), Error> {
    let text = read_text(path)?;
    let index = parse::index_ppf(&text).map_err(|e| with_file(e, path))?;
    Ok((text, index))
}

/// [`parse_outline`] for a file read by [`read_ppf_index`], errors naming the file.
pub fn read_outline(
    path: &Path,
    text: &str,
    at: OutlineRef,
    name: &str,
) -> Result<Vec<Contour>, Error> {
    parse::parse_outline(text, at, name).map_err(|e| with_file(e, path))
}

/// Reads and parses a `.ppe` file.
pub fn read_ppe(path: &Path) -> Result<Encoding, Error> {
    let text = read_text(path)?;
    parse_ppe(&text).map_err(|e| with_file(e, path))
}

/// Writes a font to a file atomically (a temporary file beside it, then a rename), so a failed
/// write never leaves a half-written font.
pub fn save_ppf(font: &Font, path: &Path) -> Result<(), Error> {
    let text = write_ppf(font)?;
    save_atomic(path, text.as_bytes())
}

/// Writes an encoding to a file atomically.
pub fn save_ppe(encoding: &Encoding, path: &Path) -> Result<(), Error> {
    let text = write_ppe(encoding)?;
    save_atomic(path, text.as_bytes())
}

/// Writes bytes to `path` through a temporary file in the same directory and a rename.
pub fn save_atomic(path: &Path, bytes: &[u8]) -> Result<(), Error> {
    let io = |source| Error::Io {
        path: path.to_path_buf(),
        source,
    };
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path.file_name().ok_or_else(|| {
        io(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "not a file name",
        ))
    })?;
    let tmp = dir.join(format!(
        ".{}.tmp{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    std::fs::write(&tmp, bytes).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(e)
    })
}
