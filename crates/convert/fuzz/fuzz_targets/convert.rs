//! Feeds arbitrary bytes to the converter (format detection, SFNT and Type 1 readers, naming,
//! kerning, assembly): it must return, never panic; a conversion must account for every glyph
//! and write a font the format crate reads back.
//!
//! Run: `cd crates/convert/fuzz && cargo +nightly fuzz run convert corpus ../tests/fonts`
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let opts = prismtext_convert::ConvertOptions::default();
    if let Ok(c) = prismtext_convert::convert(data, &opts) {
        let r = &c.report;
        assert_eq!(
            r.written + r.skipped.len() + r.not_selected,
            r.glyphs_in_font
        );
        let text = prismtext_ppf::write_ppf(&c.font).expect("converted fonts always write");
        prismtext_ppf::parse_ppf(&text).expect("and read back");
    }
});
