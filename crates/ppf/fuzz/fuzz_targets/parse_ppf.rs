//! Any bytes: the font parser returns a font or a located error, never panics; what it returns
//! writes and reads back to the same font. The index reader agrees with it: a font it accepts
//! reads the same through the index and its outlines, and a font whose index and outlines all
//! read is one it accepts.
#![no_main]

use libfuzzer_sys::fuzz_target;

/// The font through the index and its outlines, or `None` at the first error.
fn via_index(text: &str) -> Option<prismtext_ppf::Font> {
    let index = prismtext_ppf::index_ppf(text).ok()?;
    let mut font = index.font;
    for (g, &at) in font.glyphs.iter_mut().zip(&index.outlines) {
        g.contours = prismtext_ppf::parse_outline(text, at, &g.name).ok()?;
    }
    Some(font)
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let lazy = via_index(text);
    match prismtext_ppf::parse_ppf(text) {
        Ok(font) => {
            assert_eq!(lazy.as_ref(), Some(&font), "the index reads a good font the same");
            // Names the parser accepted but the writer refuses are an error of the writer's, not
            // a crash; anything written must read back identically.
            if let Ok(out) = prismtext_ppf::write_ppf(&font) {
                let back = prismtext_ppf::parse_ppf(&out).expect("written font must parse");
                assert_eq!(back, font);
            }
        }
        Err(e) => {
            assert!(e.location.offset <= text.len());
            assert!(lazy.is_none(), "the index accepted a font the parser refuses");
        }
    }
});
