//! Adaptive sampling of area lights against tracing every sample: a sphere light above a ball
//! that shadows a floor. Floor points are traced straight down from just above the floor, so
//! nothing but the ball stands between them and the light.
//!
//! Geometry (y up): floor y = 0, ball at height 2 (radius 0.5), light at height 6 (radius 1).
//! Similar triangles give the umbra radius 0.5 + (0.5 - 1) * 2 / 4 = 0.25 on the floor and the
//! penumbra's outer radius 0.5 + (0.5 + 1) * 2 / 4 = 1.25.

use glam::DVec3;
use prismtext_render::accel::Bvh;
use prismtext_render::geometry::Ray;
use prismtext_render::integrator::{Integrator, TraceOptions, TraceState};
use prismtext_render::light::{Falloff, Light, LightKind};
use prismtext_render::texture::TextureTables;
use prismtext_render::material::{Material, Rgb, Surface};
use prismtext_render::shape::{MaterialId, Polygon, Shape, Sphere};
use prismtext_render::{Camera, World};

fn world() -> World {
    let r = 20.0;
    let floor = Polygon::new(
        &[
            DVec3::new(-r, 0.0, -r),
            DVec3::new(-r, 0.0, r),
            DVec3::new(r, 0.0, r),
            DVec3::new(r, 0.0, -r),
        ],
        MaterialId(0),
    )
    .expect("floor");
    let ball = Sphere::new(DVec3::new(0.0, 2.0, 0.0), 0.5, MaterialId(0));
    let shapes: Vec<Box<dyn Shape>> = vec![Box::new(floor), Box::new(ball)];
    let matte = Material::plain(
        Surface::type1(
            Rgb::splat(0.8),
            Rgb::splat(0.9),
            Rgb::ZERO,
            3.0,
            0.0,
            Rgb::ZERO,
        ),
        1.0,
    );
    World {
        camera: Camera::new(
            DVec3::new(0.0, 10.0, 10.0),
            DVec3::ZERO,
            DVec3::Y,
            30.0,
            30.0,
        )
        .expect("camera"),
        background: Rgb::ZERO,
        ambient: Rgb::splat(0.1),
        lights: vec![Light::new(
            DVec3::new(0.0, 6.0, 0.0),
            Rgb::ONE,
            LightKind::Spiral {
                radius: 1.0,
                samples: 16,
            },
        )],
        materials: vec![matte],
        root: Bvh::new(shapes),
        falloff: Falloff::none(),
        surfaces: Vec::new(),
        texture_tables: TextureTables::rtrace(0),
    }
}

/// The floor's colour at distance `radius` from the shadow's centre (along a direction set by
/// `k`), and the shadow rays traced for it.
fn floor_colour(world: &World, adaptive: bool, radius: f64, k: u64) -> (Rgb, u64) {
    let opts = TraceOptions {
        adaptive_area_lights: adaptive,
        shading_levels: 1,
        ..Default::default()
    };
    let integrator = Integrator::new(world, opts, 1.0);
    let mut st = TraceState::new(world);
    let a = k as f64 * 2.399_963; // golden angle: directions all round
    let ray = Ray::new(
        DVec3::new(radius * a.cos(), 0.3, radius * a.sin()),
        DVec3::NEG_Y,
    );
    let c = integrator.trace_primary(&ray, k, &mut st);
    (c, st.stats.shadow)
}

#[test]
fn adaptive_area_lights_agree_with_every_sample_outside_the_penumbra() {
    let world = world();
    let (mut rays_adaptive, mut rays_all) = (0, 0);
    let mut checked = [0; 3];
    for i in 0..600u64 {
        let radius = 2.0 * i as f64 / 600.0;
        let (a, na) = floor_colour(&world, true, radius, i);
        let (b, nb) = floor_colour(&world, false, radius, i);
        rays_adaptive += na;
        rays_all += nb;
        assert!(na <= nb, "r = {radius}: {na} > {nb} shadow rays");
        let diff = (a - b).abs().max_element();
        if radius < 0.2 {
            // Umbra: no sample reaches the floor, the probes say so, only ambient is left.
            assert_eq!(a, b, "umbra at r = {radius}");
            assert_eq!(na, 4, "umbra at r = {radius}: probes only");
            checked[0] += 1;
        } else if radius > 1.35 {
            // Fully lit: every sample shaded as when traced, only the shadow rays saved.
            assert!(diff < 1e-12, "lit at r = {radius}: {a} vs {b}");
            assert_eq!(na, 4, "lit at r = {radius}: probes only");
            checked[1] += 1;
        } else if na == nb {
            // Probes disagreed: every sample traced, the same value.
            assert!(diff < 1e-12, "penumbra at r = {radius}: {a} vs {b}");
            checked[2] += 1;
        }
    }
    assert!(checked.iter().all(|&c| c > 20), "coverage {checked:?}");
    // Half of the radii sampled lie outside the penumbra (4 rays instead of 16 there), and
    // parts of the penumbra's edges are decided by the probes too.
    assert!(
        (rays_adaptive as f64) < 0.6 * rays_all as f64,
        "{rays_adaptive} vs {rays_all} shadow rays"
    );
}
