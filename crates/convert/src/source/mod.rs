//! Font sources: one reader per input format behind one small trait, so the glyph selection,
//! naming and assembly in [`crate::build`] never look at a format.

pub(crate) mod sfnt;
pub(crate) mod type1;

use crate::outline::OutlineCollector;

/// Font-level facts of a source, font units where numeric.
#[derive(Clone, Debug, Default)]
pub(crate) struct SourceInfo {
    /// Human format name for the report, e.g. "TrueType (glyf)".
    pub format: String,
    pub family: Option<String>,
    pub style: Option<String>,
    pub version: Option<String>,
    pub units_per_em: f64,
    pub ascender: Option<f64>,
    pub descender: Option<f64>,
    pub line_gap: Option<f64>,
    /// Where the glyph names come from, e.g. "post table".
    pub names_from: &'static str,
    /// Extra note for the `source` line, e.g. the variation location.
    pub instance: Option<String>,
}

/// Kerning pairs in glyph ids and font units, with notes on what was left out.
#[derive(Clone, Debug, Default)]
pub(crate) struct RawKerning {
    /// Where the pairs come from ("GPOS kern feature", "kern table", "AFM KPX").
    pub from: Option<&'static str>,
    pub pairs: Vec<(u32, u32, f64)>,
    pub notes: Vec<String>,
}

/// One input font, whatever its format.
pub(crate) trait Source {
    fn info(&self) -> &SourceInfo;
    fn glyph_count(&self) -> u32;
    /// The font's own glyph name (post, CFF charset, Type 1 CharStrings), unchecked.
    fn glyph_name(&self, gid: u32) -> Option<&str>;
    /// Every (code point, glyph) pair of the font's Unicode mapping.
    fn unicode_map(&self) -> Vec<(u32, u32)>;
    /// Advance width, font units.
    fn advance(&self, gid: u32) -> Option<f64>;
    /// Draws the outline into `sink`; `Err` with a reason when the glyph cannot be read.
    fn outline(&self, gid: u32, sink: &mut OutlineCollector) -> Result<(), String>;
    /// Pair kerning between glyphs for which `wanted` is true.
    fn kerning(&self, wanted: &[bool]) -> RawKerning;
    /// The font's own code → glyph encoding (Type 1 `Encoding`, or a symbol `cmap`).
    fn builtin_encoding(&self) -> Option<Vec<(u32, u32)>>;
}
