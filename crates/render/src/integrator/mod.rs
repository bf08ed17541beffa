//! The Whitted integrator: direct light with shadows from every light, mirror reflection and
//! refraction, recursively, with the surface model of [`crate::material`].

use glam::DVec3;

use crate::accel::LightBuffer;
use crate::geometry::{robust, Aabb, Ray};
use crate::light::{spiral_turns, Light, LightKind};
use crate::material::{Coefficients, Rgb};
use crate::shape::Shape;
use crate::world::World;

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
    /// Area lights of 8 or more samples are probed with 4 shadow rays spread over the light
    /// first. When none reaches the point, the light is taken as blocked; when all do, as
    /// unblocked (every sample is still shaded, none traced). Penumbrae get every shadow ray.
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

/// The ambient factor that reproduces RTrace 8.4.2's pictures (see [`Attenuation`]).
pub const RTRACE_AMBIENT_FACTOR: f64 = 0.8;

/// Distance fall-off of lights with positive brightness:
/// `min(1, 1 / (a + b · d / reference_distance))`, `d` the distance from the light.
///
/// RTrace's manual only says that positive brightness "attenuates with distance". The defaults
/// (`a = 0.6`, `b = 0.85`, reference distance = the eye–look distance of the view, ambient factor
/// 0.8) were fitted to the ground pixels of both reference pictures RTrace 8.4.2 rendered
/// (`rtrace/reference/`, two scenes whose sizes differ by 4.5×), where they reproduce the
/// original's values to 0.004 rms (about one 8-bit step). A reference distance of infinity turns
/// the fall-off off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation {
    /// Constant term `a`.
    pub a: f64,
    /// Linear term `b`.
    pub b: f64,
    /// The distance that `d` is measured in, world units.
    pub reference_distance: f64,
}

impl Default for Attenuation {
    fn default() -> Self {
        Attenuation {
            a: 0.6,
            b: 0.85,
            reference_distance: f64::INFINITY,
        }
    }
}

impl Attenuation {
    /// The RTrace-like fall-off for a view whose eye and look point are `gaze_distance` apart.
    pub fn rtrace(gaze_distance: f64) -> Self {
        Attenuation {
            reference_distance: gaze_distance,
            ..Default::default()
        }
    }

    /// No fall-off at all.
    pub fn none() -> Self {
        Attenuation::default()
    }

    #[inline]
    fn factor(&self, d: f64) -> f64 {
        if self.reference_distance.is_finite() && self.reference_distance > 0.0 {
            (1.0 / (self.a + self.b * d / self.reference_distance)).min(1.0)
        } else {
            1.0
        }
    }
}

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

/// Per-thread state of the tracing: ray counts and the shadow cache.
pub struct TraceState<'w> {
    /// Ray counts.
    pub stats: RayStats,
    /// Per light: the primitive that blocked its last shadow ray, if that ray was blocked.
    /// Tested first by the next shadow ray toward the same light (neighbouring shadow rays are
    /// usually blocked by the same glyph). Only the boolean answer is used, so the picture
    /// does not depend on the cache (nor on the thread count).
    occluders: Vec<Option<&'w dyn Shape>>,
}

impl<'w> TraceState<'w> {
    /// Fresh state for a world.
    pub fn new(world: &World) -> Self {
        TraceState {
            stats: RayStats::default(),
            occluders: vec![None; world.lights.len()],
        }
    }
}

/// Refraction indices of the media a ray is inside, innermost last (air = 1 below the stack).
#[derive(Clone, Copy, Debug)]
struct Media {
    iors: [f64; 8],
    len: usize,
}

impl Media {
    const AIR: Media = Media {
        iors: [1.0; 8],
        len: 0,
    };

    fn current(&self) -> f64 {
        if self.len == 0 {
            1.0
        } else {
            self.iors[self.len - 1]
        }
    }

    fn outer(&self) -> f64 {
        if self.len <= 1 {
            1.0
        } else {
            self.iors[self.len - 2]
        }
    }

    fn push(mut self, ior: f64) -> Media {
        if self.len < self.iors.len() {
            self.iors[self.len] = ior;
            self.len += 1;
        } else {
            self.iors[self.len - 1] = ior;
        }
        self
    }

    fn pop(mut self) -> Media {
        self.len = self.len.saturating_sub(1);
        self
    }
}

/// Traces rays through a world.
pub struct Integrator<'w> {
    world: &'w World,
    opts: TraceOptions,
    /// The surface coefficients of each material, derived once instead of at every hit.
    coefficients: Vec<Coefficients>,
    /// Per light: a light buffer over the world's members (point and spot lights).
    light_buffers: Vec<Option<LightBuffer>>,
    /// The same cells around the eye, for camera rays.
    eye_buffer: Option<LightBuffer>,
    /// The world boxes of the root's members (shared by the buffers).
    member_bounds: Vec<Aabb>,
    /// Some light is jittered (see [`Integrator::uses_seeds`]).
    uses_seeds: bool,
    /// `(cos, sin)` of [`spiral_turns`] for every sample index of the sphere lights.
    spiral: Vec<(f64, f64)>,
}

/// Scenes with at most this many members trace shadow and camera rays through their BVH alone
/// (for one member the buffer has nothing to choose).
const LIGHT_BUFFER_MIN_MEMBERS: usize = 1;

/// A deterministic hash (splitmix64), so area-light jitter depends only on where a sample is,
/// never on which thread computes it.
#[inline]
pub fn hash64(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    x ^ (x >> 31)
}

#[inline]
fn unit_f64(h: u64) -> f64 {
    (h >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

impl<'w> Integrator<'w> {
    /// Creates an integrator.
    pub fn new(world: &'w World, opts: TraceOptions) -> Self {
        let coefficients = world
            .materials
            .iter()
            .map(|m| m.surface.coefficients())
            .collect();
        let members = world.root.prims();
        let bounds: Vec<Aabb> = members.iter().map(|m| m.bounds()).collect();
        let buffered = opts.light_buffers && members.len() > LIGHT_BUFFER_MIN_MEMBERS;
        let light_buffers = world
            .lights
            .iter()
            .map(|l| {
                (buffered && opts.shadows && !l.is_jittered())
                    .then(|| LightBuffer::new(l.position, &bounds))
            })
            .collect();
        let eye_buffer = buffered.then(|| LightBuffer::new(world.camera.eye(), &bounds));
        Integrator {
            world,
            opts,
            coefficients,
            light_buffers,
            eye_buffer,
            member_bounds: bounds,
            uses_seeds: world.lights.iter().any(|l| l.is_jittered()),
            spiral: (0..world
                .lights
                .iter()
                .filter(|l| matches!(l.kind, LightKind::Sphere { .. }))
                .map(|l| l.sample_count())
                .max()
                .unwrap_or(0))
                .map(|i| (std::f64::consts::TAU * spiral_turns(i)).sin_cos())
                .map(|(sin, cos)| (cos, sin))
                .collect(),
        }
    }

    /// Whether the picture depends on the samples' seeds (some light is jittered); when not,
    /// a sampler may pass any seed.
    #[inline]
    pub fn uses_seeds(&self) -> bool {
        self.uses_seeds
    }

    /// The colour seen along a camera ray; `seed` identifies the sample (for area-light
    /// jitter).
    pub fn trace_primary(&self, ray: &Ray, seed: u64, st: &mut TraceState<'w>) -> Rgb {
        st.stats.primary += 1;
        self.trace(ray, 0, 1.0, Media::AIR, seed, st)
    }

    fn trace(
        &self,
        ray: &Ray,
        depth: u32,
        weight: f64,
        media: Media,
        seed: u64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let world = self.world;
        let hit = match &self.eye_buffer {
            Some(eb) if eb.starts_here(ray) => eb.nearest(
                world.root.prims(),
                &self.member_bounds,
                ray,
                0.0,
                f64::INFINITY,
            ),
            _ => world.root.intersect(ray, 0.0, f64::INFINITY),
        };
        // By reference: the callee wrote the hit in pieces, and a copy would reload it whole
        // (a store-forwarding stall on every camera ray).
        let Some(hit) = &hit else {
            return world.background;
        };
        // A flat leaf cannot shadow its own surface: shadow rays need not test it. (Asked
        // first: a call made later, with many numbers live, spills them all around it.)
        let flat_leaf = (hit.xf.is_none() && hit.leaf.is_flat()).then_some(hit.leaf);
        let s = hit.surface(ray);
        let (Some(mat), Some(k)) = (
            world.materials.get(s.material.0 as usize),
            self.coefficients.get(s.material.0 as usize),
        ) else {
            return world.background;
        };
        let dir = ray.dir.normalize();
        let view = -dir;
        // Which side the ray arrives from, by the geometric normal (robust for open surfaces).
        // Signs from the ray's own direction: the unit one waits on a square root and a
        // division, and only specular light and secondary rays need it.
        let from_outside = s.ng.dot(ray.dir) < 0.0;
        // Normals facing the viewer (RTrace normal mode 0).
        // By a sign factor rather than a select: a select copies the vectors through memory
        // whole, just after `surface` stored them in pieces (a store-forwarding stall).
        let side = if from_outside { 1.0 } else { -1.0 };
        let (ng, mut ns) = (s.ng * side, s.ns * side);
        if ns.dot(ray.dir) > 0.0 {
            ns = ng;
        }

        let mut color = world.ambient * k.diffuse * self.opts.ambient_factor;
        let mut at = ShadePoint {
            p: s.p,
            p_err: s.p_err,
            ng,
            ns,
            view,
            k,
            has_spec: k.specular.max_element() > 0.0,
            depth,
            seed,
            spin: (1.0, 0.0),
            flat_leaf,
        };
        for (li, light) in world.lights.iter().enumerate() {
            let n = light.sample_count();
            // The turn of a sphere light's sample spiral at this point.
            let spin = if matches!(light.kind, LightKind::Sphere { .. }) {
                let h = hash64(
                    seed ^ hash64(((depth as u64) << 48) ^ ((li as u64) << 32) ^ 0x5350_494e),
                );
                let (sin, cos) = (std::f64::consts::TAU * unit_f64(h)).sin_cos();
                (cos, sin)
            } else {
                (1.0, 0.0)
            };
            at.spin = spin;
            let mut sum = Rgb::ZERO;
            // Adaptive: probe samples spread over the light's strata go first. None lit: the
            // light is blocked here. All lit: the other samples are shaded but not traced.
            let adaptive = self.opts.adaptive_area_lights && n >= ADAPTIVE_MIN_SAMPLES;
            let probe = |k: u32| k * (n - 1) / (PROBES - 1);
            let mut trace = true;
            if adaptive {
                let mut lit = 0;
                for k in 0..PROBES {
                    if let Some(c) = self.light_sample(&at, light, li, probe(k), true, st) {
                        sum += c;
                        lit += 1;
                    }
                }
                if lit == 0 {
                    continue;
                }
                trace = lit < PROBES;
            }
            let mut next_probe = 0;
            for i in 0..n {
                if adaptive && next_probe < PROBES && i == probe(next_probe) {
                    next_probe += 1;
                    continue;
                }
                if let Some(c) = self.light_sample(&at, light, li, i, trace, st) {
                    sum += c;
                }
            }
            // (No division for the one sample of a point light.)
            color += if n == 1 { sum } else { sum / n as f64 };
        }

        if depth + 1 >= self.opts.max_depth {
            return color;
        }
        // Transmission (with total internal reflection folded into the reflection weight).
        let mut refl_w = k.reflection;
        let tw = weight * k.transmission.max_element();
        if tw > self.opts.min_weight {
            let (n1, n2, media_t) = if from_outside {
                (media.current(), mat.ior, media.push(mat.ior))
            } else {
                (media.current(), media.outer(), media.pop())
            };
            match refract(dir, ns, n1 / n2) {
                Some(t) => {
                    st.stats.secondary += 1;
                    let r = robust::spawn(s.p, s.p_err, ng, t);
                    color += k.transmission
                        * self.trace(&r, depth + 1, tw, media_t, hash64(seed ^ 0x7472), st);
                }
                None => refl_w += k.transmission,
            }
        }
        let rw = weight * refl_w.max_element();
        if rw > self.opts.min_weight {
            st.stats.secondary += 1;
            let rd = reflect(dir, ns);
            let rd = if rd.dot(ng) <= 0.0 {
                reflect(dir, ng)
            } else {
                rd
            };
            let r = robust::spawn(s.p, s.p_err, ng, rd);
            color += refl_w * self.trace(&r, depth + 1, rw, media, hash64(seed ^ 0x7266), st);
        }
        color
    }

    /// The light that sample `i` of light `li` brings to a surface point: `None` when the
    /// light is behind the surface, outside its cone, or (with `shadow`, when shadows are on)
    /// blocked.
    #[inline]
    fn light_sample(
        &self,
        at: &ShadePoint<'_, 'w>,
        light: &Light,
        li: usize,
        i: u32,
        shadow: bool,
        st: &mut TraceState<'w>,
    ) -> Option<Rgb> {
        let world = self.world;
        let lp = if light.is_jittered() {
            let h = hash64(
                at.seed ^ hash64(((at.depth as u64) << 48) ^ ((li as u64) << 32) ^ i as u64),
            );
            let longitude = match self.spiral.get(i as usize) {
                Some(&(c, s)) => {
                    let (cs, ss) = at.spin;
                    (c * cs - s * ss, s * cs + c * ss)
                }
                None => (0.0, 0.0), // (not a sphere light)
            };
            // (A sphere light's longitude comes from the spiral: no second jitter value.)
            let jv = if matches!(light.kind, LightKind::Planar { .. }) {
                unit_f64(hash64(h))
            } else {
                0.0
            };
            light.sample_point(i, unit_f64(h), jv, longitude)
        } else {
            light.position
        };
        let to_light = lp - at.p;
        // A light behind the geometric surface cannot reach it, whatever the shading normal
        // says. Signs first, on the unnormalised direction (false for a zero or NaN one): the
        // square root and the division are left until the sample is known to count.
        if !(at.ns.dot(to_light) > 0.0 && at.ng.dot(to_light) > 0.0) {
            return None;
        }
        let cone = if light.has_cone() {
            light.cone_factor(-to_light.normalize())
        } else {
            1.0
        };
        if cone <= 0.0 {
            return None;
        }
        if shadow && self.opts.shadows {
            st.stats.shadow += 1;
            let (sray, tmax) = robust::spawn_to(at.p, at.p_err, at.ng, lp);
            if let Some(o) = st.occluders[li] {
                if o.occluded(&sray, 0.0, tmax) {
                    return None;
                }
            }
            let blocker = match &self.light_buffers[li] {
                Some(lb) => lb.occluder(
                    world.root.prims(),
                    &self.member_bounds,
                    at.flat_leaf,
                    &sray,
                    0.0,
                    tmax,
                ),
                None => world.root.occluder(&sray, 0.0, tmax),
            };
            match blocker {
                Some(o) => {
                    st.occluders[li] = Some(o);
                    return None;
                }
                None => st.occluders[li] = None,
            }
        }
        let dist = to_light.length();
        // One division: three would wait on the square root three times.
        let l = to_light * (1.0 / dist);
        let ndl = at.ns.dot(l);
        if ndl.is_nan() || ndl <= 0.0 {
            return None;
        }
        // (A light without fall-off skips the fall-off's division.)
        let fall = if light.attenuated == Rgb::ZERO {
            Rgb::ONE
        } else {
            Rgb::ONE - light.attenuated * (1.0 - world.attenuation.factor(dist))
        };
        let k = at.k;
        let mut c = k.diffuse * ndl;
        if at.has_spec {
            let r = reflect(-l, at.ns);
            let rv = r.dot(at.view);
            if rv > 0.0 {
                c += k.specular * rv.powf(k.exponent);
            }
        }
        Some(light.color * fall * cone * c)
    }
}

/// A surface point being shaded, with what every light sample needs.
struct ShadePoint<'k, 'w> {
    p: DVec3,
    p_err: DVec3,
    /// Geometric and shading normals, facing the viewer.
    ng: DVec3,
    ns: DVec3,
    /// Unit vector toward the viewer.
    view: DVec3,
    k: &'k Coefficients,
    has_spec: bool,
    depth: u32,
    seed: u64,
    /// `(cos, sin)` of the turn of the current sphere light's sample spiral.
    spin: (f64, f64),
    /// The leaf hit, when it is flat.
    flat_leaf: Option<&'w dyn Shape>,
}

/// Lights with at least this many samples are sampled adaptively (when enabled).
const ADAPTIVE_MIN_SAMPLES: u32 = 8;

/// Probe samples of an adaptively sampled light.
const PROBES: u32 = 4;

/// Mirror `d` about the plane of unit normal `n`.
#[inline]
fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - n * (2.0 * d.dot(n))
}

/// Refracts unit `d` through a surface with unit normal `n` facing the incoming ray, with
/// `eta = n1 / n2`; `None` on total internal reflection.
#[inline]
fn refract(d: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return None;
    }
    Some(d * eta + n * (eta * cos_i - k.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refraction_obeys_snell() {
        let d = DVec3::new(0.6, -0.8, 0.0);
        let t = refract(d, DVec3::Y, 1.0 / 1.5).unwrap().normalize();
        let sin_i = 0.6;
        let sin_t = t.x;
        assert!((sin_i / sin_t - 1.5).abs() < 1e-12);
        assert!(refract(
            DVec3::new(0.9, -0.435_889_894_354_067_4, 0.0),
            DVec3::Y,
            1.5
        )
        .is_none());
    }
}
