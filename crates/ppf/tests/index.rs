//! The index reader ([`index_ppf`] and [`parse_outline`]) against the full parser: the same
//! font for every shipped and legacy font, the same errors at the same places, and on mutated
//! fonts never a font the full parser would refuse. (Legacy fonts skip visibly when
//! `../shared/rtrace` is absent, and fail under `PRISMTEXT_REQUIRE_SHARED=1`.)

use std::path::Path;

use prismtext_ppf::{index_ppf, parse_outline, parse_ppf, Font, ParseError};
use proptest::prelude::*;

/// The font the index and its outlines give, or the first error.
fn via_index(text: &str) -> Result<Font, Box<ParseError>> {
    let index = index_ppf(text)?;
    let mut font = index.font;
    for (g, &at) in font.glyphs.iter_mut().zip(&index.outlines) {
        assert!(g.contours.is_empty(), "the index keeps no contours");
        g.contours = parse_outline(text, at, &g.name)?;
    }
    Ok(font)
}

fn assert_same_font(path: &Path) {
    let text = std::fs::read_to_string(path).unwrap();
    let full = parse_ppf(&text).unwrap();
    let index = index_ppf(&text).unwrap();
    assert_eq!(
        index.outlines.len(),
        full.glyphs.len(),
        "{}",
        path.display()
    );
    assert_eq!(via_index(&text).unwrap(), full, "{}", path.display());
}

#[test]
fn shipped_fonts_read_the_same_through_the_index() {
    let files = prismtext_testkit::shipped_fonts();
    assert!(files.len() >= 6, "the shipped fonts");
    for f in files {
        assert_same_font(&f);
    }
}

#[test]
fn legacy_fonts_read_the_same_through_the_index() {
    let Some(dir) = prismtext_testkit::shared_path(
        "rtrace/fonts",
        "legacy_fonts_read_the_same_through_the_index",
    ) else {
        return;
    };
    let files = prismtext_testkit::files_with_extension(&dir, "ppf");
    assert_eq!(files.len(), 13, "the 13 legacy fonts");
    for f in files {
        assert_same_font(&f);
    }
}

const GOOD: &str = "/A\n1\n3\nl 0 0\nl 1 0\nc 1 1 0.5 1 0 1\nadvance 0.6\nunicode U+0041\n\
                    /B\n2\n2\nl 0 0\nl 1 0\n1\nc 0 0 1 1 0 1\nkern A -0.1\n";

#[test]
fn a_bad_coordinate_is_found_when_its_outline_is_read() {
    // Glyph B's second contour has a coordinate that starts like a number but is not one (a
    // word is refused by the index already: every value must start like a number).
    let text = GOOD.replace("c 0 0 1 1 0 1", "c 0 0 1 1x 0 1");
    assert!(index_ppf(&GOOD.replace("c 0 0 1 1 0 1", "c 0 0 1 oops 0 1")).is_err());
    let full = parse_ppf(&text).unwrap_err();
    let index = index_ppf(&text).expect("the structure is fine");
    assert!(parse_outline(&text, index.outlines[0], "A").is_ok());
    let lazy = parse_outline(&text, index.outlines[1], "B").unwrap_err();
    assert_eq!(lazy, full);
    assert_eq!((full.location.line, full.location.column), (15, 9));
}

#[test]
fn structural_errors_are_the_index_errors() {
    for (what, text) in [
        (
            "too few records",
            GOOD.replace("3\nl 0 0\nl 1 0\n", "4\nl 0 0\nl 1 0\n"),
        ),
        (
            "too many records",
            GOOD.replace("1\nc 0 0", "1\nl 5 5\nc 0 0"),
        ),
        (
            "unknown record",
            GOOD.replace("l 1 0\nc 1 1", "l 1 0\nq 1 1"),
        ),
        (
            "a name for a coordinate",
            GOOD.replace("l 1 0\n1\n", "l 1\n1\n"),
        ),
        (
            "a short cubic at the end",
            GOOD.replace("c 0 0 1 1 0 1", "c 0 0 1 1"),
        ),
        ("a bad keyword", GOOD.replace("advance", "advanse")),
        ("a bad count", GOOD.replace("/B\n2\n", "/B\nx\n")),
    ] {
        let full = parse_ppf(&text).expect_err(what);
        let index = index_ppf(&text).expect_err(what);
        assert_eq!(index, full, "{what}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Any mutation of a small font: the index never accepts a font whose outlines then all
    /// parse but which the full parser refuses, and whatever the full parser accepts reads the
    /// same through the index. Nothing panics.
    #[test]
    fn index_agrees_with_the_full_parser(
        edits in prop::collection::vec((0usize..200, prop::sample::select(
            vec!["", " ", "\n", "l", "c", "/", "1", "-", ".", "x", "2\n", "e5", "#", "U+0042"]
        ), 0usize..3), 1..4),
    ) {
        let mut text = GOOD.to_string();
        for (at, insert, cut) in edits {
            let at = at.min(text.len());
            let end = (at + cut).min(text.len());
            text.replace_range(at..end, insert);
        }
        match (parse_ppf(&text), via_index(&text)) {
            (Ok(full), Ok(lazy)) => prop_assert_eq!(full, lazy),
            (Ok(_), Err(e)) => prop_assert!(false, "the index refused a good font: {e}\n{text}"),
            (Err(_), Ok(_)) => prop_assert!(false, "the index accepted a bad font:\n{text}"),
            (Err(_), Err(_)) => {}
        }
    }
}

#[test]
fn an_outline_ref_for_another_text_is_an_error_not_a_panic() {
    let index = index_ppf(GOOD).unwrap();
    let other = "/é\n0\n";
    for &at in &index.outlines {
        let mut far = at;
        far.offset = other.len() + 10;
        assert!(parse_outline(other, far, "B").is_err());
        let mut inside = at;
        inside.offset = 2; // inside the two bytes of 'é'
        assert!(parse_outline(other, inside, "B").is_err());
        let mut wrong = at;
        wrong.contours += 1;
        let e = parse_outline(GOOD, wrong, "B").unwrap_err();
        assert!(e.to_string().contains("not the one indexed"), "{e}");
    }
}
