//! The scene's acceleration behind one interface: nearest hits ([`SceneAccel::intersect`]) and
//! shadow queries ([`SceneAccel::occluded`]). Inside, a ray goes to the BVH or to a light or eye
//! buffer over the BVH's members; the integrator never chooses.

use glam::DVec3;

use super::{Bvh, LightBuffer};
use crate::geometry::{Aabb, Ray};
use crate::light::Light;
use crate::shape::{Hit, Shape};

/// Scenes with at most this many members trace shadow and camera rays through their BVH alone
/// (for one member a buffer has nothing to choose).
const BUFFER_MIN_MEMBERS: usize = 1;

/// Which buffers [`SceneAccel::new`] may build.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Buffers {
    /// None: every ray descends the BVH.
    None,
    /// The eye buffer for camera rays only (no shadow rays are traced).
    Eye,
    /// The eye buffer and one light buffer per point or spot light.
    EyeAndLights,
}

/// The acceleration of one world: its BVH and the buffers over the BVH's members.
///
/// Contract: [`SceneAccel::intersect`] returns what `bvh.intersect(ray, 0, inf)` returns, and
/// [`SceneAccel::occluded`] what `bvh.occluded(ray, 0, t_max)` returns, whichever structure
/// answers; the buffers change the cost, never the answer.
pub struct SceneAccel<'w> {
    bvh: &'w Bvh,
    /// The world boxes of the BVH's members (shared by the buffers).
    member_bounds: Vec<Aabb>,
    /// Per light: a light buffer (point and spot lights).
    light_buffers: Vec<Option<LightBuffer>>,
    /// The same cells around the eye, for camera rays.
    eye_buffer: Option<LightBuffer>,
}

/// Per thread and light: the leaf that blocked the last shadow ray toward the light, tested
/// first by the next one (neighbouring shadow rays are usually blocked by the same glyph).
/// Only the boolean answer is used, so the picture depends neither on the cache nor on the
/// thread count.
pub struct ShadowCache<'w> {
    last: Vec<Option<&'w dyn Shape>>,
}

impl<'w> ShadowCache<'w> {
    /// An empty cache for `lights` lights.
    pub fn new(lights: usize) -> Self {
        ShadowCache {
            last: vec![None; lights],
        }
    }
}

impl<'w> SceneAccel<'w> {
    /// The acceleration of `bvh`, seen from `eye`, lit by `lights`.
    pub fn new(bvh: &'w Bvh, eye: DVec3, lights: &[Light], buffers: Buffers) -> Self {
        let members = bvh.prims();
        let member_bounds: Vec<Aabb> = members.iter().map(|m| m.bounds()).collect();
        let buffered = buffers != Buffers::None && members.len() > BUFFER_MIN_MEMBERS;
        let light_buffers = lights
            .iter()
            .map(|l| {
                (buffered && buffers == Buffers::EyeAndLights && !l.is_jittered())
                    .then(|| LightBuffer::new(l.position, &member_bounds))
            })
            .collect();
        let eye_buffer = buffered.then(|| LightBuffer::new(eye, &member_bounds));
        SceneAccel {
            bvh,
            member_bounds,
            light_buffers,
            eye_buffer,
        }
    }

    /// The nearest hit along the ray with `t` in `(0, inf)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<Hit<'w>> {
        match &self.eye_buffer {
            Some(eb) if eb.starts_here(ray) => eb.nearest(
                self.bvh.prims(),
                &self.member_bounds,
                ray,
                0.0,
                f64::INFINITY,
            ),
            _ => self.bvh.intersect(ray, 0.0, f64::INFINITY),
        }
    }

    /// [`SceneAccel::intersect`] ignoring every hit of the leaf `skip` (rays leaving a convex
    /// solid from a point a texture moved off its surface: RTrace's rule that such a solid never
    /// meets its own rays).
    pub fn intersect_skipping(&self, ray: &Ray, skip: &dyn Shape) -> Option<Hit<'w>> {
        let mut t_min = 0.0;
        // A convex solid is crossed at most twice.
        for _ in 0..3 {
            let h = self.bvh.intersect(ray, t_min, f64::INFINITY)?;
            if !std::ptr::addr_eq(
                h.leaf as *const dyn crate::shape::Leaf,
                skip as *const dyn Shape,
            ) {
                return Some(h);
            }
            t_min = h.t;
        }
        None
    }

    /// Whether something other than the leaf `skip` blocks the shadow ray with `t` in
    /// `(0, t_max)` (see [`SceneAccel::intersect_skipping`]).
    pub fn occluded_skipping(&self, ray: &Ray, t_max: f64, skip: &dyn Shape) -> bool {
        let mut t_min = 0.0;
        for _ in 0..3 {
            let Some(h) = self.bvh.intersect(ray, t_min, t_max) else {
                return false;
            };
            if !std::ptr::addr_eq(
                h.leaf as *const dyn crate::shape::Leaf,
                skip as *const dyn Shape,
            ) {
                return true;
            }
            t_min = h.t;
        }
        false
    }

    /// Whether something blocks the shadow ray toward light `light` with `t` in `(0, t_max)`.
    /// `skip`: a leaf known not to block it (the flat surface it leaves); `cache`: the calling
    /// thread's memory of the last blockers.
    #[inline]
    pub fn occluded(
        &self,
        ray: &Ray,
        t_max: f64,
        light: usize,
        skip: Option<&dyn Shape>,
        cache: &mut ShadowCache<'w>,
    ) -> bool {
        if let Some(o) = cache.last[light] {
            if o.occluded(ray, 0.0, t_max) {
                return true;
            }
        }
        let blocker = match &self.light_buffers[light] {
            Some(lb) => lb.occluder(self.bvh.prims(), &self.member_bounds, skip, ray, 0.0, t_max),
            None => self.bvh.occluder(ray, 0.0, t_max),
        };
        cache.last[light] = blocker;
        blocker.is_some()
    }
}
