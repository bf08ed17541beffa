//! Per-thread state of the tracing: ray counts and the shadow cache.

use crate::accel::ShadowCache;
use crate::world::World;

/// Ray counts of one thread (summed at the end).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayStats {
    /// Camera rays.
    pub primary: u64,
    /// Reflected and refracted rays.
    pub secondary: u64,
    /// Shadow rays.
    pub shadow: u64,
}

impl RayStats {
    /// All rays.
    pub fn total(&self) -> u64 {
        self.primary + self.secondary + self.shadow
    }

    /// Adds another thread's counts.
    pub fn add(&mut self, o: &RayStats) {
        self.primary += o.primary;
        self.secondary += o.secondary;
        self.shadow += o.shadow;
    }
}

/// Per-thread state of the tracing.
pub struct TraceState<'w> {
    /// Ray counts.
    pub stats: RayStats,
    /// The last blocker of each light's shadow rays.
    pub(super) shadows: ShadowCache<'w>,
}

impl<'w> TraceState<'w> {
    /// Fresh state for a world.
    pub fn new(world: &World) -> Self {
        TraceState {
            stats: RayStats::default(),
            shadows: ShadowCache::new(world.lights.len()),
        }
    }
}
