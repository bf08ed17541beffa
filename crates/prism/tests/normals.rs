//! Test 5: normals are unit length, side normals are perpendicular to the extrusion and to the
//! curve's tangent, caps' normals to both glyph axes; all point out of the solid (a step along
//! the normal leaves it, a step against it enters), consistently with enter/leave — also for
//! sheared and oblique instances.

mod common;

use std::sync::Arc;

use common::oracle::{winding, Oracle};
use common::*;
use kurbo::{ParamCurve, Point};
use prismtext_ppf::Segment;
use prismtext_prism::{DVec3, HitPart, Placement, PreparedFigure, PrismInstance, Ray};
use prismtext_testkit::assert_checked;

fn placements() -> [Placement; 3] {
    [
        simple_placement(1.0, 0.3),
        oblique_placement(),
        Placement::from_text(
            DVec3::new(1.0, 2.0, 3.0),
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::new(0.0, 0.3, 1.0), // not perpendicular to the advance: shear
            DVec3::new(-1.0, 1.0, 0.4), // oblique extrusion
            2.0,
            1.5,
            0.6,
        )
        .unwrap(),
    ]
}

/// The checks on every third glyph of `fonts` (each with its own fill rule), at least
/// `min_normals` normals, most of them with certified outward steps.
fn check_normals(fonts: &[TestFont], min_normals: usize) {
    let mut rng = Rng(21);
    let mut checked = 0;
    let mut outward_checked = 0;
    for font in fonts {
        let fill = font.fill;
        for glyph in font.glyphs.iter().step_by(3) {
            let fig = Arc::new(PreparedFigure::new(glyph, fill).unwrap());
            for p in placements() {
                let inst = PrismInstance::new(fig.clone(), p).unwrap();
                let b = inst.bounds();
                if b.is_empty() {
                    continue;
                }
                let scale = (b.max - b.min).length();
                for _ in 0..6 {
                    let target =
                        b.min + (b.max - b.min) * DVec3::new(rng.f64(), rng.f64(), rng.f64());
                    let dir = rng.unit() * rng.range(0.3, 3.0);
                    let ray = Ray::new(target - dir * 4.0 * scale / dir.length(), dir);
                    let mut hits = Vec::new();
                    inst.intersect_all(&ray, 0.0, f64::INFINITY, &mut hits);
                    for h in &hits {
                        let n = inst.normal(&ray, h);
                        checked += 1;
                        assert!((n.length() - 1.0).abs() < 1e-12, "{n:?}");
                        let d = n.dot(ray.dir);
                        if d.abs() > 1e-9 * ray.dir.length() {
                            assert_eq!(d < 0.0, h.entering, "orientation {h:?} {n:?}");
                        }
                        match h.part {
                            HitPart::Side {
                                contour,
                                element,
                                param,
                            } => {
                                let perp = n.dot(p.z_axis) / p.z_axis.length();
                                assert!(
                                    perp.abs() < 1e-12,
                                    "side normal not perpendicular to the extrusion: {perp}"
                                );
                                // Perpendicular to the world tangent, by finite differences of the
                                // element itself (not the crate's tangent).
                                let seg = glyph.contours[contour as usize]
                                    .segments()
                                    .nth(element as usize)
                                    .unwrap();
                                let at = |s: f64| match seg {
                                    Segment::Line(l) => l.eval(s),
                                    Segment::Cubic(c) => c.eval(s),
                                };
                                let (s0, s1) = ((param - 1e-6).max(0.0), (param + 1e-6).min(1.0));
                                let (a, c) = (at(s0), at(s1));
                                let tw = p.x_axis * (c.x - a.x) + p.y_axis * (c.y - a.y);
                                if tw.length() > 1e-12 {
                                    let cos = n.dot(tw) / tw.length();
                                    assert!(
                                        cos.abs() < 1e-5,
                                        "side normal not perpendicular to the curve: {cos}"
                                    );
                                }
                            }
                            HitPart::BaseCap | HitPart::TopCap => {
                                assert!(n.dot(p.x_axis).abs() < 1e-12 * p.x_axis.length());
                                assert!(n.dot(p.y_axis).abs() < 1e-12 * p.y_axis.length());
                                // Outward: away from the other cap.
                                let sign = if h.part == HitPart::TopCap { 1.0 } else { -1.0 };
                                assert!(n.dot(p.z_axis) * sign > 0.0);
                            }
                        }
                        // A small step along the normal leaves the solid, against it enters,
                        // where the oracle can certify both points.
                        let x = ray.at(h.t);
                        let delta = 1e-6 * scale;
                        let (out, inn) = (x + n * delta, x - n * delta);
                        let decided = |q: DVec3| {
                            let l = inst.frame().point(q);
                            if (l.z.abs() < 1e-4 || (l.z - 1.0).abs() < 1e-4)
                                && matches!(h.part, HitPart::Side { .. })
                            {
                                return None;
                            }
                            match winding(glyph, Point::new(l.x, l.y), 1e-7) {
                                Oracle::Near => None,
                                Oracle::Winding(w) => {
                                    Some(fill.is_inside(w) && (0.0..=1.0).contains(&l.z))
                                }
                            }
                        };
                        if let (Some(o), Some(i)) = (decided(out), decided(inn)) {
                            outward_checked += 1;
                            assert!(!o && i, "normal not outward at {h:?}: outside point inside={o}, inside point inside={i}");
                        }
                    }
                }
            }
        }
    }
    println!("{checked} normals checked, {outward_checked} with certified outward steps");
    assert_checked(checked, min_normals, "normals");
    assert!(
        outward_checked * 2 > checked,
        "{outward_checked} of {checked} certified outward"
    );
}

#[test]
fn normals_are_unit_perpendicular_and_outward() {
    check_normals(&committed_fonts(), 5000);
}

#[test]
fn normals_are_unit_perpendicular_and_outward_legacy_fonts() {
    let fonts = legacy_fonts("normals_are_unit_perpendicular_and_outward_legacy_fonts");
    if !fonts.is_empty() {
        check_normals(&fonts, 5000);
    }
}
