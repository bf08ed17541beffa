//! `prismtext render`, `text` and `sheet` from the outside: pictures, exit codes, messages,
//! determinism across thread counts, atomic output, every committed scene, and the comparison
//! with RTrace's own pictures of its example scenes (in `../shared` when present).

mod util;

use std::path::Path;

use prismtext_testkit::{assert_checked, files_with_extension, repo_path, shared_path};
use util::{s, Dir, TestCommand};

/// A small font written by the test: 'O' (a ring of cubics), 'L' (lines), 'T' and a space glyph
/// without outline; with advances, so it is laid out with metrics.
const FONT: &str = "/O
2
2
c 0.05 0.35 0.05 0.82 0.6 0.82
c 0.6 0.35 0.6 -0.12 0.05 -0.12
2
c 0.17 0.35 0.17 0.66 0.48 0.66
c 0.48 0.35 0.48 0.04 0.17 0.04
advance 0.65
unicode U+004F
/L
1
6
l 0.08 0
l 0.08 0.7
l 0.2 0.7
l 0.2 0.12
l 0.55 0.12
l 0.55 0
advance 0.6
unicode U+004C
/T
1
8
l 0.25 0
l 0.25 0.58
l 0.02 0.58
l 0.02 0.7
l 0.6 0.7
l 0.6 0.58
l 0.37 0.58
l 0.37 0
advance 0.62
unicode U+0054
/space
0
advance 0.3
unicode U+0020
";

/// A test folder with the font `test.ppf` and its encoding `test.ppe`.
fn dir_with_font(name: &str) -> Dir {
    let d = Dir::new(name);
    d.create("test.ppf", FONT);
    d.create("test.ppe", "76/L\n79/O\n84/T\n");
    d
}

/// A scene using every light type, CSG with text, a transform, a glass sphere.
fn scene(font: &str, text: &str) -> String {
    format!(
        "View
2 1.5 9
1.2 0.4 0
0 1 0
25 20
Colors
0.3 0.4 0.6
0.2 0.2 0.2
Lights
1 -4 8 8 0.7 0.7 0.7
2 6 8 6 0.5 0.5 0.5 -0.6 -1 -0.6 40 1
3 0 9 4 -0.3 -0.3 -0.3 0.5 6
4 4 6 8 0.2 0.2 0.2 1 0 0 0 1 0 2 2

Surfaces
1 0.8 0.8 0.7 0.9 0.9 0.9 0 0 0 1 0 0 0 0
1 0.8 0.3 0.2 0.8 0.8 0.8 0.3 0.3 0.3 30 0.2 0 0 0
1 0.9 0.95 1 0.05 0.05 0.05 0.2 0.2 0.2 100 0 0.85 0.85 0.85

Objects
5 1 1.0 0 0 0 20 20 20 -
4 1 2 3 4

1 0 1
1 0 -1
-1 0 -1
-1 0 1

66 0 0 1 1
2 2 1 1.2 0.5 -0.6 1.8 0.5 0.3
66 1
7 2 1 -
ORIENTATION 1 0 0 0 1 0 0 0 -1
SCALE 1 1 0.2
SPACING 0
FONT {font}
ENCODING test.ppe
AT 0 0.1 -0.2 \"{text}\"

66 2
1 3 1.5 3 0.5 1 0.5
65 0 1 0 0 0 0 1.5 0 0 0 0 1 0 0 0 0 1


End
"
    )
}

fn png_size(p: &Path) -> (u32, u32) {
    let img = image::open(p).expect("a PNG");
    (img.width(), img.height())
}

#[test]
fn a_scene_with_every_light_type_renders_the_same_on_any_number_of_threads() {
    let d = dir_with_font("threads");
    let sff = d.create("s.sff", scene("test.ppf", "LOT"));
    let mut outs = Vec::new();
    for t in ["1", "2", "3"] {
        let out = d.join(format!("t{t}.png"));
        d.command()
            .args(["render", s(&sff), "-o", s(&out)])
            .args([
                "--width",
                "96",
                "--height",
                "72",
                "--aa",
                "1",
                "--threads",
                t,
            ])
            .assert_ok()
            .assert_stderr_has(&["rays", "Mrays/s"]);
        outs.push(std::fs::read(&out).unwrap());
    }
    assert!(
        outs[0] == outs[1] && outs[1] == outs[2],
        "pictures differ between thread counts"
    );
    assert_eq!(png_size(&d.join("t1.png")), (96, 72));
    // No temporary file is left beside the output.
    let names = d.file_names();
    assert!(!names.iter().any(|n| n.contains(".tmp")), "{names:?}");
}

#[test]
fn ppm_output_has_the_requested_size() {
    let d = dir_with_font("ppm");
    let sff = d.create("s.sff", scene("test.ppf", "O"));
    let out = d.join("o.ppm");
    let r = d
        .command()
        .args(["render", s(&sff), "-o", s(&out)])
        .args(["--width", "40", "--height", "30", "--aa", "0", "--quiet"])
        .assert_ok();
    assert!(r.stderr.is_empty(), "--quiet prints nothing\n{r}");
    let bytes = std::fs::read(&out).unwrap();
    assert!(bytes.starts_with(b"P6\n40 30\n255\n"));
    assert_eq!(bytes.len(), 13 + 40 * 30 * 3);
}

/// `prismtext render SCENE -o x.png`, run in `d`.
fn render_scene(d: &Dir, sff: &Path) -> TestCommand {
    let mut cmd = d.command();
    cmd.args(["render", s(sff), "-o", s(&d.join("x.png"))]);
    cmd
}

#[test]
fn a_missing_font_names_the_text_object_and_the_string() {
    let d = dir_with_font("nofont");
    let sff = d.create("s.sff", scene("nosuch.ppf", "LOT"));
    let r = render_scene(&d, &sff).assert_exit(1);
    // The AT command is on line 38 of the scene.
    r.assert_stderr_has(&[&format!("{}:38:1", sff.display()), "\"LOT\"", "nosuch.ppf"]);
    assert!(!d.join("x.png").exists());
}

#[test]
fn a_missing_glyph_names_the_character_and_the_string() {
    let d = dir_with_font("noglyph");
    let sff = d.create("s.sff", scene("test.ppf", "LOX"));
    let r = render_scene(&d, &sff).assert_exit(1);
    r.assert_stderr_has(&[":38:1", "\"LOX\"", "'X'"]);
}

#[test]
fn a_broken_outline_fails_when_used_and_names_its_place() {
    // Glyph O's first record has a value that starts like a number but is not one.
    let d = dir_with_font("badoutline");
    let at = FONT.find("/O\n").unwrap();
    let line = FONT[at..].lines().nth(3).unwrap();
    let bad = FONT[..at].to_string() + &FONT[at..].replacen(line, "l 0.1x 0.2", 1);
    d.create("test.ppf", &bad);
    let expected_line = bad[..bad.find("0.1x").unwrap()].lines().count();
    let render = |text: &str, code: i32| {
        let sff = d.create("s.sff", scene("test.ppf", text));
        render_scene(&d, &sff)
            .args(["--width", "40", "--height", "30", "--quiet"])
            .assert_exit(code)
    };
    // A string without O renders: an outline is read only when a glyph is used.
    render("LT", 0);
    render("LOT", 1).assert_stderr_has(&[&format!("test.ppf:{expected_line}:3"), "'0.1x'"]);
}

#[test]
fn an_unwritable_output_fails_with_exit_2_and_leaves_nothing() {
    let d = dir_with_font("unwritable");
    let sff = d.create("s.sff", scene("test.ppf", "L"));
    let out = d.join("no/such/dir/x.png");
    d.command()
        .args(["render", s(&sff), "-o", s(&out)])
        .args(["--width", "16", "--height", "16", "--aa", "0"])
        .assert_exit(2);
    assert!(!out.exists());
}

#[test]
fn text_and_sheet_render_with_a_given_font() {
    let d = dir_with_font("text");
    let font = d.join("test.ppf");
    let out = d.join("t.png");
    d.command()
        .args(["text", "LOT /O/", "-o", s(&out), "--font", s(&font)])
        .args(["--width", "120", "--aa", "0", "--color", "#336699"])
        .assert_ok();
    let (w, h) = png_size(&out);
    assert_eq!(w, 120);
    assert!(h > 20 && h < 120);
    let sheet = d.join("sheet.png");
    d.command()
        .args(["sheet", s(&font), "-o", s(&sheet)])
        .args(["--cell", "32", "--aa", "0"])
        .assert_ok();
    // 4 glyphs: 3 columns (about square), 2 rows of 1.25 cells.
    assert_eq!(png_size(&sheet), (96, 80));
    d.command()
        .args(["text", "LOT", "-o", s(&out), "--font", s(&font)])
        .args(["--color", "nocolour"])
        .assert_exit(2);
}

/// RTrace 8.4.2's own pictures of its `logo` and `demo` scenes (`../shared/rtrace/reference/`,
/// demo rendered with its textures, `t2`), rendered at the same size with the default options:
/// nearly every pixel equal within 2/255. Excluded: demo's glass box, whose bottom lies on the
/// ground, where RTrace's rays pass through the ground and see the sky (a deviation listed in
/// `crates/render/README.md`).
#[test]
fn rtrace_example_scenes_match_the_original_pictures() {
    let what = "render::rtrace_example_scenes_match_the_original_pictures";
    let Some(sh) = shared_path("rtrace", what) else {
        return;
    };
    let d = Dir::new("rtrace");
    let mut pixels = 0;
    for (name, excluded) in [("logo", None), ("demo", Some((54, 130, 220, 300)))] {
        let out = d.join(format!("{name}.png"));
        d.command()
            .arg("render")
            .arg(sh.join(format!("scenes/{name}.sff")))
            .args(["-o", s(&out), "--width", "640", "--height", "480"])
            .assert_ok();
        let ours = image::open(&out).expect("ours").to_rgb8();
        let theirs = image::open(sh.join(format!("reference/{name}-640x480.png")))
            .expect("reference")
            .to_rgb8();
        assert_eq!(
            ours.dimensions(),
            theirs.dimensions(),
            "{name}: picture sizes"
        );
        let (mut compared, mut over2, mut over8) = (0usize, 0usize, 0usize);
        for (x, y, a) in ours.enumerate_pixels() {
            if let Some((x0, y0, x1, y1)) = excluded {
                if (x0..x1).contains(&x) && (y0..y1).contains(&y) {
                    continue;
                }
            }
            let b = theirs.get_pixel(x, y);
            let diff = (0..3).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0);
            compared += 1;
            over2 += usize::from(diff > 2);
            over8 += usize::from(diff > 8);
        }
        println!("{name}: {compared} pixels compared, {over2} beyond 2/255, {over8} beyond 8/255");
        assert!(
            (over2 as f64) < 0.005 * compared as f64,
            "{name}: {over2} of {compared} pixels beyond 2/255"
        );
        assert!(
            (over8 as f64) < 0.001 * compared as f64,
            "{name}: {over8} of {compared} pixels beyond 8/255"
        );
        pixels += compared;
    }
    assert_checked(pixels, 2 * 640 * 480 - 166 * 170, "pixels");
}

#[test]
fn committed_scenes_render() {
    let scenes = files_with_extension(&repo_path("scenes"), "sff");
    assert_checked(scenes.len(), 4, "committed scenes");
    let d = Dir::new("committed");
    for sff in &scenes {
        let out = d.join("x.png");
        d.command()
            .arg("render")
            .arg(sff)
            .args(["-o", s(&out), "--width", "64", "--aa", "0"])
            .assert_ok();
        let img = image::open(&out).expect("a PNG").to_rgb8();
        assert_eq!(img.width(), 64, "{}", sff.display());
        // Something in the scene was hit: the picture is not one flat colour.
        let first = img.get_pixel(0, 0);
        assert!(
            img.pixels().any(|p| p != first),
            "{}: a picture of one colour",
            sff.display()
        );
    }
}

#[test]
fn an_outline_out_of_range_fails_naming_the_font_and_glyph() {
    // A glyph 1e-40 em across: too small for the prism core's tolerances, an error (not a
    // silently wrong picture), and no output file.
    let d = Dir::new("tinyglyph");
    let font = d.create("tiny.ppf", "/A\n1\n3\nl 0 0\nl 1e-40 0\nl 0 1e-40\n");
    let out = d.join("x.png");
    d.command()
        .args(["text", "A", "--font", s(&font), "-o", s(&out)])
        .args(["--width", "40", "--quiet"])
        .assert_exit(1)
        .assert_stderr_has(&["tiny.ppf: glyph 'A'", "out of range"]);
    assert!(!out.exists());
}

/// Every picture-changing RTrace option has a flag, and its help names the RTrace letter;
/// supersampling beyond RTrace's 3 levels is refused as a usage error.
#[test]
fn render_flags_name_their_rtrace_options() {
    let d = Dir::new("rtrace-flags");
    let help = d.command().args(["render", "--help"]).assert_ok();
    let letters = [
        "[RTrace w]",
        "[RTrace h]",
        "[RTrace b]",
        "[RTrace v]",
        "[RTrace E]",
        "[RTrace p]",
        "[RTrace a]",
        "[RTrace A]",
        "[RTrace j1]",
        "[RTrace m]",
        "[RTrace s]",
        "[RTrace S]",
        "[RTrace l]",
        "[RTrace n]",
        "[RTrace z1]",
        "[RTrace t0]",
        "[RTrace d]",
        "[RTrace D]",
        "[RTrace P]",
        "[RTrace F]",
    ];
    help.assert_stdout_has(&letters);
    assert_checked(letters.len(), 20, "RTrace options in the help");
    // (Refused before the scene is read: a missing scene would exit 1.)
    d.command()
        .arg("render")
        .arg(d.join("s.sff"))
        .args(["-o", s(&d.join("x.png")), "--aa", "4"])
        .assert_exit(2)
        .assert_stderr_has(&["--aa", "4"]);
    assert!(!d.join("x.png").exists());
}

/// Size-like numbers beyond their documented limits are refused as usage errors before any
/// work (the scene named does not even exist: reading it would fail with exit 1), and inputs
/// that are not regular files (`/dev/zero`) are refused instead of read without end.
#[test]
fn limits_are_checked_before_any_work() {
    let d = Dir::new("limits");
    let missing = d.join("missing.sff");
    let out = d.join("x.png");
    let cases: [(&[&str], &str); 4] = [
        (
            &["--width", "65536", "--height", "65536"],
            "bad image size 65536x65536",
        ),
        (
            &["--width", "40000", "--height", "40000"],
            "at most 268435456 pixels",
        ),
        (&["--threads", "100000"], "--threads"),
        (&["--aa", "5000"], "--aa"),
    ];
    for (flags, message) in cases {
        d.command()
            .arg("render")
            .arg(&missing)
            .args(["-o", s(&out)])
            .args(flags)
            .assert_exit(2)
            .assert_stderr_has(&[message]);
    }
    d.command()
        .args(["sheet", "fonts/none.ppf", "-o", s(&out), "--cell", "20000"])
        .assert_exit(2)
        .assert_stderr_has(&["--cell"]);
    assert!(!out.exists());
    if std::path::Path::new("/dev/zero").exists() {
        for args in [
            vec!["info", "/dev/zero"],
            vec!["convert", "/dev/zero", "-o", s(&d.join("z.ppf"))],
        ] {
            let r = d.command().args(&args).run();
            assert_ne!(r.code, Some(0), "{args:?}\n{r}");
            r.assert_stderr_has(&["/dev/zero", "not a regular file"]);
        }
        assert!(!d.join("z.ppf").exists());
    }
    assert_checked(cases.len() + 1, 5, "limits");
}

/// An output that names one of the command's inputs is refused (exit 2) and the input is left
/// as it was, whichever spelling of the path is used.
#[test]
fn an_output_naming_an_input_is_refused() {
    let d = dir_with_font("same-path");
    let font = d.join("test.ppf");
    let before = std::fs::read(&font).expect("font");
    d.create("s.sff", scene("test.ppf", "LOT"));
    let sff = d.join("s.sff");
    let dotted = d.join(".").join("test.ppf");
    let cases: [Vec<&str>; 4] = [
        vec!["encoding", "latin1", "--font", s(&font), "-o", s(&font)],
        vec!["convert", s(&font), "-o", s(&dotted)],
        vec!["sheet", s(&font), "-o", s(&font)],
        vec!["render", s(&sff), "-o", s(&sff)],
    ];
    for args in &cases {
        d.command()
            .args(args)
            .assert_exit(2)
            .assert_stderr_has(&["the output is the input"]);
    }
    assert_eq!(
        std::fs::read(&font).expect("font"),
        before,
        "the font is intact"
    );
    assert!(std::fs::read_to_string(&sff)
        .expect("scene")
        .starts_with("View"));
    assert_checked(cases.len(), 4, "commands");
}
