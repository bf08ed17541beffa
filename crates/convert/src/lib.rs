//! Font converter: TrueType, OpenType (CFF, CFF2, collections, variable fonts) and Type 1 fonts
//! to prism font files (`.ppf`), and `.ppe` encodings.
//!
//! ```no_run
//! use prismtext_convert::{convert, ConvertOptions};
//! let bytes = std::fs::read("DejaVuSans.ttf").unwrap();
//! let conversion = convert(&bytes, &ConvertOptions::default()).unwrap();
//! eprintln!("{}", conversion.report.summary());
//! prismtext_ppf::save_ppf(&conversion.font, "DejaVuSans.ppf".as_ref()).unwrap();
//! ```
//!
//! # What the output holds
//! - Outlines exactly: TrueType quadratics are elevated to cubics (the same curves), lines
//!   stay lines, PostScript cubics are copied; implied on-curve points, composite glyphs and
//!   `seac` accents are resolved by the font libraries (ttf-parser, read-fonts); zero-length
//!   segments and duplicate closing points are removed. Coordinates are font units divided by
//!   units per em, baseline at y = 0. See [`outline`] for the rules.
//! - Fill rule non-zero, as the source formats mean it. Overlapping contours are kept as they
//!   are (no boolean operations): under the non-zero rule they fill correctly.
//! - Names from the font, else from the Adobe Glyph List, else `uniXXXX` (see [`names`]).
//! - Advance widths, line metrics, family, style, source, pair kerning.
//!
//! The format is detected from the bytes ([`detect`]); anything else is refused with an
//! [`Error`] saying what the bytes look like. Problems with single glyphs never stop a
//! conversion: they are listed in the [`Report`].

mod build;
pub mod detect;
pub mod encoding;
mod error;
pub mod kerning;
pub mod names;
mod options;
pub mod outline;
mod report;
mod source;

pub use detect::{detect, SourceFormat};
pub use error::Error;
pub use kerning::afm::{parse_afm, Afm};
pub use options::{parse_unicode_ranges, ConvertOptions, Rename, Selection, VariationSetting};
pub use report::{Report, SkippedGlyph};

use source::Source;

/// A converted font and the account of the conversion.
#[derive(Clone, Debug)]
pub struct Conversion {
    /// The font, ready for [`prismtext_ppf::save_ppf`].
    pub font: prismtext_ppf::Font,
    /// What was written and skipped.
    pub report: Report,
}

/// Progress of a conversion: `done` of `total` selected glyphs processed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Progress {
    /// Glyphs processed so far.
    pub done: usize,
    /// Glyphs to process.
    pub total: usize,
}

/// Opens `bytes` as whatever font format they hold.
pub(crate) fn open<'a>(
    bytes: &'a [u8],
    opts: &ConvertOptions,
) -> Result<Box<dyn Source + 'a>, Error> {
    match detect(bytes)? {
        SourceFormat::Sfnt | SourceFormat::Collection(_) => {
            if opts.afm.is_some() {
                return Err(Error::Selection(
                    "an AFM file only goes with a Type 1 font".into(),
                ));
            }
            Ok(Box::new(source::sfnt::SfntSource::open(
                bytes,
                opts.index,
                &opts.variations,
                opts.instance.as_deref(),
            )?))
        }
        SourceFormat::Type1 => {
            if opts.index != 0 {
                return Err(Error::IndexOutOfRange {
                    index: opts.index,
                    count: 1,
                });
            }
            if !opts.variations.is_empty() || opts.instance.is_some() {
                return Err(Error::Variation(
                    "Type 1 fonts have no variation axes".into(),
                ));
            }
            let afm = opts.afm.as_deref().map(parse_afm).transpose()?;
            Ok(Box::new(source::type1::Type1Source::open(bytes, afm)?))
        }
    }
}

/// Converts a font file's bytes to a prism font.
pub fn convert(bytes: &[u8], opts: &ConvertOptions) -> Result<Conversion, Error> {
    convert_with_progress(bytes, opts, &mut |_| {})
}

/// [`convert`], calling `progress` now and then (about every 1% of the selected glyphs) and
/// once at the end.
pub fn convert_with_progress(
    bytes: &[u8],
    opts: &ConvertOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<Conversion, Error> {
    let src = open(bytes, opts)?;
    build::build(src.as_ref(), opts, progress)
}
