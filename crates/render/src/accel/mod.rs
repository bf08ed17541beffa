//! Acceleration structures. [`SceneAccel`] is the one interface the integrator uses: nearest
//! hits and shadow queries, answered by a BVH over any shapes ([`Bvh`], itself a shape, so
//! BVHs nest) or by light buffers ([`LightBuffer`]) over its members for camera rays and shadow
//! rays toward point and spot lights.
//!
//! (A uniform 2D grid over the glyphs of a text block was tried instead of BVH leaves: the
//! same glyph tests, fewer instructions, 5–20% slower in wall time; see the render README.)

mod build;
mod bvh;
mod light_buffer;
mod scene;
mod wide;

pub use bvh::Bvh;
pub use light_buffer::LightBuffer;
pub use scene::{Buffers, SceneAccel, ShadowCache};

use crate::geometry::Ray;
use crate::shape::Hit;

/// The nearest of the hits offered by an aggregate's members.
///
/// Coincident surfaces (a glass box resting on the ground, embossed letters flush with a face,
/// touching glyphs) give hits whose t differ by rounding only. Among those, an entering hit wins
/// over a leaving one, deterministically: a ray leaving glass where it touches the ground sees
/// the ground, whatever the rounding and the traversal order.
pub(crate) struct Nearest<'a> {
    best: Option<Hit<'a>>,
    /// `|origin| / |dir|` (max norms): the scale of the tie tolerance.
    origin_scale: f64,
}

impl<'a> Nearest<'a> {
    #[inline]
    pub fn new(ray: &Ray) -> Self {
        Nearest {
            best: None,
            origin_scale: ray.origin.abs().max_element()
                / ray.dir.abs().max_element().max(f64::MIN_POSITIVE),
        }
    }

    #[inline]
    fn tol(&self, t: f64) -> f64 {
        1e-12 * (t.abs() + self.origin_scale)
    }

    /// Keeps `h` if it is nearer than the best so far (or ties with it and wins the tie).
    #[inline]
    pub fn offer(&mut self, h: Hit<'a>) {
        let better = match &self.best {
            None => true,
            Some(b) => {
                let tol = self.tol(b.t);
                h.t < b.t - tol
                    || (h.t <= b.t + tol && h.entering && !b.entering)
                    || (h.t < b.t && (h.entering == b.entering))
            }
        };
        if better {
            self.best = Some(h);
        }
    }

    /// The largest `t` a member's hit can have and still matter (ties included).
    #[inline]
    pub fn limit(&self, t_max: f64) -> f64 {
        self.best
            .as_ref()
            .map_or(t_max, |b| (b.t + self.tol(b.t)).min(t_max))
    }

    #[inline]
    pub fn into_hit(self) -> Option<Hit<'a>> {
        self.best
    }
}

/// Merges the crossings of a union's members (`all`, each member's list complete from
/// `t = -inf`, `depth0` members already containing the ray's start) into the union's own
/// crossings in `(t_min, ..)`, by depth counting.
pub(crate) fn union_crossings<'a>(
    mut all: Vec<Hit<'a>>,
    depth0: i32,
    t_min: f64,
    out: &mut Vec<Hit<'a>>,
) {
    all.sort_by(|a, b| a.t.total_cmp(&b.t));
    let mut depth = depth0;
    for h in all {
        let before = depth > 0;
        depth += if h.entering { 1 } else { -1 };
        let after = depth > 0;
        if before != after && h.t > t_min {
            out.push(h);
        }
    }
}
