//! Development aid: follows the ray tree of the eye ray through one grid point (a pixel corner)
//! and prints every hit, the shadow rays toward each light and what blocks them:
//! `debug_pixel SCENE W H X Y [DEPTH]`. Mirror rays are followed, and refracted rays of
//! transparent surfaces (printed as `T`). Geometry only: colours are not computed.
use glam::DVec3;
use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::geometry::{robust, Ray};
use prismtext_render::shading;
use prismtext_render::shape::Shape;
use prismtext_render::text::{FontLibrary, SearchPaths};
use prismtext_render::World;

fn follow(world: &World, ray: &Ray, inside: bool, depth: u32, max: u32, tag: &str) {
    let pad = "  ".repeat(depth as usize);
    let Some(hit) = world.root.intersect(ray, 0.0, f64::INFINITY) else {
        println!(
            "{pad}{tag}{depth}: miss origin {:?} dir {:?}",
            ray.origin, ray.dir
        );
        return;
    };
    let s = hit.surface(ray);
    let v = ray.dir.normalize();
    let k = -2.0 * v.dot(s.ns);
    let r = (v + s.ns * k).normalize();
    let n = if k < 0.0 { -s.ns } else { s.ns };
    println!(
        "{pad}{tag}{depth}: t={:.17e} leaf {:?} entering={}\n{pad}   P {:?} err {:?}\n{pad}   Ng {:?} N {:?} mat {}",
        hit.t * ray.dir.length(),
        hit.leaf.bounds(),
        hit.entering,
        s.p,
        s.p_err,
        s.ng,
        n,
        s.material.0
    );
    for (i, l) in world.lights.iter().enumerate() {
        let to = l.position - s.p;
        let dist = to.length();
        let dir = to / dist;
        let sr = robust::spawn(s.p, s.p_err, s.ng, dir);
        let c = n.dot(dir);
        match world.root.intersect(&sr, 0.0, dist * (1.0 - 1e-9)) {
            Some(h2) => println!(
                "{pad}   light {i} (N.L {c:.4}): blocked at t={:e} by {:?}",
                h2.t,
                h2.leaf.bounds()
            ),
            None => println!("{pad}   light {i} (N.L {c:.4}): visible dir {dir:?} dist {dist}"),
        }
    }
    if depth >= max {
        return;
    }
    let Some(mat) = world.materials.get(s.material.0 as usize) else {
        return;
    };
    if mat.surface.specular.max_element() > 1e-12 {
        follow(
            world,
            &robust::spawn(s.p, s.p_err, s.ng, r),
            inside,
            depth + 1,
            max,
            "R",
        );
    }
    if mat.surface.transmission.max_element() > 1e-12 {
        if let Some(t) = shading::refract(v, n, inside, mat.ior) {
            let t: DVec3 = t.normalize();
            follow(
                world,
                &robust::spawn(s.p, s.p_err, s.ng, t),
                !inside,
                depth + 1,
                max,
                "T",
            );
        }
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (scene, _) = prismtext_scene::read_scene(a[1].as_ref()).expect("scene");
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(scene.base_dir.as_deref()));
    let (world, _) = build_world(&scene, &mut fonts, &BuildOptions::default()).expect("world");
    let n = |i: usize| a[i].parse::<f64>().expect("number");
    let (w, h, x, y) = (n(2) as u32, n(3) as u32, n(4), n(5));
    let max = a.get(6).map_or(3, |d| d.parse().expect("depth"));
    let ray = world.camera.ray(x, y, w, h);
    follow(&world, &ray, false, 0, max, "E");
}
