//! Test 3: random rays, fast path against the brute-force reference (the paper's method): the
//! same crossings, the same distances to 1e-9 relative, wherever the reference is
//! well-conditioned (no crossing near an element end, near tangency, near another crossing, and
//! no cap point near the outline).

mod common;

use std::sync::Arc;

use common::oracle::{winding, Oracle};
use common::*;
use kurbo::{Point, Vec2};
use prismtext_ppf::{FillRule, Glyph};
use prismtext_prism::reference::{self, PaperStats, RefCrossing};
use prismtext_prism::{Hit, HitPart, Placement, PreparedFigure, PrismInstance, Ray};
use prismtext_testkit::assert_checked;

#[derive(Default, Debug)]
struct Tally {
    rays: u64,
    compared: u64,
    ill_conditioned: u64,
    hits: u64,
    mismatches: u64,
}

/// Whether the reference's answer for this ray can be trusted to 1e-9.
fn well_conditioned(inst: &PrismInstance, glyph: &Glyph, ray: &Ray) -> bool {
    let l = inst.frame().ray(ray);
    let (o, d) = (l.origin, l.dir);
    let m = d.x.abs().max(d.y.abs());
    if m < 1e-6 * d.length() {
        return false; // nearly head-on: covered by the head-on test
    }
    let e = Vec2::new(d.x / m, d.y / m);
    let mut xs: Vec<RefCrossing> = Vec::new();
    reference::line_crossings(
        inst.figure(),
        Point::new(o.x, o.y),
        e,
        &mut PaperStats::default(),
        &mut xs,
    );
    for c in &xs {
        if c.param < 1e-6 || c.param > 1.0 - 1e-6 {
            return false;
        }
        let tan = inst.figure().tangent(c.contour, c.element, c.param);
        let sin = (e.x * tan.y - e.y * tan.x) / (e.hypot() * tan.hypot());
        if sin.abs() < 1e-3 {
            return false;
        }
    }
    xs.sort_by(|a, b| a.t.total_cmp(&b.t));
    for w in xs.windows(2) {
        // Exactly equal crossings (duplicate contours) are computed identically by both.
        if w[0].t != w[1].t && (w[1].t - w[0].t).abs() < 1e-6 {
            return false;
        }
    }
    // Tangent check does not see elements the reference missed because of the open end of
    // [0, 1); near-vertex crossings of the *line* with a vertex: check vertex distance.
    for contour in &glyph.contours {
        for el in &contour.elements {
            let p = el.start();
            let h = e.x * (p.y - o.y) - e.y * (p.x - o.x);
            if h.abs() < 1e-6 * e.hypot() {
                return false;
            }
        }
    }
    if d.z != 0.0 {
        for wcap in [0.0, 1.0] {
            let t = (wcap - o.z) / d.z;
            let p = Point::new(o.x + t * d.x, o.y + t * d.y);
            if winding(glyph, p, 1e-7) == Oracle::Near {
                return false;
            }
        }
    }
    true
}

fn same(a: &[Hit], b: &[Hit]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| {
            let parts = match (x.part, y.part) {
                (
                    HitPart::Side {
                        contour: c1,
                        element: e1,
                        param: p1,
                    },
                    HitPart::Side {
                        contour: c2,
                        element: e2,
                        param: p2,
                    },
                ) => c1 == c2 && e1 == e2 && (p1 - p2).abs() < 1e-6,
                (p, q) => p == q,
            };
            parts && x.entering == y.entering && (x.t - y.t).abs() <= 1e-9 * y.t.abs().max(1e-3)
        })
}

fn run(fonts: &[TestFont], rays_per_glyph: usize, fill: FillRule, seed: u64) -> Tally {
    let mut tally = Tally::default();
    let mut rng = Rng(seed);
    let placements: [Placement; 2] = [simple_placement(1.0, 0.4), oblique_placement()];
    for font in fonts {
        let name = &font.name;
        for glyph in &font.glyphs {
            let Some(b) = glyph.bounding_box() else {
                continue;
            };
            let fig = Arc::new(PreparedFigure::new(glyph, fill).unwrap());
            for (pi, p) in placements.iter().enumerate() {
                let inst = PrismInstance::new(fig.clone(), *p).unwrap();
                for k in 0..rays_per_glyph {
                    let target = p.to_world(kurbo_local(&mut rng, b));
                    let dir = rng.unit() * rng.range(0.5, 2.0);
                    // Half the rays start outside, a quarter inside the solid's box.
                    let back = if k % 4 == 0 { 0.0 } else { 3.0 };
                    let ray = Ray::new(target - dir * back, dir);
                    tally.rays += 1;
                    let mut fast = Vec::new();
                    let mut slow = Vec::new();
                    inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut fast);
                    reference::intersect_all(&inst, &ray, 0.0, f64::INFINITY, &mut slow);
                    let first = inst.intersect(&ray, 0.0, f64::INFINITY);
                    if same(&fast, &slow) && first == fast.first().copied() {
                        tally.compared += 1;
                        tally.hits += fast.len() as u64;
                        continue;
                    }
                    if !well_conditioned(&inst, glyph, &ray) {
                        tally.ill_conditioned += 1;
                        continue;
                    }
                    tally.compared += 1;
                    tally.mismatches += 1;
                    if tally.mismatches <= 5 {
                        eprintln!("MISMATCH {name} /{} placement {pi} {ray:?}\n fast {fast:?}\n ref  {slow:?}", glyph.name);
                    }
                }
            }
        }
    }
    tally
}

fn kurbo_local(rng: &mut Rng, b: kurbo::Rect) -> prismtext_prism::DVec3 {
    prismtext_prism::DVec3::new(
        rng.range(b.x0, b.x1),
        rng.range(b.y0, b.y1),
        rng.range(0.0, 1.0),
    )
}

/// Checks a run's tally: no mismatch, at least `min_rays` rays, all but a few compared (the
/// rest ill-conditioned for the reference).
fn check(t: &Tally, min_rays: usize) {
    println!("{t:?}");
    assert_eq!(t.mismatches, 0, "{t:?}");
    assert_checked(t.rays as usize, min_rays, "rays");
    assert!(t.ill_conditioned * 20 < t.rays, "{t:?}");
}

#[test]
fn random_rays_match_reference_even_odd() {
    check(&run(&committed_fonts(), 8, FillRule::EvenOdd, 1), 8000);
}

#[test]
fn random_rays_match_reference_even_odd_legacy_fonts() {
    let fonts = legacy_fonts("random_rays_match_reference_even_odd_legacy_fonts");
    if !fonts.is_empty() {
        check(&run(&fonts, 8, FillRule::EvenOdd, 1), 8000);
    }
}

#[test]
fn random_rays_match_reference_non_zero() {
    check(&run(&committed_fonts(), 4, FillRule::NonZero, 2), 4000);
}

#[test]
fn random_rays_match_reference_non_zero_legacy_fonts() {
    let fonts = legacy_fonts("random_rays_match_reference_non_zero_legacy_fonts");
    if !fonts.is_empty() {
        check(&run(&fonts, 4, FillRule::NonZero, 2), 4000);
    }
}

/// `cargo test --release -p prismtext-prism --test random_vs_reference -- --ignored --nocapture`
#[test]
#[ignore]
fn random_rays_match_reference_many() {
    let mut fonts = committed_fonts();
    fonts.extend(legacy_fonts(
        "random_rays_match_reference_many (legacy fonts)",
    ));
    check(&run(&fonts, 200, FillRule::EvenOdd, 3), 200_000);
}
