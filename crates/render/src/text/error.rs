//! Why a font, an encoding or a glyph could not be used. Every message names the file, and the
//! glyph or character where there is one; the cause of a failed read or placement is the
//! error's source.

use std::path::PathBuf;
use std::sync::Arc;

/// What can go wrong when finding fonts and encodings, reading glyphs and laying them out.
/// Cloneable, so that a glyph's failure is cached like its success.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TextError {
    /// No font file of that name in any searched place.
    #[error("font file '{name}' not found (looked for {})", list(tried))]
    FontNotFound {
        /// The name the scene or command line gives.
        name: String,
        /// Every path tried, in order.
        tried: Vec<PathBuf>,
    },
    /// No encoding file of that name in any searched place.
    #[error("encoding file '{name}' not found (looked for {})", list(tried))]
    EncodingNotFound {
        /// The name the scene gives.
        name: String,
        /// Every path tried, in order.
        tried: Vec<PathBuf>,
    },
    /// A font or encoding file could not be read or is not valid. The format library's
    /// message already names the file, line and column, and an I/O cause, so it is shown as is
    /// (not as a source, which would repeat the cause).
    #[error("{0}")]
    Read(Arc<prismtext_ppf::Error>),
    /// A glyph's outline, read when the glyph is first used, is not valid (the message names
    /// the file, line and column).
    #[error("{0}")]
    Outline(Arc<prismtext_ppf::Error>),
    /// A glyph's figure could not be prepared or placed (outside the supported range, flat
    /// placement, ...).
    #[error("{}: glyph '{glyph}'", font.display())]
    Glyph {
        /// The font file.
        font: PathBuf,
        /// The glyph's name.
        glyph: String,
        /// Why.
        #[source]
        source: prismtext_prism::Error,
    },
    /// A `/name/` item names a glyph the font lacks.
    #[error("glyph '/{name}/' is not in font {}", font.display())]
    NamedGlyphMissing {
        /// The glyph name.
        name: String,
        /// The font file.
        font: PathBuf,
    },
    /// The encoding maps a character to a glyph name the font lacks.
    #[error("glyph '{name}' (for {}) is not in font {}", describe(*code), font.display())]
    EncodedGlyphMissing {
        /// The glyph name the encoding gives.
        name: String,
        /// The character's code.
        code: u32,
        /// The font file.
        font: PathBuf,
    },
    /// A character with no glyph: not in the encoding (when there is one), and neither the
    /// font's Unicode values nor the standard names find it.
    #[error(
        "{} is {}not in font {}",
        describe(*code),
        if *encoding { "not in the encoding, and " } else { "" },
        font.display()
    )]
    CharMissing {
        /// The character's code.
        code: u32,
        /// Whether an encoding was given (and lacked the code).
        encoding: bool,
        /// The font file.
        font: PathBuf,
    },
    /// The advance direction of a text has zero length.
    #[error("the advance direction has zero length")]
    ZeroAdvance,
    /// A glyph's placement could not be derived from the text's orientation and scale.
    #[error("cannot place glyph '{glyph}'")]
    Placement {
        /// The glyph's name.
        glyph: String,
        /// Why.
        #[source]
        source: prismtext_prism::Error,
    },
}

/// `character 'a' (U+0061)`, or `character U+000A` for a control character.
fn describe(c: u32) -> String {
    match char::from_u32(c) {
        Some(ch) if !ch.is_control() => format!("character '{ch}' (U+{c:04X})"),
        _ => format!("character U+{c:04X}"),
    }
}

fn list(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
