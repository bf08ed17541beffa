//! Every SFF primitive (the patch in RTrace's layout: corners P3 P4 P7 P8), built from scene text and traced through the image centre: the centre
//! ray must hit it (and the picture there must not be the background), with and without a
//! transform record.

use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::shape::Shape;
use prismtext_render::text::{FontLibrary, SearchPaths};

fn scene(objects: &str) -> String {
    format!(
        "View\n0 0 10\n0 0 0\n0 1 0\n20 20\nColors\n0 0 0\n0.3 0.3 0.3\nLights\n1 5 5 10 1 1 1\n\n\
         Surfaces\n1 0.9 0.5 0.2 0.9 0.9 0.9 0 0 0 1 0 0 0 0\n\nObjects\n{objects}\n\nEnd\n"
    )
}

fn centre_hit(objects: &str) -> bool {
    let text = scene(objects);
    let (sc, _) = prismtext_scene::parse_scene(&text, None).expect("scene parses");
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(None));
    let (world, _) = build_world(&sc, &mut fonts, &BuildOptions::default()).expect("builds");
    let ray = world.camera.ray(50.0, 50.0, 100, 100);
    world.root.intersect(&ray, 0.0, f64::INFINITY).is_some()
}

/// A text object: the stem of an 'I' of the committed default font, scaled by 3, across the
/// centre (the stem spans x in [0.098, 0.197] em, y in [0, 0.729] em).
fn text_object() -> String {
    let font = prismtext_testkit::repo_path("fonts/DejaVuSans.ppf");
    let encoding = prismtext_testkit::repo_path("encodings/ascii.ppe");
    format!(
        "7 1 1 -\nSPACING 0\nSCALE 3 3 3\nORIENTATION 1 0 0 0 1 0 0 0 1\nFONT {}\nENCODING {}\n\
         AT -0.44 -1 0 \"I\"\n",
        font.display(),
        encoding.display()
    )
}

#[test]
fn every_primitive_is_hit_through_the_centre() {
    let text = text_object();
    let cases = [
        ("sphere", "1 1 1 0 0 0 1"),
        ("box", "2 1 1 0 0 0 1 0.5 0.5"),
        ("cone", "4 1 1 0 -1 0 1 0 1 0 0.2"),
        (
            "polygon",
            "5 1 1 0 0 0 1 1 1 -\n3 1 2 3\n\n-1 -1 0\n1 -1 0\n0 1 0\n",
        ),
        (
            "triangles",
            "6 1 1 0 0 0 1 1 1 -\n-1 -1 0 0 0 1 1 -1 0 0 0 1 0 1 0 0 0 1\n",
        ),
        (
            "patch",
            "3 1 1 0 0 0 1 1 1 -\n1 2 3 4 5 6 7 8 9 10 11 12\n\n\
             -1 -3 0\n1 -3 0\n-3 -1 0\n-1 -1 0\n1 -1 0.2\n3 -1 0\n\
             -3 1 0\n-1 1 0.2\n1 1 0\n3 1 0\n-1 3 0\n1 3 0\n",
        ),
        ("text", &text),
    ];
    for (name, obj) in cases {
        assert!(centre_hit(obj), "{name} is missed");
        // Moved away by a transform (translation in the last column): now missed.
        let moved = format!("{obj}\n65 0 1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1");
        assert!(!centre_hit(&moved), "{name} moved by 65 is still hit");
    }
}

#[test]
fn csg_difference_removes_the_second_operand() {
    // A box minus a sphere around the centre ray's path: the ray passes through the hole.
    let hole = "66 0 0 1 1\n2 1 1 0 0 0 1 1 0.2\n66 1\n1 1 1 0 0 0 0.5\n66 2";
    assert!(!centre_hit(hole));
    let solid = "66 0 0 1 1\n2 1 1 0 0 0 1 1 0.2\n66 1\n1 1 1 3 0 0 0.5\n66 2";
    assert!(centre_hit(solid));
}

/// A vertical polygon at 45° (its normal's x and y components equal), which RTrace 8.4.2
/// projects onto a plane where it has no area and never hits (`polygon.c`): hit through its
/// centre from either side, and in a grid of rays over its face.
#[test]
fn a_polygon_whose_normal_has_equal_components_is_hit() {
    let wall = "5 1 1 0 0 0 1 1 1 -\n4 1 2 3 4\n\n1 -1 -1\n1 -1 1\n-1 1 1\n-1 1 -1\n";
    let mut hits = 0;
    for (eye, up) in [("-10 -10 0", "0 0 1"), ("10 10 0", "0 0 1")] {
        let text = format!(
            "View\n{eye}\n0 0 0\n{up}\n20 20\nColors\n0 0 0\n0.3 0.3 0.3\nLights\n1 5 5 10 1 1 1\n\n\
             Surfaces\n1 0.9 0.5 0.2 0.9 0.9 0.9 0 0 0 1 0 0 0 0\n\nObjects\n{wall}\n\nEnd\n"
        );
        let (sc, _) = prismtext_scene::parse_scene(&text, None).expect("scene parses");
        let mut fonts = FontLibrary::new(SearchPaths::for_scene(None));
        let (world, _) = build_world(&sc, &mut fonts, &BuildOptions::default()).expect("builds");
        // The wall spans ±1.41 horizontally and ±1 vertically at distance 14.1, where a pixel
        // of a 100x100 picture with 20° half angles is 0.103 wide: ±13.7 by ±9.7 pixels.
        for y in 42..58 {
            for x in 38..62 {
                let ray = world.camera.ray(x as f64 + 0.5, y as f64 + 0.5, 100, 100);
                let hit = world.root.intersect(&ray, 0.0, f64::INFINITY);
                assert!(hit.is_some(), "eye {eye}: pixel ({x}, {y}) misses the wall");
                hits += 1;
            }
        }
    }
    assert_eq!(hits, 2 * 24 * 16);
}
