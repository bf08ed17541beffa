//! The integrator's settings: RTrace's picture-changing options (the letter of each in its
//! documentation) and prismtext's own.

/// Which shading model shades every surface, whatever its SFF type (RTrace's `m`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShadingModel {
    /// `m0`: the Phong-like model (diffuse factor squared, tinted highlights and mirrors,
    /// transmission filtered by the colour).
    Phong,
    /// `m1` (RTrace's default): Strauss's model with its Fresnel and geometric factors.
    #[default]
    Strauss,
}

/// How shadow rays treat transparent objects (RTrace's `l`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LightMode {
    /// `l0` (default): every object blocks light completely.
    #[default]
    Opaque,
    /// `l1`: each object between a point and a light multiplies the light by its transmission.
    Translucent,
    /// `l2`: as `l1`, and refractive surfaces are lit from behind.
    Refractive,
}

/// Which way a hit's normal is turned (RTrace's `n`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NormalMode {
    /// `n0` (default): the normal always faces the incoming ray.
    #[default]
    FaceRay,
    /// `n1`: the normal is turned only for rays inside an object.
    InsideOnly,
}

/// Integrator settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceOptions {
    /// Shading levels: the eye ray's hit plus up to `shading_levels − 1` bounces (RTrace's `s`,
    /// default 8).
    pub shading_levels: u32,
    /// Secondary rays (and translucent shadows) stop when no channel of their weight exceeds
    /// this (RTrace's `S`, default 0.01).
    pub shading_threshold: f64,
    /// Whether shadow rays are traced (off: every light reaches every point).
    pub shadows: bool,
    /// The shading model (RTrace's `m`).
    pub model: ShadingModel,
    /// Shadows through transparent objects (RTrace's `l`).
    pub light_mode: LightMode,
    /// Normal orientation (RTrace's `n`).
    pub normal_mode: NormalMode,
    /// Normals perturbed by textures also move highlights and mirror rays, and are checked
    /// against the surface (RTrace's `z1`).
    pub texture_normals: bool,
    /// Whether the scene's textures are applied (off: RTrace's `t0`).
    pub textures: bool,
    /// Shading levels below this use distributed ambient light instead of the constant term
    /// (RTrace's `d`; 0 = never).
    pub ambient_levels: u32,
    /// Rays of distributed ambient light per hit (RTrace's `D`, default 16).
    pub ambient_rays: u32,
    /// Focal distance: replaces the eye–look distance in every fall-off (RTrace's `F`).
    pub focal_distance: Option<f64>,
    /// Shadow rays toward point and spot lights look up a light buffer
    /// ([`crate::accel::LightBuffer`]) instead of descending the BVH, and camera rays one
    /// around the eye; the picture is the same.
    pub light_buffers: bool,
    /// Spiral-sampled sphere lights (generated scenes) of [`ADAPTIVE_MIN_SAMPLES`] or more
    /// samples are probed with [`PROBES`] shadow rays first: none lit means blocked, all lit
    /// means unblocked (every sample is still shaded). Penumbrae get every shadow ray.
    pub adaptive_area_lights: bool,
}

impl Default for TraceOptions {
    fn default() -> Self {
        TraceOptions {
            shading_levels: 8,
            shading_threshold: 0.01,
            shadows: true,
            model: ShadingModel::Strauss,
            light_mode: LightMode::Opaque,
            normal_mode: NormalMode::FaceRay,
            texture_normals: false,
            textures: true,
            ambient_levels: 0,
            ambient_rays: 16,
            focal_distance: None,
            light_buffers: true,
            adaptive_area_lights: true,
        }
    }
}

/// Spiral lights with at least this many samples are sampled adaptively (when enabled).
pub const ADAPTIVE_MIN_SAMPLES: u32 = 8;

/// Probe samples of an adaptively sampled light.
pub const PROBES: u32 = 4;
