//! The fast intersector: the paper's walk (cap planes, projection along the extrusion, 2D
//! crossings, ordered walk) on top of the prepared figure's line query.
//!
//! Everything happens in the instance's local frame, where the prism is `F × [0, 1]` and the
//! projection along the extrusion simply drops `w`. The projected ray is scaled so that its
//! largest component is ±1 (scale-free), and the ray parameter of a crossing is recovered as
//! `t = g / (m |e|²)`, never by dividing by one small component.
//!
//! [`intersect_local`] takes one decision, where the walk starts ([`walk_start`]): the winding
//! number at the start of the needed stretch from the figure's grid when the grid can certify it
//! there (then only the stretch is searched, among the pieces of the line's bin in the figure's
//! line-space bins), else from the winding certified at the stretch's end (the whole stretch is
//! searched), else the line method (every crossing on the shorter side of the stretch too).
//! Two cases finish before that: a ray parallel to the extrusion (a point-in-figure test) and a
//! nearest-hit query entering through a cap where the grid's sub-cells alone say "inside". Then
//! one walk ([`walk`]) emits the hits, with one redo for nearest-hit queries whose first
//! crossings cancel.

use arrayvec::ArrayVec;
use kurbo::{Point, Vec2};

use crate::figure::grid::QuickWinding;
use crate::figure::query::{fmax, fmin, Crossing, CrossingSink, Line, Reach, Shrink};
use crate::stats::Sink;
use crate::{Hit, HitPart, PreparedFigure, Ray};

/// Crossings on the stack for the common case, spilling to the heap for huge glyphs.
#[derive(Default)]
pub(crate) struct CrossBuf {
    small: ArrayVec<Crossing, 24>,
    big: Vec<Crossing>,
}

impl CrossingSink for CrossBuf {
    #[inline]
    fn push(&mut self, c: Crossing) {
        if self.big.is_empty() {
            if let Err(e) = self.small.try_push(c) {
                self.big.extend_from_slice(&self.small);
                self.big.push(e.element());
            }
        } else {
            self.big.push(c);
        }
    }
}

impl CrossBuf {
    fn as_mut_slice(&mut self) -> &mut [Crossing] {
        if self.big.is_empty() {
            &mut self.small
        } else {
            &mut self.big
        }
    }
}

/// Insertion sort by position: the lists are short, and it is stable.
#[inline(always)]
fn sort_by_g(xs: &mut [Crossing]) {
    if xs.len() > 32 {
        xs.sort_by(|a, b| a.g.total_cmp(&b.g));
        return;
    }
    for i in 1..xs.len() {
        let c = xs[i];
        let mut j = i;
        while j > 0 && xs[j - 1].g > c.g {
            xs[j] = xs[j - 1];
            j -= 1;
        }
        xs[j] = c;
    }
}

/// Calls `emit` for every surface crossing of the local ray in `(t_min, t_max)`, in
/// increasing `t`, until `emit` returns false. With `nearest`, only the first crossing is
/// wanted: the query then drops crossings past the first one it has found (falling back to a
/// full query in the rare case where the first crossings cancel, e.g. duplicate contours).
#[inline]
pub(crate) fn intersect_local<S: Sink>(
    fig: &PreparedFigure,
    local: &Ray,
    (t_min, t_max): (f64, f64),
    nearest: bool,
    sink: &mut S,
    mut emit: impl FnMut(Hit) -> bool,
) {
    let (o, d) = (local.origin, local.dir);
    sink.count(|s| s.rays += 1);
    // A NaN or infinite component makes the sum NaN or infinite: one test for all six. (A sum
    // of finite values beyond 1e307 overflows and is refused too: no meaningful ray.)
    let sum = (o.x + o.y) + (o.z + d.x) + (d.y + d.z);
    if !sum.is_finite() {
        // NaN or infinite input: no meaningful crossing (and no panic further down).
        sink.count(|s| s.rays_rejected_early += 1);
        return;
    }
    // Step 1: the cap planes w = 0 and w = 1.
    // `down`: the ray enters through the top cap (w = 1) and leaves through the base.
    let down = d.z < 0.0;
    let Some((t_lo, t_hi)) = cap_slab(o.z, d.z) else {
        sink.count(|s| s.rays_rejected_early += 1);
        return;
    };
    // (A NaN `t_min` or `t_max` gives the cap's bound.)
    let a = fmax(t_min, t_lo);
    let b = fmin(t_max, t_hi);
    if a >= b || a.is_nan() || b.is_nan() || fig.runs.is_empty() {
        sink.count(|s| s.rays_rejected_early += 1);
        return;
    }
    let o2 = Point::new(o.x, o.y);
    // (Finite: a plain compare, not `f64::max`'s NaN handling.)
    let m = fmax(d.x.abs(), d.y.abs());
    let caps = Caps {
        t_lo,
        t_hi,
        down,
        start_cap: t_lo > t_min && t_lo < t_max,
        end_cap: t_hi < t_max && t_hi > t_min,
        lambda: (a * m, b * m),
    };
    if m == 0.0 {
        // Step 2 degenerates: the projection of the ray is the point o2: inside the prism
        // between the caps, or never.
        sink.count(|s| s.rays_point_projection += 1);
        if fig.contains_2d(o2) && entry_cap(&caps, true, &mut emit) {
            exit_cap(&caps, &mut emit);
        }
        return;
    }
    // Where the walk starts (the winding number at the stretch's start). First the grid's
    // sub-cells, which need no line: a nearest-hit query entering through a cap inside the
    // figure is then done (that cap is the first hit) before the projected line is set up.
    let p_a = Point::new(o.x + a * d.x, o.y + a * d.y);
    let quick = match &fig.grid {
        Some(grid) if a.is_finite() => grid.quick_winding(p_a),
        _ => QuickWinding::NotFinite,
    };
    if let QuickWinding::Known(w) = quick {
        if nearest && caps.start_cap && fig.fill_rule().is_inside(w) {
            sink.count(|s| s.rays_grid_winding += 1);
            entry_cap(&caps, true, &mut emit);
            return;
        }
    }
    // Steps 2–3: the projected line, its needed stretch (a, b) in units of g.
    let e = Vec2::new(d.x / m, d.y / m);
    let k = m * e.dot(e); // t = g / k
    let line = Line {
        o: o2,
        e,
        g_a: a * k,
        g_b: b * k,
        shrink: Shrink::Off,
    };
    let Some(start) = walk_start(fig, local, (a, b), quick, p_a, &line, sink) else {
        return;
    };
    // Steps 4–5: the crossings sorted by distance, walked from the start's winding number.
    walk(fig, &line, start, k, &caps, nearest, sink, emit);
}

/// What the walk over the stretch's crossings starts from: the winding number at the stretch's
/// start, or how it is found, which decides the crossings to search.
#[derive(Clone, Copy, Debug)]
enum Start {
    /// Certified by the grid at the stretch's start: only the stretch is searched.
    Certified(i32),
    /// Certified by the grid at the stretch's end (its start lies near the outline, e.g. a
    /// shadow ray leaving a side wall): every crossing of the stretch is searched, and the
    /// winding at the start is the end's minus their signs.
    CertifiedAtEnd(i32),
    /// Not certified: the line method, searching the crossings on the shorter side of the
    /// stretch too (`forward`: the side before it).
    LineMethod { forward: bool },
}

/// The "where do we start" decision for a ray whose stretch is `(a, b)` (ray parameters) and
/// whose line is `line`: the grid's winding at the stretch's start (`quick`, of the point `p_a`),
/// else at its end, else the line method; `None` when the line misses the figure.
#[inline(always)]
fn walk_start<S: Sink>(
    fig: &PreparedFigure,
    local: &Ray,
    (a, b): (f64, f64),
    quick: QuickWinding,
    p_a: Point,
    line: &Line,
    sink: &mut S,
) -> Option<Start> {
    if a.is_finite() {
        if let Some(grid) = &fig.grid {
            if let Some(w) = grid.finish_winding(fig, quick, p_a, line, sink) {
                sink.count(|s| s.rays_grid_winding += 1);
                return Some(Start::Certified(w));
            }
            // The same forward line, as seen from the end: the crossings are classified as
            // the stretch's own are, which a reversed line would not do at vertices.
            if b.is_finite() {
                let at_b = Line {
                    g_a: line.g_b,
                    ..*line
                };
                let (o, d) = (local.origin, local.dir);
                let p_b = Point::new(o.x + b * d.x, o.y + b * d.y);
                if let Some(w_b) = grid.winding(fig, p_b, &at_b, sink) {
                    sink.count(|s| s.rays_grid_winding_at_end += 1);
                    return Some(Start::CertifiedAtEnd(w_b));
                }
            }
            sink.count(|s| s.rays_grid_fallback += 1);
        }
    }
    match fig.reach(line) {
        Reach::Miss => {
            sink.count(|s| s.rays_rejected_early += 1);
            None
        }
        // The winding at g_a needs every crossing on one side of it: the shorter side.
        Reach::Extent(g_min, g_max) => Some(Start::LineMethod {
            forward: line.g_a - g_min <= g_max - line.g_b,
        }),
    }
}

/// The walk from `start`: the entry cap if inside at the stretch's start, the state flips of
/// the sorted crossings, the exit cap if still inside. A nearest-hit query first searches for
/// the first crossings only (the stretch shrinks to each one found); their group must flip the
/// state, or the search is redone in full (the first crossings cancel, e.g. duplicate contours).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn walk<S: Sink>(
    fig: &PreparedFigure,
    line: &Line,
    start: Start,
    k: f64,
    caps: &Caps,
    nearest: bool,
    sink: &mut S,
    mut emit: impl FnMut(Hit) -> bool,
) {
    let fill = fig.fill_rule();
    // (The winding from the end is only known once every crossing is.)
    let shrink = nearest && !matches!(start, Start::CertifiedAtEnd(_));
    // A winding known before any search: a stop at the entry cap saves the search.
    let known = matches!(start, Start::Certified(_));
    if let Start::Certified(w) = start {
        if !entry_cap(caps, fill.is_inside(w), &mut emit) {
            return;
        }
    }
    let mut buf = CrossBuf::default();
    let mut w = search(fig, line, start, shrink, caps.lambda, &mut buf, sink);
    let mut inside = fill.is_inside(w);
    if !known && !entry_cap(caps, inside, &mut emit) {
        return;
    }
    if shrink && !buf.as_mut_slice().is_empty() {
        let xs = buf.as_mut_slice();
        sort_by_g(xs);
        if let Some(hit) = group_flip(fig, xs, 0, &mut w, &mut inside, k).1 {
            emit(hit);
            return;
        }
        buf = CrossBuf::default();
        w = search(fig, line, start, false, caps.lambda, &mut buf, sink);
        inside = fill.is_inside(w);
    }
    let xs = buf.as_mut_slice();
    sort_by_g(xs);
    walk_crossings(fig, xs, w, inside, k, caps, &mut emit);
}

/// Pushes the crossings the walk from `start` needs into `buf`, along the forward line, and
/// returns the winding number just after the stretch's start; `shrink`: only the first
/// crossings are wanted (see [`Shrink`]).
#[inline(always)]
fn search<S: Sink>(
    fig: &PreparedFigure,
    line: &Line,
    start: Start,
    shrink: bool,
    lambda: (f64, f64),
    buf: &mut CrossBuf,
    sink: &mut S,
) -> i32 {
    match start {
        Start::Certified(w) => {
            stretch_query(fig, &mut directed(line, true, shrink), lambda, buf, sink);
            w
        }
        Start::CertifiedAtEnd(w_b) => {
            stretch_query(fig, &mut directed(line, true, false), lambda, buf, sink);
            w_b - buf.as_mut_slice().iter().map(|c| c.sign).sum::<i32>()
        }
        Start::LineMethod { forward } => {
            let mut run_line = directed(line, forward, shrink);
            let w_raw = fig.line_query::<true, _, _>(&mut run_line, buf, sink);
            to_forward(w_raw, forward, buf)
        }
    }
}

/// The ray's parameter range between the cap planes `w = 0` and `w = 1` (ordered), from its
/// origin's and direction's `w`; `None` for a ray parallel to the caps outside them. A ray
/// parallel to them between them gets the whole line (its infinite ends never match a cap).
#[inline(always)]
fn cap_slab(o_z: f64, d_z: f64) -> Option<(f64, f64)> {
    if d_z != 0.0 {
        let t0 = -o_z / d_z;
        let t1 = (1.0 - o_z) / d_z;
        // Ordered without a branch on the (unpredictable) direction; never NaN for finite
        // input, so plain comparisons (one `minsd`/`maxsd` each, not `f64::min`'s NaN
        // handling).
        Some(if t0 < t1 { (t0, t1) } else { (t1, t0) })
    } else if o_z > 0.0 && o_z < 1.0 {
        Some((f64::NEG_INFINITY, f64::INFINITY))
    } else {
        None
    }
}

/// The entry and exit cap parts: base then top, or top then base for a ray going down.
#[inline(always)]
fn cap_parts(down: bool) -> (HitPart, HitPart) {
    if down {
        (HitPart::TopCap, HitPart::BaseCap)
    } else {
        (HitPart::BaseCap, HitPart::TopCap)
    }
}

/// The cap planes of a query.
struct Caps {
    t_lo: f64,
    t_hi: f64,
    /// See [`cap_parts`].
    down: bool,
    start_cap: bool,
    end_cap: bool,
    /// The stretch `(a, b)` in units of the line parameter λ (point `o + λ e`): `(a m, b m)`,
    /// known early (`g_a / |e|²` would wait for two divisions).
    lambda: (f64, f64),
}

/// Emits the entry cap's hit when the ray is inside at the stretch's start; false when `emit`
/// asked to stop there.
#[inline(always)]
fn entry_cap(caps: &Caps, inside: bool, emit: &mut impl FnMut(Hit) -> bool) -> bool {
    !(inside
        && caps.start_cap
        && !emit(Hit {
            t: caps.t_lo,
            entering: true,
            part: cap_parts(caps.down).0,
        }))
}

/// The state flips of the sorted crossings `xs` from winding `w` (`inside` its state), then
/// the exit cap if still inside.
#[inline(always)]
fn walk_crossings(
    fig: &PreparedFigure,
    xs: &[Crossing],
    mut w: i32,
    mut inside: bool,
    k: f64,
    caps: &Caps,
    emit: &mut impl FnMut(Hit) -> bool,
) {
    let mut i = 0;
    while i < xs.len() {
        let (next, hit) = group_flip(fig, xs, i, &mut w, &mut inside, k);
        i = next;
        if let Some(hit) = hit {
            if !emit(hit) {
                return;
            }
        }
    }
    if inside {
        exit_cap(caps, emit);
    }
}

/// Emits the exit cap's hit (the ray is inside at the stretch's end), if the cap is in range.
#[inline(always)]
fn exit_cap(caps: &Caps, emit: &mut impl FnMut(Hit) -> bool) {
    if caps.end_cap {
        emit(Hit {
            t: caps.t_hi,
            entering: false,
            part: cap_parts(caps.down).1,
        });
    }
}

/// Crossings in the stretch from the figure's line-space bins, or by the runs (figures of
/// more than 256 pieces, lines through points far from the figure).
#[inline]
fn stretch_query<S: Sink>(
    fig: &PreparedFigure,
    line: &mut Line,
    lambda: (f64, f64),
    buf: &mut CrossBuf,
    sink: &mut S,
) {
    if fig
        .bins
        .as_ref()
        .is_some_and(|b| b.stretch_query(fig, line, lambda, buf, sink))
    {
        return;
    }
    sink.count(|s| s.stretches_by_runs += 1);
    if let Reach::Miss = fig.reach(line) {
        return;
    }
    fig.line_query::<false, _, _>(line, buf, sink);
}

/// The query line: forward, or reversed (then its stretch is `(-g_b, -g_a)`), with shrinking for
/// nearest-hit queries.
#[inline]
fn directed(line: &Line, forward: bool, nearest: bool) -> Line {
    if forward {
        Line {
            shrink: if nearest { Shrink::Lower } else { Shrink::Off },
            ..*line
        }
    } else {
        Line {
            o: line.o,
            e: -line.e,
            g_a: -line.g_b,
            g_b: -line.g_a,
            shrink: if nearest { Shrink::Raise } else { Shrink::Off },
        }
    }
}

/// The winding just after `g_a` along the forward line, with the crossings expressed along it.
/// A reversed query returned the winding at `g_b`; adding its crossings' signs walks back to
/// `g_a`.
#[inline]
fn to_forward(w_raw: i32, forward: bool, buf: &mut CrossBuf) -> i32 {
    if forward {
        return w_raw;
    }
    let mut w = w_raw;
    for c in buf.as_mut_slice().iter_mut() {
        w += c.sign;
        c.sign = -c.sign;
        c.g = -c.g;
    }
    w
}

/// Applies the group of equal-position crossings starting at `i`; returns the index after it
/// and the hit if the inside state flipped.
#[inline(always)]
fn group_flip(
    fig: &PreparedFigure,
    xs: &[Crossing],
    mut i: usize,
    w: &mut i32,
    inside: &mut bool,
    k: f64,
) -> (usize, Option<Hit>) {
    let fill = fig.fill_rule();
    let g = xs[i].g;
    let mut state = *inside;
    let mut flip = &xs[i];
    while i < xs.len() && xs[i].g == g {
        *w += xs[i].sign;
        let now = fill.is_inside(*w);
        if now != state {
            state = now;
            flip = &xs[i];
        }
        i += 1;
    }
    if state == *inside {
        return (i, None);
    }
    *inside = state;
    let pc = &fig.pieces[flip.piece as usize];
    let hit = Hit {
        t: g / k,
        entering: state,
        part: HitPart::Side {
            contour: pc.contour,
            element: pc.element,
            param: pc.element_param(flip.s),
        },
    };
    (i, Some(hit))
}

/// Whether the local ray has any surface crossing in `(t_min, t_max)` (a shadow ray's
/// question). First a few points of the ray inside the slab are looked up in the grid's
/// sub-cells: one certainly inside the solid, with the ray's start or end outside the slab,
/// means the ray crosses the surface between them. Otherwise the nearest-hit query decides.
#[inline]
pub(crate) fn occluded_local(
    fig: &PreparedFigure,
    local: &Ray,
    (t_min, t_max): (f64, f64),
) -> bool {
    let (o, d) = (local.origin, local.dir);
    if let Some(grid) = &fig.grid {
        if let Some((t_lo, t_hi)) = cap_slab(o.z, d.z) {
            // The ray's start (at t_min) or end (at t_max) strictly outside the slab, so
            // outside the solid (never for a ray parallel to the caps: its slab is the line).
            let ends_outside = t_lo > t_min || t_hi < t_max;
            let (a, b) = (t_lo.max(t_min), t_hi.min(t_max));
            if ends_outside && a < b {
                let inside_at = |t: f64| {
                    let p = Point::new(o.x + t * d.x, o.y + t * d.y);
                    grid.certainly_inside(p)
                };
                // Strictly between a and b (inside the slab, not on a cap).
                if inside_at(0.5 * (a + b))
                    || inside_at(0.75 * a + 0.25 * b)
                    || inside_at(0.25 * a + 0.75 * b)
                {
                    return true;
                }
            }
        }
    }
    let mut any = false;
    intersect_local(fig, local, (t_min, t_max), true, &mut (), |_| {
        any = true;
        false
    });
    any
}
