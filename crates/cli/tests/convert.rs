//! `prismtext convert` and `prismtext encoding` end to end.

use std::path::{Path, PathBuf};
use std::process::Command;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../convert/tests/fonts")
        .join(name)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("prismtext-cli-convert-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn run(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_prismtext"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn converts_a_truetype_font() {
    let out = tmp("sans.ppf");
    let (code, err) = run(&[
        "convert",
        s(&fixture("DejaVuSans-subset.ttf")),
        "-o",
        s(&out),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("wrote 252 of 252 glyphs"), "{err}");
    assert!(
        err.contains("kerning pairs from the GPOS kern feature"),
        "{err}"
    );
    let font = prismtext_ppf::read_ppf(&out).unwrap();
    assert_eq!(font.glyphs.len(), 252);
    assert_eq!(font.info.fill_rule, prismtext_ppf::FillRule::NonZero);
    assert!(font
        .info
        .source
        .unwrap()
        .starts_with("DejaVuSans-subset.ttf"));
}

#[test]
fn selection_and_rename_flags() {
    let out = tmp("sel.ppf");
    let (code, err) = run(&[
        "convert",
        s(&fixture("DejaVuSans-subset.ttf")),
        "-o",
        s(&out),
        "--chars",
        "AB",
        "--unicodes",
        "U+0030-0031",
        "--glyphs",
        "Aacute,zzz",
        "--rename",
        "Aacute=Clave_sol",
        "--no-kerning",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("not in the font: /zzz"), "{err}");
    let font = prismtext_ppf::read_ppf(&out).unwrap();
    let names: Vec<&str> = font.glyphs.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["zero", "one", "A", "B", "Clave_sol"]);
    assert!(font.kerning.is_empty());
}

#[test]
fn type1_picks_up_the_afm_beside_it() {
    let dir = tmp("t1");
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["NimbusSans-Regular.t1", "NimbusSans-Regular.afm"] {
        std::fs::copy(fixture(f), dir.join(f)).unwrap();
    }
    let out = dir.join("nimbus.ppf");
    let (code, err) = run(&[
        "convert",
        s(&dir.join("NimbusSans-Regular.t1")),
        "-o",
        s(&out),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("kerning and metrics from"), "{err}");
    assert!(err.contains("kerning pairs from the AFM KPX"), "{err}");
    let font = prismtext_ppf::read_ppf(&out).unwrap();
    assert!(font.kerning("A", "V") < 0.0);
}

#[test]
fn bad_inputs_exit_with_clear_messages() {
    let junk = tmp("junk.ttf");
    std::fs::write(&junk, "not a font at all\n").unwrap();
    let out = tmp("junk.ppf");
    let (code, err) = run(&["convert", s(&junk), "-o", s(&out)]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("not a font"), "{err}");
    assert!(!out.exists());
    let empty = tmp("empty.otf");
    std::fs::write(&empty, "").unwrap();
    let (code, err) = run(&["convert", s(&empty), "-o", s(&out)]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("empty"), "{err}");
    let (code, err) = run(&["convert", "/nonexistent/font.ttf", "-o", s(&out)]);
    assert_eq!(code, 2, "{err}");
    let (code, err) = run(&[
        "convert",
        s(&fixture("VarSquare.ttf")),
        "-o",
        s(&out),
        "--var",
        "wdth=100",
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("wght 400..700"), "{err}");
}

#[test]
fn encodings() {
    let out = tmp("ascii.ppe");
    let (code, err) = run(&["encoding", "ascii", "-o", s(&out)]);
    assert_eq!(code, 0, "{err}");
    let enc = prismtext_ppf::read_ppe(&out).unwrap();
    assert_eq!(enc.entries.len(), 94);
    assert_eq!(enc.name_for(45), Some("minus"));

    let font = tmp("enc-sans.ppf");
    let (code, err) = run(&[
        "convert",
        s(&fixture("DejaVuSans-subset.ttf")),
        "-o",
        s(&font),
    ]);
    assert_eq!(code, 0, "{err}");
    let out = tmp("unicode.ppe");
    let (code, err) = run(&["encoding", "unicode", "--font", s(&font), "-o", s(&out)]);
    assert_eq!(code, 0, "{err}");
    assert!(prismtext_ppf::read_ppe(&out).unwrap().name_for(0x20AC) == Some("Euro"));
    let (code, err) = run(&["encoding", "unicode", "-o", s(&out)]);
    assert_eq!(code, 1, "{err}");
    let out = tmp("dingbats.ppe");
    let (code, err) = run(&[
        "encoding",
        "builtin",
        "--font",
        s(&fixture("D050000L.t1")),
        "-o",
        s(&out),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(
        prismtext_ppf::read_ppe(&out).unwrap().name_for(33),
        Some("a1")
    );
    let (code, err) = run(&["encoding", "klingon", "-o", s(&out)]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("ascii, latin1, cp1252"), "{err}");
}
