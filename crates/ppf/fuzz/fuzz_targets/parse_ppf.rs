//! Any bytes: the font parser returns a font or a located error, never panics; what it returns
//! writes and reads back to the same font.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    match prismtext_ppf::parse_ppf(text) {
        Ok(font) => {
            // Names the parser accepted but the writer refuses are an error of the writer's, not
            // a crash; anything written must read back identically.
            if let Ok(out) = prismtext_ppf::write_ppf(&font) {
                let back = prismtext_ppf::parse_ppf(&out).expect("written font must parse");
                assert_eq!(back, font);
            }
        }
        Err(e) => assert!(e.location.offset <= text.len()),
    }
});
