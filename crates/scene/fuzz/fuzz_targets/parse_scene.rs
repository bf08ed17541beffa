//! Feeds arbitrary bytes to the SFF reader: it must return, never panic, and every error must
//! name a position inside the input.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let lines = text.split('\n').count() as u32;
    if let Err(e) = prismtext_scene::parse_scene(&text, None) {
        let loc = e.location();
        if loc.file.to_str() == Some("<input>") {
            assert!(loc.line >= 1 && loc.line <= lines, "{e}");
            assert!(loc.column >= 1, "{e}");
        }
    }
});
