//! RTrace's shading formulas (`../shared/spec/rtrace-semantics.md` §3–6), evaluated by hand in
//! the test and compared with what the integrator returns for rays into small scenes built from
//! SFF text: the fall-off of the eye segment and of each light, both models' diffuse terms,
//! the ambient term, an emitter, a no-shadow surface and a light channel without fall-off.

use glam::DVec3;
use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::geometry::Ray;
use prismtext_render::integrator::{Integrator, ShadingModel, TraceOptions, TraceState};
use prismtext_render::text::{FontLibrary, SearchPaths};
use prismtext_render::World;

/// A scene looking down at a ground square (y = 0) from (0, 4, 0.001), lit by `lights`, with
/// `surfaces`, ambient 0.1 and the objects given.
fn world(lights: &str, surfaces: &str, objects: &str) -> World {
    let text = format!(
        "View\n0 4 0.001\n0 0 0\n0 0 -1\n30 30\nColors\n0 0 0\n0.1 0.1 0.1\nLights\n{lights}\n\n\
         Surfaces\n{surfaces}\n\nObjects\n{objects}\n\nEnd\n"
    );
    let (scene, _) = prismtext_scene::parse_scene(&text, None).expect("scene parses");
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(None));
    build_world(&scene, &mut fonts, &BuildOptions::default())
        .expect("builds")
        .0
}

const GROUND: &str = "5 1 1 0 0 0 10 10 10 -\n4 1 2 3 4\n\n1 0 1\n1 0 -1\n-1 0 -1\n-1 0 1\n";

/// RTrace's fall-off for the gaze distance `g`.
fn att(g: f64, d: f64) -> f64 {
    g / (g + d / 4.0)
}

/// The colour of the ray from the eye straight down to (x, 0, z).
fn shade(w: &World, model: ShadingModel, x: f64, z: f64) -> DVec3 {
    let opts = TraceOptions {
        model,
        ..Default::default()
    };
    let integrator = Integrator::new(w, opts, 0.01);
    let mut st = TraceState::new(w);
    let eye = DVec3::new(0.0, 4.0, 0.001);
    let ray = Ray::new(eye, DVec3::new(x, 0.0, z) - eye);
    integrator.trace_primary(&ray, 0, &mut st)
}

/// A matte type 1 surface (Ks = 0): ambient A·Kd·C, diffuse N·L·B·att(dL)·Kd·C·dfac (Strauss) or
/// with dfac squared (Phong), all times att(t) of the eye segment.
#[test]
fn matte_ground_under_a_point_light() {
    // C = (0.8, 0.6, 0.4), Kd = 0.9, p = 30, m = 0.5: dfac = 1 − (1 − 3/30)·0.5 = 0.55.
    let w = world(
        "1 2 5 1 1 1 1",
        "1 0.8 0.6 0.4 0.9 0.9 0.9 0 0 0 30 0.5 0 0 0",
        GROUND,
    );
    let g = (16.0f64 + 1e-6).sqrt();
    let (c, kd, dfac) = (DVec3::new(0.8, 0.6, 0.4), 0.9, 0.55);
    let mut checked = 0;
    for (x, z) in [(0.0, 0.0), (1.0, -2.0), (-3.0, 2.5), (4.0, 4.0)] {
        let p = DVec3::new(x, 0.0, z);
        let t = (p - DVec3::new(0.0, 4.0, 0.001)).length();
        let to = DVec3::new(2.0, 5.0, 1.0) - p;
        let ndl = to.normalize().y;
        let light = att(g, to.length());
        let ambient = 0.1 * kd * c;
        for (model, f) in [
            (ShadingModel::Strauss, dfac),
            (ShadingModel::Phong, dfac * dfac),
        ] {
            let expected = (ambient + c * (kd * f * ndl * light)) * att(g, t);
            let got = shade(&w, model, x, z);
            assert!(
                (got - expected).abs().max_element() < 1e-9,
                "{model:?} at ({x}, {z}): {got} vs {expected}"
            );
            checked += 1;
        }
    }
    assert_eq!(checked, 8);
}

/// Negative brightness channels do not fall off; a no-shadow surface is lit through an
/// occluder; an emitter shows C·(−V·N) and nothing else.
#[test]
fn light_and_surface_flags() {
    // A light above, red channel without fall-off; a sphere shadowing the ground's centre.
    let occluder = "1 1 1 2 2.5 0 0.5";
    let lit = world(
        "1 4 5 0 -1 1 1",
        "1 1 1 1 1 1 1 0 0 0 3 0 0 0 0",
        &format!("{GROUND}\n{occluder}"),
    );
    let g = (16.0f64 + 1e-6).sqrt();
    // Beside the sphere's shadow: red = 1·1 (no fall-off), green = att(g, d).
    let p = DVec3::new(3.0, 0.0, 0.0);
    let d = (DVec3::new(4.0, 5.0, 0.0) - p).length();
    let ndl = 5.0 / d;
    let t = (p - DVec3::new(0.0, 4.0, 0.001)).length();
    let got = shade(&lit, ShadingModel::Strauss, 3.0, 0.0);
    let expected = (DVec3::splat(0.1) + DVec3::new(1.0, att(g, d), att(g, d)) * ndl) * att(g, t);
    assert!(
        (got - expected).abs().max_element() < 1e-9,
        "{got} vs {expected}"
    );
    // Under the sphere: only ambient, unless the ground receives no shadows (negative green).
    let shadowed = shade(&lit, ShadingModel::Strauss, 0.0, 0.0);
    let t0 = 4.0f64.hypot(0.001);
    assert!(
        (shadowed - DVec3::splat(0.1 * att(g, t0)))
            .abs()
            .max_element()
            < 1e-9
    );
    let no_shadow = world(
        "1 4 5 0 -1 1 1",
        "1 1 -1 1 1 1 1 0 0 0 3 0 0 0 0",
        &format!("{GROUND}\n{occluder}"),
    );
    let got = shade(&no_shadow, ShadingModel::Strauss, 0.0, 0.0);
    let d0 = 41f64.sqrt();
    let a0 = att(g, d0);
    let expected = (DVec3::splat(0.1) + DVec3::new(1.0, a0, a0) * (5.0 / d0)) * att(g, t0);
    assert!(
        (got - expected).abs().max_element() < 1e-6,
        "{got} vs {expected}"
    );
    // An emitter (negative red): C·(−V·N), times the eye segment's fall-off.
    let emitter = world(
        "1 0 5 0 1 1 1",
        "1 -0.5 0.25 1 1 1 1 0 0 0 3 0 0 0 0",
        GROUND,
    );
    let got = shade(&emitter, ShadingModel::Strauss, 0.0, 0.0);
    let cos = 4.0 / t0;
    let expected = DVec3::new(0.5, 0.25, 1.0) * cos * att(g, t0);
    assert!(
        (got - expected).abs().max_element() < 1e-9,
        "{got} vs {expected}"
    );
}
