//! Pair kerning: GPOS pair adjustment of the `kern` feature, the `kern` table, AFM `KPX`.

pub(crate) mod afm;
mod gpos;
mod kern_table;

use skrifa::raw::FontRef;

use crate::source::RawKerning;

/// Kerning of an SFNT font: the GPOS `kern` feature when the font has one (as shapers do),
/// else the `kern` table.
pub(crate) fn sfnt_kerning(font: &FontRef<'_>, wanted: &[bool], variable: bool) -> RawKerning {
    if let Some(k) = gpos::kern_feature_pairs(font, wanted, variable) {
        return k;
    }
    kern_table::pairs(font, wanted).unwrap_or_default()
}
