//! Object records, groups, transforms, textures and the format's layout quirks.

mod common;
use common::*;
use prismtext_scene::*;

const TEXT_SETUP: &str = "SPACING 0 SCALE 1 1 1 ORIENTATION 1 0 0 0 1 0 0 0 1 FONT f ENCODING e";

#[test]
fn csg_operands_may_hold_several_objects() {
    let objects = format!(
        "66 0 0 1 1 - difference\n1 1 1 0 0 0 2\n2 2 1 0 0 0 1 1 1\n66 1\n7 1 1 -\n{TEXT_SETUP}\n\
         AT 0 0 0 \"A\"\n\n66 2\n\n"
    );
    let (scene, warnings) = parse(&scene_with_objects(&objects)).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(scene.objects.len(), 1);
    let o = &scene.objects[0];
    assert_eq!(o.surface, 0);
    let ObjectKind::Csg { op, left, right } = &o.kind else {
        panic!("{:?}", o.kind)
    };
    assert_eq!(*op, CsgOp::Difference);
    assert_eq!(left.len(), 2);
    assert!(matches!(left[0].kind, ObjectKind::Sphere { radius, .. } if radius == 2.0));
    assert!(matches!(left[1].kind, ObjectKind::Box { .. }));
    assert_eq!(right.len(), 1);
    assert!(matches!(right[0].kind, ObjectKind::Text(_)));
}

#[test]
fn lists_nest_and_transforms_find_scene_objects_by_number() {
    // Scene objects: 1 list, 2 sphere, 3 CSG, 4 sphere, 5 sphere, 6 box.
    let objects = "67 0 0 0\n1 1 1 0 0 0 1\n66 0 0 1 2\n1 1 1 0 0 0 1\n66 1\n1 1 1 1 0 0 1\n66 2\n\
        67 1\n2 1 1 0 0 0 1 1 1\n65 1 1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1\n\
        65 0 2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1\n\n";
    let (scene, _) = parse(&scene_with_objects(objects)).unwrap();
    assert_eq!(scene.objects.len(), 2);
    let ObjectKind::List(children) = &scene.objects[0].kind else {
        panic!()
    };
    assert_eq!(children.len(), 2);
    assert!(matches!(children[1].kind, ObjectKind::Csg { .. }));
    let list_t = scene.objects[0].transform.expect("65 1 names the list");
    assert_eq!(
        list_t.transform_point(DVec3::ZERO),
        DVec3::new(5.0, 0.0, 0.0)
    );
    let box_t = scene.objects[1]
        .transform
        .expect("65 0 names the last object, the box");
    assert_eq!(box_t.transform_point(DVec3::ONE), DVec3::splat(2.0));
    let mut count = 0;
    scene.walk(&mut |_| count += 1);
    assert_eq!(count, 6);
}

#[test]
fn repeated_transforms_compose_later_after_earlier() {
    // First a translation by (1, 0, 0), then a scale by 2: the origin goes to (1,0,0), then to
    // (2,0,0). The other order would give (1,0,0).
    let objects = "1 1 1 0 0 0 1\n65 0 1 0 0 1 0 1 0 0 0 0 1 0 0 0 0 1\n\
        65 0 2 0 0 0 0 2 0 0 0 0 2 0 0 0 0 1\n65 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n\n";
    let (scene, warnings) = parse(&scene_with_objects(objects)).unwrap();
    let t = scene.objects[0].transform.unwrap();
    assert_eq!(t.transform_point(DVec3::ZERO), DVec3::new(2.0, 0.0, 0.0));
    assert_eq!(t.transform_vector(DVec3::X), DVec3::new(2.0, 0.0, 0.0));
    let m = t.to_dmat4();
    assert_eq!(m.transform_point3(DVec3::ZERO), DVec3::new(2.0, 0.0, 0.0));
    assert_eq!(
        warnings.len(),
        1,
        "the all-zero matrix is ignored with a warning"
    );
    assert_eq!(warnings[0].kind, WarningKind::ZeroTransform);
}

#[test]
fn triangles_with_per_vertex_surfaces_and_patches_inline() {
    let objects = "6 0 1 0 0 0 2 2 2 -\n\
        0 0 0 0 0 1  1 0 0 0 0 1  0 1 0 0 0 1  1 2 1\n\n\
        3 1 1 1 2 3 1 1 1 -\n1 2 3 4 5 6 7 8 9 10 11 12\n\n\
        0 0 0\n1 0 0\n2 0 0\n3 0 0\n0 1 0\n1 1 0\n2 1 0\n3 1 0\n0 2 0\n1 2 0\n2 2 0\n3 2 0\n\n\
        1 1 1 0 0 0 1\n\n";
    let (scene, warnings) = parse(&scene_with_objects(objects)).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(scene.objects.len(), 3);
    let ObjectKind::Triangles(t) = &scene.objects[0].kind else {
        panic!()
    };
    assert_eq!(t.scale, DVec3::splat(2.0));
    assert_eq!(t.triangles.len(), 1);
    assert_eq!(t.triangles[0].vertices[1], DVec3::X);
    assert_eq!(t.triangles[0].normals[2], DVec3::Z);
    assert_eq!(t.triangles[0].surfaces, Some([1, 2, 1]));
    let ObjectKind::Patches(ps) = &scene.objects[1].kind else {
        panic!()
    };
    assert_eq!(ps.origin, DVec3::new(1.0, 2.0, 3.0));
    assert_eq!(ps.patches, vec![[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]]);
    assert_eq!(ps.vertices.len(), 12);
    assert_eq!(ps.vertices[11], DVec3::new(3.0, 2.0, 0.0));
}

#[test]
fn inline_textures_of_every_shape() {
    let m = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1";
    let objects = format!(
        "1 1 1 0 0 0 1\n64 7 0 {m} -1 - default wood\n64 7 1 {m} 0.6 0.4 0.2\n\
         64 18 0 {m} 0.5 1 0 2 wall.pic\n64 6 0 {m} 0.1 0.2 0.3 2 4\n64 1 0 {m} 2\n\n"
    );
    let (scene, _) = parse(&scene_with_objects(&objects)).unwrap();
    let t = &scene.objects[0].textures;
    assert_eq!(t.len(), 5);
    assert!(t.iter().all(|t| t.source == TextureSource::Inline));
    assert_eq!(t[0].kind, TextureKind::Wood { color: None });
    assert_eq!(
        t[1].kind,
        TextureKind::Wood {
            color: Some(DVec3::new(0.6, 0.4, 0.2))
        }
    );
    assert_eq!(
        t[2].kind,
        TextureKind::ImageMap {
            turbulence: 0.5,
            mode: 1.0,
            u_axis: 0,
            v_axis: 2,
            file: "wall.pic".into()
        }
    );
    assert_eq!(
        t[3].kind,
        TextureKind::FbmBump {
            offset: 0.1,
            scale: 0.2,
            omega: 0.3,
            lambda: 2.0,
            octaves: 4
        }
    );
    assert_eq!(t[4].kind, TextureKind::Checker { surface: 2 });
    assert_eq!(t[4].kind.name(), "CHECKER");
    assert_eq!(t[3].kind.code(), 6);
    assert_eq!(t[0].transform, Some(Transform::IDENTITY));
}

#[test]
fn layout_quirks() {
    // Lower-case and odd headers, '#' lines, a line of spaces inside a list (transparent), a
    // spot light with negative brightness, no final empty line.
    let s = "view of the scene\n25 25 7\n0 0 0\n0 1 0\n30 30\ncolours\n0 0 0\n0 0 0\nlights\n\
             # a comment line\n1 0 60 60 0.9 0.9 0.9 - first\n   \n\
             2 0 10 0 -1 -1 -1 0 -1 0 30 2 - spot\n\nsurfaces...\n\
             1 0.9 0.2 0.2 0.99 0.99 0.99 0 0 0 0 0 0 0 0\n\nobjects\n1 1 1 0 0 0 1";
    let (scene, warnings) = parse(s).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(scene.lights.len(), 2);
    let l = &scene.lights[1];
    assert_eq!(l.no_attenuation, [true; 3]);
    assert_eq!(l.brightness, DVec3::ONE);
    assert_eq!(
        l.kind,
        LightKind::Spot {
            direction: DVec3::new(0.0, -1.0, 0.0),
            angle_deg: 30.0,
            factor: 2.0
        }
    );
    assert_eq!(scene.objects.len(), 1);
}

#[test]
fn header_that_looks_like_data_is_skipped_with_a_warning() {
    let s = scene_with_objects("1 1 1 0 0 0 1\n\n").replace("Surfaces\n", "");
    // Now the first surface line is taken as the header: one surface left, and a warning.
    let (scene, warnings) = parse(&s).unwrap();
    assert_eq!(scene.surfaces.len(), 1);
    assert_eq!(warnings.len(), 1);
    assert_eq!(warnings[0].location.line, 12);
    assert!(
        matches!(
            &warnings[0].kind,
            WarningKind::HeaderLooksLikeData { section: "Surfaces", line } if line.starts_with("1 0.9")
        ),
        "{}",
        warnings[0]
    );
}

#[test]
fn record_running_over_two_lines_is_read_with_a_warning() {
    let s = scene_with_objects("1 1 1 0 0 0\n1\n\n");
    let (scene, warnings) = parse(&s).unwrap();
    assert_eq!(scene.objects.len(), 1);
    assert_eq!(warnings.len(), 1);
    assert_eq!(
        warnings[0].to_string(),
        "scene.sff:17:1: warning: the sphere record continues on line 18; a number may be \
         missing on line 17"
    );
}

#[test]
fn crlf_files_read_like_lf_files() {
    let objects = format!(
        "5 1 1 0 0 0 1 1 1 -\n3 1 2 3\n\n0 0 0\n1 0 0\n0 1 0\n\n7 2 1 -\n{TEXT_SETUP}\n\
         AT 0 0 0 \"Hi /at/\"\n\n1 1 1 0 0 0 1\n\n"
    );
    let lf = scene_with_objects(&objects);
    let crlf = lf.replace('\n', "\r\n");
    let (a, wa) = parse(&lf).unwrap();
    let (b, wb) = parse(&crlf).unwrap();
    assert_eq!(a, b);
    assert_eq!(wa, wb);
    assert_eq!(a.objects.len(), 3);
}

#[test]
fn crlf_shared_demo_scene() {
    let Some(p) =
        prismtext_testkit::shared_path("rtrace/scenes/demo.sff", "crlf_shared_demo_scene")
    else {
        return;
    };
    let text = std::fs::read_to_string(p).unwrap();
    let (a, _) = parse(&text).unwrap();
    let (b, _) = parse(&text.replace('\n', "\r\n")).unwrap();
    assert_eq!(a, b);
}

#[test]
fn data_files_next_to_the_scene_and_latin1() {
    let dir = std::env::temp_dir().join(format!("prismtext-scene-data-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    std::fs::write(
        dir.join("sub/square.pol"),
        "# a square\n4 1 2 3 4\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n",
    )
    .unwrap();
    let mut bytes = scene_with_objects("5 1 1 0 0 0 2 2 2 sub/square.pol\n\n").into_bytes();
    bytes.extend_from_slice(b"End\nDemo \xe7 Latin-1 junk\n");
    let scene_path = dir.join("s.sff");
    std::fs::write(&scene_path, &bytes).unwrap();
    let (scene, warnings) = read_scene(&scene_path).unwrap();
    assert_eq!(warnings.len(), 1);
    assert_eq!(warnings[0].kind, WarningKind::Latin1);
    let ObjectKind::Polygons(p) = &scene.objects[0].kind else {
        panic!()
    };
    assert_eq!(p.vertices.len(), 4);
    assert_eq!(
        p.data,
        DataSource::File {
            name: "sub/square.pol".into(),
            path: dir.join("sub/square.pol")
        }
    );
    assert_eq!(scene.base_dir.as_deref(), Some(dir.as_path()));
    std::fs::remove_dir_all(&dir).ok();
}
