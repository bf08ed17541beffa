//! Rays and axis-aligned boxes in world space: the one vocabulary of the prism core and the
//! renderer (which re-exports both from its `geometry` module).

use glam::DVec3;

/// A ray `origin + t * dir`. `dir` need not be unit length; `t` is measured in units of `dir`,
/// so an affine transform of the ray keeps the same `t` for the same point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Start point.
    pub origin: DVec3,
    /// Direction (any non-zero length); its length sets the unit of `t`.
    pub dir: DVec3,
}

impl Ray {
    /// Creates a ray.
    #[inline]
    pub fn new(origin: DVec3, dir: DVec3) -> Self {
        Ray { origin, dir }
    }

    /// The point at parameter `t`.
    #[inline]
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

/// An axis-aligned box. The empty box has `min = +inf`, `max = -inf`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub min: DVec3,
    /// Largest corner.
    pub max: DVec3,
}

impl Default for Aabb {
    fn default() -> Self {
        Aabb::EMPTY
    }
}

impl Aabb {
    /// The empty box (min = +inf, max = -inf); `union` with it is the identity.
    pub const EMPTY: Aabb = Aabb {
        min: DVec3::INFINITY,
        max: DVec3::NEG_INFINITY,
    };

    /// A box from two corners in any order.
    #[inline]
    pub fn new(a: DVec3, b: DVec3) -> Self {
        Aabb {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// The smallest box holding all points.
    pub fn from_points(points: impl IntoIterator<Item = DVec3>) -> Self {
        points
            .into_iter()
            .fold(Aabb::EMPTY, |b, p| b.union_point(p))
    }

    /// Whether the box contains no point.
    #[inline]
    pub fn is_empty(&self) -> bool {
        !(self.min.x <= self.max.x && self.min.y <= self.max.y && self.min.z <= self.max.z)
    }

    /// Whether all coordinates are finite (an unbounded shape makes an infinite box).
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.min.is_finite() && self.max.is_finite()
    }

    /// Smallest box containing both.
    #[inline]
    pub fn union(&self, other: &Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// Smallest box holding this one and a point.
    #[inline]
    pub fn union_point(&self, p: DVec3) -> Aabb {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    /// Overlap of two boxes (possibly empty).
    #[inline]
    pub fn intersection(&self, o: &Aabb) -> Aabb {
        Aabb {
            min: self.min.max(o.min),
            max: self.max.min(o.max),
        }
    }

    /// Centre point.
    #[inline]
    pub fn center(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    /// Edge lengths (zero for the empty box).
    #[inline]
    pub fn size(&self) -> DVec3 {
        if self.is_empty() {
            DVec3::ZERO
        } else {
            self.max - self.min
        }
    }

    /// Surface area (0 for the empty box).
    #[inline]
    pub fn surface_area(&self) -> f64 {
        let d = self.size();
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }

    /// Index (0, 1, 2) of the longest axis.
    #[inline]
    pub fn longest_axis(&self) -> usize {
        let d = self.size();
        if d.x >= d.y && d.x >= d.z {
            0
        } else if d.y >= d.z {
            1
        } else {
            2
        }
    }

    /// Whether `p` lies in the closed box.
    #[inline]
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// The box grown by a relative margin of its largest coordinate magnitude plus `abs`
    /// (world units), used to make boxes conservative against rounding.
    pub fn padded(&self, abs: f64) -> Aabb {
        if self.is_empty() {
            return *self;
        }
        let m = self.min.abs().max(self.max.abs()).max_element();
        let pad = DVec3::splat(abs + m * 1e-12);
        Aabb {
            min: self.min - pad,
            max: self.max + pad,
        }
    }

    /// Applies a function to the 8 corners and bounds the result.
    pub fn map_corners(&self, f: impl Fn(DVec3) -> DVec3) -> Aabb {
        if self.is_empty() {
            return *self;
        }
        let mut b = Aabb::EMPTY;
        for i in 0..8 {
            let p = DVec3::new(
                if i & 1 == 0 { self.min.x } else { self.max.x },
                if i & 2 == 0 { self.min.y } else { self.max.y },
                if i & 4 == 0 { self.min.z } else { self.max.z },
            );
            b = b.union_point(f(p));
        }
        b
    }

    /// The ray parameter interval `(t_enter, t_exit)` over which the ray is inside the closed
    /// box, clipped to `[t_min, t_max]`; `None` if it misses. Exact slabs, one division per
    /// axis, an axis-parallel ray handled apart (the prism core's entry test).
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

    /// Slab test for a culling box: the parameter interval `(t0, t1)` where the ray is inside
    /// the box, clipped to `(t_min, t_max)`, its exit padded by a few ulps; `None` when it
    /// misses. `inv_dir` is `1 / ray.dir` per component (computed once per ray by the caller).
    #[inline]
    pub fn hit_interval(
        &self,
        ray: &Ray,
        inv_dir: DVec3,
        t_min: f64,
        t_max: f64,
    ) -> Option<(f64, f64)> {
        let t_a = (self.min - ray.origin) * inv_dir;
        let t_b = (self.max - ray.origin) * inv_dir;
        // NaN (0 * inf when the origin lies on a slab plane and dir is 0 on that axis) must not
        // reject the box: min/max of glam ignore NaN in the favourable direction only, so
        // handle it explicitly.
        let lo = t_a.min(t_b);
        let hi = t_a.max(t_b);
        let mut t0 = t_min;
        let mut t1 = t_max;
        for k in 0..3 {
            let (l, h) = (lo[k], hi[k]);
            if l > t0 {
                t0 = l;
            }
            if h < t1 {
                t1 = h;
            }
        }
        // Pad the exit by a few ulps: the slab computation rounds, and a ray grazing a face
        // must not miss a box whose contents it touches.
        // (One multiplication: 4 and EPSILON are powers of two, so `|t1| * 4 * EPSILON` is
        // exactly `|t1| * (4 EPSILON)`.)
        let t1 = t1 + t1.abs() * (4.0 * f64::EPSILON);
        (t0 <= t1).then_some((t0, t1))
    }
}
