//! Triangle with vertex normals (one triangle of an SFF object 6; also the tessellation of
//! bicubic patches).

use glam::DVec3;

use super::{Hit, Leaf, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// A triangle; the shading normal interpolates the vertex normals. its hits carry their
/// barycentric coordinates ([`LocalHit::Barycentric`]).
#[derive(Clone, Debug)]
pub struct Triangle {
    p: [DVec3; 3],
    n: [DVec3; 3],
    /// Unit geometric normal, (p1 - p0) × (p2 - p0).
    ng: DVec3,
    material: MaterialId,
    /// One material per vertex (SFF surface 0: the surfaces are interpolated at each hit).
    vertex_materials: Option<[MaterialId; 3]>,
    /// Rays that see all three vertex normals from behind miss it (RTrace's back-face
    /// culling).
    cull_back: bool,
}

impl Triangle {
    /// Creates a triangle; `None` when degenerate or not finite. Vertex normals of zero length
    /// are replaced by the geometric normal.
    pub fn new(p: [DVec3; 3], n: [DVec3; 3], material: MaterialId) -> Option<Self> {
        if p.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let c = (p[1] - p[0]).cross(p[2] - p[0]);
        let len = c.length();
        let e = (p[1] - p[0]).length().max((p[2] - p[0]).length());
        if len.is_nan() || len <= 1e-20 * e * e {
            return None;
        }
        let mut ng = c / len;
        // The outside is where the vertex normals point, whatever the winding.
        if n.iter().map(|v| v.dot(ng)).sum::<f64>() < 0.0 {
            ng = -ng;
        }
        let n = n.map(|v| {
            let l = v.length();
            if l > 0.0 && l.is_finite() {
                v / l
            } else {
                ng
            }
        });
        Some(Triangle {
            p,
            n,
            ng,
            material,
            vertex_materials: None,
            cull_back: false,
        })
    }

    /// The triangle with one material per vertex, blended at each hit (the first is also its
    /// [`Leaf::material`]).
    pub fn with_vertex_materials(mut self, m: [MaterialId; 3]) -> Self {
        self.material = m[0];
        self.vertex_materials = Some(m);
        self
    }

    /// Whether all three vertex normals face away from `dir` (RTrace's back-face test).
    pub fn faces_away(&self, dir: DVec3) -> bool {
        self.n.iter().all(|n| dir.dot(*n) >= 0.0)
    }

    /// The triangle with back-face culling.
    pub fn culling_back_faces(mut self) -> Self {
        self.cull_back = true;
        self
    }

    /// Möller–Trumbore in f64, edges inclusive.
    #[inline]
    fn hit_tuv(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<(f64, f64, f64)> {
        let e1 = self.p[1] - self.p[0];
        let e2 = self.p[2] - self.p[0];
        let pv = ray.dir.cross(e2);
        let det = e1.dot(pv);
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let inv = 1.0 / det;
        let tv = ray.origin - self.p[0];
        let u = tv.dot(pv) * inv;
        if !(0.0..=1.0).contains(&u) {
            return None;
        }
        let qv = tv.cross(e1);
        let v = ray.dir.dot(qv) * inv;
        if v < 0.0 || u + v > 1.0 {
            return None;
        }
        let t = e2.dot(qv) * inv;
        (t > t_min && t < t_max).then_some((t, u, v))
    }
}

impl Shape for Triangle {
    fn bounds(&self) -> Aabb {
        Aabb::from_points(self.p).padded(0.0)
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        if self.cull_back && self.faces_away(ray.dir) {
            return None;
        }
        self.hit_tuv(ray, t_min, t_max).map(|(t, u, v)| {
            Hit::new(
                t,
                self.ng.dot(ray.dir) < 0.0,
                self,
                LocalHit::Barycentric { u, v },
            )
        })
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        out.extend(self.intersect(ray, t_min, t_max));
    }

    fn contains(&self, _p: DVec3) -> bool {
        false
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
    }
}

impl Leaf for Triangle {
    fn surface(&self, _ray: &Ray, hit: &Hit) -> LocalSurface {
        let LocalHit::Barycentric { u, v } = hit.local else {
            unreachable!("a triangle's hits carry their barycentric coordinates")
        };
        let w = 1.0 - u - v;
        // The barycentric point is on the triangle's plane up to a few ulps of the vertices.
        let p = self.p[0] * w + self.p[1] * u + self.p[2] * v;
        let p_err =
            (self.p[0].abs() * w.abs() + self.p[1].abs() * u.abs() + self.p[2].abs() * v.abs())
                * robust::gamma(8);
        let mut ns = self.n[0] * w + self.n[1] * u + self.n[2] * v;
        ns = ns.try_normalize().unwrap_or(self.ng);
        // Keep the shading normal on the geometric normal's side.
        if ns.dot(self.ng) < 0.0 {
            ns = -ns;
        }
        LocalSurface {
            p,
            p_err,
            ng: self.ng,
            ns,
        }
    }

    fn material(&self) -> MaterialId {
        self.material
    }

    fn vertex_materials(&self) -> Option<[MaterialId; 3]> {
        self.vertex_materials
    }

    fn is_flat(&self) -> bool {
        true
    }
}
