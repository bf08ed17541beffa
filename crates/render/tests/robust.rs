//! Robustness properties, seeded and repeatable (proptest):
//! - a ray spawned at a hit (reflection, refraction into the solid, shadow ray) never finds the
//!   surface it left again at a tiny distance (no acne), for every primitive, under random
//!   transforms, glyph prisms with random shear and oblique extrusion included;
//! - CSG crossings agree with point containment between them.

use std::sync::Arc;

use glam::{DMat3, DVec3};
use prismtext_ppf::FillRule;
use prismtext_prism::{Placement, PreparedFigure, PrismInstance};
use prismtext_render::geometry::{robust, Affine, Ray};
use prismtext_render::shape::{
    Cone, Csg, CsgOp, Cuboid, GlyphPrism, MaterialId, Polygon, Shape, Sphere, Transformed, Triangle,
};
use proptest::prelude::*;

const M: MaterialId = MaterialId(0);

/// The paper's 'D' (lines and cubics, a counter made of one closed cubic).
const PAPER_D: &str = "/D\n2\n4\nl 0 0\nl 0 23\nc 8 23 25 21 23 0\nl 8 0\n1\nc 6 15 4 -6 23 17\n";

/// Glyphs of the shipped default font.
fn shipped_figures() -> &'static [Arc<PreparedFigure>] {
    static F: std::sync::OnceLock<Vec<Arc<PreparedFigure>>> = std::sync::OnceLock::new();
    F.get_or_init(|| {
        let font = prismtext_ppf::read_ppf(&prismtext_testkit::repo_path("fonts/DejaVuSans.ppf"))
            .expect("the default font parses");
        ["at", "g", "B", "m", "ampersand", "e", "S", "percent"]
            .iter()
            .map(|n| font.glyph(n).unwrap_or_else(|| panic!("no glyph {n}")))
            .map(|g| Arc::new(PreparedFigure::new(g, font.info.fill_rule).unwrap()))
            .collect()
    })
}

fn figure() -> Arc<PreparedFigure> {
    let f = prismtext_ppf::parse_ppf(PAPER_D).unwrap();
    Arc::new(PreparedFigure::new(&f.glyphs[0], FillRule::EvenOdd).unwrap())
}

fn vec3() -> impl Strategy<Value = DVec3> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

fn unit() -> impl Strategy<Value = DVec3> {
    vec3()
        .prop_filter("non-zero", |v| v.length() > 0.1)
        .prop_map(|v| v.normalize())
}

/// A random well-conditioned affine map with scale 1e-3..1e3 and an offset up to 1e3.
fn affine() -> impl Strategy<Value = Affine> {
    (vec3(), vec3(), vec3(), -3.0f64..3.0, vec3()).prop_filter_map(
        "invertible",
        |(a, b, c, s, t)| {
            let m = DMat3::from_cols(DVec3::X + a * 0.5, DVec3::Y + b * 0.5, DVec3::Z + c * 0.5);
            Affine::new(m * 10f64.powf(s), t * 1000.0 * 10f64.powf(s.min(0.0)))
        },
    )
}

/// One primitive of each kind, by index, placed through `xf`.
fn shape(kind: u8, xf: Affine) -> Box<dyn Shape> {
    let p = |v: DVec3| xf.point(v);
    match kind {
        0 => Box::new(Transformed::new(
            Box::new(Sphere::new(DVec3::ZERO, 1.0, M)),
            xf,
        )),
        1 => Box::new(Transformed::new(
            Box::new(Cuboid::new(DVec3::ZERO, DVec3::new(1.0, 0.5, 0.7), M)),
            xf,
        )),
        2 => Box::new(Transformed::new(
            Box::new(Cone::new(DVec3::ZERO, 1.0, DVec3::Y * 2.0, 0.3, M).unwrap()),
            xf,
        )),
        3 => Box::new(
            Polygon::new(
                &[
                    p(DVec3::new(-1.0, 0.0, -1.0)),
                    p(DVec3::new(1.0, 0.0, -1.0)),
                    p(DVec3::new(0.2, 0.0, 1.0)),
                    p(DVec3::new(-0.7, 0.0, 0.4)),
                ],
                M,
            )
            .unwrap(),
        ),
        4 => {
            let v = [
                DVec3::new(-1.0, 0.0, 0.0),
                DVec3::new(1.0, 0.2, 0.0),
                DVec3::new(0.0, 1.0, 0.3),
            ];
            let n = [
                DVec3::Z,
                DVec3::new(0.2, 0.1, 1.0),
                DVec3::new(-0.1, 0.3, 1.0),
            ];
            Box::new(Triangle::new(v.map(p), n.map(|n| xf.normal(n)), M).unwrap())
        }
        _ => {
            // Glyph 'D' of about 23 em, scaled to about 1 unit, axes through the transform
            // (which shears and skews them: italic and oblique extrusion included).
            let s = 1.0 / 23.0;
            let pl = Placement {
                origin: xf.point(DVec3::new(-0.5, -0.5, 0.0)),
                x_axis: xf.vector(DVec3::X * s),
                y_axis: xf.vector(DVec3::Y * s),
                z_axis: xf.vector(DVec3::Z * 0.4),
            };
            Box::new(GlyphPrism::new(
                PrismInstance::new(figure(), pl).unwrap(),
                M,
            ))
        }
    }
}

/// A ray from far away toward a random point near the shape's centre.
fn probe(xf: &Affine, from: DVec3, at: DVec3) -> Ray {
    let target = xf.point(at * 0.6);
    let scale = xf.max_stretch();
    let o = target + from * 5.0 * scale;
    Ray::new(o, target - o)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, .. ProptestConfig::default() })]

    #[test]
    fn spawned_rays_do_not_find_the_surface_they_leave(
        kind in 0u8..6, xf in affine(), from in unit(), at in vec3(), out_dir in unit()
    ) {
        let s = shape(kind, xf);
        let ray = probe(&xf, from, at);
        let Some(hit) = s.intersect(&ray, 0.0, f64::INFINITY) else { return Ok(()) };
        let sp = hit.surface(&ray);
        prop_assert!((sp.ng.length() - 1.0).abs() < 1e-9);
        let size = xf.max_stretch();
        // Every direction on the outer side of the geometric normal (facing the incoming ray),
        // and the refracted-like direction into the solid.
        let ng = if sp.ng.dot(ray.dir) < 0.0 { sp.ng } else { -sp.ng };
        let d_out = if out_dir.dot(ng) > 0.0 { out_dir } else { -out_dir };
        let d_in = -d_out;
        for (d, what) in [(d_out, "outward"), (d_in, "inward"), (ray.dir - ng * (2.0 * ray.dir.dot(ng)), "reflected")] {
            let r = robust::spawn(sp.p, sp.p_err, ng, d);
            if let Some(h2) = s.intersect(&r, 0.0, f64::INFINITY) {
                let dist = (r.at(h2.t) - r.origin).length();
                prop_assert!(
                    dist > 1e-7 * size,
                    "{what} ray re-hit its own surface at distance {dist:e} (size {size:e}, kind {kind})"
                );
            }
        }
        // A shadow ray toward a light on the outer side.
        let light = sp.p + d_out * 10.0 * size;
        let (r, tmax) = robust::spawn_to(sp.p, sp.p_err, ng, light);
        if let Some(h2) = s.intersect(&r, 0.0, tmax) {
            let dist = (r.at(h2.t) - r.origin).length();
            prop_assert!(dist > 1e-7 * size, "shadow ray re-hit at {dist:e} (kind {kind})");
        }
    }

    #[test]
    fn csg_crossings_agree_with_containment(
        op in 0u8..3, c in vec3(), h in vec3(), from in unit(), at in vec3(), glyph in any::<bool>()
    ) {
        let op = [CsgOp::Union, CsgOp::Difference, CsgOp::Intersection][op as usize];
        let a: Box<dyn Shape> = Box::new(Sphere::new(DVec3::ZERO, 1.0, M));
        let b: Box<dyn Shape> = if glyph {
            let pl = Placement {
                origin: c * 0.5 - DVec3::new(0.6, 0.6, 0.3),
                x_axis: DVec3::X / 20.0,
                y_axis: DVec3::new(0.2, 1.0, 0.0) / 20.0,
                z_axis: DVec3::new(0.3, 0.2, 0.8),
            };
            Box::new(GlyphPrism::new(PrismInstance::new(figure(), pl).unwrap(), M))
        } else {
            Box::new(Cuboid::new(c * 0.8, h.abs() * 0.8 + DVec3::splat(0.1), M))
        };
        let csg = Csg::new(op, a, b);
        let target = at * 0.9;
        let ray = Ray::new(target + from * 4.0, -from);
        let mut hits = Vec::new();
        csg.intersect_all(&ray, 0.0, 100.0, &mut hits);
        // Between consecutive crossings (and before the first / after the last) the midpoint's
        // containment must be what the crossings say. Skip gaps too thin to test.
        let mut ts = vec![0.0];
        ts.extend(hits.iter().map(|h| h.t));
        ts.push(100.0);
        let mut inside = csg.contains(ray.at(0.0));
        for (i, w) in ts.windows(2).enumerate() {
            if i > 0 {
                prop_assert_eq!(hits[i - 1].entering, !inside, "crossing {} flag", i - 1);
                inside = hits[i - 1].entering;
            }
            if w[1] - w[0] > 1e-6 {
                let mid = ray.at((w[0] + w[1]) * 0.5);
                prop_assert_eq!(csg.contains(mid), inside, "gap {} of {:?}", i, ts);
            }
        }
        // The nearest hit is the first crossing.
        let first = csg.intersect(&ray, 0.0, 100.0).map(|h| h.t);
        prop_assert_eq!(first, hits.first().map(|h| h.t));
    }

    #[test]
    fn glyph_hits_agree_with_a_march_of_containment(
        xf in affine(), from in unit(), at in vec3(), which in 0usize..9
    ) {
        // The first hit of a ray with a glyph prism must be where a fine march along the ray
        // first finds a point inside (contains() is the 2D point-in-figure test, independent
        // of the crossing search). Catches missed hits (holes in shadows) and early ones.
        // One of the eight shipped glyphs (em units, about 0.7 tall, scaled to about 1 unit),
        // or the paper's 'D'.
        let s: Box<dyn Shape> = match shipped_figures().get(which) {
            Some(fig) => {
                let pl = Placement {
                    origin: xf.point(DVec3::new(-0.5, -0.5, 0.0)),
                    x_axis: xf.vector(DVec3::X * 1.3),
                    y_axis: xf.vector(DVec3::Y * 1.3),
                    z_axis: xf.vector(DVec3::Z * 0.4),
                };
                Box::new(GlyphPrism::new(PrismInstance::new(fig.clone(), pl).unwrap(), M))
            }
            None => shape(5, xf),
        };
        let ray = probe(&xf, from, at);
        let hit = s.intersect(&ray, 0.0, f64::INFINITY).map(|h| h.t);
        let steps = 4000;
        let (t0, t1) = (0.5, 1.5);
        let mut first_inside = None;
        for i in 0..=steps {
            let t = t0 + (t1 - t0) * i as f64 / steps as f64;
            if s.contains(ray.at(t)) {
                first_inside = Some(t);
                break;
            }
        }
        let dt = (t1 - t0) / steps as f64;
        // A hit earlier than the march's first inside sample must open an interval thinner than
        // the step (a corner clipped): check that interval's midpoint with contains().
        let confirm_sliver = |t: f64| {
            let mut all = Vec::new();
            s.intersect_all(&ray, 0.0, f64::INFINITY, &mut all);
            all.iter()
                .position(|h| h.t == t)
                .and_then(|i| all.get(i + 1))
                .is_some_and(|next| next.t - t < dt && s.contains(ray.at((t + next.t) * 0.5)))
        };
        match (hit, first_inside) {
            (None, None) => {}
            (Some(t), Some(m)) => prop_assert!(
                (t <= m + 1e-9 && t >= m - dt - 1e-9) || (t < m && confirm_sliver(t)),
                "hit at {t}, first inside sample at {m}"
            ),
            // A hit with no inside sample: a sliver thinner than the march step.
            (Some(t), None) => prop_assert!(t < t0 || t > t1 || confirm_sliver(t), "hit at {t} inside nothing"),
            (None, Some(m)) => prop_assert!(false, "missed: the ray is inside at t = {m}"),
        }
    }
}
