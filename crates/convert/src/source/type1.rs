//! Type 1 fonts (`.pfa`, `.t1`, `.pfb`) through skrifa's parser (read-fonts, feature `type1`),
//! with pair kerning and line metrics from an AFM file.

use skrifa::raw::ps::charstring::{CommandSink, NopFilterSink, TransformSink};
use skrifa::raw::ps::type1::Type1Font;
use skrifa::raw::types::{Fixed, GlyphId};

use super::{RawKerning, Source, SourceInfo};
use crate::kerning::afm::Afm;
use crate::outline::OutlineCollector;
use crate::Error;

/// An opened Type 1 font and its optional AFM.
pub(crate) struct Type1Source {
    font: Type1Font,
    afm: Option<Afm>,
    info: SourceInfo,
}

fn fixed(v: Fixed) -> f64 {
    // 16.16 fixed point: exact in f64.
    f64::from(v.to_bits()) / 65536.0
}

impl Type1Source {
    pub(crate) fn open(bytes: &[u8], afm: Option<Afm>) -> Result<Self, Error> {
        let font = Type1Font::new(bytes).map_err(|e| Error::Malformed {
            format: "Type 1",
            detail: format!("cannot read the font program ({e:?}); is it truncated?"),
        })?;
        if font.is_cid_keyed() {
            return Err(Error::UnknownFormat {
                found: "a CID-keyed Type 1 font, which is not supported".into(),
            });
        }
        if font.num_glyphs() == 0 {
            return Err(Error::Malformed {
                format: "Type 1",
                detail: "the font has no CharStrings".into(),
            });
        }
        let upem = f64::from(font.upem());
        if !(upem.is_finite() && upem > 0.0) {
            return Err(Error::Malformed {
                format: "Type 1",
                detail: format!("bad units per em {upem}"),
            });
        }
        let bbox = font.bbox();
        let (ascender, descender) = match &afm {
            // Some AFMs (URW's) state 0 for both: as good as absent.
            Some(a) if a.ascender.unwrap_or(0.0) != 0.0 || a.descender.unwrap_or(0.0) != 0.0 => {
                (a.ascender, a.descender)
            }
            // Else the font bounding box is the only vertical extent a Type 1 font states.
            _ => (Some(fixed(bbox.y_max)), Some(fixed(bbox.y_min))),
        };
        let family = font
            .family_name()
            .map(str::to_string)
            .or_else(|| afm.as_ref().and_then(|a| a.family.clone()));
        let style = font
            .weight()
            .map(str::to_string)
            .or_else(|| afm.as_ref().and_then(|a| a.weight.clone()));
        let info = SourceInfo {
            format: "Type 1".into(),
            family,
            style,
            version: font.version().map(str::to_string),
            units_per_em: upem,
            ascender,
            descender,
            line_gap: None,
            names_from: "Type 1 CharStrings",
            instance: None,
        };
        Ok(Type1Source { font, afm, info })
    }
}

/// Receives charstring commands after the font matrix, in exact 16.16 values.
struct Sink<'c>(&'c mut OutlineCollector);

impl CommandSink for Sink<'_> {
    fn move_to(&mut self, x: Fixed, y: Fixed) {
        self.0.move_to(fixed(x), fixed(y));
    }
    fn line_to(&mut self, x: Fixed, y: Fixed) {
        self.0.line_to(fixed(x), fixed(y));
    }
    fn curve_to(&mut self, cx0: Fixed, cy0: Fixed, cx1: Fixed, cy1: Fixed, x: Fixed, y: Fixed) {
        self.0.curve_to(
            fixed(cx0),
            fixed(cy0),
            fixed(cx1),
            fixed(cy1),
            fixed(x),
            fixed(y),
        );
    }
    fn close(&mut self) {
        self.0.close();
    }
}

impl Source for Type1Source {
    fn info(&self) -> &SourceInfo {
        &self.info
    }

    fn glyph_count(&self) -> u32 {
        self.font.num_glyphs()
    }

    fn glyph_name(&self, gid: u32) -> Option<&str> {
        self.font.glyph_name(GlyphId::new(gid))
    }

    fn unicode_map(&self) -> Vec<(u32, u32)> {
        let mut out: Vec<(u32, u32)> = self
            .font
            .glyph_names()
            // "A.sc" is a variant of A, not A: only plain names stand for a character.
            .filter(|(_, n)| !n.contains('.'))
            .filter_map(|(g, n)| {
                skrifa::raw::ps::agl::name_to_char(n).map(|c| (c as u32, g.to_u32()))
            })
            .filter(|&(_, g)| g != 0)
            .collect();
        out.sort_by_key(|&(cp, _)| cp);
        out.dedup_by_key(|&mut (cp, _)| cp);
        out
    }

    fn advance(&self, gid: u32) -> Option<f64> {
        self.font
            .evaluate_width(GlyphId::new(gid))
            .ok()
            .flatten()
            .map(fixed)
    }

    fn outline(&self, gid: u32, sink: &mut OutlineCollector) -> Result<(), String> {
        let gid = GlyphId::new(gid);
        let sub = self
            .font
            .subfont_index(gid)
            .and_then(|i| self.font.subfont(i))
            .ok_or("no font dictionary for this glyph")?;
        let transform = sub.transform(None, self.font.upem());
        let mut inner = Sink(sink);
        let mut filter = NopFilterSink::new(&mut inner);
        let mut transformed = TransformSink::new(&mut filter, transform);
        // The same chain of sinks as skrifa's own `draw`, minus the final f32 rounding.
        self.font
            .evaluate_charstring(gid, &mut transformed)
            .map(|_| ())
            .map_err(|e| format!("charstring error: {e:?}"))
    }

    fn kerning(&self, wanted: &[bool]) -> RawKerning {
        let Some(afm) = &self.afm else {
            return RawKerning::default();
        };
        let index: std::collections::HashMap<&str, u32> = self
            .font
            .glyph_names()
            .map(|(g, n)| (n, g.to_u32()))
            .collect();
        crate::kerning::afm::pairs_to_gids(afm, &index, wanted)
    }

    fn builtin_encoding(&self) -> Option<Vec<(u32, u32)>> {
        let enc = self.font.encoding()?;
        let mut out = Vec::new();
        for code in 0u8..=255 {
            if let Some(g) = enc.map(code).filter(|g| g.to_u32() != 0) {
                out.push((u32::from(code), g.to_u32()));
            }
        }
        Some(out)
    }
}
