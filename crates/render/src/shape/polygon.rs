//! Planar polygon (one polygon of an SFF object 5).

use glam::{DVec2, DVec3};

use super::{Hit, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// A planar polygon with any number of vertices (even-odd inside rule, so self-intersecting
/// outlines behave like RTrace's). One side is "outside": the side of the Newell normal of the
/// vertex order.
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
    bounds: Aabb,
    /// Largest coordinate magnitude (scales the error bound).
    size: f64,
    material: MaterialId,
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
        let normal = n / len;
        let dominant = normal.abs().max_position();
        let axes = match dominant {
            0 => (1, 2),
            1 => (2, 0),
            _ => (0, 1),
        };
        Some(Polygon {
            normal,
            offset: normal.dot(c),
            axes,
            verts2: verts
                .iter()
                .map(|v| DVec2::new(v[axes.0], v[axes.1]))
                .collect(),
            bounds: bounds.padded(extent * 1e-9),
            size,
            material,
        })
    }

    /// Even-odd point-in-polygon in the projection; a crossing counts at an edge's lower end
    /// and not its upper one, so a ray through a vertex counts once.
    fn inside_2d(&self, p: DVec2) -> bool {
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
        self.hit_t(ray, t_min, t_max)
            .map(|t| Hit::new(t, self.normal.dot(ray.dir) < 0.0, self, LocalHit::default()))
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        out.extend(self.intersect(ray, t_min, t_max));
    }

    fn contains(&self, _p: DVec3) -> bool {
        false
    }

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

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>() + self.verts2.capacity() * std::mem::size_of::<DVec2>()
    }
}
