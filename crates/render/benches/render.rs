//! Tracing speed on a text wall like the benchmark scene (scenes/benchmark.sff), small enough
//! for a bench: 40 × 12 glyph prisms of the paper's 'D' in front of a wall, one point light with
//! shadows, 320 × 180 pixels, no anti-aliasing, one thread. Throughput is in camera rays.
//! The full-size comparison with POV-Ray is tests/bench/povray_compare.sh.

use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use glam::DVec3;
use prismtext_ppf::FillRule;
use prismtext_prism::{Placement, PreparedFigure, PrismInstance};
use prismtext_render::accel::Bvh;
use prismtext_render::light::{Falloff, Light, LightKind};
use prismtext_render::material::{Material, Rgb, Surface};
use prismtext_render::sampler::AaOptions;
use prismtext_render::shape::{GlyphPrism, MaterialId, Polygon, Shape};
use prismtext_render::texture::TextureTables;
use prismtext_render::{render, Camera, RenderOptions, World};

const PAPER_D: &str = "/D\n2\n4\nl 0 0\nl 0 23\nc 8 23 25 21 23 0\nl 8 0\n1\nc 6 15 4 -6 23 17\n";

fn world() -> World {
    let f = prismtext_ppf::parse_ppf(PAPER_D).unwrap();
    let fig = Arc::new(PreparedFigure::new(&f.glyphs[0], FillRule::EvenOdd).unwrap());
    let mut shapes: Vec<Box<dyn Shape>> = Vec::new();
    for row in 0..12 {
        for col in 0..40 {
            let pl = Placement {
                origin: DVec3::new(col as f64 * 1.1, -(row as f64) * 1.3, 0.0),
                x_axis: DVec3::X / 23.0,
                y_axis: DVec3::Y / 23.0,
                z_axis: DVec3::NEG_Z * 0.3,
            };
            shapes.push(Box::new(GlyphPrism::new(
                PrismInstance::new(fig.clone(), pl).unwrap(),
                MaterialId(1),
            )));
        }
    }
    let (cx, cy) = (22.0, -7.0);
    let r = 200.0;
    let wall = [
        DVec3::new(cx - r, cy - r, -1.0),
        DVec3::new(cx + r, cy - r, -1.0),
        DVec3::new(cx + r, cy + r, -1.0),
        DVec3::new(cx - r, cy + r, -1.0),
    ];
    shapes.push(Box::new(Polygon::new(&wall, MaterialId(0)).unwrap()));
    let look = DVec3::new(cx, cy, 0.0);
    World {
        camera: Camera::new(
            look + DVec3::new(-1.0, 5.0, 40.0),
            look,
            DVec3::Y,
            30.0,
            17.0,
        )
        .unwrap(),
        background: Rgb::splat(0.3),
        ambient: Rgb::splat(0.2),
        lights: vec![Light::new(
            look + DVec3::new(-15.0, 20.0, 40.0),
            Rgb::ONE,
            LightKind::Point,
        )],
        materials: vec![
            Material::plain(Surface::matte(Rgb::new(0.85, 0.82, 0.75)), 1.0),
            Material::plain(Surface::matte(Rgb::new(0.15, 0.3, 0.8)), 1.0),
        ],
        root: Bvh::new(shapes),
        falloff: Falloff::none(),
        surfaces: Vec::new(),
        texture_tables: TextureTables::rtrace(0),
    }
}

fn bench(c: &mut Criterion) {
    let w = world();
    let mut opts = RenderOptions::new(320, 180);
    // The default sampling: each pixel the mean of its four corner rays.
    opts.aa = AaOptions::default();
    opts.threads = 1;
    let mut g = c.benchmark_group("text wall 320x180, shadows, 1 thread");
    g.throughput(Throughput::Elements(320 * 180));
    g.sample_size(20);
    g.bench_function("render", |b| {
        b.iter(|| render(&w, &opts, &|_, _| ()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
