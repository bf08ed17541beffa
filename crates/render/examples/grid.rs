//! Development aid: the colour of the eye ray through every grid point (corner) of a W×H
//! picture, one line `x y r g b` each, for comparison with RTrace's corner rays:
//! `grid SCENE W H OUT [m0] [lN] [n1] [bN] [sN] [S<x>] [t0] [z1] [x0,y0,x1,y1]` (RTrace's option
//! letters; a rectangle of grid points limits the output).
use std::io::Write;

use prismtext_render::build::{build_world, BackFaces, BuildOptions};
use prismtext_render::integrator::{
    Integrator, LightMode, NormalMode, ShadingModel, TraceOptions, TraceState,
};
use prismtext_render::text::{FontLibrary, SearchPaths};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (scene, _) = prismtext_scene::read_scene(a[1].as_ref()).expect("scene");
    let (w, h): (u32, u32) = (a[2].parse().expect("W"), a[3].parse().expect("H"));
    let mut opts = TraceOptions::default();
    let mut build = BuildOptions::default();
    let mut rect = (0, 0, w + 1, h + 1);
    for o in &a[5..] {
        let (l, v) = o.split_at(1);
        match l {
            "m" => {
                opts.model = if v == "0" {
                    ShadingModel::Phong
                } else {
                    ShadingModel::Strauss
                }
            }
            "l" => {
                opts.light_mode = match v {
                    "0" => LightMode::Opaque,
                    "1" => LightMode::Translucent,
                    _ => LightMode::Refractive,
                }
            }
            "n" => {
                if v == "1" {
                    opts.normal_mode = NormalMode::InsideOnly
                }
            }
            "b" => {
                build.back_faces = match v {
                    "1" => BackFaces::Cull,
                    "2" => BackFaces::Discard,
                    _ => BackFaces::Keep,
                }
            }
            "s" => opts.shading_levels = v.parse().expect("s"),
            "S" => opts.shading_threshold = v.parse().expect("S"),
            "t" => opts.textures = v != "0",
            "z" => opts.texture_normals = v == "1",
            _ => {
                let r: Vec<u32> = o.split(',').map(|x| x.parse().expect("rect")).collect();
                rect = (r[0], r[1], r[2], r[3]);
            }
        }
    }
    if opts.light_mode != LightMode::Opaque {
        build.back_faces = BackFaces::Keep;
    }
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(scene.base_dir.as_deref()));
    let (world, _) = build_world(&scene, &mut fonts, &build).expect("world");
    let gaze = world.falloff.gaze_distance;
    let pd = world.camera.pixel_diagonal(gaze, w, h);
    let integrator = Integrator::new(&world, opts, pd);
    let mut st = TraceState::new(&world);
    let mut out = std::io::BufWriter::new(std::fs::File::create(&a[4]).expect("out"));
    for y in rect.1..rect.3.min(h + 1) {
        for x in rect.0..rect.2.min(w + 1) {
            let ray = world.camera.ray(f64::from(x), f64::from(y), w, h);
            let c = integrator.trace_primary(&ray, 0, &mut st);
            writeln!(out, "{x} {y} {:.17e} {:.17e} {:.17e}", c.x, c.y, c.z).expect("write");
        }
    }
}
