//! The paper's examples, typed in from the paper (OCR errors corrected), parse as described.

use kurbo::Point;
use prismtext_ppf::parse::{parse_ppe_with_map, parse_ppf_with_map};
use prismtext_ppf::validate::{check_encoding, check_font, Severity};
use prismtext_ppf::{parse_ppe, parse_ppf, write_ppf, Element};

const D: &str = include_str!("fixtures/paper_d.ppf");
const EXAMPLE1: &str = include_str!("fixtures/paper_example1.ppf");
const ENCODING: &str = include_str!("fixtures/paper_encoding.ppe");

#[test]
fn the_d_figure() {
    let font = parse_ppf(D).unwrap();
    let d = font.glyph("D").unwrap();
    assert_eq!(d.contours.len(), 2);
    assert_eq!(d.contours[0].elements.len(), 4);
    assert_eq!(
        d.contours[0].elements[2],
        Element::Cubic {
            start: Point::new(8.0, 23.0),
            c1: Point::new(25.0, 21.0),
            c2: Point::new(23.0, 0.0)
        }
    );
    // The cubic ends where the next element starts: (8, 0).
    let segs: Vec<_> = d.contours[0].segments().collect();
    assert_eq!(segs[2].end(), Point::new(8.0, 0.0));
    assert_eq!(segs[3].end(), Point::new(0.0, 0.0));
    // The single-cubic contour closes on itself.
    let s = d.contours[1].segments().next().unwrap();
    assert_eq!(s.start(), s.end());
    // Legacy advance: the largest x, Bézier extrema included (beyond the end points' 8 and 23).
    assert!(d.legacy_advance() > 8.0 && d.legacy_advance() < 25.0);
}

#[test]
fn example_1_at_and_a() {
    let (font, map) = parse_ppf_with_map(EXAMPLE1).unwrap();
    let names: Vec<&str> = font.glyphs.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["at", "A"]);
    let at = font.glyph("at").unwrap();
    let counts: Vec<usize> = at.contours.iter().map(|c| c.elements.len()).collect();
    assert_eq!(counts, [13, 4]);
    let a = font.glyph("A").unwrap();
    let counts: Vec<usize> = a.contours.iter().map(|c| c.elements.len()).collect();
    assert_eq!(counts, [3, 18]);
    // Positions point at the records in the text: glyph 'A' starts on line 24.
    let line_of = |off: usize| EXAMPLE1[..off].matches('\n').count() + 1;
    assert_eq!(line_of(map.glyphs[1].name), 24);
    assert!(check_font(&font, &map)
        .iter()
        .all(|d| d.severity != Severity::Error));
    assert_eq!(parse_ppf(&write_ppf(&font).unwrap()).unwrap(), font);
}

#[test]
fn encoding_snippet_with_comments() {
    let enc = parse_ppe(ENCODING).unwrap();
    assert_eq!(enc.name_for(64), Some("at"));
    assert_eq!(enc.name_for(65), Some("A"));
    assert_eq!(enc.entries.len(), 2);
    let (enc, map) = parse_ppe_with_map(ENCODING).unwrap();
    let font = parse_ppf(EXAMPLE1).unwrap();
    assert!(check_encoding(&enc, &map, Some(&font)).is_empty());
}

#[test]
fn crlf_tabs_and_trailing_spaces() {
    let messy = EXAMPLE1.replace('\n', " \t\r\n").replace(' ', "\t ");
    assert_eq!(parse_ppf(&messy).unwrap(), parse_ppf(EXAMPLE1).unwrap());
    let enc = parse_ppe("64/at\r\n65/A  \r\n").unwrap();
    assert_eq!(enc.name_for(65), Some("A"));
}

#[test]
fn exponent_numbers_as_in_legacy_fonts() {
    let f = parse_ppf("/x 1 2 l 9.740194e-005 -1E+2 l +.5 5.\n").unwrap();
    let e = &f.glyphs[0].contours[0].elements;
    assert_eq!(e[0].start(), Point::new(9.740194e-5, -100.0));
    assert_eq!(e[1].start(), Point::new(0.5, 5.0));
}
