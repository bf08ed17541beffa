//! Snapshot tests: the exact message for typical mistakes in `.ppf` and `.ppe` files.
//! Each expected text was read and judged by a person: it must say where, what was expected and
//! what was found.

use prismtext_ppf::{parse_ppe, parse_ppf};

/// Parses `src` (tokens separated by newlines) and returns "line:col: message".
fn ppf_error(src: &str) -> String {
    parse_ppf(src).expect_err("must fail").to_string()
}

#[test]
fn ppf_mistakes() {
    let cases: &[(&str, &str)] = &[
        ("A\n1\n1\nl 0 0\n", "1:1: expected '/' and a glyph name (a font file starts with its first glyph), found 'A'"),
        ("/A\n1\n1\nl 0 0\nx\n", "5:1: expected '/' and the next glyph name, or an extension keyword ('advance', 'unicode' or 'kern') after the records of glyph 'A', found 'x'"),
        ("/A\n1\n2\nl 0 0\n", "4:6: file ends too early: expected record 2 of 2 of contour 1 of glyph 'A'"),
        ("/A\n1\n2\nl 0 0\n/B\n0\n", "5:1: contour 1 of glyph 'A' declares 2 elements but has only 1: expected record 2 ('l' or 'c'), found '/B'"),
        ("/A\n1\n1\nl 0 0\nl 1 1\n", "5:1: glyph 'A' declares 1 contour and its last contour 1 element, but another record follows: expected '/' and the next glyph name, found 'l'"),
        ("/A\n1\n1\nq 0 0\n", "4:1: unknown record 'q': expected 'l x y' (segment) or 'c x0 y0 x1 y1 x2 y2' (cubic)"),
        ("/A\n1\n1\nl 0 nan\n", "4:5: expected a finite number, found 'nan'"),
        ("/A\n1\n1\nl 0 1e999\n", "4:5: expected a finite number, found '1e999'"),
        ("/ 1 1 l 0 0\n", "1:1: empty glyph name after '/'"),
        ("/A\n-1\n", "2:1: bad count '-1' (counts cannot be negative)"),
        ("/A\n2000000000\n1\nl 0 0\n", "4:6: file ends too early: expected the number of elements of contour 2 of glyph 'A' (it declares 2000000000 contours)"),
        ("/A\n99999999999\n", "2:1: bad count '99999999999' (larger than the largest count the original accepts, 2147483647)"),
        ("/A\n1\n1\nc 0 0 1 1 2\n", "4:12: file ends too early: expected a coordinate of a 'c x0 y0 x1 y1 x2 y2' record"),
        ("/A\n1\n0\n", "3:1: expected a positive number of elements for contour 1 of glyph 'A', found '0'"),
        ("/A\n1\n1\nl 0 0,5\n", "4:5: expected a coordinate of an 'l x y' record, found '0,5'"),
        ("/A\n1\n1\nl 0 0\nadvance\n", "5:8: file ends too early: expected the advance width after 'advance'"),
        ("/.fontinfo\n0\nfamily DejaVu\n", "3:8: expected the family (a \"quoted string\"), found 'DejaVu'"),
        ("/.fontinfo\n0\nfill winding\n", "3:6: expected 'evenodd' or 'nonzero' after 'fill', found 'winding'"),
        ("/A\n1\n1\nl 0 0\nunicode 41\n", "5:9: expected a Unicode scalar value such as 'U+0041', found '41'"),
        ("/A\n1\n1\nl 0 0\nkern V\n", "5:7: file ends too early: expected the kerning value for 'V'"),
    ];
    for (src, want) in cases {
        assert_eq!(&ppf_error(src), want, "for input {src:?}");
    }
}

#[test]
fn ppf_errors_name_the_file_when_read_from_disk() {
    let dir = std::env::temp_dir().join(format!("ppf-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.ppf");
    std::fs::write(&path, "/A\n1\n1\nz 0 0\n").unwrap();
    let msg = prismtext_ppf::read_ppf(&path).unwrap_err().to_string();
    assert_eq!(
        msg,
        format!("{}:4:1: unknown record 'z': expected 'l x y' (segment) or 'c x0 y0 x1 y1 x2 y2' (cubic)", path.display())
    );
    let missing = prismtext_ppf::read_ppf(&dir.join("none.ppf"))
        .unwrap_err()
        .to_string();
    assert!(
        missing.contains("none.ppf") && missing.contains("No such file"),
        "{missing}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn ppe_mistakes() {
    let cases: &[(&str, &str)] = &[
        ("65 A\n", "1:1: expected 'CODE/NAME' (a decimal code, '/', a glyph name), found '65 A'"),
        ("x/A\n", "1:1: expected a decimal character code before '/', found 'x'"),
        ("65/\n", "1:4: empty glyph name after '/'"),
        ("65/A B\n", "1:5: expected the end of the line after the glyph name (names contain no white space), found 'B'"),
        ("-1/A\n", "1:1: bad count '-1' (counts cannot be negative)"),
        ("/A\n", "1:1: expected a decimal character code before '/', found nothing"),
    ];
    for (src, want) in cases {
        assert_eq!(
            &parse_ppe(src).expect_err("must fail").to_string(),
            want,
            "for input {src:?}"
        );
    }
}

#[test]
fn absurd_count_does_not_allocate() {
    // 2e9 declared contours with nothing behind them: fails at once (the test would abort on an
    // allocation of gigabytes).
    let err = parse_ppf("/A 2000000000 2000000000 l 0 0").unwrap_err();
    assert!(err.to_string().contains("file ends too early"), "{err}");
}
