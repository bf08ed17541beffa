//! Property: `parse(write(font)) == font` exactly, for random fonts with every extension, and
//! the parser never panics on arbitrary or mutated input.

use kurbo::Point;
use prismtext_ppf::{
    parse_ppe, parse_ppf, write_ppe, write_ppf, Contour, Element, Encoding, EncodingEntry,
    FillRule, Font, FontInfo, Glyph, KernPair,
};
use proptest::prelude::*;

fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        -2.0f64..3.0,
        any::<f64>().prop_filter("finite", |v| v.is_finite()),
        Just(0.0),
        Just(-0.0),
        (-1000i32..1000).prop_map(|i| i as f64 / 24.0),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
}

fn element() -> impl Strategy<Value = Element> {
    prop_oneof![
        point().prop_map(|start| Element::Line { start }),
        (point(), point(), point()).prop_map(|(start, c1, c2)| Element::Cubic { start, c1, c2 }),
    ]
}

fn name() -> impl Strategy<Value = String> {
    "[A-Za-z_.][A-Za-z0-9_.\\-]{0,12}".prop_filter("not the info glyph", |n| n != ".fontinfo")
}

fn text() -> impl Strategy<Value = String> {
    // Quotes, backslashes, slashes, control characters and non-ASCII all must survive.
    proptest::collection::vec(
        prop_oneof![
            Just('/'),
            Just('"'),
            Just('\\'),
            Just('\t'),
            Just('\u{1}'),
            Just('é'),
            Just(' '),
            proptest::char::range('a', 'z')
        ],
        0..20,
    )
    .prop_map(|v| v.into_iter().collect())
}

fn glyph() -> impl Strategy<Value = Glyph> {
    (
        name(),
        proptest::collection::vec(proptest::collection::vec(element(), 1..6), 0..4),
        proptest::option::of(coord()),
        proptest::collection::vec(prop_oneof![0u32..0xD800, 0xE000u32..0x11_0000], 0..3),
    )
        .prop_map(|(name, contours, advance, unicodes)| Glyph {
            name,
            contours: contours.into_iter().map(Contour::new).collect(),
            advance,
            unicodes,
        })
}

fn info() -> impl Strategy<Value = FontInfo> {
    (
        proptest::option::of(text()),
        proptest::option::of(text()),
        proptest::option::of(text()),
        proptest::option::of(coord()),
        proptest::option::of(coord()),
        proptest::option::of(coord()),
        proptest::option::of(coord()),
        any::<bool>(),
    )
        .prop_map(
            |(family, style, source, upm, asc, desc, gap, nz)| FontInfo {
                family,
                style,
                source,
                units_per_em: upm,
                ascender: asc,
                descender: desc,
                line_gap: gap,
                fill_rule: if nz {
                    FillRule::NonZero
                } else {
                    FillRule::EvenOdd
                },
            },
        )
}

fn font() -> impl Strategy<Value = Font> {
    (
        info(),
        proptest::collection::vec(glyph(), 0..6),
        proptest::collection::vec((0usize..6, name(), coord()), 0..8),
    )
        .prop_map(|(info, glyphs, kerns)| {
            // Kerning is stored with the first glyph of its left name, so the parser returns the
            // pairs grouped by left glyph in glyph order: build them in that order.
            let mut kerning = Vec::new();
            let mut seen = std::collections::HashSet::new();
            for g in &glyphs {
                if !seen.insert(g.name.clone()) {
                    continue;
                }
                for (i, right, value) in &kerns {
                    if glyphs.get(*i).is_some_and(|k| k.name == g.name) {
                        kerning.push(KernPair {
                            left: g.name.clone(),
                            right: right.clone(),
                            value: *value,
                        });
                    }
                }
            }
            Font {
                info,
                glyphs,
                kerning,
            }
        })
}

fn bit_exact(a: &Font, b: &Font) -> bool {
    // `==` on f64 treats 0.0 and -0.0 as equal; compare the written text too, which shows signs.
    a == b && write_ppf(a).unwrap() == write_ppf(b).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn font_round_trips(f in font()) {
        let text = write_ppf(&f).unwrap();
        let back = parse_ppf(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        prop_assert!(bit_exact(&f, &back), "{text}");
    }

    #[test]
    fn written_files_are_legal_for_the_original(f in font()) {
        // The original reads a file that starts with '/', and skips up to the next '/' after a
        // glyph's records: extension text must contain no '/'. So every '/' in the output must
        // start a line and begin a glyph name.
        let text = write_ppf(&f).unwrap();
        prop_assert!(text.is_empty() || text.starts_with('/'));
        for (i, _) in text.match_indices('/') {
            prop_assert!(i == 0 || text.as_bytes()[i - 1] == b'\n', "stray '/' at {i}: {text}");
        }
    }

    #[test]
    fn encoding_round_trips(entries in proptest::collection::vec((0u32..0x11_0000, name()), 0..20)) {
        let enc = Encoding { entries: entries.into_iter().map(|(code, name)| EncodingEntry { code, name }).collect() };
        let valid = enc.entries.iter().all(|e| e.code < 256 || char::from_u32(e.code).is_some());
        match write_ppe(&enc) {
            Ok(text) => {
                prop_assert!(valid);
                prop_assert_eq!(parse_ppe(&text).unwrap(), enc);
            }
            // Surrogates beyond the byte range are refused by the writer, not written badly.
            Err(e) => prop_assert!(!valid, "{e}"),
        }
    }

    #[test]
    fn parser_never_panics_on_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        let s = String::from_utf8_lossy(&bytes);
        let _ = parse_ppf(&s);
        let _ = parse_ppe(&s);
    }

    #[test]
    fn parser_never_panics_on_mutations(f in font(), cut in 0usize..10_000, junk in "[ /lc0-9.e+\\-#\"\\\\\n]{0,8}") {
        let text = write_ppf(&f).unwrap();
        let cut = cut % (text.len() + 1);
        let cut = (0..=cut).rev().find(|&i| text.is_char_boundary(i)).unwrap_or(0);
        let mutated = format!("{}{}{}", &text[..cut], junk, &text[cut..]);
        if let Err(e) = parse_ppf(&mutated) {
            // Every error has a position inside the text.
            prop_assert!(e.location.offset <= mutated.len());
            prop_assert!(e.location.line >= 1 && e.location.column >= 1);
        }
        let _ = parse_ppf(&text[..cut]);
    }
}
