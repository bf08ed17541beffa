//! Every legacy font and encoding shipped with RTrace 8.4.2 parses and round-trips exactly.
//! Skips visibly when `../shared/rtrace` is absent (fails under `PRISMTEXT_REQUIRE_SHARED=1`).

use prismtext_ppf::{parse_ppe, parse_ppf, write_ppe, write_ppf};
use prismtext_testkit::{files_with_extension, shared_path};

#[test]
fn all_legacy_fonts_parse_and_round_trip() {
    let Some(dir) = shared_path("rtrace/fonts", "all_legacy_fonts_parse_and_round_trip") else {
        return;
    };
    let fonts = files_with_extension(&dir, "ppf");
    assert_eq!(fonts.len(), 13, "the 13 legacy fonts");
    for path in fonts {
        let text = std::fs::read_to_string(&path).unwrap();
        let font = parse_ppf(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            font.glyphs.len() > 90,
            "{}: {} glyphs",
            path.display(),
            font.glyphs.len()
        );
        let again = parse_ppf(&write_ppf(&font).unwrap()).unwrap();
        assert_eq!(font, again, "{}", path.display());
    }
}

#[test]
fn legacy_encodings_parse_and_round_trip() {
    let Some(dir) = shared_path("rtrace/fonts", "legacy_encodings_parse_and_round_trip") else {
        return;
    };
    let encs = files_with_extension(&dir, "ppe");
    assert_eq!(encs.len(), 2);
    for path in encs {
        let text = std::fs::read_to_string(&path).unwrap();
        let enc = parse_ppe(&text).unwrap();
        assert_eq!(enc.entries.len(), 94, "{}: codes 33..=126", path.display());
        assert_eq!(enc.entries[0].code, 33);
        assert_eq!(enc.name_for(64), Some("at"));
        assert_eq!(parse_ppe(&write_ppe(&enc).unwrap()).unwrap(), enc);
    }
}
