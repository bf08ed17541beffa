//! Test 2 (proptest): degenerate rays — exactly through contour vertices, along axis-aligned
//! edges, tangent to cubics at their extrema, grazing and lying in the cap planes, parallel to
//! the extrusion. No crossing may be lost or doubled: the crossings stay watertight and the
//! inside state between them agrees with the independent oracle.

mod common;

use std::sync::Arc;

use common::oracle::{winding, Oracle};
use common::*;
use kurbo::{ParamCurve, ParamCurveExtrema, Point};
use prismtext_ppf::{FillRule, Glyph, Segment};
use prismtext_prism::{DVec3, Hit, PreparedFigure, PrismInstance, Ray};
use proptest::prelude::*;
use proptest::test_runner::TestRunner;

/// The synthetic test glyphs and those of `fonts` (outlines only).
fn glyphs(fonts: Vec<TestFont>) -> Vec<Glyph> {
    let mut v = vec![square_glyph(), ring_glyph()];
    for f in fonts {
        v.extend(f.glyphs.into_iter().filter(|g| g.element_count() > 0));
    }
    v
}

/// A special point and direction (local 2D) on the outline of a glyph.
fn special(glyph: &Glyph, pick: usize, kind: u8, angle: f64) -> (Point, (f64, f64)) {
    let segs: Vec<Segment> = glyph.contours.iter().flat_map(|c| c.segments()).collect();
    let seg = segs[pick % segs.len()];
    match kind % 4 {
        // Through a vertex, in a random direction.
        0 => (seg.start(), (angle.cos(), angle.sin())),
        // Through a vertex, along the element's chord (along a straight edge).
        1 => {
            let d = seg.end() - seg.start();
            (seg.start(), (d.x, d.y))
        }
        // Through a vertex, axis-aligned (along horizontal/vertical edges where there are some).
        2 => (
            seg.start(),
            if angle > 0.0 { (1.0, 0.0) } else { (0.0, 1.0) },
        ),
        // Tangent to a cubic at an extremum (horizontal or vertical tangent there).
        _ => match seg {
            Segment::Cubic(c) => {
                let ex = c.extrema();
                if ex.is_empty() {
                    (c.p0, (angle.cos(), angle.sin()))
                } else {
                    let s = ex[pick % ex.len()];
                    let p = c.eval(s);
                    let d = kurbo::ParamCurveDeriv::deriv(&c).eval(s).to_vec2();
                    // Exactly axis-aligned direction of the near-zero-derivative coordinate.
                    if d.x.abs() > d.y.abs() {
                        (p, (1.0, 0.0))
                    } else {
                        (p, (0.0, 1.0))
                    }
                }
            }
            Segment::Line(l) => (l.p0, (l.p1.x - l.p0.x, l.p1.y - l.p0.y)),
        },
    }
}

fn check(glyph: &Glyph, fill: FillRule, ray: Ray) -> Result<(), TestCaseError> {
    let fig = Arc::new(PreparedFigure::new(glyph, fill).unwrap());
    let inst = PrismInstance::new(fig, simple_placement(1.0, 1.0)).unwrap();
    let mut hits: Vec<Hit> = Vec::new();
    inst.intersect_all(&ray, f64::NEG_INFINITY, f64::INFINITY, &mut hits);
    prop_assert!(watertight(&hits).is_ok(), "{:?} {ray:?}", watertight(&hits));
    // Inside state between crossings vs the oracle.
    for pair in hits.windows(2) {
        let (a, b) = (pair[0].t, pair[1].t);
        if b - a <= 1e-7 * (a.abs() + b.abs() + 1.0) {
            continue;
        }
        for f in [0.2, 0.5, 0.8] {
            let p = ray.at(a + (b - a) * f);
            if p.z < 1e-9 || p.z > 1.0 - 1e-9 {
                continue;
            }
            if let Oracle::Winding(w) = winding(glyph, Point::new(p.x, p.y), 7e-10) {
                prop_assert_eq!(
                    fill.is_inside(w),
                    pair[0].entering,
                    "state at t={} between {} and {}: {:?} ray {:?}",
                    a + (b - a) * f,
                    a,
                    b,
                    hits,
                    ray
                );
            }
        }
    }
    // Nothing inside before the first or after the last crossing (sampled near them).
    for (t, ok) in [
        (hits.first().map(|h| h.t - 1e-3), true),
        (hits.last().map(|h| h.t + 1e-3), true),
    ]
    .into_iter()
    .filter_map(|(t, ok)| t.map(|t| (t, ok)))
    {
        let p = ray.at(t);
        if ok && p.z > 1e-9 && p.z < 1.0 - 1e-9 {
            if let Oracle::Winding(w) = winding(glyph, Point::new(p.x, p.y), 7e-10) {
                // Only decisive when the sample is not past another crossing (1e-3 is small
                // against glyph features, but check against the hit list anyway).
                let near_other = hits.iter().any(|h| (h.t - t).abs() < 1e-3 - 1e-12);
                if !near_other {
                    prop_assert!(
                        !fill.is_inside(w),
                        "inside outside the crossings at t={t}: {hits:?} {ray:?}"
                    );
                }
            }
        }
    }
    let first = inst.intersect(&ray, f64::NEG_INFINITY, f64::INFINITY);
    prop_assert_eq!(first, hits.first().copied());
    Ok(())
}

/// Rays through outline features: a glyph, a feature (`pick`, `kind`, `angle`), a depth
/// (`wsel`), a slope along the extrusion, a fill rule.
type FeatureRay = (usize, usize, u8, f64, u8, f64, bool);

fn feature_rays() -> impl Strategy<Value = FeatureRay> {
    (
        0usize..10_000,
        0usize..1000,
        0u8..4,
        -3.2f64..3.2,
        0u8..6,
        prop_oneof![Just(0.0), Just(1e-300), Just(1e-12), -2.0f64..2.0],
        any::<bool>(),
    )
}

fn feature_ray_case(gs: &[Glyph], case: FeatureRay) -> Result<(), TestCaseError> {
    let (gi, pick, kind, angle, wsel, dz, nonzero) = case;
    let glyph = &gs[gi % gs.len()];
    let (p, (dx, dy)) = special(glyph, pick, kind, angle);
    let w = match wsel {
        0 => 0.0,
        1 => 1.0,
        2 => 0.5,
        3 => 1e-300,
        4 => 1.0 - 1e-16,
        _ => 0.37,
    };
    let ray = Ray::new(DVec3::new(p.x, p.y, w), DVec3::new(dx, dy, dz));
    prop_assume!(ray.dir != DVec3::ZERO);
    let fill = if nonzero {
        FillRule::NonZero
    } else {
        FillRule::EvenOdd
    };
    check(glyph, fill, ray)
}

/// Rays along the extrusion through a vertex: a glyph, a vertex, up or down.
type ParallelRay = (usize, usize, bool);

fn parallel_rays() -> impl Strategy<Value = ParallelRay> {
    (0usize..10_000, 0usize..1000, any::<bool>())
}

fn parallel_ray_case(gs: &[Glyph], (gi, pick, up): ParallelRay) -> Result<(), TestCaseError> {
    let glyph = &gs[gi % gs.len()];
    let (p, _) = special(glyph, pick, 0, 0.0);
    let dz = if up { 1.0 } else { -1.0 };
    let ray = Ray::new(DVec3::new(p.x, p.y, 0.5), DVec3::new(0.0, 0.0, dz));
    check(glyph, FillRule::EvenOdd, ray)
}

/// Runs 3000 cases of `strategy` (after the seeds saved in `degenerate.proptest-regressions`),
/// panicking with the smallest failing case.
fn run_cases<S: Strategy>(strategy: S, case: impl Fn(S::Value) -> Result<(), TestCaseError>) {
    let config = ProptestConfig {
        cases: 3000,
        source_file: Some(file!()),
        ..ProptestConfig::default()
    };
    let mut runner = TestRunner::new(config);
    if let Err(e) = runner.run(&strategy, case) {
        panic!("{e}\n{runner}");
    }
}

#[test]
fn degenerate_rays_through_outline_features() {
    let gs = glyphs(committed_fonts());
    run_cases(feature_rays(), |c| feature_ray_case(&gs, c));
}

#[test]
fn degenerate_rays_through_outline_features_legacy_fonts() {
    let fonts = legacy_fonts("degenerate_rays_through_outline_features_legacy_fonts");
    if !fonts.is_empty() {
        let gs = glyphs(fonts);
        run_cases(feature_rays(), |c| feature_ray_case(&gs, c));
    }
}

#[test]
fn rays_parallel_to_extrusion_through_vertices() {
    let gs = glyphs(committed_fonts());
    run_cases(parallel_rays(), |c| parallel_ray_case(&gs, c));
}

#[test]
fn rays_parallel_to_extrusion_through_vertices_legacy_fonts() {
    let fonts = legacy_fonts("rays_parallel_to_extrusion_through_vertices_legacy_fonts");
    if !fonts.is_empty() {
        let gs = glyphs(fonts);
        run_cases(parallel_rays(), |c| parallel_ray_case(&gs, c));
    }
}
