//! Text seen head-on: the rendered mask (text or background) at every pixel centre must equal
//! the exact point-in-glyph answer there, except within a thin band around the outline where
//! the side walls can be seen or rounding decides.
//!
//! The oracle is independent of the prism core: each contour is flattened into a fine polyline
//! (error bound computed from the control polygon) and the crossing number / winding number of
//! the polyline decides. PreparedFigure::contains_2d is checked against it too.

use std::sync::Arc;

use glam::DVec3;
use kurbo::{ParamCurve, Point};
use prismtext_ppf::{FillRule, Font, Glyph, Segment};
use prismtext_prism::{Placement, PreparedFigure, PrismInstance};
use prismtext_render::accel::Bvh;
use prismtext_render::integrator::{Integrator, TraceOptions, TraceState};
use prismtext_render::light::Falloff;
use prismtext_render::material::{Material, Rgb, Surface};
use prismtext_render::shape::{GlyphPrism, MaterialId, Shape};
use prismtext_render::texture::TextureTables;
use prismtext_render::{Camera, World};

/// A flattened outline: polylines and the flattening error bound, em.
struct Oracle {
    polys: Vec<Vec<Point>>,
    err: f64,
    rule: FillRule,
}

const STEPS: usize = 512;

impl Oracle {
    fn new(g: &Glyph, rule: FillRule) -> Self {
        let mut err: f64 = 0.0;
        let polys = g
            .contours
            .iter()
            .map(|c| {
                let mut pts = Vec::new();
                for s in c.segments() {
                    match s {
                        Segment::Line(l) => pts.push(l.p0),
                        Segment::Cubic(cb) => {
                            // |P''| <= 6 max |second differences|; chord error <= |P''| h² / 8.
                            let v = |p: Point| p.to_vec2();
                            let d1 = v(cb.p0) - v(cb.p1) * 2.0 + v(cb.p2);
                            let d2 = v(cb.p1) - v(cb.p2) * 2.0 + v(cb.p3);
                            let m = 6.0 * d1.hypot().max(d2.hypot());
                            let h = 1.0 / STEPS as f64;
                            err = err.max(m * h * h / 8.0);
                            for i in 0..STEPS {
                                pts.push(cb.eval(i as f64 * h));
                            }
                        }
                    }
                }
                pts
            })
            .collect();
        Oracle { polys, err, rule }
    }

    /// Winding number with the half-open rule.
    fn winding(&self, p: Point) -> i32 {
        let mut w = 0;
        for poly in &self.polys {
            let n = poly.len();
            for i in 0..n {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                if (a.y <= p.y) != (b.y <= p.y) {
                    let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
                    if x > p.x {
                        w += if b.y > a.y { 1 } else { -1 };
                    }
                }
            }
        }
        w
    }

    fn inside(&self, p: Point) -> bool {
        self.rule.is_inside(self.winding(p))
    }

    /// Distance from p to the polyline.
    fn distance(&self, p: Point) -> f64 {
        let mut d = f64::INFINITY;
        for poly in &self.polys {
            let n = poly.len();
            for i in 0..n {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                let ab = b - a;
                let t = ((p - a).dot(ab) / ab.hypot2().max(1e-300)).clamp(0.0, 1.0);
                d = d.min((a + ab * t - p).hypot());
            }
        }
        d
    }
}

/// Renders one glyph head-on into a `size`² picture and compares. Returns (checked pixels,
/// pixels in the outline band).
fn check_glyph(g: &Glyph, rule: FillRule, size: u32) -> (usize, usize) {
    let fig = Arc::new(PreparedFigure::new(g, rule).expect("figure"));
    let b = fig.bounds_2d();
    let scale = 1.0 / b.width().max(b.height());
    // Glyph (u, v) -> world (x, y) = (u - cx) * scale, front cap at z = 0, depth along -z.
    let (cx, cy) = ((b.x0 + b.x1) * 0.5, (b.y0 + b.y1) * 0.5);
    let depth = 0.02;
    let pl = Placement {
        origin: DVec3::new(-cx * scale, -cy * scale, 0.0),
        x_axis: DVec3::X * scale,
        y_axis: DVec3::Y * scale,
        z_axis: DVec3::NEG_Z * depth,
    };
    let inst = PrismInstance::new(fig.clone(), pl).expect("instance");
    let dist = 50.0;
    let half = (0.6f64 / dist).atan().to_degrees();
    let camera = Camera::new(
        DVec3::new(0.0, 0.0, dist),
        DVec3::ZERO,
        DVec3::Y,
        half,
        half,
    )
    .unwrap();
    let world = World {
        camera,
        background: Rgb::ZERO,
        ambient: Rgb::ONE,
        lights: Vec::new(),
        materials: vec![Material::plain(Surface::matte(Rgb::ONE), 1.0)],
        root: Bvh::new(vec![
            Box::new(GlyphPrism::new(inst, MaterialId(0))) as Box<dyn Shape>
        ]),
        falloff: Falloff::none(),
        surfaces: Vec::new(),
        texture_tables: TextureTables::rtrace(0),
    };
    // One ray through each pixel's centre, shaded by the integrator (the sampler's corner
    // rays would blur the mask).
    let integrator = Integrator::new(&world, TraceOptions::default(), 1.0);
    let mut st = TraceState::new(&world);
    let oracle = Oracle::new(g, rule);
    // A ray through a cap point outside the figure can still reach a side wall if the point is
    // within (lateral slope × depth) of the outline; plus flattening and rounding.
    let slope = 0.6 * std::f64::consts::SQRT_2 / dist;
    let band = (slope * depth + 1e-9) / scale + oracle.err + 1e-9;
    let (mut checked, mut in_band) = (0, 0);
    for y in 0..size {
        for x in 0..size {
            let ray = world.camera.ray(x as f64 + 0.5, y as f64 + 0.5, size, size);
            let t = -ray.origin.z / ray.dir.z;
            let p = ray.at(t);
            let q = Point::new(p.x / scale + cx, p.y / scale + cy);
            if oracle.distance(q) <= band {
                in_band += 1;
                continue;
            }
            let expected = oracle.inside(q);
            assert_eq!(
                fig.contains_2d(q),
                expected,
                "contains_2d disagrees with the oracle at {q:?} ({})",
                g.name
            );
            let drawn = integrator.trace_primary(&ray, 0, &mut st) != Rgb::ZERO;
            assert_eq!(
                drawn, expected,
                "pixel ({x}, {y}) of '{}': rendered {drawn}, exact {expected}",
                g.name
            );
            checked += 1;
        }
    }
    (checked, in_band)
}

/// The paper's 'D' (two contours: lines and cubics, one a single closed cubic).
const PAPER_D: &str = "/D\n2\n4\nl 0 0\nl 0 23\nc 8 23 25 21 23 0\nl 8 0\n1\nc 6 15 4 -6 23 17\n";

/// Two overlapping squares of the same orientation: a hole under even-odd, filled under
/// non-zero.
const OVERLAP: &str = "/sq\n2\n4\nl 0 0\nl 2 0\nl 2 2\nl 0 2\n4\nl 1 1\nl 3 1\nl 3 3\nl 1 3\n";

fn glyph(src: &str) -> Glyph {
    let f: Font = prismtext_ppf::parse_ppf(src).expect("fixture parses");
    f.glyphs[0].clone()
}

#[test]
fn paper_d_mask_is_exact_away_from_the_outline() {
    let (checked, band) = check_glyph(&glyph(PAPER_D), FillRule::EvenOdd, 160);
    assert!(checked > 20_000, "checked {checked}, band {band}");
}

#[test]
fn overlapping_contours_follow_the_fill_rule() {
    for rule in [FillRule::EvenOdd, FillRule::NonZero] {
        let (checked, _) = check_glyph(&glyph(OVERLAP), rule, 120);
        assert!(checked > 10_000);
    }
}

/// The mask check on the named glyphs of the font at `path` under its own fill rule: the
/// pixels checked, at least 50,000.
fn check_font_glyphs(path: &std::path::Path, names: &[&str]) {
    let font = prismtext_ppf::read_ppf(path).expect("font");
    let mut total = 0;
    for name in names {
        let g = font.glyph(name).expect("glyph");
        let (checked, band) = check_glyph(g, font.info.fill_rule, 128);
        println!("{name}: {checked} pixels checked, {band} in the outline band");
        total += checked;
    }
    prismtext_testkit::assert_checked(total, 50_000, "pixels");
}

/// Four glyphs (their outlines have more elements than the legacy font's, which the oracle's
/// cost follows).
#[test]
fn committed_font_glyphs_mask_is_exact() {
    check_font_glyphs(
        &prismtext_testkit::repo_path("fonts/NimbusRoman-Regular.ppf"),
        &["at", "A", "g", "B"],
    );
}

#[test]
fn legacy_font_glyphs_mask_is_exact() {
    let Some(path) = prismtext_testkit::shared_path(
        "rtrace/fonts/avalon.ppf",
        "legacy_font_glyphs_mask_is_exact",
    ) else {
        return;
    };
    check_font_glyphs(&path, &["at", "A", "g", "B", "ampersand", "percent"]);
}
