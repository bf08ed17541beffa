//! Hand-checkable cases: a box and a ring, whose crossings follow from elementary geometry.

mod common;

use common::*;
use prismtext_ppf::FillRule;
use prismtext_prism::{reference, DVec3, HitPart, PreparedFigure, Ray};

#[test]
fn head_on_ray_through_box() {
    let inst = instance(
        &square_glyph(),
        FillRule::EvenOdd,
        simple_placement(2.0, 3.0),
    );
    let ray = Ray::new(DVec3::new(1.0, 1.0, -1.0), DVec3::Z);
    let mut hits = Vec::new();
    inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut hits);
    assert_eq!(hits.len(), 2);
    assert_eq!(hits[0].part, HitPart::BaseCap);
    assert!(hits[0].entering);
    assert!((hits[0].t - 1.0).abs() < 1e-15);
    assert_eq!(hits[1].part, HitPart::TopCap);
    assert!(!hits[1].entering);
    assert!((hits[1].t - 4.0).abs() < 1e-15);
    assert_eq!(inst.normal(&ray, &hits[0]), DVec3::NEG_Z);
    assert_eq!(inst.normal(&ray, &hits[1]), DVec3::Z);
}

#[test]
fn side_ray_through_box_and_from_inside() {
    let inst = instance(
        &square_glyph(),
        FillRule::EvenOdd,
        simple_placement(2.0, 3.0),
    );
    let ray = Ray::new(DVec3::new(-1.0, 0.5, 1.5), DVec3::X);
    let h = inst.intersect(&ray, 0.0, f64::INFINITY).expect("hit");
    assert!((h.t - 1.0).abs() < 1e-15 && h.entering);
    assert!(matches!(h.part, HitPart::Side { .. }));
    let n = inst.normal(&ray, &h);
    assert!((n - DVec3::NEG_X).length() < 1e-15);
    // From inside: the first hit leaves.
    let inside = Ray::new(DVec3::new(1.0, 0.5, 1.5), DVec3::X);
    let h = inst.intersect(&inside, 0.0, f64::INFINITY).expect("hit");
    assert!(!h.entering && (h.t - 1.0).abs() < 1e-15);
    assert!(inst.contains(DVec3::new(1.0, 0.5, 1.5)));
    assert!(!inst.contains(DVec3::new(1.0, 0.5, 3.5)));
    let b = inst.bounds();
    assert!(
        (b.min - DVec3::ZERO).length() < 1e-12
            && (b.max - DVec3::new(2.0, 2.0, 3.0)).length() < 1e-12
    );
}

#[test]
fn ring_even_odd_counter_is_empty() {
    let inst = instance(&ring_glyph(), FillRule::EvenOdd, simple_placement(1.0, 1.0));
    // Along x through the centre at mid depth: enters at 0, leaves at 0.25, enters 0.75, leaves 1.
    let ray = Ray::new(DVec3::new(-1.0, 0.5, 0.5), DVec3::X);
    let mut hits = Vec::new();
    inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut hits);
    let ts: Vec<f64> = hits.iter().map(|h| h.t).collect();
    assert_eq!(hits.len(), 4, "{ts:?}");
    for (h, (t, e)) in hits
        .iter()
        .zip([(1.0, true), (1.25, false), (1.75, true), (2.0, false)])
    {
        assert!((h.t - t).abs() < 1e-12, "{ts:?}");
        assert_eq!(h.entering, e);
    }
    assert!(!reference::contains_2d(
        inst.figure(),
        kurbo::Point::new(0.5, 0.5)
    ));
    assert!(inst.figure().contains_2d(kurbo::Point::new(0.1, 0.5)));
}

#[test]
fn bad_rays_do_not_panic() {
    let inst = instance(&ring_glyph(), FillRule::NonZero, simple_placement(1.0, 1.0));
    for ray in [
        Ray::new(DVec3::new(f64::NAN, 0.5, 0.5), DVec3::X),
        Ray::new(
            DVec3::new(0.5, 0.5, 0.5),
            DVec3::new(f64::INFINITY, 0.0, 0.0),
        ),
        Ray::new(DVec3::new(0.5, 0.5, 0.5), DVec3::ZERO),
        Ray::new(
            DVec3::new(1e308, -1e308, 0.5),
            DVec3::new(-1e308, 1e308, 0.0),
        ),
    ] {
        let mut v = Vec::new();
        inst.intersect_all(&ray, f64::NEG_INFINITY, f64::INFINITY, &mut v);
        let _ = inst.intersect(&ray, 0.0, f64::INFINITY);
        let _ = prismtext_prism::reference::intersect(&inst, &ray, 0.0, 1.0);
    }
    assert!(!inst.contains(DVec3::new(f64::NAN, 0.0, 0.0)));
}

#[test]
fn bad_placements_and_figures_are_errors() {
    use prismtext_prism::{Error, Placement, PreparedFigure};
    let p = Placement::from_text(DVec3::ZERO, DVec3::X, DVec3::X, DVec3::Z, 1.0, 1.0, 1.0);
    assert!(matches!(p, Err(Error::DependentAxes { .. })));
    let p = Placement::from_text(DVec3::ZERO, DVec3::ZERO, DVec3::Y, DVec3::Z, 1.0, 1.0, 1.0);
    assert!(matches!(p, Err(Error::ZeroDirection { .. })));
    let p = Placement::from_text(
        DVec3::ZERO,
        DVec3::X,
        DVec3::Y,
        DVec3::Z,
        f64::NAN,
        1.0,
        1.0,
    );
    assert!(matches!(p, Err(Error::NonFinitePlacement { .. })));
    let p = Placement::from_text(DVec3::ZERO, DVec3::X, DVec3::Y, DVec3::Z, 1.0, 1.0, 0.0);
    assert!(matches!(p, Err(Error::DependentAxes { .. })));
    let mut g = square_glyph();
    g.contours[0].elements[1] = prismtext_ppf::Element::Line {
        start: kurbo::Point::new(f64::INFINITY, 0.0),
    };
    assert!(matches!(
        PreparedFigure::new(&g, FillRule::EvenOdd),
        Err(Error::NonFiniteFigure {
            contour: 0,
            element: 1
        })
    ));
    // An empty glyph is an empty figure with no surface.
    let empty = PreparedFigure::new(
        &prismtext_ppf::Glyph::new("space", vec![]),
        FillRule::EvenOdd,
    )
    .unwrap();
    assert!(empty.is_empty());
    let inst =
        prismtext_prism::PrismInstance::new(std::sync::Arc::new(empty), simple_placement(1.0, 1.0))
            .unwrap();
    assert!(inst.bounds().is_empty());
    assert!(inst
        .intersect(
            &Ray::new(DVec3::new(0.5, 0.5, -1.0), DVec3::Z),
            0.0,
            f64::INFINITY
        )
        .is_none());
}

#[test]
fn shared_types_are_thread_safe_and_small() {
    fn assert_send_sync<T: Send + Sync>() {}
    assert_send_sync::<prismtext_prism::PreparedFigure>();
    assert_send_sync::<prismtext_prism::PrismInstance>();
    assert!(std::mem::size_of::<prismtext_prism::PrismInstance>() <= 128);
}

/// The same crossings, up to rounding: entering and leaving alike, on the same parts (side
/// parameters within 1e-6), at `t` within 1e-6 (relative above 1) once `b`'s are shifted by
/// `t_shift`.
fn assert_same_crossings(
    a: &[prismtext_prism::Hit],
    b: &[prismtext_prism::Hit],
    t_shift: f64,
    what: &str,
) {
    assert_eq!(a.len(), b.len(), "{what}: {a:?} vs {b:?}");
    for (x, y) in a.iter().zip(b) {
        assert_eq!(x.entering, y.entering, "{what}: {x:?} vs {y:?}");
        match (x.part, y.part) {
            (
                HitPart::Side {
                    contour: c0,
                    element: e0,
                    param: p0,
                },
                HitPart::Side {
                    contour: c1,
                    element: e1,
                    param: p1,
                },
            ) => assert!(
                c0 == c1 && e0 == e1 && (p0 - p1).abs() < 1e-6,
                "{what}: {x:?} vs {y:?}"
            ),
            (p, q) => assert_eq!(p, q, "{what}"),
        }
        assert!(
            ((y.t - t_shift) - x.t).abs() < 1e-6 * (1.0 + x.t.abs()),
            "{what}: {x:?} vs {y:?}"
        );
    }
}

/// Rays from far away (beyond the line-space bins' reach, so the stretch comes from the runs)
/// hit the ring where the same rays started nearby do, entering and leaving alike.
#[test]
fn rays_from_far_away_agree_with_the_same_rays_from_nearby() {
    let inst = instance(&ring_glyph(), FillRule::EvenOdd, oblique_placement());
    let b = inst.bounds();
    let mut rng = Rng(77);
    let (mut far_runs, mut near_bins) = (0, 0);
    for _ in 0..2000 {
        let target = rng.point_in(&b);
        let dir = rng.unit();
        let near = Ray::new(target - dir * 3.0, dir);
        let far = Ray::new(target - dir * 3.0e6, dir);
        let mut s_near = prismtext_prism::FastStats::default();
        let mut s_far = prismtext_prism::FastStats::default();
        let (mut h_near, mut h_far) = (Vec::new(), Vec::new());
        inst.intersect_all_with_stats(&near, 0.0, f64::INFINITY, &mut h_near, &mut s_near);
        inst.intersect_all_with_stats(&far, 0.0, f64::INFINITY, &mut h_far, &mut s_far);
        far_runs += s_far.stretches_by_runs;
        near_bins += s_near.stretches_by_bins;
        // The far ray's t is 3e6 - 3 larger; its rounding is about 1e-9 there.
        assert_same_crossings(&h_near, &h_far, 3.0e6 - 3.0, &format!("{near:?}"));
    }
    assert!(far_runs > 100 && near_bins > 100, "{far_runs} {near_bins}");
}

/// The ring with its em coordinates scaled by `s` and shifted by `shift` em.
fn ring_scaled(s: f64, shift: f64) -> prismtext_ppf::Glyph {
    use prismtext_ppf::{Contour, Element, Glyph};
    let map = |p: kurbo::Point| kurbo::Point::new(p.x * s + shift, p.y * s + shift);
    let g = ring_glyph();
    let contours = g
        .contours
        .iter()
        .map(|c| {
            Contour::new(
                c.elements
                    .iter()
                    .map(|e| match *e {
                        Element::Line { start } => Element::Line { start: map(start) },
                        Element::Cubic { start, c1, c2 } => Element::Cubic {
                            start: map(start),
                            c1: map(c1),
                            c2: map(c2),
                        },
                    })
                    .collect(),
            )
        })
        .collect();
    Glyph::new("ring-scaled", contours)
}

/// Outlines whose em coordinates are tiny, huge or far from their origin, placed so that the
/// world solid is the same: the same crossings (the grid, the bins and the runs all work in
/// units relative to the figure). Beyond the supported range preparing is an error.
#[test]
fn outlines_at_extreme_em_scales_give_the_same_crossings() {
    for (s, shift) in [(1e-150, 0.0), (1e150, 0.0), (1.0, 1e31)] {
        let err = PreparedFigure::new(&ring_scaled(s, shift), FillRule::EvenOdd).unwrap_err();
        assert!(
            matches!(err, prismtext_prism::Error::FigureOutOfRange { .. }),
            "{err}"
        );
    }
    let base = instance(&ring_glyph(), FillRule::EvenOdd, oblique_placement());
    let b = base.bounds();
    for (s, shift) in [
        (1e-29, 0.0),
        (1e-25, 0.0),
        (1e25, 0.0),
        (1e29, 0.0),
        (1.0, 1e6),
        (1e-3, -3e4),
    ] {
        let p = oblique_placement();
        // world = origin + u x + v y + w z with u = s u' + shift: undo it in the placement.
        let placement = prismtext_prism::Placement {
            origin: p.origin - (p.x_axis + p.y_axis) * (shift / s),
            x_axis: p.x_axis / s,
            y_axis: p.y_axis / s,
            z_axis: p.z_axis,
        };
        let inst = instance(&ring_scaled(s, shift), FillRule::EvenOdd, placement);
        let mut rng = Rng(5);
        for _ in 0..500 {
            let target = rng.point_in(&b);
            let dir = rng.unit();
            let ray = Ray::new(target - dir * 3.0, dir);
            let (mut h0, mut h1) = (Vec::new(), Vec::new());
            base.intersect_all(&ray, 0.0, f64::INFINITY, &mut h0);
            inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut h1);
            assert_same_crossings(&h0, &h1, 0.0, &format!("s = {s}, shift = {shift}"));
        }
    }
}
