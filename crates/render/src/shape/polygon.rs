//! Planar polygon (one polygon of an SFF object 5).

use glam::{DVec2, DVec3};

use super::{Hit, Leaf, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// A planar polygon with any number of vertices (even-odd inside rule, so self-intersecting
/// outlines behave like RTrace's). One side is "outside": the side of `(v1 − v0) × (v2 − v0)`,
/// as in RTrace (the plane itself is Newell's, robust for nearly collinear first vertices).
#[derive(Clone, Debug)]
pub struct Polygon {
    /// Unit plane normal (Newell).
    normal: DVec3,
    /// Plane offset: normal · p for points of the plane.
    offset: f64,
    /// Axes kept when projecting to 2D (the two other than the dominant normal axis).
    axes: (usize, usize),
    /// Vertices projected to those axes.
    verts2: Vec<DVec2>,
    /// For a strictly convex outline (the common quad): its edges, oriented so that the
    /// inside is on their left, for a test without divisions.
    convex: Option<Vec<Edge2>>,
    bounds: Aabb,
    /// Largest coordinate magnitude (scales the error bound).
    size: f64,
    material: MaterialId,
    /// Rays that see the polygon from behind its normal miss it (RTrace's back-face culling).
    cull_back: bool,
}

/// A directed edge of a convex outline in the projection: `a` and `b - a`.
#[derive(Clone, Copy, Debug)]
struct Edge2 {
    a: DVec2,
    d: DVec2,
}

/// The edges of `v` oriented with the inside on their left, if the outline is strictly convex
/// and simple (every turn the same way and one turn in all; a pentagram turns twice).
fn convex_edges(v: &[DVec2]) -> Option<Vec<Edge2>> {
    let n = v.len();
    let edge = |i: usize| v[(i + 1) % n] - v[i];
    let mut sign = 0.0;
    let mut turning = 0.0;
    for i in 0..n {
        let (e, f) = (edge(i), edge((i + 1) % n));
        let c = e.perp_dot(f);
        if c == 0.0 || !c.is_finite() || (sign != 0.0 && c.signum() != sign) {
            return None;
        }
        sign = c.signum();
        turning += c.atan2(e.dot(f));
    }
    if (turning.abs() - std::f64::consts::TAU).abs() > 1e-6 {
        return None;
    }
    Some(
        (0..n)
            .map(|i| {
                let (a, b) = if sign > 0.0 {
                    (v[i], v[(i + 1) % n])
                } else {
                    (v[(i + 1) % n], v[i])
                };
                Edge2 { a, d: b - a }
            })
            .collect(),
    )
}

impl Polygon {
    /// Creates a polygon; `None` for fewer than 3 vertices, non-finite coordinates or a
    /// degenerate (zero-area) outline.
    pub fn new(verts: &[DVec3], material: MaterialId) -> Option<Self> {
        if verts.len() < 3 || verts.iter().any(|v| !v.is_finite()) {
            return None;
        }
        // Newell's normal: robust for non-convex and slightly non-planar outlines.
        let c = verts.iter().copied().sum::<DVec3>() / verts.len() as f64;
        let mut n = DVec3::ZERO;
        for i in 0..verts.len() {
            let a = verts[i] - c;
            let b = verts[(i + 1) % verts.len()] - c;
            n += a.cross(b);
        }
        let len = n.length();
        let bounds = Aabb::from_points(verts.iter().copied());
        let size = bounds.min.abs().max(bounds.max.abs()).max_element();
        let extent = bounds.size().max_element();
        if len.is_nan() || len <= 1e-20 * extent * extent {
            return None;
        }
        // The raw normal's side is RTrace's: that of its first three vertices (which the
        // Strauss model's incidence factor reads), for concave outlines too.
        let first = (verts[1] - verts[0]).cross(verts[2] - verts[0]);
        let normal = if first.dot(n) < 0.0 { -n / len } else { n / len };
        let dominant = normal.abs().max_position();
        let axes = match dominant {
            0 => (1, 2),
            1 => (2, 0),
            _ => (0, 1),
        };
        let verts2: Vec<DVec2> = verts
            .iter()
            .map(|v| DVec2::new(v[axes.0], v[axes.1]))
            .collect();
        Some(Polygon {
            normal,
            offset: normal.dot(c),
            axes,
            convex: convex_edges(&verts2),
            verts2,
            bounds: bounds.padded(extent * 1e-9),
            size,
            material,
            cull_back: false,
        })
    }

    /// The unit normal (the side of its first three vertices).
    pub fn normal(&self) -> DVec3 {
        self.normal
    }

    /// The polygon with back-face culling: rays seeing it from behind its normal miss it.
    pub fn culling_back_faces(mut self) -> Self {
        self.cull_back = true;
        self
    }

    /// Even-odd point-in-polygon in the projection; a crossing counts at an edge's lower end
    /// and not its upper one, so a ray through a vertex counts once.
    fn inside_2d(&self, p: DVec2) -> bool {
        if let Some(edges) = &self.convex {
            // Inside or on every edge's left, up to the rounding of the edge function (so a
            // point on an edge shared with a neighbour is inside both, never neither).
            return edges.iter().all(|e| {
                let (x, y) = (e.d.x * (p.y - e.a.y), e.d.y * (p.x - e.a.x));
                x - y >= -(x.abs() + y.abs()) * robust::gamma(3)
            });
        }
        let mut inside = false;
        let n = self.verts2.len();
        let mut j = n - 1;
        for i in 0..n {
            let (a, b) = (self.verts2[j], self.verts2[i]);
            if (a.y > p.y) != (b.y > p.y) {
                let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
                if p.x < x {
                    inside = !inside;
                }
            }
            j = i;
        }
        inside
    }

    #[inline]
    fn hit_t(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<f64> {
        let denom = self.normal.dot(ray.dir);
        if denom == 0.0 {
            return None;
        }
        let t = (self.offset - self.normal.dot(ray.origin)) / denom;
        if !(t > t_min && t < t_max) {
            return None;
        }
        let p = ray.at(t);
        self.inside_2d(DVec2::new(p[self.axes.0], p[self.axes.1]))
            .then_some(t)
    }
}

impl Shape for Polygon {
    fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        if self.cull_back && ray.dir.dot(self.normal) >= 0.0 {
            return None;
        }
        self.hit_t(ray, t_min, t_max)
            .map(|t| Hit::new(t, self.normal.dot(ray.dir) < 0.0, self, LocalHit::default()))
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        out.extend(self.intersect(ray, t_min, t_max));
    }

    fn contains(&self, _p: DVec3) -> bool {
        false
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
            + self.verts2.capacity() * std::mem::size_of::<DVec2>()
            + self
                .convex
                .as_ref()
                .map_or(0, |e| e.capacity() * std::mem::size_of::<Edge2>())
    }
}

impl Leaf for Polygon {
    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface {
        // Re-project onto the plane (the division for t loses digits for grazing rays).
        let p = ray.at(hit.t);
        let p = p - self.normal * (self.normal.dot(p) - self.offset);
        let p_err = robust::point_error(p, self.size * robust::gamma(16));
        LocalSurface {
            p,
            p_err,
            ng: self.normal,
            ns: self.normal,
        }
    }

    fn material(&self) -> MaterialId {
        self.material
    }

    fn is_flat(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quad(pts: &[(f64, f64)]) -> Polygon {
        let v: Vec<DVec3> = pts.iter().map(|&(x, y)| DVec3::new(x, y, 0.0)).collect();
        Polygon::new(&v, MaterialId(0)).unwrap()
    }

    /// The even-odd crossing count, the answer for any outline.
    fn crossing_rule(poly: &Polygon, p: DVec2) -> bool {
        let general = Polygon {
            convex: None,
            ..poly.clone()
        };
        general.inside_2d(p)
    }

    #[test]
    fn convex_outlines_take_the_edge_test_and_agree_with_the_crossing_rule() {
        let shapes = [
            quad(&[(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0)]),
            quad(&[(0.0, 0.0), (0.0, 1.0), (2.0, 1.0), (2.0, 0.0)]),
            quad(&[(0.0, 0.0), (3.0, -1.0), (4.0, 2.0), (1.0, 3.0), (-1.0, 1.5)]),
        ];
        for poly in &shapes {
            assert!(poly.convex.is_some());
            for i in 0..60 {
                for j in 0..60 {
                    // Off-grid points: never exactly on an edge.
                    let p = DVec2::new(-1.3 + i as f64 * 0.0937, -1.2 + j as f64 * 0.0791);
                    assert_eq!(poly.inside_2d(p), crossing_rule(poly, p), "{p:?}");
                }
            }
        }
    }

    #[test]
    fn non_convex_and_star_outlines_keep_the_crossing_rule() {
        let l_shape = quad(&[
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ]);
        assert!(l_shape.convex.is_none());
        let star: Vec<(f64, f64)> = (0..5)
            .map(|k| {
                let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
                (a.cos(), a.sin())
            })
            .collect();
        let star = quad(&star);
        assert!(star.convex.is_none(), "a pentagram turns twice");
        // Its centre is wound twice: outside by even-odd.
        assert!(!star.inside_2d(DVec2::ZERO));
    }

    #[test]
    fn points_on_a_shared_edge_are_inside_both_neighbours() {
        let left = quad(&[(0.0, 0.0), (0.3, 0.0), (0.7, 1.0), (0.0, 1.0)]);
        let right = quad(&[(0.3, 0.0), (1.0, 0.0), (1.0, 1.0), (0.7, 1.0)]);
        for k in 0..=1000 {
            let s = k as f64 / 1000.0;
            let p = DVec2::new(0.3 + 0.4 * s, s);
            assert!(left.inside_2d(p) || right.inside_2d(p), "crack at {p:?}");
        }
    }
}
