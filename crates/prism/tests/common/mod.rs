//! Shared helpers for the integration tests.
#![allow(dead_code)]

pub mod oracle;

use std::sync::Arc;

use kurbo::Point;
use prismtext_ppf::{Contour, Element, FillRule, Font, Glyph};
use prismtext_prism::{DVec3, Placement, PreparedFigure, PrismInstance};

/// Path of a legacy font in the shared folder.
pub fn shared_font_path(name: &str) -> std::path::PathBuf {
    std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/rtrace/fonts/"
    ))
    .join(name)
}

/// Loads a legacy font, or prints SKIPPED and returns None when the shared folder is absent.
pub fn legacy_font(name: &str) -> Option<Font> {
    let path = shared_font_path(name);
    let Ok(text) = std::fs::read_to_string(&path) else {
        println!("SKIPPED: {} not found", path.display());
        return None;
    };
    Some(prismtext_ppf::parse_ppf(&text).expect("legacy font parses"))
}

/// Loads a font shipped with the project (`fonts/`, converted TrueType: clockwise outlines,
/// winding -1 inside, non-zero fill).
pub fn shipped_font(name: &str) -> Font {
    let path =
        std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../fonts/")).join(name);
    prismtext_ppf::read_ppf(&path).expect("shipped font parses")
}

/// A polygon contour.
pub fn poly(points: &[(f64, f64)]) -> Contour {
    Contour::new(
        points
            .iter()
            .map(|&(x, y)| Element::Line {
                start: Point::new(x, y),
            })
            .collect(),
    )
}

/// The unit square [0,1]².
pub fn square_glyph() -> Glyph {
    Glyph::new(
        "sq",
        vec![poly(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])],
    )
}

/// A ring: a circle-ish outer cubic contour and an inner one (counter), for even-odd tests.
pub fn ring_glyph() -> Glyph {
    let circle = |cx: f64, cy: f64, r: f64, ccw: bool| {
        let k = 0.552_284_749_831 * r;
        let mut pts = vec![
            // (start, c1, c2) for four quarter arcs, counter-clockwise from (cx + r, cy).
            ((cx + r, cy), (cx + r, cy + k), (cx + k, cy + r)),
            ((cx, cy + r), (cx - k, cy + r), (cx - r, cy + k)),
            ((cx - r, cy), (cx - r, cy - k), (cx - k, cy - r)),
            ((cx, cy - r), (cx + k, cy - r), (cx + r, cy - k)),
        ];
        if !ccw {
            // Reverse: each arc from its end to its start with swapped controls.
            let ends: Vec<(f64, f64)> = (0..4).map(|i| pts[(i + 1) % 4].0).collect();
            pts = (0..4)
                .rev()
                .map(|i| (ends[i], pts[i].2, pts[i].1))
                .collect();
        }
        Contour::new(
            pts.into_iter()
                .map(|(s, a, b)| Element::Cubic {
                    start: Point::new(s.0, s.1),
                    c1: Point::new(a.0, a.1),
                    c2: Point::new(b.0, b.1),
                })
                .collect(),
        )
    };
    Glyph::new(
        "ring",
        vec![circle(0.5, 0.5, 0.5, true), circle(0.5, 0.5, 0.25, false)],
    )
}

/// An axis-aligned placement: scale s em -> world, depth along +z.
pub fn simple_placement(s: f64, depth: f64) -> Placement {
    Placement {
        origin: DVec3::ZERO,
        x_axis: DVec3::X * s,
        y_axis: DVec3::Y * s,
        z_axis: DVec3::Z * depth,
    }
}

/// A sheared, oblique, rotated placement.
pub fn oblique_placement() -> Placement {
    Placement {
        origin: DVec3::new(0.3, -1.2, 2.5),
        x_axis: DVec3::new(1.7, 0.4, -0.2),
        y_axis: DVec3::new(0.5, 1.9, 0.3),
        z_axis: DVec3::new(0.6, -0.5, 0.8),
    }
}

/// Instance of a glyph.
pub fn instance(g: &Glyph, fill: FillRule, p: Placement) -> PrismInstance {
    let fig = Arc::new(PreparedFigure::new(g, fill).expect("figure"));
    PrismInstance::new(fig, p).expect("instance")
}

/// A small deterministic generator (SplitMix64), so tests need no extra dependency.
pub struct Rng(pub u64);

impl Rng {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.f64()
    }

    /// Uniform in a box.
    pub fn point_in(&mut self, b: &prismtext_prism::Aabb) -> DVec3 {
        b.min + (b.max - b.min) * DVec3::new(self.f64(), self.f64(), self.f64())
    }

    /// Uniform unit vector.
    pub fn unit(&mut self) -> DVec3 {
        loop {
            let v = DVec3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            let l = v.length();
            if l > 0.1 && l <= 1.0 {
                return v / l;
            }
        }
    }
}

/// Legacy fonts used by the tests (any that exist).
pub const TEST_FONTS: [&str; 3] = ["aardvark.ppf", "avalon.ppf", "cupertin.ppf"];

/// Checks that hits alternate enter/leave and pair up (first enters, last leaves), in
/// increasing t. Returns a description of the first violation.
pub fn watertight(hits: &[prismtext_prism::Hit]) -> Result<(), String> {
    if hits.len() % 2 != 0 {
        return Err(format!("odd number of crossings: {hits:?}"));
    }
    for (i, h) in hits.iter().enumerate() {
        if h.entering != (i % 2 == 0) {
            return Err(format!("crossing {i} breaks alternation: {hits:?}"));
        }
        if i > 0 && hits[i - 1].t > h.t {
            return Err(format!("not sorted: {hits:?}"));
        }
    }
    Ok(())
}
