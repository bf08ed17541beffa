//! `prismtext check` and `prismtext info` from the outside: output format, exit codes, JSON.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_prismtext"))
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("prismtext-check-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn shared_fonts() -> Option<PathBuf> {
    let d = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/rtrace/fonts");
    if d.is_dir() {
        Some(d)
    } else {
        eprintln!("SKIPPED: {} not found", d.display());
        None
    }
}

#[test]
fn syntax_error_is_reported_like_a_compiler_and_exits_1() {
    let d = temp_dir("syntax");
    let f = d.join("bad.ppf");
    std::fs::write(&f, "/A\n1\n2\nl 0 0\nl 1 zz\n").unwrap();
    let out = bin().arg("check").arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let stdout = String::from_utf8(out.stdout).unwrap();
    let first = stdout.lines().next().unwrap();
    assert_eq!(
        first,
        format!(
            "{}:5:5: error[E0001]: expected a coordinate of an 'l x y' record, found 'zz'",
            f.display()
        )
    );
    // The source line and a caret under the offending token.
    assert!(stdout.contains("5 | l 1 zz"), "{stdout}");
    assert!(stdout.contains("^^"), "{stdout}");
}

#[test]
fn warnings_exit_0_unless_denied_and_json_has_every_field() {
    let d = temp_dir("warn");
    let f = d.join("dup.ppf");
    std::fs::write(
        &f,
        "/A\n1\n3\nl 0 0\nl 1 0\nl 0 1\n/A\n1\n3\nl 0 0\nl 1 0\nl 0 1\n",
    )
    .unwrap();
    let ok = bin().arg("check").arg(&f).output().unwrap();
    assert_eq!(ok.status.code(), Some(0));
    let denied = bin()
        .args(["check", "--deny-warnings"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(denied.status.code(), Some(1));
    let json = bin().args(["check", "--json"]).arg(&f).output().unwrap();
    let line = String::from_utf8(json.stdout).unwrap();
    let v: serde_json::Value = serde_json::from_str(line.lines().next().unwrap()).unwrap();
    assert_eq!(v["file"], f.display().to_string());
    assert_eq!(v["line"], 7);
    assert_eq!(v["column"], 1);
    assert_eq!(v["severity"], "warning");
    assert_eq!(v["code"], "W0101");
    assert_eq!(v["glyph"], "A");
    assert!(v["message"].as_str().unwrap().contains("defined again"));
}

#[test]
fn encoding_cross_checked_against_a_font() {
    let d = temp_dir("enc");
    let font = d.join("f.ppf");
    std::fs::write(&font, "/A\n1\n3\nl 0 0\nl 1 0\nl 0 1\n").unwrap();
    let enc = d.join("e.ppe");
    std::fs::write(&enc, "65/A\n66/B \n65/A").unwrap();
    let out = bin()
        .args(["check", "--json", "--font"])
        .arg(&font)
        .arg(&enc)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let codes: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            serde_json::from_str::<serde_json::Value>(l).unwrap()["code"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    // B is missing from the font and carries a trailing space; 65 is mapped twice; no final newline.
    assert_eq!(codes, ["W0203", "W0202", "W0201", "W0204"]);
}

#[test]
fn missing_file_and_bad_usage_exit_2() {
    let out = bin()
        .args(["check", "/nonexistent/x.ppf"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.contains("/nonexistent/x.ppf") && err.contains("No such file"),
        "{err}"
    );
    assert_eq!(bin().arg("check").output().unwrap().status.code(), Some(2));
    assert_eq!(
        bin()
            .args(["check", "--bogus", "x"])
            .output()
            .unwrap()
            .status
            .code(),
        Some(2)
    );
}

#[test]
fn legacy_fonts_have_no_errors() {
    let Some(dir) = shared_fonts() else { return };
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "ppf" || e == "ppe"))
        .collect();
    files.sort();
    assert_eq!(files.len(), 15);
    let out = bin()
        .args(["check", "--json"])
        .args(&files)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let stdout = String::from_utf8(out.stdout).unwrap();
    let diags: Vec<serde_json::Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert!(diags.iter().all(|d| d["severity"] == "warning"));
    // Every legacy font defines /periodcentered twice.
    let dups = diags.iter().filter(|d| d["code"] == "W0101").count();
    assert_eq!(dups, 13);
}

#[test]
fn info_reports_exact_bbox_and_advance() {
    let d = temp_dir("info");
    let f = d.join("o.ppf");
    // One cubic loop whose x extremum (0.75) lies beyond all its points but 1.
    std::fs::write(&f, "/o\n1\n2\nc 0 0 1 0 1 1\nl 0 1\n").unwrap();
    let out = bin().args(["info", "--json"]).arg(&f).output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["glyphs"], 1);
    let g = &v["glyph_list"][0];
    assert_eq!(g["contours"], 1);
    assert_eq!(g["elements"], 2);
    // x(t) = 3t(1-t)^2 + 3t^2(1-t) + t^3 ... for (0,0),(1,0),(1,1),(0,1): max x = 0.75 at t = 1/2.
    assert!((g["bbox"][2].as_f64().unwrap() - 0.75).abs() < 1e-12, "{g}");
    assert!((g["advance"].as_f64().unwrap() - 0.75).abs() < 1e-12);
    assert_eq!(g["advance_declared"], false);
}
