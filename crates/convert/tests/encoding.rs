//! Encodings against independent references: the font's AFM, the font's cmap, the original
//! RTrace ascii.ppe.

mod common;

use common::read_fixture;
use prismtext_convert::encoding::{generate, EncodingFont, EncodingKind};
use prismtext_convert::{convert, ConvertOptions};

#[test]
fn builtin_encoding_matches_the_afm_codes() {
    // The AFM's `C code ; ... N name ;` lines list the font's built-in encoding.
    let afm = String::from_utf8_lossy(&read_fixture("D050000L.afm")).into_owned();
    let mut expect = Vec::new();
    for l in afm.lines() {
        let f: Vec<&str> = l.split(';').map(str::trim).collect();
        let (Some(c), Some(n)) = (f.first().and_then(|c| c.strip_prefix("C ")), f.get(2)) else {
            continue;
        };
        let code: i32 = c.trim().parse().unwrap();
        if code >= 0 {
            expect.push((code as u32, n.strip_prefix("N ").unwrap().to_string()));
        }
    }
    assert!(expect.len() > 150);
    let bytes = read_fixture("D050000L.t1");
    let o = ConvertOptions::default();
    let (enc, _) = generate(
        EncodingKind::Builtin,
        Some(EncodingFont::Source(&bytes, &o)),
    )
    .unwrap();
    let got: Vec<(u32, String)> = enc.entries.into_iter().map(|e| (e.code, e.name)).collect();
    assert_eq!(got, expect);
    // A .ppf cannot give a built-in encoding; a plain TrueType font has none.
    let font = convert(&bytes, &o).unwrap().font;
    assert!(generate(EncodingKind::Builtin, Some(EncodingFont::Ppf(&font))).is_err());
    let ttf = read_fixture("DejaVuSans-subset.ttf");
    assert!(generate(EncodingKind::Builtin, Some(EncodingFont::Source(&ttf, &o))).is_err());
}

#[test]
fn unicode_encoding_lists_the_cmap() {
    let bytes = read_fixture("DejaVuSans-subset.ttf");
    let face = ttf_parser::Face::parse(&bytes, 0).unwrap();
    let mut cps = Vec::new();
    for sub in face.tables().cmap.unwrap().subtables {
        if sub.is_unicode() {
            sub.codepoints(|c| cps.push(c));
        }
    }
    cps.sort_unstable();
    cps.dedup();
    let font = convert(&bytes, &ConvertOptions::default()).unwrap().font;
    let (enc, rep) = generate(EncodingKind::Unicode, Some(EncodingFont::Ppf(&font))).unwrap();
    let codes: Vec<u32> = enc.entries.iter().map(|e| e.code).collect();
    assert_eq!(codes, cps);
    assert!(codes.iter().any(|&c| c > 255));
    assert!(rep.left_out.is_empty());
    for e in &enc.entries {
        let gid = face.glyph_index(char::from_u32(e.code).unwrap()).unwrap();
        assert_eq!(Some(e.name.as_str()), face.glyph_name(gid));
    }
}

#[test]
fn fitting_to_a_font_leaves_out_what_it_lacks() {
    let bytes = read_fixture("DejaVuSans-subset.ttf");
    let mut o = ConvertOptions::default();
    o.selection.chars = "ABC".chars().collect();
    let font = convert(&bytes, &o).unwrap().font;
    let (enc, rep) = generate(EncodingKind::Latin1, Some(EncodingFont::Ppf(&font))).unwrap();
    let names: Vec<&str> = enc.entries.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names, ["A", "B", "C"]);
    assert_eq!(rep.left_out.len(), 95 + 96 - 3);
    let (enc, rep) = generate(EncodingKind::Ascii, Some(EncodingFont::Ppf(&font))).unwrap();
    assert_eq!(enc.entries.len(), 3);
    assert_eq!(rep.left_out.len(), 91);
}

#[test]
fn ascii_is_the_original_file() {
    let Some(path) =
        prismtext_testkit::shared_path("rtrace/fonts/ascii.ppe", "ascii_is_the_original_file")
    else {
        return;
    };
    let text = std::fs::read_to_string(&path).unwrap();
    let original = prismtext_ppf::parse_ppe(&text).unwrap();
    let (ours, _) = generate(EncodingKind::Ascii, None).unwrap();
    assert_eq!(ours, original);
}
