//! Rays and axis-aligned boxes in world space.

use glam::DVec3;

/// A ray: `origin + t * dir` (dir need not be unit length; t is in units of dir).
#[derive(Clone, Copy, Debug)]
pub struct Ray {
    /// Start point, world space.
    pub origin: DVec3,
    /// Direction, world space; its length sets the unit of `t`.
    pub dir: DVec3,
}

impl Ray {
    /// Creates a ray.
    pub fn new(origin: DVec3, dir: DVec3) -> Self {
        Ray { origin, dir }
    }

    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// Axis-aligned box, world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub min: DVec3,
    /// Largest corner.
    pub max: DVec3,
}

impl Aabb {
    /// The empty box (min = +inf, max = -inf); `union` with it is the identity.
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::splat(f64::INFINITY),
        max: DVec3::splat(f64::NEG_INFINITY),
    };

    /// Whether the box contains no point.
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y && self.min.z <= self.max.z)
    }

    /// Smallest box containing both.
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// Whether `p` lies in the closed box.
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// The ray parameter interval `(t_enter, t_exit)` over which the ray is inside the closed
    /// box, clipped to `[t_min, t_max]`; `None` if it misses.
    pub fn ray_interval(&self, ray: &Ray, t_min: f64, t_max: f64) -> Option<(f64, f64)> {
        let mut lo = t_min;
        let mut hi = t_max;
        for k in 0..3 {
            let o = ray.origin[k];
            let d = ray.dir[k];
            if d == 0.0 {
                if o < self.min[k] || o > self.max[k] {
                    return None;
                }
                continue;
            }
            let inv = 1.0 / d;
            let (a, b) = {
                let a = (self.min[k] - o) * inv;
                let b = (self.max[k] - o) * inv;
                if a <= b {
                    (a, b)
                } else {
                    (b, a)
                }
            };
            lo = lo.max(a);
            hi = hi.min(b);
            if lo > hi {
                return None;
            }
        }
        Some((lo, hi))
    }
}
