//! Sphere (SFF object 1).

use glam::DVec3;

use super::{Hit, Leaf, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// A sphere by centre and radius, object units.
#[derive(Clone, Debug)]
pub struct Sphere {
    center: DVec3,
    radius: f64,
    material: MaterialId,
}

impl Sphere {
    /// Creates a sphere; `radius` must be positive and finite (checked by the builder).
    pub fn new(center: DVec3, radius: f64, material: MaterialId) -> Self {
        Sphere {
            center,
            radius,
            material,
        }
    }

    /// The two roots (t0 <= t1), if the ray meets the sphere's surface.
    ///
    /// The discriminant is computed from the distance of the centre to the ray's line
    /// (|oc - (b/a) d|), not from b² - ac, which loses every digit for far, small spheres.
    #[inline]
    fn roots(&self, ray: &Ray) -> Option<(f64, f64)> {
        let oc = ray.origin - self.center;
        let a = ray.dir.length_squared();
        let b = oc.dot(ray.dir);
        let perp = oc - ray.dir * (b / a);
        let r2 = self.radius * self.radius;
        let disc = r2 - perp.length_squared();
        if disc < 0.0 {
            return None;
        }
        let c = oc.length_squared() - r2;
        let q = -b - b.signum() * (a * disc).sqrt();
        if q == 0.0 {
            // b == 0 and disc == 0: tangent ray through the centre's foot point.
            return Some((0.0, 0.0));
        }
        let (t0, t1) = (q / a, c / q);
        Some(if t0 <= t1 { (t0, t1) } else { (t1, t0) })
    }
}

impl Shape for Sphere {
    fn bounds(&self) -> Aabb {
        let r = DVec3::splat(self.radius);
        Aabb::new(self.center - r, self.center + r).padded(0.0)
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        let (t0, t1) = self.roots(ray)?;
        if t0 > t_min && t0 < t_max {
            Some(Hit::new(t0, true, self, LocalHit::default()))
        } else if t1 > t_min && t1 < t_max {
            Some(Hit::new(t1, false, self, LocalHit::default()))
        } else {
            None
        }
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        if let Some((t0, t1)) = self.roots(ray) {
            for (t, entering) in [(t0, true), (t1, false)] {
                if t > t_min && t < t_max {
                    out.push(Hit::new(t, entering, self, LocalHit::default()));
                }
            }
        }
    }

    fn contains(&self, p: DVec3) -> bool {
        (p - self.center).length_squared() <= self.radius * self.radius
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
    }
}

impl Leaf for Sphere {
    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface {
        // Re-project onto the sphere: the projected point is accurate to a few ulps of its own
        // magnitude, whatever the error of t.
        let q = ray.at(hit.t) - self.center;
        let len = q.length();
        let n = if len > 0.0 { q / len } else { DVec3::Z };
        let p = self.center + n * self.radius;
        let p_err =
            robust::point_error(p, 0.0) + (self.center.abs() + self.radius) * robust::gamma(6);
        LocalSurface {
            p,
            p_err,
            ng: n,
            ns: n,
        }
    }

    fn material(&self) -> MaterialId {
        self.material
    }

    fn is_convex(&self) -> bool {
        true
    }
}
