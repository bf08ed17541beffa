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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gpos_pairs_equal_the_kern_table_in_dejavu() {
        // DejaVu ships the same kerning twice, as GPOS class pairs and as a kern table: the two
        // readers must produce the same glyph pairs and values.
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/fonts/DejaVuSans-subset.ttf"
        );
        let bytes = std::fs::read(path).unwrap();
        let font = FontRef::new(&bytes).unwrap();
        let n = ttf_parser::Face::parse(&bytes, 0)
            .unwrap()
            .number_of_glyphs();
        let wanted = vec![true; usize::from(n)];
        let mut g = gpos::kern_feature_pairs(&font, &wanted, false).unwrap();
        let mut k = kern_table::pairs(&font, &wanted).unwrap();
        assert!(g.pairs.len() > 1000, "{}", g.pairs.len());
        g.pairs.sort_by(|a, b| a.partial_cmp(b).unwrap());
        k.pairs.sort_by(|a, b| a.partial_cmp(b).unwrap());
        assert_eq!(g.pairs, k.pairs);
        // With half the glyphs wanted, only pairs among them remain.
        let half: Vec<bool> = (0..n).map(|i| i % 2 == 0).collect();
        let h = gpos::kern_feature_pairs(&font, &half, false).unwrap();
        let expect = g
            .pairs
            .iter()
            .filter(|p| p.0 % 2 == 0 && p.1 % 2 == 0)
            .count();
        assert_eq!(h.pairs.len(), expect);
    }
}
