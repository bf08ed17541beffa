//! `prismtext convert` and `prismtext encoding` end to end, on the converter's committed test
//! fonts (`crates/convert/tests/fonts`).

mod util;

use std::path::{Path, PathBuf};

use prismtext_testkit::repo_path;
use util::{s, Dir, TestCommand};

/// A font committed in `crates/convert/tests/fonts` (a panic when the checkout lacks it).
fn fixture(name: &str) -> PathBuf {
    repo_path(&format!("crates/convert/tests/fonts/{name}"))
}

/// `prismtext convert DejaVuSans-subset.ttf -o OUT`, run in `d`.
fn convert_sans(d: &Dir, out: &Path) -> TestCommand {
    let mut cmd = d.command();
    cmd.args([
        "convert",
        s(&fixture("DejaVuSans-subset.ttf")),
        "-o",
        s(out),
    ]);
    cmd
}

#[test]
fn converts_a_truetype_font() {
    let d = Dir::new("truetype");
    let out = d.join("sans.ppf");
    convert_sans(&d, &out).assert_ok().assert_stderr_has(&[
        "wrote 252 of 252 glyphs",
        "kerning pairs from the GPOS kern feature",
    ]);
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
    let d = Dir::new("selection");
    let out = d.join("sel.ppf");
    convert_sans(&d, &out)
        .args(["--chars", "AB", "--unicodes", "U+0030-0031"])
        .args(["--glyphs", "Aacute,zzz", "--rename", "Aacute=Clave_sol"])
        .arg("--no-kerning")
        .assert_ok()
        .assert_stderr_has(&["not in the font: /zzz"]);
    let font = prismtext_ppf::read_ppf(&out).unwrap();
    let names: Vec<&str> = font.glyphs.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["zero", "one", "A", "B", "Clave_sol"]);
    assert!(font.kerning.is_empty());
}

#[test]
fn type1_picks_up_the_afm_beside_it() {
    let d = Dir::new("type1");
    let t1 = d.copy_in(&fixture("NimbusSans-Regular.t1"));
    d.copy_in(&fixture("NimbusSans-Regular.afm"));
    let out = d.join("nimbus.ppf");
    d.command()
        .args(["convert", s(&t1), "-o", s(&out)])
        .assert_ok()
        .assert_stderr_has(&["kerning and metrics from", "kerning pairs from the AFM KPX"]);
    let font = prismtext_ppf::read_ppf(&out).unwrap();
    assert!(font.kerning("A", "V") < 0.0);
}

#[test]
fn bad_inputs_exit_with_clear_messages() {
    let d = Dir::new("bad-inputs");
    let junk = d.create("junk.ttf", "not a font at all\n");
    let out = d.join("junk.ppf");
    d.command()
        .args(["convert", s(&junk), "-o", s(&out)])
        .assert_exit(1)
        .assert_stderr_has(&["not a font"]);
    assert!(!out.exists());
    let empty = d.create("empty.otf", "");
    d.command()
        .args(["convert", s(&empty), "-o", s(&out)])
        .assert_exit(1)
        .assert_stderr_has(&["empty"]);
    d.command()
        .args(["convert", "/nonexistent/font.ttf", "-o", s(&out)])
        .assert_exit(2);
    d.command()
        .args(["convert", s(&fixture("VarSquare.ttf")), "-o", s(&out)])
        .args(["--var", "wdth=100"])
        .assert_exit(2)
        .assert_stderr_has(&["wght 400..700"]);
}

#[test]
fn encodings() {
    let d = Dir::new("encodings");
    let out = d.join("ascii.ppe");
    d.command()
        .args(["encoding", "ascii", "-o", s(&out)])
        .assert_ok();
    let enc = prismtext_ppf::read_ppe(&out).unwrap();
    assert_eq!(enc.entries.len(), 94);
    assert_eq!(enc.name_for(45), Some("minus"));

    let font = d.join("enc-sans.ppf");
    convert_sans(&d, &font).assert_ok();
    let out = d.join("unicode.ppe");
    d.command()
        .args(["encoding", "unicode", "--font", s(&font), "-o", s(&out)])
        .assert_ok();
    assert_eq!(
        prismtext_ppf::read_ppe(&out).unwrap().name_for(0x20AC),
        Some("Euro")
    );
    d.command()
        .args(["encoding", "unicode", "-o", s(&out)])
        .assert_exit(1);
    let out = d.join("dingbats.ppe");
    d.command()
        .args(["encoding", "builtin", "--font", s(&fixture("D050000L.t1"))])
        .args(["-o", s(&out)])
        .assert_ok();
    assert_eq!(
        prismtext_ppf::read_ppe(&out).unwrap().name_for(33),
        Some("a1")
    );
    d.command()
        .args(["encoding", "klingon", "-o", s(&out)])
        .assert_exit(2)
        .assert_stderr_has(&["ascii, latin1, cp1252"]);
}
