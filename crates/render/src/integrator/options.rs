//! The integrator's settings.

/// Integrator settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceOptions {
    /// Maximum depth of the ray tree (RTrace's default is 8).
    pub max_depth: u32,
    /// Secondary rays whose weight falls below this are not traced (RTrace's shading
    /// threshold, default 0.01).
    pub min_weight: f64,
    /// Whether shadow rays are traced.
    pub shadows: bool,
    /// Factor of the ambient term (ambient light × colour × diffuse × this).
    pub ambient_factor: f64,
    /// Area lights of [`ADAPTIVE_MIN_SAMPLES`] or more samples are probed with [`PROBES`] shadow
    /// rays spread over the light first. When none reaches the point, the light is taken as
    /// blocked; when all do, as unblocked (every sample is still shaded, none traced).
    /// Penumbrae get every shadow ray.
    pub adaptive_area_lights: bool,
    /// Shadow rays toward point and spot lights look up a light buffer
    /// ([`crate::accel::LightBuffer`]) instead of descending the BVH, and camera rays one
    /// around the eye; the picture is the same.
    pub light_buffers: bool,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions {
            max_depth: 8,
            min_weight: 0.01,
            shadows: true,
            ambient_factor: RTRACE_AMBIENT_FACTOR,
            adaptive_area_lights: true,
            light_buffers: true,
        }
    }
}

/// The ambient factor that reproduces RTrace 8.4.2's pictures (see
/// [`crate::light::Attenuation`]).
pub const RTRACE_AMBIENT_FACTOR: f64 = 0.8;

/// Lights with at least this many samples are sampled adaptively (when enabled).
pub const ADAPTIVE_MIN_SAMPLES: u32 = 8;

/// Probe samples of an adaptively sampled light.
pub const PROBES: u32 = 4;
