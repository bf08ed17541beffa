//! Textures are evaluated at the point where the ray meets the surface (RTrace's P = origin +
//! t·V), so a checker boundary on an integer coordinate is decided by the spec's cell rule
//! (`../shared/spec/rtrace-semantics.md` §8.6: c = int(q) for q > 0, int(1 − q) for q ≤ 0), not by
//! the rounding of a refined hit point.
//!
//! Scene: a sphere centred at x = 0.9 (radius 1) whose checker has cells of 0.3, seen by an eye
//! on the plane x = 0. The eye rays of the middle column of a 320-wide picture have V_x = 0, so
//! they meet the sphere exactly on x = 0, q_x = 0: the cell of q ≤ 0, the same as just left of
//! the column (q_x < 0) and not the one just right of it (q_x > 0).

use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::integrator::{Integrator, TraceOptions, TraceState};
use prismtext_render::text::{FontLibrary, SearchPaths};

const SCENE: &str = "View
0 2.6 7.5
0 0.8 0
0 1 0
22 16.5
Colors
0.35 0.55 0.75
0.2 0.2 0.2
Lights
1 -5 9 7 1 1 1

Surfaces
1 0.85 0.35 0.2 0.8 0.8 0.8 0.5 0.5 0.5 40 0.2 0 0 0
1 0.9 0.9 0.9 0.6 0.6 0.6 0.4 0.4 0.4 30 0 0 0 0

Objects
1 1 1 0.9 1 0 1

Textures
1 1 0.3 0 0 0 0 0.3 0 0.05 0 0 0.3 0 0 0 0 1 2

End
";

#[test]
fn a_checker_boundary_on_the_hit_line_follows_the_cell_rule() {
    let dir = std::env::temp_dir().join(format!("prismtext-texpoint-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("checker.sff");
    std::fs::write(&path, SCENE).expect("scene");
    let (scene, _) = prismtext_scene::read_scene(&path).expect("read");
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(None));
    let (world, _) = build_world(&scene, &mut fonts, &BuildOptions::default()).expect("world");
    let (w, h) = (320, 240);
    let pd = world
        .camera
        .pixel_diagonal(world.falloff.gaze_distance, w, h);
    let integrator = Integrator::new(&world, TraceOptions::default(), pd);
    let mut st = TraceState::new(&world);
    assert_eq!(world.camera.ray(160.0, 100.0, w, h).dir.x, 0.0);
    let mut color = |x: f64, y: f64| {
        let ray = world.camera.ray(x, y, w, h);
        integrator.trace_primary(&ray, 0, &mut st)
    };
    let mut checked = 0;
    // Rows 90..130 see the sphere; the cells change along y too, so compare per row.
    for y in 90..131 {
        let y = f64::from(y);
        let (left, mid, right) = (color(159.999, y), color(160.0, y), color(160.001, y));
        if (left - right).abs().max_element() < 0.05 {
            continue; // the same cell on both sides here (or the ray misses the sphere)
        }
        assert!(
            (mid - left).abs().max_element() < 0.01,
            "row {y}: the column takes the cell of q > 0: {mid:?} (left {left:?}, right {right:?})"
        );
        checked += 1;
    }
    assert!(checked > 10, "only {checked} rows straddle a cell boundary");
    std::fs::remove_dir_all(&dir).ok();
}
