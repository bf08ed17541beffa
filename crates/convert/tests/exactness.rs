//! Must-show exactness: for every glyph of a TrueType, a CFF and a Type 1 font, the converted
//! contours' exact signed area and exact bounding box (kurbo, on the `.ppf` model) equal those
//! computed independently (Gauss-Legendre quadrature, derivative roots; see common/mod.rs) from
//! the font library's own curves, to 1e-9 em; and every glyph of the font is accounted for.

mod common;

use common::{area_and_bbox, read_fixture, Recorder};
use prismtext_convert::{convert, ConvertOptions};
use prismtext_ppf::Glyph;

const TOL: f64 = 1e-9;

/// Compares one converted glyph with the reference outline (font units); returns the largest
/// deviation seen, em units.
fn compare(glyph: &Glyph, reference: Vec<Vec<common::Seg>>, upem: f64) -> f64 {
    let (area, bbox) = area_and_bbox(&reference);
    let got_area: f64 = glyph.contours.iter().map(|c| c.signed_area()).sum();
    let mut worst = (got_area - area / (upem * upem)).abs();
    assert!(
        worst <= TOL,
        "/{}: area {got_area} vs reference {}",
        glyph.name,
        area / (upem * upem)
    );
    match (glyph.bounding_box(), bbox) {
        (None, None) => {}
        (Some(g), Some(r)) => {
            let got = [g.x0, g.y0, g.x1, g.y1];
            for k in 0..4 {
                let d = (got[k] - r[k] / upem).abs();
                worst = worst.max(d);
                assert!(
                    d <= TOL,
                    "/{}: bbox {got:?} vs reference {r:?}/{upem}",
                    glyph.name
                );
            }
        }
        (g, r) => panic!("/{}: bbox {g:?} vs reference {r:?}", glyph.name),
    }
    worst
}

fn check_sfnt(file: &str, expect_format: &str) {
    let bytes = read_fixture(file);
    let conv = convert(&bytes, &ConvertOptions::default()).unwrap();
    let face = ttf_parser::Face::parse(&bytes, 0).unwrap();
    let upem = f64::from(face.units_per_em());
    let n = usize::from(face.number_of_glyphs());
    let r = &conv.report;
    assert_eq!(r.format, expect_format);
    assert_eq!(r.glyphs_in_font, n);
    assert_eq!(r.not_selected, 0);
    assert_eq!(r.written + r.skipped.len(), n, "every glyph accounted for");
    assert!(r.skipped.is_empty(), "{:?}", r.skipped);
    assert_eq!(conv.font.glyphs.len(), r.written);
    let skipped: Vec<u32> = r.skipped.iter().map(|s| s.gid).collect();
    let gids = (0..n as u32).filter(|g| !skipped.contains(g));
    let mut worst: f64 = 0.0;
    let mut curves = 0;
    for (gid, glyph) in gids.zip(&conv.font.glyphs) {
        let mut rec = Recorder::default();
        face.outline_glyph(ttf_parser::GlyphId(gid as u16), &mut rec);
        let reference = rec.finish();
        curves += reference.iter().map(Vec::len).sum::<usize>();
        worst = worst.max(compare(glyph, reference, upem));
        let adv = face
            .glyph_hor_advance(ttf_parser::GlyphId(gid as u16))
            .unwrap();
        assert_eq!(glyph.advance, Some(f64::from(adv) / upem));
    }
    eprintln!("{file}: {n} glyphs, {curves} source segments, worst deviation {worst:e} em");
}

#[test]
fn truetype_glyphs_are_exact() {
    check_sfnt("DejaVuSans-subset.ttf", "TrueType (glyf)");
}

#[test]
fn cff_glyphs_are_exact() {
    check_sfnt("NimbusSans-subset.otf", "OpenType CFF");
}

#[test]
fn cff2_converts_to_the_same_outlines_as_cff() {
    // The same subset with its charstrings converted to CFF2 by fontTools (make_test_fonts.py).
    // ttf-parser reads no CFF2 charstring of a font without an item variation store, so these
    // outlines come from skrifa's CFF2 interpreter: they must equal the CFF original's, read by
    // ttf-parser, exactly (and those are checked against the source in cff_glyphs_are_exact).
    let cff = convert(
        &read_fixture("NimbusSans-subset.otf"),
        &ConvertOptions::default(),
    )
    .unwrap();
    let cff2 = convert(
        &read_fixture("NimbusSans-subset-cff2.otf"),
        &ConvertOptions::default(),
    )
    .unwrap();
    assert_eq!(cff2.report.format, "OpenType CFF2");
    assert!(cff2.report.skipped.is_empty(), "{:?}", cff2.report.skipped);
    assert_eq!(cff.font.glyphs.len(), cff2.font.glyphs.len());
    let drawn = cff2.font.glyphs.iter().filter(|g| !g.contours.is_empty());
    assert!(drawn.count() > 200);
    for (a, b) in cff.font.glyphs.iter().zip(&cff2.font.glyphs) {
        assert_eq!(a.contours, b.contours, "/{}", a.name);
        assert_eq!(a.advance, b.advance, "/{}", a.name);
    }
}

#[test]
fn type1_glyphs_are_exact() {
    use skrifa::raw::ps::charstring::{NopFilterSink, TransformSink};
    use skrifa::raw::ps::type1::Type1Font;
    use skrifa::raw::types::GlyphId;

    for file in ["NimbusSans-Regular.t1", "D050000L.t1"] {
        let bytes = read_fixture(file);
        let conv = convert(&bytes, &ConvertOptions::default()).unwrap();
        let font = Type1Font::new(&bytes).unwrap();
        let upem = f64::from(font.upem());
        let n = font.num_glyphs() as usize;
        let r = &conv.report;
        assert_eq!(r.format, "Type 1");
        assert_eq!(r.written + r.skipped.len() + r.not_selected, n);
        assert!(r.skipped.is_empty(), "{:?}", r.skipped);
        let mut worst: f64 = 0.0;
        // f32 drawing through the library's public `draw`, to show what it would have lost.
        let mut worst_f32: f64 = 0.0;
        for (gid, glyph) in (0..n as u32).zip(&conv.font.glyphs) {
            let g = GlyphId::new(gid);
            assert_eq!(Some(glyph.name.as_str()), font.glyph_name(g));
            // The library's own curves: its charstring evaluator, font matrix applied, through
            // the same filter `draw` uses, in exact 16.16 values.
            let sub = font.subfont(font.subfont_index(g).unwrap()).unwrap();
            let mut rec = Recorder::default();
            {
                let mut filter = NopFilterSink::new(&mut rec);
                let mut tr = TransformSink::new(&mut filter, sub.transform(None, font.upem()));
                font.evaluate_charstring(g, &mut tr).unwrap();
            }
            worst = worst.max(compare(glyph, rec.finish(), upem));
            let mut pen = F32Pen::default();
            font.draw(g, None, &mut pen).unwrap();
            let (a, _) = area_and_bbox(&pen.0.finish());
            let got: f64 = glyph.contours.iter().map(|c| c.signed_area()).sum();
            worst_f32 = worst_f32.max((got - a / (upem * upem)).abs());
        }
        eprintln!(
            "{file}: {n} glyphs, worst deviation {worst:e} em (f32 draw path: {worst_f32:e})"
        );
    }
}

#[derive(Default)]
struct F32Pen(Recorder);

impl skrifa::raw::model::glyph::outline::PathSink for F32Pen {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.move_to(x.into(), y.into())
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.0.line_to(x.into(), y.into())
    }
    fn quad_to(&mut self, cx0: f32, cy0: f32, x: f32, y: f32) {
        self.0.quad_to(cx0.into(), cy0.into(), x.into(), y.into())
    }
    fn curve_to(&mut self, cx0: f32, cy0: f32, cx1: f32, cy1: f32, x: f32, y: f32) {
        self.0.curve_to(
            cx0.into(),
            cy0.into(),
            cx1.into(),
            cy1.into(),
            x.into(),
            y.into(),
        )
    }
    fn close(&mut self) {
        self.0.close()
    }
}

#[test]
fn truetype_and_cff_match_a_second_library() {
    // The same comparison against skrifa's own glyf/CFF interpreter (implied points, composite
    // transforms, charstrings evaluated independently of ttf-parser), unhinted, font units.
    for file in ["DejaVuSans-subset.ttf", "NimbusSans-subset.otf"] {
        let bytes = read_fixture(file);
        let conv = convert(&bytes, &ConvertOptions::default()).unwrap();
        let font = skrifa::font::Font::new(bytes.clone(), 0).unwrap();
        let upem = f64::from(font.units_per_em());
        let scaler = skrifa::ScalerFont::unhinted(font, None);
        let mut worst: f64 = 0.0;
        for (gid, glyph) in conv.font.glyphs.iter().enumerate() {
            let mut pen = F32Pen::default();
            if let Some(o) = scaler.outline(skrifa::GlyphId::new(gid as u32)) {
                o.draw(skrifa::DrawMemory::Scratch, &mut pen).unwrap();
            }
            worst = worst.max(compare(glyph, pen.0.finish(), upem));
        }
        eprintln!("{file}: against skrifa, worst deviation {worst:e} em");
    }
}
