//! Open cone or cylinder (SFF object 4): a surface of revolution between a base circle and an
//! apex circle, without caps (as in RTrace).

use glam::DVec3;

use super::{Hit, Leaf, LocalHit, LocalSurface, MaterialId, Shape};
use crate::geometry::{robust, Aabb, Ray};

/// An open truncated cone from `base` (radius `rb`) to `apex` (radius `ra`); equal radii give a
/// cylinder. Its "outside" is away from the axis.
#[derive(Clone, Debug)]
pub struct Cone {
    base: DVec3,
    apex: DVec3,
    /// Unit axis from base to apex.
    axis: DVec3,
    height: f64,
    rb: f64,
    /// Radius change per unit of height.
    slope: f64,
    material: MaterialId,
}

impl Cone {
    /// Creates a cone; `None` when base and apex coincide or a radius is negative or both zero.
    pub fn new(base: DVec3, rb: f64, apex: DVec3, ra: f64, material: MaterialId) -> Option<Self> {
        let h = (apex - base).length();
        let bad = |x: f64| x.is_nan() || x < 0.0;
        if bad(rb) || bad(ra) || rb + ra == 0.0 || !h.is_finite() || h <= 0.0 {
            return None;
        }
        Some(Cone {
            base,
            apex,
            axis: (apex - base) / h,
            height: h,
            rb,
            slope: (ra - rb) / h,
            material,
        })
    }

    /// Roots of the quadratic |q⊥(t)|² = r(s(t))², filtered to the finite part of the surface.
    #[inline]
    fn roots(&self, ray: &Ray) -> ([f64; 2], usize) {
        let q0 = ray.origin - self.base;
        let s0 = q0.dot(self.axis);
        let ds = ray.dir.dot(self.axis);
        let p0 = q0 - self.axis * s0;
        let pd = ray.dir - self.axis * ds;
        let r0 = self.rb + self.slope * s0;
        let dr = self.slope * ds;
        let a = pd.length_squared() - dr * dr;
        let b = p0.dot(pd) - r0 * dr;
        let c = p0.length_squared() - r0 * r0;
        let mut out = [0.0; 2];
        let mut n = 0;
        let mut push = |t: f64| {
            let s = s0 + t * ds;
            // Only the sheet where the radius is non-negative belongs to the surface.
            if (0.0..=self.height).contains(&s) && r0 + dr * t >= 0.0 {
                out[n] = t;
                n += 1;
            }
        };
        let scale = pd.length_squared() + dr * dr;
        if a.abs() <= 1e-14 * scale {
            // Ray parallel to a generator: one root of the linear equation.
            if b != 0.0 {
                push(-c / (2.0 * b));
            }
        } else {
            let disc = b * b - a * c;
            if disc < 0.0 {
                return (out, 0);
            }
            let q = -b - b.signum() * disc.sqrt();
            let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
            let (t0, t1) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
            push(t0);
            push(t1);
        }
        (out, n)
    }

    /// Outward normal at a point (object space).
    fn normal_at(&self, p: DVec3) -> DVec3 {
        let q = p - self.base;
        let s = q.dot(self.axis);
        let radial = q - self.axis * s;
        let len = radial.length();
        let radial = if len > 0.0 {
            radial / len
        } else {
            self.axis.any_orthonormal_vector()
        };
        (radial - self.axis * self.slope).normalize()
    }
}

impl Shape for Cone {
    fn bounds(&self) -> Aabb {
        let rmax = self.rb.max(self.rb + self.slope * self.height);
        let r = DVec3::splat(rmax);
        Aabb::new(self.base.min(self.apex) - r, self.base.max(self.apex) + r).padded(0.0)
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        let (ts, n) = self.roots(ray);
        ts[..n]
            .iter()
            .copied()
            .find(|&t| t > t_min && t < t_max)
            .map(|t| {
                let ng = self.normal_at(ray.at(t));
                Hit::new(t, ng.dot(ray.dir) < 0.0, self, LocalHit::default())
            })
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        let (ts, n) = self.roots(ray);
        for &t in &ts[..n] {
            if t > t_min && t < t_max {
                let ng = self.normal_at(ray.at(t));
                out.push(Hit::new(
                    t,
                    ng.dot(ray.dir) < 0.0,
                    self,
                    LocalHit::default(),
                ));
            }
        }
    }

    fn contains(&self, _p: DVec3) -> bool {
        false
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>()
    }
}

impl Leaf for Cone {
    fn surface(&self, ray: &Ray, hit: &Hit) -> LocalSurface {
        // Re-project onto the surface along the radial direction: the quadratic's root can be
        // off by much more than an ulp for grazing rays (b² - ac cancels), the projected point
        // is on the surface up to a few ulps of the cone's own coordinates.
        let q = ray.at(hit.t) - self.base;
        let s = q.dot(self.axis).clamp(0.0, self.height);
        let radial = q - self.axis * s;
        let len = radial.length();
        let dir = if len > 0.0 {
            radial / len
        } else {
            self.axis.any_orthonormal_vector()
        };
        let p = self.base + self.axis * s + dir * (self.rb + self.slope * s);
        let size = self.base.abs().max_element()
            + self.height
            + self.rb.max(self.rb + self.slope * self.height);
        let p_err = robust::point_error(p, size * robust::gamma(16));
        let n = self.normal_at(p);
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
}
