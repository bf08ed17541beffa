//! Monotone pieces: every element split, once at load time, at the parameters where its x or y
//! derivative vanishes. A piece is monotone in x and in y, so its tight box is the box of its
//! two end points, and it crosses any axis-parallel line at most once.

use kurbo::{CubicBez, ParamCurve, Point};
use prismtext_ppf::Segment;

/// One monotone piece of an element (em units, glyph frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Piece {
    /// Bézier control points; a line piece has `p[1] == p[0]` and `p[2] == p[3]` (unused).
    pub p: [Point; 4],
    /// Element parameters of the piece's start and end (piece parameter s maps to
    /// `s0 + (s1 - s0) * s`).
    pub s0: f64,
    /// See `s0`.
    pub s1: f64,
    /// Contour index.
    pub contour: u32,
    /// Element index within the contour.
    pub element: u32,
    /// Whether this is a cubic (else a straight segment).
    pub cubic: bool,
    /// Largest distance of a control point from the chord, times √2 (the largest |e| of a query
    /// line) with a little margin: if both end values of `h` exceed it in magnitude with one
    /// sign, the control values have that sign too (a cheap convex-hull rejection).
    pub hull_margin: f64,
}

impl Piece {
    /// Smallest corner of the tight box (monotone: the box of the end points).
    #[inline]
    pub fn lo(&self) -> Point {
        Point::new(self.p[0].x.min(self.p[3].x), self.p[0].y.min(self.p[3].y))
    }

    /// Largest corner of the tight box.
    #[inline]
    pub fn hi(&self) -> Point {
        Point::new(self.p[0].x.max(self.p[3].x), self.p[0].y.max(self.p[3].y))
    }

    /// The element parameter of piece parameter `s`.
    #[inline]
    pub fn element_param(&self, s: f64) -> f64 {
        (self.s0 + (self.s1 - self.s0) * s).clamp(0.0, 1.0)
    }
}

/// Appends the monotone pieces of one element. Degenerate elements (zero length) give none:
/// they cannot change any winding number.
pub(crate) fn split_segment(seg: &Segment, contour: u32, element: u32, out: &mut Vec<Piece>) {
    match *seg {
        Segment::Line(l) => {
            if l.p0 != l.p1 {
                out.push(Piece {
                    p: [l.p0, l.p0, l.p1, l.p1],
                    s0: 0.0,
                    s1: 1.0,
                    contour,
                    element,
                    cubic: false,
                    hull_margin: 0.0,
                });
            }
        }
        Segment::Cubic(c) => split_cubic(&c, contour, element, out),
    }
}

fn split_cubic(c: &CubicBez, contour: u32, element: u32, out: &mut Vec<Piece>) {
    if c.p0 == c.p1 && c.p1 == c.p2 && c.p2 == c.p3 {
        return;
    }
    // Split parameters and, per split, which coordinate has its extremum there.
    let mut splits: Vec<(f64, bool, bool)> = Vec::with_capacity(4);
    let d0 = c.p1 - c.p0;
    let d1 = c.p2 - c.p1;
    let d2 = c.p3 - c.p2;
    for (is_x, (a, b, cc)) in [(true, (d0.x, d1.x, d2.x)), (false, (d0.y, d1.y, d2.y))] {
        for s in derivative_roots(a, b, cc) {
            if let Some(e) = splits.iter_mut().find(|e| (e.0 - s).abs() < 1e-12) {
                if is_x {
                    e.1 = true;
                } else {
                    e.2 = true;
                }
            } else {
                splits.push((s, is_x, !is_x));
            }
        }
    }
    splits.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut s_prev = 0.0;
    let mut prev_flags = (false, false);
    let n = splits.len();
    let ends = splits
        .iter()
        .copied()
        .chain(std::iter::once((1.0, false, false)));
    for (i, (s_next, fx, fy)) in ends.enumerate() {
        let mut sub = c.subsegment(s_prev..s_next);
        // Pin the end points exactly (shared vertices must be bit-identical).
        if i == 0 {
            sub.p0 = c.p0;
        }
        if i == n {
            sub.p3 = c.p3;
        }
        // At an extremum the derivative of that coordinate is zero: make it exactly so, which
        // keeps the piece monotone despite rounding in the split.
        if prev_flags.0 {
            sub.p1.x = sub.p0.x;
        }
        if prev_flags.1 {
            sub.p1.y = sub.p0.y;
        }
        if fx {
            sub.p2.x = sub.p3.x;
        }
        if fy {
            sub.p2.y = sub.p3.y;
        }
        if i > 0 {
            // Start exactly where the previous piece ended.
            sub.p0 = out.last().map_or(sub.p0, |p: &Piece| p.p[3]);
        }
        out.push(Piece {
            p: [sub.p0, sub.p1, sub.p2, sub.p3],
            s0: s_prev,
            s1: s_next,
            contour,
            element,
            cubic: true,
            hull_margin: hull_margin(&sub),
        });
        s_prev = s_next;
        prev_flags = (fx, fy);
    }
}

/// √2 · max distance of the control points from the chord segment, padded by 1e-9 relative.
fn hull_margin(c: &CubicBez) -> f64 {
    let dist = |p: Point| {
        let d = c.p3 - c.p0;
        let len2 = d.hypot2();
        let s = if len2 > 0.0 {
            ((p - c.p0).dot(d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (c.p0 + d * s - p).hypot()
    };
    let dev = dist(c.p1).max(dist(c.p2));
    dev * std::f64::consts::SQRT_2 * (1.0 + 1e-9) + 1e-300
}

/// Roots in (0, 1) of the Bernstein quadratic `a (1-s)² + 2 b s (1-s) + c s²`.
pub(crate) fn derivative_roots(a: f64, b: f64, c: f64) -> impl Iterator<Item = f64> {
    let qa = a - 2.0 * b + c;
    let qb = 2.0 * (b - a);
    let (r, n) = crate::solve::quadratic_roots(qa, qb, a);
    r.into_iter()
        .take(n)
        .filter(|s| *s > 1e-12 && *s < 1.0 - 1e-12)
}

/// Cubic pieces whose box diagonal exceeds this fraction of the figure's size are halved (see
/// [`split_large`]): on cupertin's `O` (quarter arcs) 1,105 -> 914 instructions per isotropic
/// ray, for about 10% more memory per glyph.
pub(crate) const SPLIT_DIAG_REL: f64 = 0.25;

/// Splits every cubic piece whose box diagonal exceeds `max_diag` in halves (recursively, at
/// most 3 levels), in place and in contour order. The halves are the same curve (de Casteljau
/// at the middle, the shared vertex computed once), still monotone; their smaller boxes cull
/// more crossings that lie outside a ray's stretch without a root solve, and their roots start
/// closer (regula falsi on a flatter piece).
pub(crate) fn split_large(pieces: &mut Vec<Piece>, max_diag: f64) {
    let mut out = Vec::with_capacity(pieces.len());
    for pc in pieces.drain(..) {
        halve_into(pc, max_diag, 0, &mut out);
    }
    *pieces = out;
}

fn halve_into(pc: Piece, max_diag: f64, depth: u32, out: &mut Vec<Piece>) {
    let diag = (pc.hi() - pc.lo()).hypot();
    if !pc.cubic || depth >= 3 || diag.is_nan() || diag <= max_diag {
        out.push(pc);
        return;
    }
    let c = CubicBez::new(pc.p[0], pc.p[1], pc.p[2], pc.p[3]);
    let (mut a, mut b) = c.subdivide();
    a.p0 = pc.p[0];
    b.p3 = pc.p[3];
    b.p0 = a.p3;
    let mid = 0.5 * (pc.s0 + pc.s1);
    let half = |c: CubicBez, s0: f64, s1: f64| Piece {
        p: [c.p0, c.p1, c.p2, c.p3],
        s0,
        s1,
        hull_margin: hull_margin(&c),
        ..pc
    };
    halve_into(half(a, pc.s0, mid), max_diag, depth + 1, out);
    halve_into(half(b, mid, pc.s1), max_diag, depth + 1, out);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The halves of long pieces are the original curve (each point of a half, mapped back
    /// through its element parameter), chained bit for bit, each inside its end points' box.
    #[test]
    fn halved_pieces_trace_the_original_curve() {
        let mut rnd = crate::test_support::uniform(0x1234_5678);
        for _ in 0..500 {
            let mut p = || Point::new(rnd() * 2.0 - 1.0, rnd() * 2.0 - 1.0);
            let c = CubicBez::new(p(), p(), p(), p());
            let mut pieces = Vec::new();
            split_cubic(&c, 0, 0, &mut pieces);
            let before = pieces.len();
            split_large(&mut pieces, 0.3);
            assert!(pieces.len() >= before);
            for w in pieces.windows(2) {
                assert_eq!(w[0].p[3], w[1].p[0]);
                assert_eq!(w[0].s1, w[1].s0);
            }
            assert_eq!(pieces[0].p[0], c.p0);
            assert_eq!(pieces.last().unwrap().p[3], c.p3);
            for pc in &pieces {
                let half = CubicBez::new(pc.p[0], pc.p[1], pc.p[2], pc.p[3]);
                let (lo, hi) = (pc.lo(), pc.hi());
                for k in 0..=16 {
                    let s = k as f64 / 16.0;
                    let q = half.eval(s);
                    let want = c.eval(pc.element_param(s));
                    assert!((q - want).hypot() < 1e-12, "{q:?} vs {want:?}");
                    let tol = 1e-12;
                    assert!(q.x >= lo.x - tol && q.x <= hi.x + tol);
                    assert!(q.y >= lo.y - tol && q.y <= hi.y + tol);
                }
            }
        }
    }
}
