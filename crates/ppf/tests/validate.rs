//! Each warning of the validator fires on a small hand-made case and stays quiet on its clean
//! counterpart.

use prismtext_ppf::parse::{parse_ppe_with_map, parse_ppf_with_map};
use prismtext_ppf::validate::{check_encoding, check_font};

fn codes(src: &str) -> Vec<&'static str> {
    let (font, map) = parse_ppf_with_map(src).unwrap();
    check_font(&font, &map)
        .into_iter()
        .map(|d| d.code)
        .collect()
}

const SQUARE: &str = "4\nl 0 0\nl 1 0\nl 1 1\nl 0 1\n";
const SQUARE_CW: &str = "4\nl 0 0\nl 0 1\nl 1 1\nl 1 0\n";
const SHIFTED: &str = "4\nl 0.5 0.5\nl 1.5 0.5\nl 1.5 1.5\nl 0.5 1.5\n";
const INNER: &str = "4\nl 0.25 0.25\nl 0.75 0.25\nl 0.75 0.75\nl 0.25 0.75\n";

#[test]
fn clean_square_has_no_warnings() {
    assert!(codes(&format!("/a\n1\n{SQUARE}")).is_empty());
}

#[test]
fn zero_length_and_degenerate_cubic() {
    assert_eq!(codes("/a\n1\n4\nl 0 0\nl 0 0\nl 1 0\nl 0 1\n"), ["W0102"]);
    assert_eq!(
        codes("/a\n1\n3\nc 0 0 0.3 0 0.6 0\nl 1 0\nl 0 1\n"),
        ["W0103"]
    );
    // A real curve is not degenerate.
    assert!(codes("/a\n1\n3\nc 0 0 0.3 -0.2 0.6 0\nl 1 0\nl 0 1\n").is_empty());
}

#[test]
fn zero_area_and_self_intersecting() {
    assert_eq!(codes("/a\n1\n2\nl 0 0\nl 1 1\n"), ["W0104"]);
    // A figure eight (bow tie) crosses itself.
    assert_eq!(codes("/a\n1\n4\nl 0 0\nl 1 1\nl 1 0\nl 0 1\n"), ["W0105"]);
}

#[test]
fn overlapping_contours_that_fill_differently() {
    // Two overlapping squares wound the same way: the overlap has winding 2.
    assert_eq!(codes(&format!("/a\n2\n{SQUARE}{SHIFTED}")), ["W0106"]);
    // Wound opposite ways the overlap has winding 0: both rules leave it empty.
    let opposite = "4\nl 0.5 0.5\nl 0.5 1.5\nl 1.5 1.5\nl 1.5 0.5\n";
    assert!(codes(&format!("/a\n2\n{SQUARE}{opposite}")).is_empty());
    // A nested counter wound the same way is the legacy even-odd idiom: no warning there...
    assert!(codes(&format!("/a\n2\n{SQUARE}{INNER}")).is_empty());
    // ...but in a non-zero font it would be filled, unlike what an even-odd reader shows.
    let nz = format!("/.fontinfo\n0\nfill nonzero\n/a\n2\n{SQUARE}{INNER}");
    assert_eq!(codes(&nz), ["W0106"]);
    // A properly reversed counter in a non-zero font is fine.
    let inner_cw = "4\nl 0.25 0.25\nl 0.25 0.75\nl 0.75 0.75\nl 0.75 0.25\n";
    assert!(codes(&format!(
        "/.fontinfo\n0\nfill nonzero\n/a\n2\n{SQUARE}{inner_cw}"
    ))
    .is_empty());
    let _ = SQUARE_CW;
}

#[test]
fn the_message_names_glyph_and_contours() {
    let (font, map) =
        parse_ppf_with_map(&format!("/x\n1\n{INNER}/a\n3\n{INNER}{SQUARE}{SHIFTED}")).unwrap();
    let d = check_font(&font, &map);
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].glyph.as_deref(), Some("a"));
    assert!(
        d[0].message.contains("contours 2, 3 overlap"),
        "{}",
        d[0].message
    );
}

#[test]
fn duplicates_far_coordinates_and_kerning() {
    assert_eq!(codes(&format!("/a\n1\n{SQUARE}/a\n1\n{SQUARE}")), ["W0101"]);
    assert_eq!(codes("/a\n1\n3\nl 0 0\nl 100 0\nl 0 1\n"), ["W0107"]);
    assert_eq!(codes("/a\n1\n3\nl 0 0\nl 1e-40 0\nl 0 1e-40\n"), ["W0109"]);
    assert!(codes("/a\n1\n3\nl 0 0\nl 1e-20 0\nl 0 1e-20\n").is_empty());
    // Beyond the renderer's range: warned (with W0107), never a panic in the geometric checks,
    // whose squares overflow there (a cubic with control points near 1e154..1e308).
    for big in ["1e31", "1e154", "1e200", "1e308", "-1.7e308"] {
        let src = format!("/a\n1\n2\nl 0 0\nc {big} 1 0 {big} 1 1\n");
        let c = codes(&src);
        assert!(c.contains(&"W0107") && c.contains(&"W0110"), "{big}: {c:?}");
    }
    // At the limit itself: far outside the em box, but within the renderer's range.
    let at_limit = codes("/a\n1\n3\nl 0 0\nl 1e30 0\nl 0 1e30\n");
    assert!(
        at_limit.contains(&"W0107") && !at_limit.contains(&"W0110"),
        "{at_limit:?}"
    );
    assert_eq!(codes(&format!("/a\n1\n{SQUARE}kern b -0.1\n")), ["W0108"]);
    assert!(codes(&format!("/a\n1\n{SQUARE}kern a -0.1\n")).is_empty());
}

#[test]
fn encoding_warnings() {
    let src = "65/A\n66/B\t\n65/C\n";
    let (enc, map) = parse_ppe_with_map(src).unwrap();
    let font = prismtext_ppf::parse_ppf(&format!("/A\n1\n{SQUARE}/C\n1\n{SQUARE}")).unwrap();
    let c: Vec<_> = check_encoding(&enc, &map, Some(&font))
        .into_iter()
        .map(|d| d.code)
        .collect();
    assert_eq!(c, ["W0203", "W0202", "W0201"]);
    let (enc, map) = parse_ppe_with_map("65/A").unwrap();
    let c: Vec<_> = check_encoding(&enc, &map, None)
        .into_iter()
        .map(|d| d.code)
        .collect();
    assert_eq!(c, ["W0204"]);
}

#[test]
fn exact_self_intersection_test_has_no_false_alarms_at_joints() {
    // A circle of four cubics joined at its extrema (pieces of zero length at t = 0 and 1),
    // plus a spur with a vertical tangent: no crossing anywhere.
    let k = 0.5522847498;
    let circle = format!(
        "/o\n1\n4\nc 1 0 1 {k} {a} 1\nc 0 1 -{k} 1 -1 {k}\nc -1 0 -1 -{k} -{k} -1\nc 0 -1 {k} -1 1 -{k}\n",
        a = k
    );
    assert!(codes(&circle).is_empty(), "{:?}", codes(&circle));
    let spur = "/t\n1\n5\nl .15 .775\nc .15 .720833 .125 .704167 .0708333 .629167\nc .0708333 .55 .0708333 .491667 0 .491667\nl 0 .541667\nl 0 .775\n";
    assert!(codes(spur).is_empty());
    // One cubic with a loop (its control points crossed) does cross itself.
    assert_eq!(codes("/q\n1\n2\nc 0 0 2 1 -1 1\nl 1 0\n"), ["W0105"]);
}
