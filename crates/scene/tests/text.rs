//! Text blocks: the paper's examples and the original's rules (formats.md).

mod common;
use common::*;
use prismtext_scene::*;

const EXAMPLE_1: &str = "7 2 1 -\nSPACING 0.1\nSCALE 3 3 3\nORIENTATION 1 0 0 0 1 0 0 0 1\n\
FONT Font_exemplo.ppf\nENCODING encoding_ascii.ppe\nAT .8 0 -3 \"@A\"\n";

const EXAMPLE_2: &str = "7 2 1 -\nSPACING 0.1\nORIENTATION 1 1 0 0 0 1 -1 1 0\nSCALE 3 3 3\n\
FONT Musica.ppf\nAT 1 -3 -4 \"/Clave_sol/\"\n";

#[test]
fn paper_example_1() {
    let (scene, warnings) = parse(&scene_with_objects(EXAMPLE_1)).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(scene.objects.len(), 1);
    assert_eq!(scene.objects[0].surface, 2);
    assert_eq!(scene.objects[0].refraction, 1.0);
    let r = runs(&scene, 0);
    assert_eq!(r.len(), 1);
    let run = &r[0];
    assert_eq!(run.spacing, 0.1);
    assert_eq!(run.scale, DVec3::splat(3.0));
    assert_eq!(run.orientation.advance, DVec3::X);
    assert_eq!(run.orientation.up, DVec3::Y);
    assert_eq!(run.orientation.extrusion, DVec3::Z);
    assert_eq!(run.font, "Font_exemplo.ppf");
    assert_eq!(run.encoding, "encoding_ascii.ppe");
    assert_eq!(run.position, DVec3::new(0.8, 0.0, -3.0));
    assert_eq!(run.string, "@A");
    // '@' is 64 and 'A' is 65 in ASCII (the paper's encoding maps 64/at, 65/A).
    assert_eq!(run.items, vec![TextItem::Char(64), TextItem::Char(65)]);
    assert_eq!(run.location.line, FIRST_OBJECT_LINE + 6);
    assert_eq!(run.location.column, 1);
}

#[test]
fn paper_example_2_needs_an_encoding_given_before() {
    // Alone, Example 2 has no ENCODING: the original stops with "Undefined ENCODING".
    let e = error_of(&scene_with_objects(EXAMPLE_2));
    assert_eq!(
        e,
        "scene.sff:22:1: AT needs ENCODING to be given first (ORIENTATION, SCALE, SPACING, FONT \
         and ENCODING must all precede the first AT of the scene)"
    );
}

#[test]
fn paper_example_2_after_example_1_settings_persist() {
    // Example 1's text block ends at the empty line; the next text object follows.
    let objects = format!("{EXAMPLE_1}\n{EXAMPLE_2}");
    let (scene, _) = parse(&scene_with_objects(&objects)).unwrap();
    assert_eq!(scene.objects.len(), 2);
    let run = &runs(&scene, 1)[0];
    assert_eq!(run.orientation.advance, DVec3::new(1.0, 1.0, 0.0));
    assert_eq!(run.orientation.up, DVec3::Z);
    assert_eq!(run.orientation.extrusion, DVec3::new(-1.0, 1.0, 0.0));
    assert_eq!(run.font, "Musica.ppf");
    assert_eq!(
        run.encoding, "encoding_ascii.ppe",
        "persisted from example 1"
    );
    assert_eq!(run.position, DVec3::new(1.0, -3.0, -4.0));
    assert_eq!(run.items, vec![TextItem::Named("Clave_sol".into())]);
}

#[test]
fn commands_any_case_several_per_line_and_runs_keep_their_settings() {
    let objects = "7 1 1.5 -\nspacing 0 Scale 1 2 0.5 orientation 1 0 0 0 1 0 0 0 1\n\
        Font a.ppf encoding b.ppe at 0 0 0 \"ab\" AT 1 2 3 \"c\"\n\
        SPACING 0.25 AT 4 5 6 \"d e\"\n   \t\n";
    let (scene, _) = parse(&scene_with_objects(objects)).unwrap();
    let r = runs(&scene, 0);
    assert_eq!(r.len(), 3);
    assert_eq!(r[0].spacing, 0.0);
    assert_eq!(r[1].position, DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(r[2].spacing, 0.25);
    assert_eq!(r[2].scale, DVec3::new(1.0, 2.0, 0.5));
    assert_eq!(
        r[2].items,
        vec![TextItem::Char(100), TextItem::Space, TextItem::Char(101)]
    );
    assert_eq!(r[1].location.line, FIRST_OBJECT_LINE + 2);
}

#[test]
fn a_line_of_spaces_ends_the_text_block_and_objects_continue() {
    let objects = format!("{EXAMPLE_1}   \n1 1 1 0 0 0 1\n\n");
    let (scene, _) = parse(&scene_with_objects(&objects)).unwrap();
    assert_eq!(scene.objects.len(), 2);
    assert!(matches!(scene.objects[1].kind, ObjectKind::Sphere { .. }));
}

#[test]
fn names_inside_strings_and_unicode() {
    let objects = format!("{EXAMPLE_1}\n7 1 1 -\nAT 0 0 0 \"x/at/y ção/Euro/\"\n");
    let (scene, _) = parse(&scene_with_objects(&objects)).unwrap();
    let run = &runs(&scene, 1)[0];
    assert_eq!(
        run.items,
        vec![
            TextItem::Char('x' as u32),
            TextItem::Named("at".into()),
            TextItem::Char('y' as u32),
            TextItem::Space,
            TextItem::Char(0xE7),
            TextItem::Char(0xE3),
            TextItem::Char('o' as u32),
            TextItem::Named("Euro".into()),
        ]
    );
    assert_eq!(run.string, "x/at/y ção/Euro/");
}

#[test]
fn no_escape_for_quotes() {
    // The string ends at the second quote; `b"` is then read as a command.
    let objects = format!("{EXAMPLE_1}\n7 1 1 -\nAT 0 0 0 \"a\\\"b\"\n");
    let e = error_of(&scene_with_objects(&objects));
    assert_eq!(
        e,
        "scene.sff:26:14: unknown text command 'b\"' (expected ORIENTATION, SCALE, SPACING, \
         FONT, ENCODING or AT)"
    );
}

#[test]
fn text_from_a_file_next_to_the_scene() {
    let dir = std::env::temp_dir().join(format!("prismtext-scene-text-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cmds = "SPACING 0.1 SCALE 1 1 1 ORIENTATION 1 0 0 0 1 0 0 0 1\nFONT f.ppf\n\
                ENCODING e.ppe\nAT 0 0 0 \"Hi\"\n";
    std::fs::write(dir.join("hello.txt"), cmds).unwrap();
    let scene_path = dir.join("s.sff");
    std::fs::write(
        &scene_path,
        scene_with_objects("7 1 1 hello.txt\n1 1 1 0 0 0 1\n\n"),
    )
    .unwrap();
    let (scene, _) = read_scene(&scene_path).unwrap();
    let run = &runs(&scene, 0)[0];
    assert_eq!(run.items.len(), 2);
    assert_eq!(run.location.file.as_ref(), dir.join("hello.txt").as_path());
    assert_eq!(run.location.line, 4);
    assert_eq!(scene.objects.len(), 2);
    std::fs::remove_dir_all(&dir).ok();
}
