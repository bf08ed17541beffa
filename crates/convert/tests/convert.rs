//! Conversion behaviour: collections, variations, names, selection, kerning, metadata,
//! round trip through the format crate.

mod common;

use common::read_fixture;
use prismtext_convert::{convert, ConvertOptions, Error, Rename, VariationSetting};

fn opts() -> ConvertOptions {
    ConvertOptions::default()
}

fn bbox_of(font: &prismtext_ppf::Font, name: &str) -> [f64; 4] {
    let b = font.glyph(name).unwrap().bounding_box().unwrap();
    [b.x0, b.y0, b.x1, b.y1]
}

#[test]
fn collections_select_by_index() {
    let bytes = read_fixture("DejaVu-pair.ttc");
    let a = convert(&bytes, &opts()).unwrap();
    let mut o = opts();
    o.index = 1;
    let b = convert(&bytes, &o).unwrap();
    assert_eq!(a.font.info.family.as_deref(), Some("DejaVu Serif"));
    assert_eq!(b.font.info.family.as_deref(), Some("DejaVu Sans Mono"));
    o.index = 2;
    assert!(matches!(
        convert(&bytes, &o),
        Err(Error::IndexOutOfRange { index: 2, count: 2 })
    ));
}

#[test]
fn variable_fonts_follow_axis_values_and_named_instances() {
    // VarSquare.ttf (made by make_test_fonts.py): the box (100,0)-(500,400), advance 600, at
    // wght=400; its right side and advance move +300 units at wght=700, linearly in between.
    let bytes = read_fixture("VarSquare.ttf");
    let at = |o: &ConvertOptions| {
        let c = convert(&bytes, o).unwrap();
        let g = c.font.glyph("square").unwrap().clone();
        (bbox_of(&c.font, "square"), g.advance.unwrap(), c.font)
    };
    let (b, adv, _) = at(&opts());
    assert_eq!(b, [0.1, 0.0, 0.5, 0.4]);
    assert_eq!(adv, 0.6);
    let mut o = opts();
    o.variations = vec!["wght=700".parse().unwrap()];
    let (b, adv, f) = at(&o);
    assert_eq!(b, [0.1, 0.0, 0.8, 0.4]);
    assert_eq!(adv, 0.9);
    assert!(f.info.source.unwrap().contains("wght=700"));
    o.variations = vec!["wght=550".parse().unwrap()];
    let (b, _, _) = at(&o);
    assert!((b[2] - 0.65).abs() < 1e-4, "{b:?}");
    let mut o = opts();
    o.instance = Some("bold".into());
    let (b, _, f) = at(&o);
    assert_eq!(b, [0.1, 0.0, 0.8, 0.4]);
    assert_eq!(f.info.style.as_deref(), Some("Bold"));
    o.instance = Some("Heavy".into());
    let e = convert(&bytes, &o).unwrap_err().to_string();
    assert!(e.contains("Regular") && e.contains("Bold"), "{e}");
    let mut o = opts();
    o.variations = vec![VariationSetting {
        axis: "wdth".into(),
        value: 100.0,
    }];
    let e = convert(&bytes, &o).unwrap_err().to_string();
    assert!(e.contains("wght 400..700"), "{e}");
    o.variations = vec!["wght=900".parse().unwrap()];
    assert!(matches!(convert(&bytes, &o), Err(Error::Variation(_))));
    // Not variable at all.
    let e = convert(&read_fixture("DejaVuSans-subset.ttf"), &o)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not variable"), "{e}");
}

#[test]
fn names_are_valid_unique_and_fall_back_to_the_agl() {
    for file in [
        "DejaVuSans-subset.ttf",
        "DejaVuSans-noname.ttf",
        "NimbusSans-subset.otf",
        "NimbusSans-Regular.t1",
        "D050000L.t1",
        "DejaVu-pair.ttc",
    ] {
        let c = convert(&read_fixture(file), &opts()).unwrap();
        let mut seen = std::collections::HashSet::new();
        for g in &c.font.glyphs {
            assert!(
                prismtext_convert::names::is_valid_name(&g.name),
                "{file}: {:?}",
                g.name
            );
            assert!(seen.insert(g.name.clone()), "{file}: /{} twice", g.name);
        }
    }
    // Without a post table's names, each glyph is named from its code point: the result must
    // match the names DejaVu itself gives the same characters (its names follow the AGL).
    let named = convert(&read_fixture("DejaVuSans-subset.ttf"), &opts()).unwrap();
    let bare = convert(&read_fixture("DejaVuSans-noname.ttf"), &opts()).unwrap();
    assert_eq!(bare.report.names.from_font, 0);
    assert_eq!(bare.report.names_from, "none in the font");
    assert!(bare.report.names.agl > 50);
    let mut compared = 0;
    for g in &bare.font.glyphs {
        let Some(&cp) = g.unicodes.first() else {
            continue;
        };
        let theirs = named
            .font
            .glyphs
            .iter()
            .find(|h| h.unicodes.first() == Some(&cp))
            .map(|h| h.name.as_str());
        if let Some(theirs) = theirs {
            assert_eq!(g.name, theirs, "U+{cp:04X}");
            compared += 1;
        }
    }
    assert!(compared > 90, "{compared}");
    assert_eq!(bare.font.glyphs[0].name, ".notdef");
    assert!(bare.font.glyph("fi").is_some());
}

#[test]
fn selection_and_renames() {
    let bytes = read_fixture("DejaVuSans-subset.ttf");
    let mut o = opts();
    o.selection.chars = "AV\u{2603}".chars().collect();
    let c = convert(&bytes, &o).unwrap();
    let names: Vec<&str> = c.font.glyphs.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["A", "V"]);
    assert_eq!(c.report.missing.len(), 1);
    assert!(c.report.missing[0].contains("U+2603"));
    assert_eq!(
        c.report.written + c.report.not_selected,
        c.report.glyphs_in_font
    );
    // Kerning only between written glyphs; DejaVu kerns A V.
    assert!(c.font.kerning("A", "V") < 0.0);
    assert!(c
        .font
        .kerning
        .iter()
        .all(|k| names.contains(&k.left.as_str()) && names.contains(&k.right.as_str())));

    let mut o = opts();
    o.selection.unicodes = prismtext_convert::parse_unicode_ranges("U+0030-0039").unwrap();
    o.selection.glyphs = vec!["Aacute".into(), "nosuch".into()];
    o.renames = vec!["Aacute=Clave_sol".parse::<Rename>().unwrap()];
    let c = convert(&bytes, &o).unwrap();
    assert_eq!(c.font.glyphs.len(), 11);
    assert!(c.font.glyph("Clave_sol").is_some() && c.font.glyph("Aacute").is_none());
    assert_eq!(c.report.missing, vec!["/nosuch".to_string()]);

    let mut o = opts();
    o.renames = vec!["A=B".parse().unwrap()];
    assert!(matches!(convert(&bytes, &o), Err(Error::Selection(_))));
    o.renames = vec!["nosuch=B2".parse().unwrap()];
    assert!(matches!(convert(&bytes, &o), Err(Error::Selection(_))));
    let mut o = opts();
    o.selection.chars = vec!['\u{2603}'];
    assert!(matches!(
        convert(&bytes, &o),
        Err(Error::NothingSelected(_))
    ));
}

/// Independent reading of an AFM's KPX lines.
fn kpx(afm: &str) -> Vec<(String, String, f64)> {
    afm.lines()
        .filter_map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            (w.first() == Some(&"KPX")).then(|| (w[1].into(), w[2].into(), w[3].parse().unwrap()))
        })
        .collect()
}

#[test]
fn type1_kerning_comes_from_the_afm() {
    let afm = read_fixture("NimbusSans-Regular.afm");
    let mut o = opts();
    o.afm = Some(afm.clone());
    let c = convert(&read_fixture("NimbusSans-Regular.t1"), &o).unwrap();
    assert_eq!(c.report.kerning_from.as_deref(), Some("AFM KPX"));
    let pairs = kpx(&String::from_utf8_lossy(&afm));
    let nonzero: Vec<_> = pairs.iter().filter(|p| p.2 != 0.0).collect();
    assert_eq!(c.font.kerning.len(), nonzero.len());
    for (a, b, v) in nonzero {
        assert_eq!(c.font.kerning(a, b), v / 1000.0, "{a} {b}");
    }
    // URW's AFM states Ascender 0 and Descender 0: the font box (`/FontBBox {-210 -299 1032
    // 1075}` in the font program) stands in.
    assert_eq!(c.font.info.ascender, Some(1.075));
    assert_eq!(c.font.info.descender, Some(-0.299));
    // Without an AFM: no kerning, the font box as the vertical extent.
    let c = convert(&read_fixture("NimbusSans-Regular.t1"), &opts()).unwrap();
    assert!(c.font.kerning.is_empty());
    assert_eq!(c.report.kerning_from, None);
}

#[test]
fn cff_gpos_kerning_matches_the_type1_afm_of_the_same_design() {
    // URW ship NimbusSans as OpenType CFF (GPOS kerning) and as Type 1 (AFM KPX) from one
    // source: the two readers must agree on every pair both fonts have.
    let otf = convert(&read_fixture("NimbusSans-subset.otf"), &opts()).unwrap();
    assert_eq!(
        otf.report.kerning_from.as_deref(),
        Some("GPOS kern feature")
    );
    assert!(otf.font.kerning.len() > 500, "{}", otf.font.kerning.len());
    let afm = kpx(&String::from_utf8_lossy(&read_fixture(
        "NimbusSans-Regular.afm",
    )));
    let map: std::collections::HashMap<(&str, &str), f64> = afm
        .iter()
        .map(|(a, b, v)| ((a.as_str(), b.as_str()), *v))
        .collect();
    let mut agree = 0;
    for k in &otf.font.kerning {
        if let Some(v) = map.get(&(k.left.as_str(), k.right.as_str())) {
            assert_eq!(k.value, v / 1000.0, "{} {}", k.left, k.right);
            agree += 1;
        }
    }
    assert!(agree > 500, "{agree}");
}

#[test]
fn metadata_is_recorded() {
    let mut o = opts();
    o.source_name = Some("DejaVuSans-subset.ttf".into());
    let c = convert(&read_fixture("DejaVuSans-subset.ttf"), &o).unwrap();
    let i = &c.font.info;
    assert_eq!(i.family.as_deref(), Some("DejaVu Sans"));
    assert_eq!(i.style.as_deref(), Some("Book"));
    assert_eq!(i.units_per_em, Some(2048.0));
    assert_eq!(i.fill_rule, prismtext_ppf::FillRule::NonZero);
    assert_eq!(i.ascender, Some(1901.0 / 2048.0));
    assert_eq!(i.descender, Some(-483.0 / 2048.0));
    assert!(i
        .source
        .as_deref()
        .unwrap()
        .starts_with("DejaVuSans-subset.ttf, Version 2.37"));
    assert_eq!(c.font.glyph("A").unwrap().unicodes, vec![0x41]);
    assert_eq!(c.font.glyph("space").unwrap().contours.len(), 0);
    assert!(c.report.empty >= 2);
}

#[test]
fn every_fixture_round_trips_through_the_format_crate() {
    for file in [
        "DejaVuSans-subset.ttf",
        "NimbusSans-subset.otf",
        "NimbusSans-Regular.t1",
        "D050000L.t1",
        "VarSquare.ttf",
    ] {
        let c = convert(&read_fixture(file), &opts()).unwrap();
        let text = prismtext_ppf::write_ppf(&c.font).unwrap();
        let back = prismtext_ppf::parse_ppf(&text).unwrap();
        assert_eq!(back, c.font, "{file}");
    }
}

#[test]
fn progress_is_reported_and_ends_complete() {
    let bytes = read_fixture("NimbusSans-Regular.t1");
    let mut calls = Vec::new();
    let c =
        prismtext_convert::convert_with_progress(&bytes, &opts(), &mut |p| calls.push(p)).unwrap();
    assert!(calls.len() > 2, "{calls:?}");
    assert!(calls.windows(2).all(|w| w[0].done <= w[1].done));
    let last = calls.last().unwrap();
    assert_eq!(
        (last.done, last.total),
        (c.report.written, c.report.written)
    );
}
