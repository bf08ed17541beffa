//! Any bytes: parsing with source maps and validating never panics.
#![no_main]

use libfuzzer_sys::fuzz_target;
use prismtext_ppf::parse::{parse_ppe_with_map, parse_ppf_with_map};
use prismtext_ppf::validate::{check_encoding, check_font};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok((font, map)) = parse_ppf_with_map(text) {
        let _ = check_font(&font, &map);
    }
    if let Ok((enc, map)) = parse_ppe_with_map(text) {
        let _ = check_encoding(&enc, &map, None);
    }
});
