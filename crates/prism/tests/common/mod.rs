//! Shared helpers for the integration tests.
#![allow(dead_code)]

pub mod oracle;

use std::sync::Arc;

use kurbo::Point;
use prismtext_ppf::{Contour, Element, FillRule, Font, Glyph};
use prismtext_prism::{DVec3, Placement, PreparedFigure, PrismInstance};

/// A font the tests run on: its file name (for messages), its glyphs (all, or a subset) and
/// its own fill rule.
pub struct TestFont {
    pub name: String,
    pub glyphs: Vec<Glyph>,
    pub fill: FillRule,
}

impl TestFont {
    fn new(path: &std::path::Path, glyph_step: usize) -> Self {
        let font =
            prismtext_ppf::read_ppf(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        TestFont {
            name,
            glyphs: font.glyphs.into_iter().step_by(glyph_step).collect(),
            fill: font.info.fill_rule,
        }
    }
}

/// The committed fonts the correctness tests run on, as many glyphs as the three legacy fonts
/// hold together (about 640): every glyph of a Type 1 font (NimbusRoman) and of a CFF font with
/// intricate outlines (Musica), and a TrueType font (every fourth glyph of DejaVuSerif), all
/// non-zero with overlapping contours.
pub fn committed_fonts() -> Vec<TestFont> {
    [
        ("NimbusRoman-Regular.ppf", 1),
        ("Musica.ppf", 1),
        ("DejaVuSerif.ppf", 4),
    ]
    .iter()
    .map(|&(file, step)| {
        TestFont::new(
            &prismtext_testkit::repo_path(&format!("fonts/{file}")),
            step,
        )
    })
    .collect()
}

/// The legacy RTrace fonts the tests run on ([`LEGACY_FONTS`], even-odd), every glyph; none
/// (after a visible skip, or a failure under `PRISMTEXT_REQUIRE_SHARED=1`) without `../shared`.
pub fn legacy_fonts(what: &str) -> Vec<TestFont> {
    let Some(dir) = prismtext_testkit::shared_path("rtrace/fonts", what) else {
        return Vec::new();
    };
    LEGACY_FONTS
        .iter()
        .map(|file| TestFont::new(&dir.join(file), 1))
        .collect()
}

/// Loads a committed font (`fonts/`, converted TrueType: clockwise outlines, winding -1
/// inside, non-zero fill).
pub fn shipped_font(name: &str) -> Font {
    let path = prismtext_testkit::repo_path(&format!("fonts/{name}"));
    prismtext_ppf::read_ppf(&path).expect("shipped font parses")
}

/// The number of glyphs of `fonts`.
pub fn glyph_count(fonts: &[TestFont]) -> usize {
    fonts.iter().map(|f| f.glyphs.len()).sum()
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

/// The legacy fonts of `../shared/rtrace/fonts` the tests run on.
pub const LEGACY_FONTS: [&str; 3] = ["aardvark.ppf", "avalon.ppf", "cupertin.ppf"];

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
