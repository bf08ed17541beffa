//! Exact messages for typical mistakes. Each expected text was written from the input by hand
//! (line and column counted in the input shown), not copied from the parser's output.

mod common;
use common::*;
use prismtext_scene::*;

/// The base scene with line `n` (1-based) replaced.
fn with_line(n: usize, line: &str) -> String {
    let base = scene_with_objects("1 1 1 0 0 0 1\n\n");
    let mut lines: Vec<&str> = base.split('\n').collect();
    lines[n - 1] = line;
    lines.join("\n")
}

#[test]
fn bad_number_in_eye() {
    assert_eq!(
        error_of(&with_line(2, "25 x 7")),
        "scene.sff:2:4: expected 3 numbers for Eye, found 'x'"
    );
}

#[test]
fn view_angle_is_a_half_angle() {
    assert_eq!(
        error_of(&with_line(5, "30 95")),
        "scene.sff:5:4: the vertical view angle is half the field of view and must be between 0 \
         and 90 degrees, found 95"
    );
}

#[test]
fn light_samples_are_limited_as_in_the_original() {
    // Line 10 holds the light; columns counted by hand: "3 0 60 60 1 1 1 0.5 " is 20 characters.
    assert_eq!(
        error_of(&with_line(10, "3 0 60 60 1 1 1 0.5 257")),
        "scene.sff:10:21: the extended light samples must be in 1..=256, found 257"
    );
    // "4 0 60 60 1 1 1 1 0 0 0 1 0 4 " is 30 characters.
    assert_eq!(
        error_of(&with_line(10, "4 0 60 60 1 1 1 1 0 0 0 1 0 4 100000")),
        "scene.sff:10:31: the planar light samples 2 must be in 0..=256, found 100000"
    );
    // A planar light with 0 samples along its second vector is a segment, and legal.
    let (scene, _) = parse_scene(&with_line(10, "4 0 60 60 1 1 1 1 0 0 0 1 0 4 0"), None)
        .expect("a segment light parses");
    assert!(matches!(
        scene.lights[0].kind,
        LightKind::Planar { samples2: 0, .. }
    ));
}

#[test]
fn unknown_light_type() {
    assert_eq!(
        error_of(&with_line(10, "7 0 60 60 0.9 0.9 0.9")),
        "scene.sff:10:1: unknown light type 7 (expected 1 point, 2 spot, 3 extended or 4 planar)"
    );
}

#[test]
fn spaces_do_not_end_a_list() {
    // Line 11 should be empty; with spaces the reader goes on to 'Surfaces'.
    assert_eq!(
        error_of(&with_line(11, "   ")),
        "scene.sff:11:4: expected a light type (1 point, 2 spot, 3 extended or 4 planar), found \
         end of line (next: 'Surfaces' on line 12); note: line 11 holds only white space, which \
         does not end a list (make it empty)"
    );
}

#[test]
fn missing_number_at_end_of_record() {
    assert_eq!(
        error_of(&with_line(10, "1 0 60 60 0.9 0.9")),
        "scene.sff:10:18: expected 3 numbers for light brightness, found end of line (next: \
         'Surfaces' on line 12)"
    );
}

#[test]
fn surface_that_does_not_exist() {
    assert_eq!(
        error_of(&with_line(17, "1 5 1 0 0 0 1")),
        "scene.sff:17:3: surface 5 does not exist (the scene defines 2 surfaces)"
    );
}

#[test]
fn unknown_object_type() {
    assert_eq!(
        error_of(&with_line(17, "9 1 1 0 0 0 1")),
        "scene.sff:17:1: unknown object type 9 (expected 1 sphere, 2 box, 3 patches, 4 \
         cone/cylinder, 5 polygons, 6 triangles, 7 text, 64 texture, 65 transform, 66 CSG or 67 \
         list)"
    );
}

#[test]
fn negative_radius() {
    assert_eq!(
        error_of(&with_line(17, "1 1 1 0 0 0 -2")),
        "scene.sff:17:13: the sphere radius must be positive, found -2"
    );
}

#[test]
fn at_names_every_missing_setting() {
    let s = scene_with_objects("7 1 1 -\nFONT x.ppf\nAT 0 0 0 \"a\"\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:19:1: AT needs ORIENTATION, SCALE, SPACING and ENCODING to be given first \
         (ORIENTATION, SCALE, SPACING, FONT and ENCODING must all precede the first AT of the \
         scene)"
    );
}

#[test]
fn unterminated_string() {
    let s = scene_with_objects(
        "7 1 1 -\nSPACING 0 SCALE 1 1 1 ORIENTATION 1 0 0 0 1 0 0 0 1 FONT f ENCODING e\n\
         AT 0 0 0 \"abc\n\n",
    );
    assert_eq!(
        error_of(&s),
        "scene.sff:19:10: unterminated AT string: no closing '\"' on this line (there is no \
         escape for '\"' inside a string)"
    );
}

#[test]
fn unknown_text_command() {
    let s = scene_with_objects("7 1 1 -\nSPACING 0.1 COLOUR 1 0 0\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:18:13: unknown text command 'COLOUR' (expected ORIENTATION, SCALE, SPACING, \
         FONT, ENCODING or AT)"
    );
}

#[test]
fn dependent_orientation() {
    let s = scene_with_objects("7 1 1 -\nORIENTATION 1 0 0 2 0 0 0 0 1\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:18:1: the ORIENTATION vectors are linearly dependent (advance, up and \
         extrusion must not lie in one plane)"
    );
}

#[test]
fn polygon_index_out_of_range() {
    let s = scene_with_objects(
        "5 1 1 0 0 0 1 1 1 -\n4 1 2 3 5\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n\n\n",
    );
    assert_eq!(
        error_of(&s),
        "scene.sff:18:1: this polygon uses vertex 5, but the data gives 4 vertices"
    );
}

#[test]
fn missing_data_file() {
    let s = scene_with_objects("5 1 1 0 0 0 1 1 1 no-such-file.pol\n\n");
    let e = parse(&s).unwrap_err();
    // The message names the record and the file; the cause is the I/O error, as a source.
    assert_eq!(
        e.to_string(),
        "scene.sff:17:19: cannot read polygon data 'no-such-file.pol'"
    );
    let Error::Io {
        location,
        what,
        path,
        source,
    } = &e
    else {
        panic!("not an I/O error: {e:?}")
    };
    assert_eq!((location.line, location.column), (17, 19));
    assert_eq!(*what, "polygon data");
    assert_eq!(path.file_name().unwrap(), "no-such-file.pol");
    assert_eq!(source.kind(), std::io::ErrorKind::NotFound);
    let cause = std::error::Error::source(&e).expect("the I/O error is the source");
    assert_eq!(cause.to_string(), source.to_string());
    assert_eq!(
        e.with_sources(),
        format!("scene.sff:17:19: cannot read polygon data 'no-such-file.pol': {source}")
    );
}

#[test]
fn unreadable_scene_file_has_its_cause() {
    let dir = std::env::temp_dir().join(format!("prismtext-scene-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A directory is not a regular file: refused before reading.
    let e = read_scene(&dir).unwrap_err();
    assert_eq!(e.location().line, 0);
    let cause = std::error::Error::source(&e).expect("a cause");
    assert_eq!(cause.to_string(), "not a regular file");
    assert!(e.with_sources().ends_with("': not a regular file"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_unexpected_token_is_a_typed_expected_error() {
    let e = parse(&with_line(2, "25 x 7")).unwrap_err();
    let Error::Expected {
        location,
        expected,
        found,
        notes,
    } = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!((location.line, location.column), (2, 4));
    assert_eq!(expected, "3 numbers for Eye");
    assert_eq!(*found, Found::Token("x".into()));
    assert!(notes.is_empty());
    assert!(std::error::Error::source(&e).is_none());
    assert_eq!(e.with_sources(), e.to_string());
}

#[test]
fn a_field_missing_at_the_end_of_a_line_names_the_next_token() {
    let e = parse(&with_line(10, "1 0 60 60 0.9 0.9")).unwrap_err();
    let Error::Expected {
        location, found, ..
    } = &e
    else {
        panic!("{e:?}")
    };
    assert_eq!((location.line, location.column), (10, 18));
    assert_eq!(
        *found,
        Found::EndOfLine {
            next: Some(("Surfaces".into(), 12))
        }
    );
}

#[test]
fn a_line_of_spaces_before_a_failing_record_adds_a_note() {
    let e = parse(&with_line(11, "   ")).unwrap_err();
    let Error::Expected { notes, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(*notes, [Note::WhiteSpaceLine { line: 11 }]);
}

#[test]
fn long_tokens_are_shortened() {
    let e = parse(&with_line(2, "25 abcdefghijklmnopqrstuvwxyz 7")).unwrap_err();
    let Error::Expected { found, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!(*found, Found::Token("abcdefghijklmnopqrstuvwx…".into()));
}

/// Warnings: each kind has its code and name, the message is its `Display`, and the location
/// is the record's.
#[test]
fn warnings_carry_kind_code_and_location() {
    // Line 17: a cone wider at the apex and with refraction 0.5; line 18: an all-zero transform;
    // lines 19-21: a one-object list; line 22: a text object without AT.
    let objects = "4 1 0.5 0 0 0 1 0 1 0 2\n65 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n\
                   67 0 0 1\n1 1 1 0 0 0 1\n67 1\n7 1 1 -\n\n\n";
    let (_, warnings) = parse(&scene_with_objects(objects)).unwrap();
    let got: Vec<(u32, &str, &str)> = warnings
        .iter()
        .map(|w| (w.location.line, w.kind.code(), w.kind.name()))
        .collect();
    assert_eq!(
        got,
        [
            (17, "W0306", "refraction-below-one"),
            (17, "W0307", "cone-apex-wider"),
            (18, "W0308", "zero-transform"),
            (21, "W0310", "short-list"),
            (22, "W0311", "text-without-at"),
        ]
    );
    assert_eq!(
        warnings[0].kind,
        WarningKind::RefractionBelowOne { index: 0.5 }
    );
    assert_eq!(
        warnings[1].kind,
        WarningKind::ConeApexWider {
            apex_radius: 2.0,
            base_radius: 1.0
        }
    );
    assert_eq!(
        warnings[3].kind,
        WarningKind::ShortList {
            opened_line: 19,
            objects: 1
        }
    );
    assert_eq!(
        warnings[3].to_string(),
        "scene.sff:21:1: warning: the list opened at line 19 holds 1 object (the original \
         requires at least 2)"
    );
}

#[test]
fn data_file_name_missing() {
    let s = scene_with_objects("5 1 1 0 0 0 1 1 1\n4 1 2 3 4\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:17:18: expected a polygon data file name or '-' for inline data, found end of \
         line (next: '4' on line 18)"
    );
}

#[test]
fn csg_never_closed() {
    let s = scene_with_objects("66 0 0 1 0\n1 1 1 0 0 0 1\n66 1\n1 1 1 1 0 0 1\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:17:1: this CSG node is never closed (66 2 is missing before the end of the \
         objects)"
    );
}

#[test]
fn csg_next_without_open() {
    let s = scene_with_objects("1 1 1 0 0 0 1\n66 1\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:18:1: 66 1 (second CSG operand) without an open CSG node (66 0)"
    );
}

#[test]
fn transform_of_a_later_object() {
    let s = scene_with_objects("1 1 1 0 0 0 1\n65 3 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:18:4: the transform names object 3, but only 1 object precedes it (expected \
         0..1, 0 = the last one)"
    );
}

#[test]
fn unknown_texture_type() {
    let s = scene_with_objects("1 1 1 0 0 0 1\n64 25 0 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n\n");
    assert_eq!(
        error_of(&s),
        "scene.sff:18:4: unknown texture type 25 (expected 0-20)"
    );
}

#[test]
fn text_block_swallows_the_list_end() {
    // The empty line after the AT ends the text block, not the Objects list.
    let s = scene_with_objects(
        "7 1 1 -\nSPACING 0 SCALE 1 1 1 ORIENTATION 1 0 0 0 1 0 0 0 1 FONT f ENCODING e\n\
         AT 0 0 0 \"a\"\n\nTextures\n\n",
    );
    assert_eq!(
        error_of(&s),
        "scene.sff:21:1: expected an object type (1-7, 64-67), found 'Textures'; note: the \
         white-space line 20 ended the text block before it, so the Objects list goes on (end it \
         with another empty line)"
    );
}

#[test]
fn no_surfaces() {
    let s = "View\n0 0 10\n0 0 0\n0 1 0\n30 30\nColors\n0 0 0\n0 0 0\nLights\n\nSurfaces\n\n\
             Objects\n1 1 1 0 0 0 1\n\n";
    assert_eq!(
        error_of(s),
        "scene.sff:12:1: the scene defines no surfaces (the Surfaces list is empty)"
    );
}
