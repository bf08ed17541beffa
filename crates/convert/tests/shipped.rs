//! The shipped fonts/ and encodings/ re-parse, round-trip through the writer, hold valid unique
//! names, and the encodings name glyphs of the default font.

use prismtext_testkit::{repo_path, shipped_fonts};

#[test]
fn shipped_fonts_round_trip() {
    let fonts = shipped_fonts();
    assert!(fonts.len() >= 7, "{fonts:?}");
    let mut total = 0;
    for p in &fonts {
        total += std::fs::metadata(p).unwrap().len();
        let font = prismtext_ppf::read_ppf(p).unwrap();
        assert_eq!(
            font.info.fill_rule,
            prismtext_ppf::FillRule::NonZero,
            "{p:?}"
        );
        let mut seen = std::collections::HashSet::new();
        for g in &font.glyphs {
            assert!(prismtext_convert::names::is_valid_name(&g.name));
            assert!(seen.insert(&g.name), "{p:?}: /{} twice", g.name);
            assert!(g.advance.is_some(), "{p:?}: /{} has no advance", g.name);
        }
        let text = prismtext_ppf::write_ppf(&font).unwrap();
        assert_eq!(prismtext_ppf::parse_ppf(&text).unwrap(), font, "{p:?}");
    }
    assert!(total < 10_000_000, "fonts/ holds {total} bytes");
    let music = prismtext_ppf::read_ppf(&repo_path("fonts/Musica.ppf")).unwrap();
    assert_eq!(music.glyph("Clave_sol").unwrap().unicodes, vec![0x1D11E]);
}

#[test]
fn shipped_encodings_fit_their_fonts() {
    let default = prismtext_ppf::read_ppf(&repo_path("fonts/DejaVuSans.ppf")).unwrap();
    for (enc, font) in [
        ("ascii", None),
        ("standard", None),
        ("isolatin1", None),
        ("latin1", None),
        ("cp1252", None),
        ("unicode", None),
        ("dingbats", Some("D050000L")),
        ("symbol", Some("StandardSymbolsPS")),
        ("music", Some("Musica")),
    ] {
        let e = prismtext_ppf::read_ppe(&repo_path(&format!("encodings/{enc}.ppe"))).unwrap();
        let f =
            font.map(|f| prismtext_ppf::read_ppf(&repo_path(&format!("fonts/{f}.ppf"))).unwrap());
        let f = f.as_ref().unwrap_or(&default);
        assert!(!e.entries.is_empty());
        for entry in &e.entries {
            assert!(
                f.glyph(&entry.name).is_some(),
                "{enc}: {}/{}",
                entry.code,
                entry.name
            );
        }
    }
}
