//! Property tests: random and mutated inputs never panic, and every error names a real place in
//! the input (line within the text, column ≥ 1).

mod common;
use common::*;
use proptest::prelude::*;

/// Seeds: a scene using most record kinds, including text, CSG, lists and inline data.
fn seed() -> String {
    let m = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
    scene_with_objects(&format!(
        "5 1 1 0 0 0 1 1 1 -\n4 1 2 3 4\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n\n\
         66 0 0 1 1\n1 1 1 0 0 0 2\n2 2 1 0 0 0 1 1 1\n66 1\n7 1 1 -\n\
         SPACING 0.1 SCALE 1 1 1 ORIENTATION 1 0 0 0 1 0 0 0 1 FONT f ENCODING e\n\
         AT 0 0 0 \"A/at/ b\"\n\n66 2\n67 0 0 0\n4 1 1 0 0 0 1 0 1 0 0.5\n\
         6 0 1 0 0 0 1 1 1 -\n0 0 0 0 0 1 1 0 0 0 0 1 0 1 0 0 0 1 1 2 1\n\n67 1\n\
         65 0 {m}\n64 5 1 {m} 0 1 0.5 2 0.1 4 -\n\
         3 1 1 0 0 0 1 1 1 -\n1 2 3 4 5 6 7 8 9 10 11 12\n\n\
         0 0 0\n1 0 0\n2 0 0\n3 0 0\n0 1 0\n1 1 0\n2 1 0\n3 1 0\n0 2 0\n1 2 0\n2 2 0\n3 2 0\n\n\n\
         Textures\n7 1 {m} -1\n\n"
    ))
}

/// Pieces worth inserting: tokens with meaning, extreme numbers, separators.
const PIECES: &[&str] = &[
    "\n",
    "\n\n",
    " ",
    "   \n",
    "\r\n",
    "-",
    "\"",
    "/",
    "//",
    "#",
    "0",
    "1",
    "2",
    "7",
    "64",
    "65",
    "66 0 0 1 0",
    "66 1",
    "66 2",
    "67 0 0 0",
    "67 1",
    "AT 0 0 0 \"x\"",
    "ORIENTATION",
    "SCALE",
    "1e308",
    "1e999",
    "-1e308",
    "99999999999999999999",
    "4294967297",
    "nan",
    "inf",
    ".",
    "é",
    "\u{0}",
    "\t",
    "5 1 1 0 0 0 1 1 1 -\n",
    "3000000000 1 2 3",
];

fn check(text: &str) {
    let lines = text.split('\n').count() as u32;
    match parse(text) {
        Ok(_) => {}
        Err(e) => {
            let loc = e.location();
            // Errors in data files name other files; in-memory scenes have none.
            assert_eq!(loc.file.to_str(), Some("scene.sff"), "{e}");
            assert!(
                loc.line >= 1 && loc.line <= lines,
                "{e} (text has {lines} lines)"
            );
            assert!(loc.column >= 1, "{e}");
            let msg = e.to_string();
            assert!(msg.starts_with("scene.sff:"), "{msg}");
            assert!(!msg.contains('\n'), "one line: {msg}");
        }
    }
}

#[test]
fn the_seed_parses() {
    let (scene, warnings) = parse(&seed()).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    // polygon, CSG, list (cone, triangles), patches; 64 and the section texture name object 1.
    assert_eq!(scene.objects.len(), 4);
    assert_eq!(scene.objects[0].textures.len(), 2);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..600)) {
        check(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn random_scene_prefix_then_garbage(cut in 0usize..2000, tail in ".{0,80}") {
        let s = seed();
        let cut = cut.min(s.len());
        let cut = (0..=cut).rev().find(|&i| s.is_char_boundary(i)).unwrap_or(0);
        check(&format!("{}{tail}", &s[..cut]));
    }

    #[test]
    fn mutated_scene(edits in proptest::collection::vec(
        (0usize..4, any::<proptest::sample::Index>(), any::<proptest::sample::Index>(),
         0usize..PIECES.len()), 1..6)) {
        let mut s = seed();
        for (kind, a, b, piece) in edits {
            let n = s.len();
            let mut i = a.index(n + 1);
            while !s.is_char_boundary(i) { i -= 1; }
            match kind {
                0 => s.insert_str(i, PIECES[piece]),
                1 => {
                    let mut j = (i + b.index(40)).min(n);
                    while !s.is_char_boundary(j) { j -= 1; }
                    s.replace_range(i..j, "");
                }
                2 => {
                    // Duplicate a line.
                    let start = s[..i].rfind('\n').map_or(0, |k| k + 1);
                    let end = s[i..].find('\n').map_or(n, |k| i + k + 1);
                    let line = s[start..end].to_string();
                    s.insert_str(start, &line);
                }
                _ => {
                    let mut j = (i + b.index(8)).min(n);
                    while !s.is_char_boundary(j) { j -= 1; }
                    s.replace_range(i..j, PIECES[piece]);
                }
            }
        }
        check(&s);
    }
}
