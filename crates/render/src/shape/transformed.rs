//! A shape under an affine object-to-world transform (SFF record 65), for shapes that cannot
//! absorb a transform into their own data (spheres become ellipsoids, boxes parallelepipeds).

use glam::DVec3;

use super::{Hit, Shape};
use crate::geometry::{Aabb, Affine, Ray};

/// `inner` seen through `xf`. The builder flattens transforms so that `inner` never contains
/// another `Transformed`: a hit carries exactly one transform.
pub struct Transformed {
    inner: Box<dyn Shape>,
    xf: Affine,
    bounds: Aabb,
}

impl Transformed {
    /// Wraps a shape.
    pub fn new(inner: Box<dyn Shape>, xf: Affine) -> Self {
        let bounds = inner.bounds().map_corners(|p| xf.point(p)).padded(0.0);
        Transformed { inner, xf, bounds }
    }
}

impl Shape for Transformed {
    fn bounds(&self) -> Aabb {
        self.bounds
    }

    fn intersect<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64) -> Option<Hit<'a>> {
        let local = self.xf.inv_ray(ray);
        self.inner.intersect(&local, t_min, t_max).map(|mut h| {
            debug_assert!(h.xf.is_none(), "nested transforms must be flattened");
            h.xf = Some(&self.xf);
            h
        })
    }

    fn occluded(&self, ray: &Ray, t_min: f64, t_max: f64) -> bool {
        self.inner.occluded(&self.xf.inv_ray(ray), t_min, t_max)
    }

    fn intersect_all<'a>(&'a self, ray: &Ray, t_min: f64, t_max: f64, out: &mut Vec<Hit<'a>>) {
        let start = out.len();
        self.inner
            .intersect_all(&self.xf.inv_ray(ray), t_min, t_max, out);
        for h in &mut out[start..] {
            h.xf = Some(&self.xf);
        }
    }

    fn contains(&self, p: DVec3) -> bool {
        self.inner.contains(self.xf.inv_point(p))
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Self>() + self.inner.memory_bytes()
    }

    fn leaf_count(&self) -> usize {
        self.inner.leaf_count()
    }
}
