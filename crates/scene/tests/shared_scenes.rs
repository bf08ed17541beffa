//! The two RTrace scenes shipped with the original (in ../shared) parse, and what they contain
//! matches the file read by eye (independent of the parser: counts and values copied from the
//! scene text).

use std::path::PathBuf;

use prismtext_scene::*;

/// An RTrace scene of `../shared/rtrace/scenes`, for the test `what`.
fn shared(name: &str, what: &str) -> Option<PathBuf> {
    prismtext_testkit::shared_path(&format!("rtrace/scenes/{name}"), what)
}

#[test]
fn demo_scene() {
    let Some(path) = shared("demo.sff", "demo_scene") else {
        return;
    };
    let (scene, warnings) = read_scene(&path).unwrap();
    for w in &warnings {
        println!("{w}");
    }
    assert_eq!(scene.view.eye, DVec3::new(25.0, 25.0, 7.0));
    assert_eq!(scene.view.look, DVec3::ZERO);
    assert_eq!(scene.view.up, DVec3::Y);
    assert_eq!(scene.view.half_angle_x_deg, 30.0);
    assert_eq!(scene.background, DVec3::new(0.196, 0.6, 0.8));
    assert_eq!(scene.ambient, DVec3::splat(0.1));
    assert_eq!(scene.lights.len(), 2);
    assert_eq!(scene.lights[1].position, DVec3::new(20.0, 40.0, -7.0));
    assert_eq!(scene.lights[0].no_attenuation, [false; 3]);
    assert_eq!(scene.surfaces.len(), 4);
    match &scene.surfaces[2].kind {
        SurfaceKind::Type1 {
            phong,
            metal,
            transmission,
            ..
        } => {
            assert_eq!(*phong, 200.0);
            assert_eq!(*metal, 0.7);
            assert_eq!(*transmission, DVec3::splat(0.8));
        }
        k => panic!("{k:?}"),
    }
    assert_eq!(scene.objects.len(), 4);
    let ObjectKind::Polygons(poly) = &scene.objects[0].kind else {
        panic!("{:?}", scene.objects[0].kind)
    };
    assert_eq!(poly.scale, DVec3::splat(15.0));
    assert_eq!(poly.polygons, vec![vec![0, 1, 2, 3]]);
    assert_eq!(poly.vertices[1], DVec3::new(1.0, 0.0, -1.0));
    assert_eq!(poly.data, DataSource::Inline);
    assert_eq!(
        scene.objects[2].kind,
        ObjectKind::Box {
            center: DVec3::new(0.0, 5.0, 10.0),
            half_size: DVec3::new(3.0, 5.0, 3.0)
        }
    );
    assert_eq!(scene.objects[2].refraction, 1.5);
    assert_eq!(scene.objects[3].surface, 4);
    // The Textures section: blotch on object 1, marble on 2, fBm on 4.
    assert!(scene.has_texture_section);
    let t = &scene.objects[0].textures;
    assert_eq!(t.len(), 1);
    assert_eq!(t[0].source, TextureSource::Section);
    assert_eq!(
        t[0].kind,
        TextureKind::Blotch {
            scale: 0.4,
            surface: 4,
            color_map: None
        }
    );
    assert_eq!(t[0].transform.unwrap().rows[1], [0.0, 2.0, 0.0, 0.0]);
    assert!(matches!(
        scene.objects[1].textures[0].kind,
        TextureKind::Marble { color_map: None }
    ));
    match &scene.objects[3].textures[0].kind {
        TextureKind::Fbm {
            offset,
            scale,
            omega,
            lambda,
            threshold,
            octaves,
            color_map,
        } => {
            assert_eq!(
                (*offset, *scale, *omega, *lambda, *threshold, *octaves),
                (0.0, 0.6, 0.5, 2.0, 0.1, 6)
            );
            assert!(color_map.is_none());
        }
        k => panic!("{k:?}"),
    }
    assert_eq!(
        scene.objects[3].textures[0].transform.unwrap().rows[2],
        [1.0, 1.0, 10.0, 0.0]
    );
}

#[test]
fn logo_scene() {
    let Some(path) = shared("logo.sff", "logo_scene") else {
        return;
    };
    let (scene, warnings) = read_scene(&path).unwrap();
    for w in &warnings {
        println!("{w}");
    }
    assert!(warnings.is_empty());
    assert_eq!(scene.surfaces.len(), 3);
    let count = |f: fn(&ObjectKind) -> bool| scene.objects.iter().filter(|o| f(&o.kind)).count();
    // From the file (`grep -c '^1 [12] 1.0'`, `grep -c '^4 2 1.0'`): 20 spheres, 17 cylinders,
    // and one polygon record.
    assert_eq!(count(|k| matches!(k, ObjectKind::Sphere { .. })), 20);
    assert_eq!(count(|k| matches!(k, ObjectKind::ConeCylinder { .. })), 17);
    assert_eq!(count(|k| matches!(k, ObjectKind::Polygons(_))), 1);
    assert_eq!(scene.objects.len(), 38);
    assert!(!scene.has_texture_section);
    // "4 2 1.0 10.0 30.0 0.0 1.5 10.0 70.0 0.0 1.5": base first.
    assert_eq!(
        scene.objects[11].kind,
        ObjectKind::ConeCylinder {
            base: DVec3::new(10.0, 30.0, 0.0),
            base_radius: 1.5,
            apex: DVec3::new(10.0, 70.0, 0.0),
            apex_radius: 1.5
        }
    );
    assert_eq!(scene.objects[0].location.line, 19);
    assert_eq!(scene.objects[0].location.column, 1);
}
