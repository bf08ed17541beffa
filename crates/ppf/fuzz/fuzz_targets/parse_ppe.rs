//! Any bytes: the encoding parser never panics, and round-trips what it accepts.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(enc) = prismtext_ppf::parse_ppe(text) {
        if let Ok(out) = prismtext_ppf::write_ppe(&enc) {
            assert_eq!(prismtext_ppf::parse_ppe(&out).expect("written encoding must parse"), enc);
        }
    }
});
