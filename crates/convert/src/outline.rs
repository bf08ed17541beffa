//! Collects a glyph outline from a font library's path callbacks (font units) and turns it into
//! closed `.ppf` contours (em units).
//!
//! Exactness rules, in the order they are applied when a contour is finished:
//! 1. a quadratic `p0 q p3` becomes the cubic `p0, p0 + 2/3 (q - p0), p3 + 2/3 (q - p3), p3`,
//!    which is the *same* curve (degree elevation is exact); each control point is computed as
//!    `(p + 2 q) / (3 upem)` so it is rounded once;
//! 2. a contour whose last point differs from its first is closed by a straight line (both
//!    TrueType and PostScript close contours that way), and one whose last point equals its first
//!    needs nothing: the `.ppf` record list closes by construction, so no duplicate closing
//!    point is ever stored;
//! 3. zero-length segments (a line, or a curve whose points all coincide) are dropped; they
//!    change neither area nor shape. A contour with nothing left (a lone point: TrueType uses
//!    them as anchors) is dropped too;
//! 4. a curve whose control points lie exactly on its chord, between its ends (fonts have many
//!    such "straight curves"), is written as the line `l` it is: it covers the same points, and
//!    the signed area of any path along a straight line depends only on its end points, so
//!    area and bounding box are unchanged. The test is exact (font units, no tolerance).

use kurbo::Point;
use prismtext_ppf::{Contour, Element};

/// One drawing command's geometry after the current point, font units.
#[derive(Clone, Copy, Debug)]
enum Seg {
    Line(Point),
    Quad(Point, Point),
    Cubic(Point, Point, Point),
}

impl Seg {
    fn end(&self) -> Point {
        match *self {
            Seg::Line(p) | Seg::Quad(_, p) | Seg::Cubic(_, _, p) => p,
        }
    }
}

#[derive(Clone, Debug)]
struct RawContour {
    start: Point,
    segs: Vec<Seg>,
}

/// What cleaning changed in one glyph (counts are summed into the report).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Cleanup {
    /// Zero-length segments dropped.
    pub zero_length_segments: usize,
    /// Contours dropped because nothing but a point was left.
    pub degenerate_contours: usize,
    /// Curves whose control points lie on their chord, written as lines.
    pub straight_curves: usize,
    /// Contours closed with an added straight line because their last point differed from the
    /// first (the implicit closing segment of the source format made explicit).
    pub closing_lines_added: usize,
}

impl std::ops::AddAssign for Cleanup {
    fn add_assign(&mut self, o: Cleanup) {
        self.zero_length_segments += o.zero_length_segments;
        self.degenerate_contours += o.degenerate_contours;
        self.closing_lines_added += o.closing_lines_added;
        self.straight_curves += o.straight_curves;
    }
}

/// Receives path callbacks in font units; [`OutlineCollector::finish`] yields em contours.
#[derive(Debug, Default)]
pub struct OutlineCollector {
    done: Vec<RawContour>,
    current: Option<RawContour>,
    /// Set when a drawing command arrived before any move: the source is malformed.
    pub(crate) drew_without_move: bool,
    /// Set when a coordinate was NaN or infinite.
    pub(crate) non_finite: bool,
}

impl OutlineCollector {
    /// An empty collector.
    pub fn new() -> Self {
        Self::default()
    }

    /// Clears everything for reuse (keeps allocations).
    pub fn clear(&mut self) {
        self.done.clear();
        self.current = None;
        self.drew_without_move = false;
        self.non_finite = false;
    }

    /// Whether any command was received.
    pub fn is_empty(&self) -> bool {
        self.done.is_empty() && self.current.is_none()
    }

    fn pt(&mut self, x: f64, y: f64) -> Point {
        if !x.is_finite() || !y.is_finite() {
            self.non_finite = true;
        }
        Point::new(x, y)
    }

    fn push(&mut self, seg: Seg) {
        if self.current.is_none() {
            self.drew_without_move = true;
            self.current = Some(RawContour {
                start: Point::ZERO,
                segs: Vec::new(),
            });
        }
        if let Some(c) = self.current.as_mut() {
            c.segs.push(seg);
        }
    }

    /// Starts a new contour at (x, y), finishing the open one.
    pub fn move_to(&mut self, x: f64, y: f64) {
        self.close();
        let start = self.pt(x, y);
        self.current = Some(RawContour {
            start,
            segs: Vec::new(),
        });
    }

    /// A straight segment to (x, y).
    pub fn line_to(&mut self, x: f64, y: f64) {
        let p = self.pt(x, y);
        self.push(Seg::Line(p));
    }

    /// A quadratic Bézier with control (cx, cy) to (x, y).
    pub fn quad_to(&mut self, cx: f64, cy: f64, x: f64, y: f64) {
        let q = self.pt(cx, cy);
        let p = self.pt(x, y);
        self.push(Seg::Quad(q, p));
    }

    /// A cubic Bézier with controls (c1x, c1y), (c2x, c2y) to (x, y).
    pub fn curve_to(&mut self, c1x: f64, c1y: f64, c2x: f64, c2y: f64, x: f64, y: f64) {
        let c1 = self.pt(c1x, c1y);
        let c2 = self.pt(c2x, c2y);
        let p = self.pt(x, y);
        self.push(Seg::Cubic(c1, c2, p));
    }

    /// Ends the open contour (a no-op when none is open).
    pub fn close(&mut self) {
        if let Some(c) = self.current.take() {
            self.done.push(c);
        }
    }

    /// Finishes the outline: closed contours in em units (coordinates divided by `upem`).
    pub fn finish(&mut self, upem: f64) -> (Vec<Contour>, Cleanup) {
        self.close();
        let mut cleanup = Cleanup::default();
        let mut out = Vec::with_capacity(self.done.len());
        for raw in self.done.drain(..) {
            let mut segs = raw.segs;
            let last_end = segs.last().map_or(raw.start, Seg::end);
            if last_end != raw.start {
                segs.push(Seg::Line(raw.start));
                cleanup.closing_lines_added += 1;
            }
            let em = |p: Point| Point::new(p.x / upem, p.y / upem);
            let third = |p: Point, q: Point| {
                let d = 3.0 * upem;
                Point::new((p.x + 2.0 * q.x) / d, (p.y + 2.0 * q.y) / d)
            };
            let mut elements = Vec::with_capacity(segs.len());
            let mut p0 = raw.start;
            for seg in segs {
                let zero = match seg {
                    Seg::Line(p) => p == p0,
                    Seg::Quad(q, p) => q == p0 && p == p0,
                    Seg::Cubic(c1, c2, p) => c1 == p0 && c2 == p0 && p == p0,
                };
                if zero {
                    cleanup.zero_length_segments += 1;
                    continue;
                }
                let straight = match seg {
                    Seg::Line(_) => false,
                    Seg::Quad(q, p) => on_chord(p0, q, p),
                    Seg::Cubic(c1, c2, p) => on_chord(p0, c1, p) && on_chord(p0, c2, p),
                };
                if straight {
                    cleanup.straight_curves += 1;
                }
                elements.push(match seg {
                    _ if straight => Element::Line { start: em(p0) },
                    Seg::Line(_) => Element::Line { start: em(p0) },
                    Seg::Quad(q, p3) => Element::Cubic {
                        start: em(p0),
                        c1: third(p0, q),
                        c2: third(p3, q),
                    },
                    Seg::Cubic(c1, c2, _) => Element::Cubic {
                        start: em(p0),
                        c1: em(c1),
                        c2: em(c2),
                    },
                });
                p0 = seg.end();
            }
            if elements.is_empty() {
                cleanup.degenerate_contours += 1;
            } else {
                out.push(Contour::new(elements));
            }
        }
        (out, cleanup)
    }
}

/// Whether `c` lies exactly on the segment `a`-`b` (within its span), for distinct `a`, `b`.
fn on_chord(a: Point, c: Point, b: Point) -> bool {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let (cx, cy) = (c.x - a.x, c.y - a.y);
    if dx == 0.0 && dy == 0.0 {
        return false;
    }
    // Font coordinates are integers or short binary fractions, so these products are exact.
    let cross = dx * cy - dy * cx;
    let dot = dx * cx + dy * cy;
    cross == 0.0 && dot >= 0.0 && dot <= dx * dx + dy * dy
}

#[cfg(test)]
mod tests {
    use super::*;
    use kurbo::{ParamCurve, QuadBez};

    #[test]
    fn quadratic_elevation_is_the_same_curve() {
        let mut c = OutlineCollector::new();
        c.move_to(0.0, 0.0);
        c.quad_to(500.0, 1000.0, 1000.0, 0.0);
        c.close();
        let (contours, cleanup) = c.finish(1000.0);
        assert_eq!(cleanup.closing_lines_added, 1);
        let seg = contours[0].segments().next().unwrap();
        let quad = QuadBez::new((0.0, 0.0), (0.5, 1.0), (1.0, 0.0));
        let prismtext_ppf::Segment::Cubic(cubic) = seg else {
            panic!("expected a cubic")
        };
        for i in 0..=100 {
            let t = i as f64 / 100.0;
            assert!((cubic.eval(t) - quad.eval(t)).hypot() < 1e-15);
        }
        // Area of the parabolic segment closed by its chord: 2/3 * base * height/2... exactly
        // 2/3 * 1 * 0.5 = 1/3 (clockwise here, so negative).
        assert!((contours[0].signed_area() + 1.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn zero_length_and_duplicate_closing_points_go() {
        let mut c = OutlineCollector::new();
        c.move_to(0.0, 0.0);
        c.line_to(0.0, 0.0);
        c.line_to(10.0, 0.0);
        c.curve_to(10.0, 0.0, 10.0, 0.0, 10.0, 0.0);
        c.line_to(10.0, 10.0);
        c.line_to(0.0, 0.0);
        c.close();
        c.move_to(5.0, 5.0);
        c.close();
        let (contours, cleanup) = c.finish(10.0);
        assert_eq!(contours.len(), 1);
        assert_eq!(contours[0].elements.len(), 3);
        assert_eq!(
            cleanup,
            Cleanup {
                zero_length_segments: 2,
                degenerate_contours: 1,
                closing_lines_added: 0,
                straight_curves: 0,
            }
        );
        assert!((contours[0].signed_area() - 0.5).abs() < 1e-15);
    }

    #[test]
    fn straight_curves_become_lines_with_the_same_area() {
        let mut c = OutlineCollector::new();
        c.move_to(0.0, 0.0);
        c.quad_to(5.0, 0.0, 10.0, 0.0); // straight: control on the chord
        c.curve_to(10.0, 3.0, 10.0, 7.0, 10.0, 10.0); // straight
        c.quad_to(12.0, 12.0, 0.0, 10.0); // a real curve
        c.quad_to(0.0, 12.0, 0.0, 5.0); // control beyond the chord: overshoots, stays a curve
        c.close();
        let (contours, cleanup) = c.finish(10.0);
        assert_eq!(cleanup.straight_curves, 2);
        let letters: String = contours[0].elements.iter().map(|e| e.letter()).collect();
        assert_eq!(letters, "llccl");
    }

    #[test]
    fn drawing_before_move_is_flagged() {
        let mut c = OutlineCollector::new();
        c.line_to(1.0, 1.0);
        assert!(c.drew_without_move);
        c.clear();
        c.move_to(f64::NAN, 0.0);
        assert!(c.non_finite);
    }
}
