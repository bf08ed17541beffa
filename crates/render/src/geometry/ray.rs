//! A ray in world (or object) space.

use glam::DVec3;

/// A ray `origin + t * dir`. `dir` need not be unit length; `t` is measured in units of `dir`,
/// so an affine transform of the ray keeps the same `t` for the same point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Start point.
    pub origin: DVec3,
    /// Direction (any non-zero length).
    pub dir: DVec3,
}

impl Ray {
    /// Creates a ray.
    pub fn new(origin: DVec3, dir: DVec3) -> Self {
        Ray { origin, dir }
    }

    /// The point at parameter `t`.
    #[inline]
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}
