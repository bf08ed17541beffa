//! The plain reference implementation of the paper's method, kept for tests and benchmarks.
//!
//! Every element of every contour is intersected with the projected 2D ray: segments directly,
//! cubics by forming the cubic polynomial of the signed distance to the line, rejecting it early
//! with the paper's sign tests ([`paper_reject`]) and otherwise solving it in closed form
//! ([`solve_cubic`]). Roots are accepted on the half-open parameter interval [0, 1), as the
//! original program did. The crossings are sorted by ray distance and walked as in the paper
//! (cap point inside the figure, or side crossing between the cap planes), extended with signed
//! crossings so non-zero fonts work too.
//!
//! It shares nothing with the fast path except the placement inverse and the input outline, so
//! tests can compare the two. It is not robust at vertices and tangencies (that is the point of
//! the fast path): compare only on well-conditioned rays.

mod cubic;
mod paper_tests;

pub use cubic::{solve_cubic, solve_cubic_closed_form, solve_quadratic};
pub use paper_tests::{paper_reject, PaperStats, Rejection};

use kurbo::{Point, Vec2};
use prismtext_ppf::{FillRule, Segment};

use crate::{Hit, HitPart, PreparedFigure, PrismInstance, Ray};

/// One crossing of a 2D line with an element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefCrossing {
    /// Line parameter: the crossing is at `o + t * e` for the line given to [`line_crossings`].
    pub t: f64,
    /// +1 when the outline crosses from the left of the line direction to its right (the winding
    /// number along the line increases by one), −1 the other way.
    pub sign: i32,
    /// Contour index.
    pub contour: u32,
    /// Element index.
    pub element: u32,
    /// Curve parameter of the element.
    pub param: f64,
}

#[inline]
fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// All crossings of the infinite 2D line `o + t e` (em units, local frame) with the figure's
/// elements, appended unsorted (cubic roots polished: see [`line_crossings_with`]).
pub fn line_crossings(
    fig: &PreparedFigure,
    o: Point,
    e: Vec2,
    stats: &mut PaperStats,
    out: &mut Vec<RefCrossing>,
) {
    line_crossings_with(fig, o, e, true, stats, out)
}

/// [`line_crossings`], choosing whether the closed-form cubic roots are polished by Newton
/// steps (`polish`; accurate, for tests) or used as they are (the paper's method).
pub fn line_crossings_with(
    fig: &PreparedFigure,
    o: Point,
    e: Vec2,
    polish: bool,
    stats: &mut PaperStats,
    out: &mut Vec<RefCrossing>,
) {
    let ee = e.dot(e);
    for (ci, contour) in fig.segments().iter().enumerate() {
        for (ei, seg) in contour.iter().enumerate() {
            let mut push = |param: f64, p: Point, dh: f64| {
                if dh == 0.0 {
                    return; // tangent: a double root counts zero times
                }
                out.push(RefCrossing {
                    t: e.dot(p - o) / ee,
                    sign: if dh < 0.0 { 1 } else { -1 },
                    contour: ci as u32,
                    element: ei as u32,
                    param,
                });
            };
            match *seg {
                Segment::Line(l) => {
                    let h0 = cross(e, l.p0 - o);
                    let h1 = cross(e, l.p1 - o);
                    if h0 == h1 {
                        continue;
                    }
                    let s = h0 / (h0 - h1);
                    if (0.0..1.0).contains(&s) {
                        push(s, l.p0.lerp(l.p1, s), h1 - h0);
                    }
                }
                Segment::Cubic(c) => {
                    let h0 = cross(e, c.p0 - o);
                    let h1 = cross(e, c.p1 - o);
                    let h2 = cross(e, c.p2 - o);
                    let h3 = cross(e, c.p3 - o);
                    // Power basis a s³ + b s² + c s + d.
                    let pa = -h0 + 3.0 * h1 - 3.0 * h2 + h3;
                    let pb = 3.0 * (h0 - 2.0 * h1 + h2);
                    let pc = 3.0 * (h1 - h0);
                    let pd = h0;
                    stats.cubics += 1;
                    if (h0 > 0.0 && h1 > 0.0 && h2 > 0.0 && h3 > 0.0)
                        || (h0 < 0.0 && h1 < 0.0 && h2 < 0.0 && h3 < 0.0)
                    {
                        stats.hull_would_reject += 1;
                    }
                    match paper_reject(pa, pb, pc, pd) {
                        Some(Rejection::AllPositive) => {
                            stats.rejected_all_positive += 1;
                            continue;
                        }
                        Some(Rejection::SingleExtremum) => {
                            stats.rejected_single_extremum += 1;
                            continue;
                        }
                        Some(Rejection::Monotone) => {
                            stats.rejected_monotone += 1;
                            continue;
                        }
                        None => {}
                    }
                    if pa == 0.0 {
                        stats.not_normalisable += 1;
                    }
                    let (roots, n) = if polish {
                        solve_cubic(pa, pb, pc, pd)
                    } else {
                        solve_cubic_closed_form(pa, pb, pc, pd)
                    };
                    let mut seen = [f64::NAN; 3];
                    for (k, &s) in roots[..n].iter().enumerate() {
                        if !(0.0..1.0).contains(&s) || seen[..k].contains(&s) {
                            continue;
                        }
                        seen[k] = s;
                        let dh = (3.0 * pa * s + 2.0 * pb) * s + pc;
                        use kurbo::ParamCurve;
                        push(s, c.eval(s), dh);
                    }
                }
            }
        }
    }
}

/// Winding number of the figure around `p` (em), by crossings of the horizontal line through it.
pub fn winding_2d(fig: &PreparedFigure, p: Point) -> i32 {
    let mut stats = PaperStats::default();
    let mut xs = Vec::new();
    line_crossings(fig, p, Vec2::new(1.0, 0.0), &mut stats, &mut xs);
    // Winding at p = sum of the signs of the crossings before it along the line.
    xs.iter().filter(|c| c.t < 0.0).map(|c| c.sign).sum()
}

/// Point-in-figure under the figure's fill rule.
pub fn contains_2d(fig: &PreparedFigure, p: Point) -> bool {
    fig.fill_rule().is_inside(winding_2d(fig, p))
}

/// Reusable buffers, so that benchmarks of the reference do not measure the allocator.
#[derive(Clone, Debug)]
pub struct Scratch {
    crossings: Vec<RefCrossing>,
    hits: Vec<Hit>,
    /// Counters of the paper's tests, accumulated over every call using this scratch.
    pub stats: PaperStats,
    /// Polish the closed-form cubic roots with Newton steps (default: yes; the paper did not).
    pub polish: bool,
}

impl Default for Scratch {
    fn default() -> Self {
        Scratch {
            crossings: Vec::new(),
            hits: Vec::new(),
            stats: PaperStats::default(),
            polish: true,
        }
    }
}

impl Scratch {
    /// Exactly the paper's method: closed-form cubic roots, not polished.
    pub fn paper() -> Self {
        Scratch {
            polish: false,
            ..Scratch::default()
        }
    }
}

/// All crossings of the ray with the prism in `(t_min, t_max)`, in increasing `t`.
pub fn intersect_all(inst: &PrismInstance, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit>) {
    let mut scratch = Scratch::default();
    intersect_all_with(inst, ray, t_min, t_max, out, &mut scratch);
}

/// Nearest crossing in `(t_min, t_max)`.
pub fn intersect(inst: &PrismInstance, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit> {
    intersect_with(inst, ray, t_min, t_max, &mut Scratch::default())
}

/// [`intersect`] with reusable buffers (and counters in `scratch.stats`).
pub fn intersect_with(
    inst: &PrismInstance,
    ray: &Ray,
    t_min: f64,
    t_max: f64,
    scratch: &mut Scratch,
) -> Option<Hit> {
    let mut hits = std::mem::take(&mut scratch.hits);
    hits.clear();
    intersect_all_with(inst, ray, t_min, t_max, &mut hits, scratch);
    let first = hits.first().copied();
    scratch.hits = hits;
    first
}

/// [`intersect_all`] with reusable buffers; the paper's early rejections are counted into
/// `scratch.stats`.
pub fn intersect_all_with(
    inst: &PrismInstance,
    ray: &Ray,
    t_min: f64,
    t_max: f64,
    out: &mut Vec<Hit>,
    scratch: &mut Scratch,
) {
    let stats = &mut scratch.stats;
    let fig = inst.figure();
    if fig.is_empty() {
        return;
    }
    let local = inst.frame().ray(ray);
    let (o, d) = (local.origin, local.dir);
    // Step 1: the cap planes w = 0 and w = 1.
    let (t_lo, t_hi, lo_part, hi_part) = if d.z != 0.0 {
        let t0 = -o.z / d.z;
        let t1 = (1.0 - o.z) / d.z;
        if d.z > 0.0 {
            (t0, t1, Some(HitPart::BaseCap), Some(HitPart::TopCap))
        } else {
            (t1, t0, Some(HitPart::TopCap), Some(HitPart::BaseCap))
        }
    } else if o.z > 0.0 && o.z < 1.0 {
        (f64::NEG_INFINITY, f64::INFINITY, None, None)
    } else {
        return;
    };
    let o2 = Point::new(o.x, o.y);
    let m = d.x.abs().max(d.y.abs());
    if m == 0.0 {
        // The projection of the ray is a point.
        if contains_2d(fig, o2) {
            let mut push = |t: f64, entering: bool, part: Option<HitPart>| {
                if let Some(part) = part {
                    if t > t_min && t < t_max {
                        out.push(Hit { t, entering, part });
                    }
                }
            };
            push(t_lo, true, lo_part);
            push(t_hi, false, hi_part);
        }
        return;
    }
    // Steps 2–3: project along the extrusion (the local w axis) and cross the figure.
    let e = Vec2::new(d.x / m, d.y / m);
    let xs = &mut scratch.crossings;
    xs.clear();
    line_crossings_with(fig, o2, e, scratch.polish, stats, xs);
    for c in xs.iter_mut() {
        c.t /= m; // line parameter in units of e -> ray parameter
    }
    // Step 4: sort by distance.
    xs.sort_by(|a, b| a.t.total_cmp(&b.t));
    // Step 5: walk.
    walk(
        xs,
        (t_lo, lo_part),
        (t_hi, hi_part),
        fig.fill_rule(),
        t_min,
        t_max,
        out,
    );
}

fn walk(
    xs: &[RefCrossing],
    (t_lo, lo_part): (f64, Option<HitPart>),
    (t_hi, hi_part): (f64, Option<HitPart>),
    fill: FillRule,
    t_min: f64,
    t_max: f64,
    out: &mut Vec<Hit>,
) {
    let in_range = |t: f64| t > t_min && t < t_max;
    let mut i = 0;
    let mut w = 0;
    while i < xs.len() && xs[i].t <= t_lo {
        w += xs[i].sign;
        i += 1;
    }
    let mut inside = fill.is_inside(w);
    if inside && in_range(t_lo) {
        if let Some(part) = lo_part {
            out.push(Hit {
                t: t_lo,
                entering: true,
                part,
            });
        }
    }
    while i < xs.len() && xs[i].t < t_hi {
        let t = xs[i].t;
        let mut flip: Option<&RefCrossing> = None;
        let mut state = inside;
        while i < xs.len() && xs[i].t == t {
            w += xs[i].sign;
            let s = fill.is_inside(w);
            if s != state {
                flip = Some(&xs[i]);
                state = s;
            }
            i += 1;
        }
        if state != inside {
            inside = state;
            if in_range(t) {
                let c = flip.expect("a flip was seen");
                out.push(Hit {
                    t,
                    entering: inside,
                    part: HitPart::Side {
                        contour: c.contour,
                        element: c.element,
                        param: c.param,
                    },
                });
            }
        }
    }
    if inside && in_range(t_hi) {
        if let Some(part) = hi_part {
            out.push(Hit {
                t: t_hi,
                entering: false,
                part,
            });
        }
    }
}
