//! Shadow rays through light buffers give the very same pictures as through the BVH, on the
//! shipped scenes (text, CSG, lists, spot and point lights) and RTrace's own.

use std::path::PathBuf;

use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::text::{FontLibrary, SearchPaths};
use prismtext_render::{render, RenderOptions};

fn scenes() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = [
        "example1.sff",
        "example2.sff",
        "showcase.sff",
        "benchmark.sff",
    ]
    .iter()
    .map(|s| prismtext_testkit::repo_path(&format!("scenes/{s}")))
    .collect();
    for s in ["demo.sff", "logo.sff"] {
        v.extend(prismtext_testkit::shared_path(
            &format!("rtrace/scenes/{s}"),
            "light_buffers_change_nothing_in_the_picture (RTrace scenes)",
        ));
    }
    v
}

#[test]
fn light_buffers_change_nothing_in_the_picture() {
    let mut buffered = 0;
    for path in scenes() {
        let (scene, _) = prismtext_scene::read_scene(&path).expect("scene");
        let mut fonts = FontLibrary::new(SearchPaths::for_scene(scene.base_dir.as_deref()));
        let (world, _) = build_world(&scene, &mut fonts, &BuildOptions::default()).expect("world");
        // Light buffers serve point and spot lights of scenes with more than one member.
        if world.root.prims().len() > 1 && world.lights.iter().any(|l| !l.is_jittered()) {
            buffered += 1;
        }
        let mut opts = RenderOptions::new(160, 120);
        opts.aa.level = 0;
        opts.threads = 1;
        let with = render(&world, &opts, &|_, _| {}).expect("render");
        opts.trace.light_buffers = false;
        let without = render(&world, &opts, &|_, _| {}).expect("render");
        assert_eq!(
            with.1.rays.shadow,
            without.1.rays.shadow,
            "{}: shadow ray counts",
            path.display()
        );
        assert!(
            with.0 == without.0,
            "{}: the pictures differ",
            path.display()
        );
    }
    assert!(buffered >= 4, "only {buffered} scenes use light buffers");
}
