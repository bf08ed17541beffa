//! `prismtext check` and `prismtext info` from the outside: output format, exit codes, JSON, and
//! every committed font and encoding (plus the legacy fonts in `../shared` when present).

mod util;

use prismtext_testkit::{
    assert_checked, files_with_extension, repo_path, shared_path, shipped_fonts,
};
use util::Dir;

#[test]
fn syntax_error_is_reported_like_a_compiler_and_exits_1() {
    let d = Dir::new("syntax");
    let f = d.create("bad.ppf", "/A\n1\n2\nl 0 0\nl 1 zz\n");
    let out = d.command().arg("check").arg(&f).assert_exit(1);
    assert_eq!(
        out.stdout.lines().next().unwrap(),
        format!(
            "{}:5:5: error[E0001]: expected a coordinate of an 'l x y' record, found 'zz'",
            f.display()
        )
    );
    // The source line and a caret under the offending token.
    out.assert_stdout_has(&["5 | l 1 zz", "^^"]);
}

#[test]
fn warnings_exit_0_unless_denied_and_json_has_every_field() {
    let d = Dir::new("warn");
    let f = d.create(
        "dup.ppf",
        "/A\n1\n3\nl 0 0\nl 1 0\nl 0 1\n/A\n1\n3\nl 0 0\nl 1 0\nl 0 1\n",
    );
    d.command().arg("check").arg(&f).assert_ok();
    d.command()
        .args(["check", "--deny-warnings"])
        .arg(&f)
        .assert_exit(1);
    let json = d.command().args(["check", "--json"]).arg(&f).assert_ok();
    let v = &json.json_lines()[0];
    assert_eq!(v["file"], f.display().to_string());
    assert_eq!(v["line"], 7);
    assert_eq!(v["column"], 1);
    assert_eq!(v["severity"], "warning");
    assert_eq!(v["code"], "W0101");
    assert_eq!(v["kind"], "duplicate-glyph");
    assert_eq!(v["glyph"], "A");
    assert!(v["message"].as_str().unwrap().contains("defined again"));
}

#[test]
fn encoding_cross_checked_against_a_font() {
    let d = Dir::new("enc");
    let font = d.create("f.ppf", "/A\n1\n3\nl 0 0\nl 1 0\nl 0 1\n");
    let enc = d.create("e.ppe", "65/A\n66/B \n65/A");
    let out = d
        .command()
        .args(["check", "--json", "--font"])
        .arg(&font)
        .arg(&enc)
        .assert_ok();
    let codes: Vec<String> = out
        .json_lines()
        .iter()
        .map(|v| v["code"].as_str().unwrap().to_string())
        .collect();
    // B is missing from the font and carries a trailing space; 65 is mapped twice; no final newline.
    assert_eq!(codes, ["W0203", "W0202", "W0201", "W0204"]);
}

#[test]
fn missing_file_and_bad_usage_exit_2() {
    let d = Dir::new("usage");
    d.command()
        .args(["check", "/nonexistent/x.ppf"])
        .assert_exit(2)
        .assert_stderr_has(&["/nonexistent/x.ppf", "No such file"]);
    d.command().arg("check").assert_exit(2);
    d.command().args(["check", "--bogus", "x"]).assert_exit(2);
}

#[test]
fn committed_fonts_and_encodings_have_no_errors() {
    let d = Dir::new("committed");
    let fonts = shipped_fonts();
    let encodings = files_with_extension(&repo_path("encodings"), "ppe");
    assert_checked(fonts.len(), 7, "committed fonts");
    assert_checked(encodings.len(), 9, "committed encodings");
    let n = fonts.len() + encodings.len();
    let text = d
        .command()
        .arg("check")
        .args(&fonts)
        .args(&encodings)
        .assert_ok();
    text.assert_stderr_has(&[&format!("checked {n} files: 0 errors")]);
    let json = d
        .command()
        .args(["check", "--json"])
        .args(&fonts)
        .args(&encodings)
        .assert_ok();
    let diags = json.json_lines();
    assert!(diags.iter().all(|v| v["severity"] == "warning"), "{json}");
}

#[test]
fn info_reads_every_committed_font() {
    let d = Dir::new("info-committed");
    let mut glyphs = 0;
    for font in shipped_fonts() {
        let v = d
            .command()
            .args(["info", "--json", "--summary"])
            .arg(&font)
            .assert_ok()
            .json();
        let n = v["glyphs"].as_u64().unwrap() as usize;
        assert!(n > 0 && v["contours"].as_u64().unwrap() > 0, "{v}");
        assert!(v["glyph_list"].as_array().unwrap().is_empty(), "--summary");
        glyphs += n;
    }
    assert_checked(glyphs, 1000, "glyphs");
}

#[test]
fn legacy_fonts_have_no_errors() {
    let what = "check::legacy_fonts_have_no_errors";
    let Some(dir) = shared_path("rtrace/fonts", what) else {
        return;
    };
    let mut files = files_with_extension(&dir, "ppf");
    files.extend(files_with_extension(&dir, "ppe"));
    assert_eq!(files.len(), 15, "13 fonts and 2 encodings");
    let d = Dir::new("legacy");
    let out = d
        .command()
        .args(["check", "--json"])
        .args(&files)
        .assert_ok();
    let diags = out.json_lines();
    assert!(diags.iter().all(|d| d["severity"] == "warning"), "{out}");
    // Every legacy font defines /periodcentered twice.
    let dups = diags.iter().filter(|d| d["code"] == "W0101").count();
    assert_eq!(dups, 13);
}

#[test]
fn info_reports_exact_bbox_and_advance() {
    let d = Dir::new("info");
    // One cubic loop whose x extremum (0.75) lies beyond all its points but 1.
    let f = d.create("o.ppf", "/o\n1\n2\nc 0 0 1 0 1 1\nl 0 1\n");
    let v = d
        .command()
        .args(["info", "--json"])
        .arg(&f)
        .assert_ok()
        .json();
    assert_eq!(v["glyphs"], 1);
    let g = &v["glyph_list"][0];
    assert_eq!(g["contours"], 1);
    assert_eq!(g["elements"], 2);
    // x(t) = 3t(1-t)^2 + 3t^2(1-t) + t^3 ... for (0,0),(1,0),(1,1),(0,1): max x = 0.75 at t = 1/2.
    assert!((g["bbox"][2].as_f64().unwrap() - 0.75).abs() < 1e-12, "{g}");
    assert!((g["advance"].as_f64().unwrap() - 0.75).abs() < 1e-12);
    assert_eq!(g["advance_declared"], false);
}
