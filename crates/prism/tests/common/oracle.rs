//! An independent point-in-figure oracle: winding number by recursive de Casteljau subdivision of
//! the original elements with a certified distance bound. It shares no code with the crate.
//!
//! For a horizontal ray from `p` to +x, a sub-curve whose control points all lie above / below
//! the ray, or all to its left, contributes nothing; one whose control points all lie to the right
//! contributes the change of its end points' classes (the curve lies in its control hull). Those
//! shortcuts are only taken when `p` is farther than `eps` from the sub-curve's control box;
//! otherwise the sub-curve is halved. A sub-curve whose control box has shrunk below `eps` while
//! still within `eps` of `p` proves `p` lies within `3·eps` of the outline: the oracle then
//! abstains. So a verdict certifies that `p` is farther than `eps` from the outline, and an
//! abstention that it is within `3·eps`.

use kurbo::{CubicBez, Point};
use prismtext_ppf::{Glyph, Segment};

/// Outcome of the oracle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Oracle {
    /// Winding number of the outline around the point.
    Winding(i32),
    /// The point lies within `3·eps` of the outline: no verdict.
    Near,
}

fn above(y: f64, p: Point) -> bool {
    y > p.y
}

fn line_winding(a: Point, b: Point, p: Point, eps: f64) -> Option<i32> {
    // Distance from p to the segment.
    let d = b - a;
    let len2 = d.hypot2();
    let s = if len2 > 0.0 {
        ((p - a).dot(d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    if (a + d * s - p).hypot() <= eps {
        return None;
    }
    let (ca, cb) = (above(a.y, p), above(b.y, p));
    if ca == cb {
        return Some(0);
    }
    if a.x.max(b.x) < p.x {
        return Some(0);
    }
    let net = if cb { 1 } else { -1 };
    if a.x.min(b.x) > p.x {
        return Some(net);
    }
    let d = b - a;
    let cross = d.x * (p.y - a.y) - d.y * (p.x - a.x);
    // p to the left of a upward edge (cross > 0 for upward d) means the crossing is to its right.
    let left_of_edge = cross > 0.0;
    let upward = cb;
    Some(if left_of_edge == upward { net } else { 0 })
}

fn cubic_winding(c: &CubicBez, p: Point, eps: f64, depth: u32) -> Option<i32> {
    let pts = [c.p0, c.p1, c.p2, c.p3];
    let xmax = pts.iter().map(|q| q.x).fold(f64::NEG_INFINITY, f64::max);
    let xmin = pts.iter().map(|q| q.x).fold(f64::INFINITY, f64::min);
    let ymax = pts.iter().map(|q| q.y).fold(f64::NEG_INFINITY, f64::max);
    let ymin = pts.iter().map(|q| q.y).fold(f64::INFINITY, f64::min);
    let near_box = p.x >= xmin - eps && p.x <= xmax + eps && p.y >= ymin - eps && p.y <= ymax + eps;
    if near_box {
        if (xmax - xmin).max(ymax - ymin) < eps || depth > 80 {
            return None;
        }
        return split(c, p, eps, depth);
    }
    let ca = pts.map(|q| above(q.y, p));
    if ca.iter().all(|&b| b) || ca.iter().all(|&b| !b) {
        return Some(0);
    }
    if xmax < p.x {
        return Some(0);
    }
    let (c0, c3) = (ca[0], ca[3]);
    if xmin > p.x {
        return Some(match (c0, c3) {
            (false, true) => 1,
            (true, false) => -1,
            _ => 0,
        });
    }
    split(c, p, eps, depth)
}

fn split(c: &CubicBez, p: Point, eps: f64, depth: u32) -> Option<i32> {
    // de Casteljau halving, written out (independent of kurbo's subdivide).
    let m01 = c.p0.midpoint(c.p1);
    let m12 = c.p1.midpoint(c.p2);
    let m23 = c.p2.midpoint(c.p3);
    let m012 = m01.midpoint(m12);
    let m123 = m12.midpoint(m23);
    let mid = m012.midpoint(m123);
    let l = CubicBez::new(c.p0, m01, m012, mid);
    let r = CubicBez::new(mid, m123, m23, c.p3);
    Some(cubic_winding(&l, p, eps, depth + 1)? + cubic_winding(&r, p, eps, depth + 1)?)
}

/// Winding number of the glyph's outline around `p` (certified: `p` is farther than `eps` from
/// it), or `Near` (within `3·eps`).
pub fn winding(glyph: &Glyph, p: Point, eps: f64) -> Oracle {
    let mut w = 0;
    for contour in &glyph.contours {
        if contour.elements.is_empty() {
            continue;
        }
        for seg in contour.segments() {
            let r = match seg {
                Segment::Line(l) => line_winding(l.p0, l.p1, p, eps),
                Segment::Cubic(c) => cubic_winding(&c, p, eps, 0),
            };
            match r {
                Some(k) => w += k,
                None => return Oracle::Near,
            }
        }
    }
    Oracle::Winding(w)
}
