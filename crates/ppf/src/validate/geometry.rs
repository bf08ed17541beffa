//! Geometry behind the contour checks: flattening with a bounded error, segment crossings and
//! scanline winding numbers. Used for warnings only, so a flattening tolerance is acceptable.

use kurbo::{CubicBez, Point};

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

fn orient(a: Point, b: Point, c: Point) -> f64 {
    (b - a).cross(c - a)
}

/// Proper crossing of segments ab and cd (touching at an endpoint does not count).
fn segments_cross(a: Point, b: Point, c: Point, d: Point) -> bool {
    if a.x.max(b.x) < c.x.min(d.x)
        || c.x.max(d.x) < a.x.min(b.x)
        || a.y.max(b.y) < c.y.min(d.y)
        || c.y.max(d.y) < a.y.min(b.y)
    {
        return false;
    }
    let o1 = orient(a, b, c);
    let o2 = orient(a, b, d);
    let o3 = orient(c, d, a);
    let o4 = orient(c, d, b);
    o1 * o2 < 0.0 && o3 * o4 < 0.0
}

fn edges(poly: &Polyline) -> impl Iterator<Item = (Point, Point)> + '_ {
    let n = poly.len();
    (0..n).map(move |i| (poly[i], poly[(i + 1) % n]))
}

/// Whether a closed polyline crosses itself (non-adjacent edges crossing properly).
pub(super) fn self_intersects(poly: &Polyline) -> bool {
    let n = poly.len();
    if n < 4 {
        return false;
    }
    let e: Vec<(Point, Point)> = edges(poly).collect();
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            if segments_cross(e[i].0, e[i].1, e[j].0, e[j].1) {
                return true;
            }
        }
    }
    false
}

fn boundaries_cross(a: &Polyline, b: &Polyline) -> bool {
    let bb = |p: &Polyline| {
        p.iter().fold(
            kurbo::Rect::new(f64::MAX, f64::MAX, f64::MIN, f64::MIN),
            |r, q| kurbo::Rect::new(r.x0.min(q.x), r.y0.min(q.y), r.x1.max(q.x), r.y1.max(q.y)),
        )
    };
    if bb(a).intersect(bb(b)).is_zero_area() && !bb(a).overlaps(bb(b)) {
        return false;
    }
    edges(a).any(|(p, q)| edges(b).any(|(r, s)| segments_cross(p, q, r, s)))
}

/// Finds a region where the winding number is even and non-zero (filled under non-zero, empty
/// under even-odd) and returns the contours that wind around it, 0-based. When `only_crossing` is
/// set, such a region counts only if the contours around it cross each other (true overlaps, not
/// nested counters).
pub(super) fn fill_rule_difference(polys: &[Polyline], only_crossing: bool) -> Option<Vec<usize>> {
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
                            .any(|&b| boundaries_cross(&polys[a], &polys[b]))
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
