//! Follows the ray tree of one pixel centre and prints every hit (development aid):
//! `debug_pixel SCENE W H X Y`.
use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::geometry::robust;
use prismtext_render::shape::Shape;
use prismtext_render::text::{FontLibrary, SearchPaths};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (scene, _) = prismtext_scene::read_scene(a[1].as_ref()).unwrap();
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(scene.base_dir.as_deref()));
    let (world, _) = build_world(&scene, &mut fonts, &BuildOptions::default()).unwrap();
    let n = |i: usize| a[i].parse::<f64>().unwrap();
    let (w, h, x, y) = (n(2) as u32, n(3) as u32, n(4), n(5));
    let mut ray = world.camera.ray(x + 0.5, y + 0.5, w, h);
    let mut inside = false;
    for depth in 0..6 {
        let Some(hit) = world.root.intersect(&ray, 0.0, f64::INFINITY) else {
            println!("{depth}: miss (origin {:?} dir {:?})", ray.origin, ray.dir);
            break;
        };
        let s = hit.surface(&ray);
        println!(
            "{depth}: t={:e} p={:?} err={:?} ng={:?} entering={} mat={:?}",
            hit.t, s.p, s.p_err, s.ng, hit.entering, s.material
        );
        let d = ray.dir.normalize();
        {
            let ngf = if s.ng.dot(d) < 0.0 { s.ng } else { -s.ng };
            for (i, l) in world.lights.iter().enumerate() {
                let (sr, tmax) = robust::spawn_to(s.p, s.p_err, ngf, l.position);
                match world.root.intersect(&sr, 0.0, tmax) {
                    Some(h2) => println!(
                        "   light {i}: blocked at t={:e} (of 1) by {:?}",
                        h2.t,
                        h2.leaf.bounds()
                    ),
                    None => println!("   light {i}: visible"),
                }
            }
            let rd = d - ngf * (2.0 * d.dot(ngf));
            let rr = robust::spawn(s.p, s.p_err, ngf, rd);
            match world.root.intersect(&rr, 0.0, f64::INFINITY) {
                Some(h2) => println!("   reflection: hit t={:e} {:?}", h2.t, h2.leaf.bounds()),
                None => println!("   reflection: miss"),
            }
        }
        let from_outside = s.ng.dot(d) < 0.0;
        let ng = if from_outside { s.ng } else { -s.ng };
        let ior = world.materials[s.material.0 as usize].ior;
        let eta = if from_outside { 1.0 / ior } else { ior };
        let cos_i = -d.dot(ng);
        let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
        let nd = if k < 0.0 {
            d - ng * (2.0 * d.dot(ng))
        } else {
            d * eta + ng * (eta * cos_i - k.sqrt())
        };
        inside = !inside;
        ray = robust::spawn(s.p, s.p_err, ng, nd);
        println!(
            "   spawn origin {:?} dir {:?} (inside={inside})",
            ray.origin, ray.dir
        );
    }
}
