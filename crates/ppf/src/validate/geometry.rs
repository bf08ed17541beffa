//! Geometry behind the contour checks: flattening with a bounded error, segment crossings and
//! scanline winding numbers. Used for warnings only, so a flattening tolerance is acceptable.

use kurbo::{CubicBez, ParamCurve, ParamCurveExtrema, PathSeg, Point};

use crate::model::Contour;

/// A closed polyline: the last point connects back to the first.
pub(super) type Polyline = Vec<Point>;

/// Flattens a contour with a tolerance relative to its size (1e-4 of its extent).
pub(super) fn flatten(contour: &Contour) -> Polyline {
    let size = contour
        .bounding_box()
        .map_or(0.0, |b| b.width().max(b.height()));
    let tolerance = (size * 1e-4).max(1e-12);
    let mut pts: Polyline = Vec::new();
    kurbo::flatten(contour.to_bez_path(), tolerance, |el| match el {
        kurbo::PathEl::MoveTo(p) | kurbo::PathEl::LineTo(p) if pts.last() != Some(&p) => {
            pts.push(p);
        }
        _ => {}
    });
    while pts.len() > 1 && pts.first() == pts.last() {
        pts.pop();
    }
    pts
}

/// Whether all control points lie on the chord (within 1e-9 of the chord length): the cubic is a
/// straight line.
pub(super) fn cubic_is_flat(c: &CubicBez) -> bool {
    let chord = c.p3 - c.p0;
    let len = chord.hypot();
    let dist = |p: Point| -> f64 {
        if len == 0.0 {
            (p - c.p0).hypot()
        } else {
            chord.cross(p - c.p0).abs() / len
        }
    };
    let size = len.max((c.p1 - c.p0).hypot()).max((c.p2 - c.p0).hypot());
    dist(c.p1) <= 1e-9 * size && dist(c.p2) <= 1e-9 * size
}

fn edges(poly: &Polyline) -> impl Iterator<Item = (Point, Point)> + '_ {
    let n = poly.len();
    (0..n).map(move |i| (poly[i], poly[(i + 1) % n]))
}

/// A monotone piece of a segment: x and y are monotone on `[t0, t1]`, so the box of any
/// sub-range is the box of its end points.
#[derive(Clone, Copy)]
struct Piece {
    seg: PathSeg,
    t0: f64,
    t1: f64,
}

/// The contour's segments split at their x and y extrema, without pieces shorter than
/// `1e-9 * size` (zero-length segments, extrema at t = 0): dropping them makes their neighbours
/// consecutive, as they are geometrically.
fn pieces(contour: &Contour, size: f64) -> Vec<Piece> {
    contour
        .segments()
        .flat_map(|s| {
            let seg = s.to_path_seg();
            seg.extrema_ranges().into_iter().map(move |r| Piece {
                seg,
                t0: r.start,
                t1: r.end,
            })
        })
        .filter(|p| (p.seg.eval(p.t1) - p.seg.eval(p.t0)).hypot() > 1e-9 * size)
        .collect()
}

fn bbox(p: Point, q: Point) -> kurbo::Rect {
    kurbo::Rect::from_points(p, q)
}

/// Whether two monotone pieces meet anywhere, except within `1e-6 * size` of `joint` (the point
/// that adjacent pieces share). Exact up to `1e-9 * size`: subdivision of the true curves, not of
/// a flattening.
fn pieces_meet(a: Piece, b: Piece, joint: Option<Point>, size: f64) -> bool {
    let stop = 1e-9 * size;
    let near_joint = 1e-6 * size;
    let mut stack = vec![(a.t0, a.t1, b.t0, b.t1)];
    let mut work = 0usize;
    while let Some((a0, a1, b0, b1)) = stack.pop() {
        work += 1;
        if work > 20_000 {
            // Only collinear overlaps need this much: they do meet.
            return true;
        }
        let (pa0, pa1) = (a.seg.eval(a0), a.seg.eval(a1));
        let (pb0, pb1) = (b.seg.eval(b0), b.seg.eval(b1));
        let (ba, bb) = (bbox(pa0, pa1), bbox(pb0, pb1));
        if ba.x1 < bb.x0 || bb.x1 < ba.x0 || ba.y1 < bb.y0 || bb.y1 < ba.y0 {
            continue;
        }
        let size_a = ba.width().max(ba.height());
        let size_b = bb.width().max(bb.height());
        if size_a <= stop && size_b <= stop {
            let at = ba.center();
            if joint.is_some_and(|j| (at - j).hypot() <= near_joint) {
                continue;
            }
            return true;
        }
        if size_a >= size_b {
            let m = 0.5 * (a0 + a1);
            stack.push((a0, m, b0, b1));
            stack.push((m, a1, b0, b1));
        } else {
            let m = 0.5 * (b0 + b1);
            stack.push((a0, a1, b0, m));
            stack.push((a0, a1, m, b1));
        }
    }
    false
}

fn pieces_box(p: &Piece) -> kurbo::Rect {
    bbox(p.seg.eval(p.t0), p.seg.eval(p.t1))
}

/// Whether a contour crosses or touches itself anywhere but at the joints of consecutive pieces.
pub(super) fn contour_self_intersects(contour: &Contour) -> bool {
    let size = contour
        .bounding_box()
        .map_or(0.0, |b| b.width().max(b.height()));
    if size == 0.0 {
        return false;
    }
    let ps = pieces(contour, size);
    let n = ps.len();
    let boxes: Vec<kurbo::Rect> = ps.iter().map(pieces_box).collect();
    for i in 0..n {
        for j in i + 1..n {
            if !boxes[i].overlaps(boxes[j]) && !touching(boxes[i], boxes[j]) {
                continue;
            }
            // Consecutive pieces share a joint; with two pieces they share both ends.
            let joint = if j == i + 1 {
                Some(ps[j].seg.eval(ps[j].t0))
            } else if i == 0 && j == n - 1 {
                Some(ps[i].seg.eval(ps[i].t0))
            } else {
                None
            };
            if n == 2 {
                // A two-piece contour meets at both joints: test the two halves of each.
                if halves_meet(ps[0], ps[1], size) {
                    return true;
                }
                continue;
            }
            if pieces_meet(ps[i], ps[j], joint, size) {
                return true;
            }
        }
    }
    false
}

fn touching(a: kurbo::Rect, b: kurbo::Rect) -> bool {
    a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1
}

/// For two pieces joined at both ends, split each in half so every pair shares at most one joint.
fn halves_meet(a: Piece, b: Piece, size: f64) -> bool {
    let half = |p: Piece| {
        let m = 0.5 * (p.t0 + p.t1);
        [Piece { t1: m, ..p }, Piece { t0: m, ..p }]
    };
    let (ha, hb) = (half(a), half(b));
    let start = a.seg.eval(a.t0);
    let end = a.seg.eval(a.t1);
    // a0-b1 share `start`, a1-b0 share `end`, a0-b0 and a1-b1 share nothing.
    pieces_meet(ha[0], hb[1], Some(start), size)
        || pieces_meet(ha[1], hb[0], Some(end), size)
        || pieces_meet(ha[0], hb[0], None, size)
        || pieces_meet(ha[1], hb[1], None, size)
}

/// Whether the outlines of two contours cross or touch.
fn contours_meet(a: &Contour, b: &Contour) -> bool {
    let size = a
        .bounding_box()
        .zip(b.bounding_box())
        .map_or(0.0, |(x, y)| x.union(y).width().max(x.union(y).height()));
    let (pa, pb) = (pieces(a, size), pieces(b, size));
    let bb: Vec<kurbo::Rect> = pb.iter().map(pieces_box).collect();
    pa.iter().any(|p| {
        let bp = pieces_box(p);
        pb.iter()
            .zip(&bb)
            .any(|(q, bq)| touching(bp, *bq) && pieces_meet(*p, *q, None, size))
    })
}

/// Area with a non-zero winding number (em²), by scanlines through the middle of every band
/// between vertex heights: exact for a polyline without crossings inside a band.
pub(super) fn enclosed_area(poly: &Polyline) -> f64 {
    let mut ys: Vec<f64> = poly.iter().map(|p| p.y).collect();
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    let mut area = 0.0;
    let mut xs: Vec<(f64, i32)> = Vec::new();
    for w in ys.windows(2) {
        let y = 0.5 * (w[0] + w[1]);
        xs.clear();
        for (a, b) in edges(poly) {
            if (a.y <= y) != (b.y <= y) {
                xs.push((
                    a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y),
                    if b.y > a.y { 1 } else { -1 },
                ));
            }
        }
        xs.sort_by(|p, q| p.0.total_cmp(&q.0));
        let mut winding = 0;
        for pair in xs.windows(2) {
            winding += pair[0].1;
            if winding != 0 {
                area += (pair[1].0 - pair[0].0) * (w[1] - w[0]);
            }
        }
    }
    area
}

/// Finds a region where the winding number is even and non-zero (filled under non-zero, empty
/// under even-odd) and returns the contours that wind around it, 0-based. When `only_crossing` is
/// set, such a region counts only if the contours around it cross each other (true overlaps, not
/// nested counters).
pub(super) fn fill_rule_difference(
    contours: &[Contour],
    polys: &[Polyline],
    only_crossing: bool,
) -> Option<Vec<usize>> {
    let mut ys: Vec<f64> = polys.iter().flatten().map(|p| p.y).collect();
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    if ys.len() < 2 {
        return None;
    }
    // Scanlines through the middle of each band between vertex heights (at most 512 of them).
    let bands = ys.len() - 1;
    let step = bands.div_ceil(512).max(1);
    let mut crossings: Vec<(f64, i32, usize)> = Vec::new();
    let mut reported: Vec<Vec<usize>> = Vec::new();
    for k in (0..bands).step_by(step) {
        let y = 0.5 * (ys[k] + ys[k + 1]);
        crossings.clear();
        for (ci, poly) in polys.iter().enumerate() {
            for (a, b) in edges(poly) {
                if (a.y <= y) != (b.y <= y) {
                    let x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
                    crossings.push((x, if b.y > a.y { 1 } else { -1 }, ci));
                }
            }
        }
        crossings.sort_by(|p, q| p.0.total_cmp(&q.0));
        let mut w = 0;
        for pair in crossings.windows(2) {
            w += pair[0].1;
            if w != 0 && w % 2 == 0 && pair[1].0 - pair[0].0 > 1e-9 {
                let xm = 0.5 * (pair[0].0 + pair[1].0);
                let mut around: Vec<usize> = (0..polys.len())
                    .filter(|&ci| {
                        crossings
                            .iter()
                            .filter(|c| c.2 == ci && c.0 > xm)
                            .map(|c| c.1)
                            .sum::<i32>()
                            != 0
                    })
                    .collect();
                around.sort_unstable();
                if reported.contains(&around) {
                    continue;
                }
                let crossing_pair = around.len() == 1
                    || around.iter().enumerate().any(|(i, &a)| {
                        around[i + 1..]
                            .iter()
                            .any(|&b| contours_meet(&contours[a], &contours[b]))
                    });
                if !only_crossing || crossing_pair {
                    return Some(around);
                }
                reported.push(around);
            }
        }
    }
    None
}
