//! The core 2D query: crossings of a line with the figure's pieces, in the frame where the line
//! is an axis.
//!
//! For a line through `o` with direction `e`, every point `P` gets two coordinates:
//! `h(P) = e × (P − o)` (signed distance across the line, times |e|) and
//! `g(P) = e · (P − o)` (position along it, times |e|). A piece crosses the line where the
//! Bernstein polynomial of `h` changes class, class = `h >= 0`. Each vertex is classified once by
//! the same expression whatever piece it belongs to, so a line through a vertex counts it exactly
//! once and a tangent line counts zero or two crossings: parity and winding are always
//! consistent (the half-open endpoint rule, in its sign form).
//!
//! The query needs the winding number at one point `g_a` of the line and the crossings in
//! `(g_a, g_b)`. Pieces before `g_a` only contribute their net sign (end-point classes, no
//! solve); pieces past `g_b` are skipped.

use kurbo::{Point, Vec2};

use super::piece::Piece;
use super::PreparedFigure;
use crate::solve::{bracketed_root, quadratic_roots, Cubic};
use crate::stats::Sink;

/// Whether the needed stretch may shrink while the query runs (nearest-hit queries).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shrink {
    /// Collect every crossing in the stretch.
    Off,
    /// Only the smallest-`g` crossings matter: lower `g_b` to each crossing found.
    Lower,
    /// Only the largest-`g` crossings matter: raise `g_a` to each crossing found (the ones
    /// below then only count by sign).
    Raise,
}

/// A line query: line `o + λ e`, winding wanted at `g = g_a`, crossings in `(g_a, g_b)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Line {
    /// A point on the line (em).
    pub o: Point,
    /// Direction (any length; scale it so its largest component is ±1).
    pub e: Vec2,
    /// Start of the needed stretch, in units of `g` (may be −inf).
    pub g_a: f64,
    /// End of the needed stretch, in units of `g` (may be +inf).
    pub g_b: f64,
    /// Shrinking of the stretch as crossings are found.
    pub shrink: Shrink,
}

/// Minimum of two numbers by a plain compare (`b` if either is NaN): `f64::min`'s NaN handling
/// in this module and the fast path costs 65 more instructions per ray (callgrind, cupertin
/// isotropic, 841 → 906).
#[inline(always)]
pub(crate) fn fmin(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// Maximum of two numbers by a plain compare (`b` if either is NaN); see [`fmin`].
#[inline(always)]
pub(crate) fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

impl Line {
    /// Signed distance across the line (times |e|).
    #[inline(always)]
    pub(crate) fn h(&self, p: Point) -> f64 {
        self.e.x * (p.y - self.o.y) - self.e.y * (p.x - self.o.x)
    }

    /// Position along the line (times |e|).
    #[inline(always)]
    pub(crate) fn g(&self, p: Point) -> f64 {
        self.e.x * (p.x - self.o.x) + self.e.y * (p.y - self.o.y)
    }

    /// Corners of a box giving the extremes of the computed `h` and `g` (floating-point
    /// arithmetic is monotone, so the computed values at any point of the box lie between the
    /// computed values at these corners).
    #[inline(always)]
    fn box_extremes(&self, lo: Point, hi: Point) -> (f64, f64, f64, f64) {
        let (h_min, h_max) = self.box_h(lo, hi);
        let (g_min, g_max) = self.box_g(lo, hi);
        (h_min, h_max, g_min, g_max)
    }

    /// `(min, max)` of the computed `h` over a box. Each term of `h` is monotone in its own
    /// coordinate, so taking the extreme term values is bit-for-bit the value at the extreme
    /// corner (branch-free).
    #[inline(always)]
    fn box_h(&self, lo: Point, hi: Point) -> (f64, f64) {
        let (y0, y1) = (self.e.x * (lo.y - self.o.y), self.e.x * (hi.y - self.o.y));
        let (x0, x1) = (self.e.y * (lo.x - self.o.x), self.e.y * (hi.x - self.o.x));
        (fmin(y0, y1) - fmax(x0, x1), fmax(y0, y1) - fmin(x0, x1))
    }

    /// `(min, max)` of the computed `g` over a box (as [`Line::box_h`]).
    #[inline(always)]
    pub(crate) fn box_g(&self, lo: Point, hi: Point) -> (f64, f64) {
        let (x0, x1) = (self.e.x * (lo.x - self.o.x), self.e.x * (hi.x - self.o.x));
        let (y0, y1) = (self.e.y * (lo.y - self.o.y), self.e.y * (hi.y - self.o.y));
        (fmin(x0, x1) + fmin(y0, y1), fmax(x0, x1) + fmax(y0, y1))
    }
}

/// One crossing in the needed stretch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Crossing {
    /// Position along the line, units of `g`.
    pub g: f64,
    /// Piece parameter of the crossing.
    pub s: f64,
    /// Index of the piece.
    pub piece: u32,
    /// +1: the outline crosses from the left of `e` to its right (winding along the line
    /// increases), −1 the other way.
    pub sign: i32,
}

/// Destination of crossings.
pub(crate) trait CrossingSink {
    /// Records one crossing.
    fn push(&mut self, c: Crossing);
}

impl CrossingSink for Vec<Crossing> {
    fn push(&mut self, c: Crossing) {
        Vec::push(self, c);
    }
}

/// Outcome of examining the whole figure's box against the line.
pub(crate) enum Reach {
    /// The needed stretch of the line misses the figure's box: winding 0 there, no crossings.
    Miss,
    /// The figure's box extents along the line, `(g_min, g_max)`.
    Extent(f64, f64),
}

impl PreparedFigure {
    /// Whether the needed stretch can touch the figure, and the figure's extent along the line.
    #[inline]
    pub(crate) fn reach(&self, line: &Line) -> Reach {
        if self.runs.is_empty() {
            return Reach::Miss;
        }
        let (h_min, h_max, g_min, g_max) = line.box_extremes(self.piece_lo, self.piece_hi);
        if h_max < 0.0 || h_min >= 0.0 || g_max <= line.g_a || g_min >= line.g_b {
            return Reach::Miss;
        }
        Reach::Extent(g_min, g_max)
    }

    /// Winding number at `g_a` (crossings with `g <= g_a` summed) and crossings in
    /// `(g_a, g_b)` pushed (unsorted). Without `WINDING` the caller knows the winding at `g_a`
    /// already: runs wholly before `g_a` are skipped and the returned number is meaningless.
    pub(crate) fn line_query<const WINDING: bool, S: Sink, C: CrossingSink>(
        &self,
        line: &mut Line,
        out: &mut C,
        sink: &mut S,
    ) -> i32 {
        let mut w0 = 0;
        let verts: &[Point] = &self.verts;
        for run in &self.runs {
            sink.count(|s| s.runs_visited += 1);
            let (h_min, h_max) = line.box_h(run.lo, run.hi);
            if h_max < 0.0 || h_min >= 0.0 {
                sink.count(|s| s.runs_culled_side += 1);
                continue;
            }
            let (g_min, g_max) = line.box_g(run.lo, run.hi);
            if g_min >= line.g_b {
                sink.count(|s| s.runs_culled_range += 1);
                continue;
            }
            let v0 = run.vertex as usize;
            let n = run.count as usize;
            if g_max <= line.g_a {
                // Every crossing of the run lies before the stretch: the nets telescope.
                sink.count(|s| s.runs_sign_only += 1);
                if WINDING {
                    let first = line.h(verts[v0]) >= 0.0;
                    let last = line.h(verts[v0 + n]) >= 0.0;
                    w0 += first as i32 - last as i32;
                }
                continue;
            }
            let first = run.first as usize;
            let pieces = &self.pieces[first..first + n];
            let chain = &verts[v0..v0 + n + 1];
            let mut h_prev = line.h(chain[0]);
            for (k, pc) in pieces.iter().enumerate() {
                let h_next = line.h(chain[k + 1]);
                w0 += piece_step(pc, (first + k) as u32, h_prev, h_next, line, out, sink);
                h_prev = h_next;
            }
        }
        w0
    }
}

/// One piece of a query given the values of `h` at its end points: the common case (same class
/// at both ends and, for cubics, both ends farther from the line than the control points are
/// from the chord) inline, the rest in [`piece_crossings`].
#[inline(always)]
pub(crate) fn piece_step<S: Sink, C: CrossingSink>(
    pc: &Piece,
    index: u32,
    h_prev: f64,
    h_next: f64,
    line: &mut Line,
    out: &mut C,
    sink: &mut S,
) -> i32 {
    if may_cross(pc, h_prev, h_next) {
        piece_crossings(pc, index, h_prev, h_next, line, out, sink)
    } else {
        sink.count(|s| {
            s.pieces_tested += 1;
            s.pieces_hull_rejected += 1;
        });
        0
    }
}

/// Whether a piece with end values `h0`, `h3` of `h` may cross the line: the end classes differ,
/// or it is a cubic with an end nearer the line than the hull margin. By non-short-circuit
/// `|`/`&`, one branch: with `||`/`&&`, 0.22 more mispredicted branches per ray for 8 fewer
/// instructions (callgrind, cupertin isotropic), 1% slower; written with `!=` instead of
/// `!(==)`, LLVM branches again (+0.44 mispredicted per ray).
#[inline(always)]
fn may_cross(pc: &Piece, h0: f64, h3: f64) -> bool {
    let same = (h0 >= 0.0) == (h3 >= 0.0);
    let near = (h0.abs() <= pc.hull_margin) | (h3.abs() <= pc.hull_margin);
    !same | (pc.cubic & near)
}

/// Whether the Bernstein coefficients `q` of a piece's `h'` (over 3) share one sign, so `h` is
/// monotone on the piece. By non-short-circuit `&`/`|`: with `&&`/`||`, 0.12 more mispredicted
/// branches per ray for 4 fewer instructions (callgrind, cupertin isotropic).
#[inline(always)]
fn same_sign(q0: f64, q1: f64, q2: f64) -> bool {
    ((q0 >= 0.0) & (q1 >= 0.0) & (q2 >= 0.0)) | ((q0 <= 0.0) & (q1 <= 0.0) & (q2 <= 0.0))
}

/// Net winding contribution before `g_a` of one piece whose end values of `h` are `h0`, `h3`;
/// crossings inside the stretch are pushed.
#[inline(always)]
pub(crate) fn piece_crossings<S: Sink, C: CrossingSink>(
    pc: &Piece,
    index: u32,
    h0: f64,
    h3: f64,
    line: &mut Line,
    out: &mut C,
    sink: &mut S,
) -> i32 {
    sink.count(|s| s.pieces_tested += 1);
    let c0 = h0 >= 0.0;
    let c3 = h3 >= 0.0;
    // Net sign when the classes of the ends differ: above -> below is +1.
    let net = c0 as i32 - c3 as i32;
    // Range of the computed g over the piece's box (equal, bit for bit, to the values at the
    // box corners: each term is monotone in its coordinate).
    let gx0 = line.e.x * (pc.p[0].x - line.o.x);
    let gx3 = line.e.x * (pc.p[3].x - line.o.x);
    let gy0 = line.e.y * (pc.p[0].y - line.o.y);
    let gy3 = line.e.y * (pc.p[3].y - line.o.y);
    if !pc.cubic {
        if net == 0 {
            sink.count(|s| s.pieces_hull_rejected += 1);
            return 0;
        }
        let (g0, g3) = (gx0 + gy0, gx3 + gy3);
        let (lo, hi) = (fmin(g0, g3), fmax(g0, g3));
        if hi <= line.g_a {
            sink.count(|s| s.pieces_range_resolved += 1);
            return net;
        }
        if lo >= line.g_b {
            sink.count(|s| s.pieces_range_resolved += 1);
            return 0;
        }
        sink.count(|s| {
            s.pieces_solved += 1;
            s.roots += 1;
        });
        let s = h0 / (h0 - h3);
        // Clamped to the piece's own range: a crossing is never placed outside its piece's
        // box by rounding, so decisions taken from boxes (sign only, skip) and from
        // positions always agree.
        let g = fmax(lo, fmin(hi, g0 + (g3 - g0) * s));
        return place(g, s, index, net, line, out);
    }
    let mut h1 = 0.0;
    let mut h2 = 0.0;
    if net == 0 {
        if fmin(h0.abs(), h3.abs()) > pc.hull_margin {
            // Cheap hull rejection: the control points are within hull_margin of the chord.
            sink.count(|s| s.pieces_hull_rejected += 1);
            return 0;
        }
        h1 = line.h(pc.p[1]);
        h2 = line.h(pc.p[2]);
        if (h1 >= 0.0) == c0 && (h2 >= 0.0) == c0 {
            sink.count(|s| s.pieces_hull_rejected += 1);
            return 0;
        }
    }
    let g_min = fmin(gx0, gx3) + fmin(gy0, gy3);
    let g_max = fmax(gx0, gx3) + fmax(gy0, gy3);
    if g_max <= line.g_a {
        sink.count(|s| s.pieces_range_resolved += 1);
        return net;
    }
    if g_min >= line.g_b {
        sink.count(|s| s.pieces_range_resolved += 1);
        return 0;
    }
    if net != 0 {
        h1 = line.h(pc.p[1]);
        h2 = line.h(pc.p[2]);
    }
    sink.count(|s| s.pieces_solved += 1);
    let f = Cubic::from_bernstein([h0, h1, h2, h3]);
    // Cut [0, 1] where h' = 0 (Bernstein coefficients of h'/3: q0, q1, q2).
    let (q0, q1, q2) = (h1 - h0, h2 - h1, h3 - h2);
    let g_range = (g_min, g_max);
    if same_sign(q0, q1, q2) {
        // The common case: then net != 0 (equal end classes were hull-rejected above), one root.
        return root(
            pc,
            index,
            &f,
            (0.0, 1.0),
            (h0, h3),
            g_range,
            line,
            out,
            sink,
        );
    }
    let mut cuts = [0.0, 1.0, 1.0, 1.0];
    let mut vals = [h0, h3, h3, h3];
    let mut n = 2;
    sink.count(|s| s.pieces_split_at_critical += 1);
    let (r, k) = quadratic_roots(q0 - 2.0 * q1 + q2, 2.0 * (q1 - q0), q0);
    for &s in &r[..k] {
        if s > cuts[n - 2] && s < 1.0 {
            cuts[n - 1] = s;
            vals[n - 1] = f.eval(s);
            n += 1;
            cuts[n - 1] = 1.0;
            vals[n - 1] = h3;
        }
    }
    let mut acc = 0;
    for k in 0..n - 1 {
        let (fa, fb) = (vals[k], vals[k + 1]);
        if (fa >= 0.0) != (fb >= 0.0) {
            let (lo, hi) = (cuts[k], cuts[k + 1]);
            acc += root(pc, index, &f, (lo, hi), (fa, fb), g_range, line, out, sink);
        }
    }
    acc
}

/// The crossing of a cubic piece where `h` (`f`) changes class on `[lo, hi]` (end values
/// `fa`, `fb`), filed by [`place`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn root<S: Sink, C: CrossingSink>(
    pc: &Piece,
    index: u32,
    f: &Cubic,
    (lo, hi): (f64, f64),
    (fa, fb): (f64, f64),
    (g_min, g_max): (f64, f64),
    line: &mut Line,
    out: &mut C,
    sink: &mut S,
) -> i32 {
    // The position along the line as a cubic in s too: its coefficients do not wait for the
    // root, and its value then costs fewer dependent steps than the point's.
    let [p0, p1, p2, p3] = pc.p;
    let pos = Cubic::from_bernstein([line.g(p0), line.g(p1), line.g(p2), line.g(p3)]);
    let (s, iters) = bracketed_root(f, lo, hi, fa, fb);
    sink.count(|st| {
        st.roots += 1;
        st.solver_iterations += iters as u64;
    });
    let g = fmax(g_min, fmin(g_max, pos.eval_estrin(s)));
    place(g, s, index, if fa >= 0.0 { 1 } else { -1 }, line, out)
}

/// Files one crossing: before the stretch it adds to the winding, inside it is recorded.
#[inline(always)]
fn place<C: CrossingSink>(
    g: f64,
    s: f64,
    piece: u32,
    sign: i32,
    line: &mut Line,
    out: &mut C,
) -> i32 {
    if g <= line.g_a {
        sign
    } else {
        if g < line.g_b {
            out.push(Crossing { g, s, piece, sign });
            // Keep crossings equal to this one (they may cancel it), drop those past it.
            match line.shrink {
                Shrink::Off => {}
                Shrink::Lower => line.g_b = g.next_up(),
                Shrink::Raise => line.g_a = g.next_down(),
            }
        }
        0
    }
}
