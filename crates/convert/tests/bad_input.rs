//! Bad input never panics: empty files, non-fonts, truncated and mutated fonts give a clear
//! error or a conversion whose report accounts for every glyph (the same input path the fuzz
//! target drives).

mod common;

use common::read_fixture;
use prismtext_convert::{convert, ConvertOptions, Error};
use proptest::prelude::*;

/// Converts and, when that succeeds, checks the account and that the result can be written and
/// read back.
fn survive(bytes: &[u8]) -> Result<(), Error> {
    let c = convert(bytes, &ConvertOptions::default())?;
    let r = &c.report;
    assert_eq!(
        r.written + r.skipped.len() + r.not_selected,
        r.glyphs_in_font
    );
    assert_eq!(c.font.glyphs.len(), r.written);
    let text = prismtext_ppf::write_ppf(&c.font).expect("converted fonts always write");
    prismtext_ppf::parse_ppf(&text).expect("and read back");
    Ok(())
}

#[test]
fn empty_and_non_fonts_are_refused_clearly() {
    assert!(matches!(survive(b""), Err(Error::Empty)));
    let e = survive(b"just some text\n").unwrap_err().to_string();
    assert!(
        e.contains("not a font") && e.contains("text starting with"),
        "{e}"
    );
    let e = survive(&[0x89, b'P', b'N', b'G', 13, 10, 26, 10])
        .unwrap_err()
        .to_string();
    assert!(e.contains("binary data"), "{e}");
    let e = survive(b"StartFontMetrics 4.1\n").unwrap_err().to_string();
    assert!(e.contains("AFM"), "{e}");
    let e = survive(b"/A 1 1 l 0 0\n").unwrap_err().to_string();
    assert!(e.contains("not a font"), "{e}");
}

#[test]
fn truncated_fonts_never_panic() {
    for file in [
        "DejaVuSans-subset.ttf",
        "NimbusSans-subset.otf",
        "NimbusSans-Regular.t1",
        "DejaVu-pair.ttc",
        "VarSquare.ttf",
    ] {
        let bytes = read_fixture(file);
        let mut errors = 0;
        let mut partial = 0;
        let n = bytes.len();
        let cuts: Vec<usize> = (1..200)
            .map(|k| n * k / 200)
            .chain([1, 4, 11, 12, 13, n - 1])
            .collect();
        for cut in cuts {
            match survive(&bytes[..cut]) {
                Err(e) => {
                    errors += 1;
                    assert!(!e.to_string().is_empty());
                }
                Ok(()) => partial += 1,
            }
        }
        eprintln!("{file}: {errors} truncations refused, {partial} converted partially");
        assert!(errors > 0);
    }
}

#[test]
fn a_truncated_glyph_table_skips_glyphs_with_reasons() {
    // Cut DejaVu inside glyf: the font opens (its tables are listed) but later glyphs are gone.
    let bytes = read_fixture("DejaVuSans-subset.ttf");
    let face = ttf_parser::RawFace::parse(&bytes, 0).unwrap();
    let glyf = face.table(ttf_parser::Tag::from_bytes(b"glyf")).unwrap();
    let start = glyf.as_ptr() as usize - bytes.as_ptr() as usize;
    let mut cut = bytes.clone();
    // Overwrite the second half of glyf with garbage instead of cutting (the directory stays
    // valid).
    for b in &mut cut[start + glyf.len() / 2..start + glyf.len()] {
        *b = 0xFF;
    }
    let c = convert(&cut, &ConvertOptions::default()).unwrap();
    assert!(!c.report.skipped.is_empty());
    assert!(c.report.skipped.iter().all(|s| !s.reason.is_empty()));
    assert!(c.report.summary().contains("skipped"));
    survive(&cut).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..2048)) {
        let _ = survive(&bytes);
    }

    #[test]
    fn random_bytes_after_a_font_magic_never_panic(
        magic in prop::sample::select(vec![
            b"\0\x01\0\0".to_vec(), b"OTTO".to_vec(), b"ttcf".to_vec(), b"true".to_vec(),
            b"%!PS-AdobeFont-1.0: X\n".to_vec(), b"\x80\x01\x10\0\0\0%!FontType1".to_vec(),
        ]),
        tail in proptest::collection::vec(any::<u8>(), 0..4096),
    ) {
        let mut bytes = magic;
        bytes.extend(tail);
        let _ = survive(&bytes);
    }

    #[test]
    fn mutated_fonts_never_panic(
        which in 0usize..4,
        edits in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..16),
    ) {
        let file = ["DejaVuSans-subset.ttf", "NimbusSans-subset.otf", "NimbusSans-Regular.t1",
                    "VarSquare.ttf"][which];
        let mut bytes = read_fixture(file);
        for (i, b) in edits {
            let k = i.index(bytes.len());
            bytes[k] = b;
        }
        let _ = survive(&bytes);
    }
}
