//! The Whitted integrator: direct light with shadows from every light, mirror reflection and
//! refraction, recursively. Which rays are traced is decided here; what a surface does with
//! the light is [`crate::shading`]'s, and how a ray finds the geometry [`SceneAccel`]'s.
//!
//! Submodules: `options` ([`TraceOptions`]), `state` (per-thread [`TraceState`] and
//! [`RayStats`]), `media` (the refraction indices around a ray).

use glam::DVec3;

use crate::accel::{Buffers, SceneAccel};
use crate::geometry::{robust, Ray};
use crate::light::{Light, LightKind, SphereSpiral};
use crate::material::Rgb;
use crate::shading::Coefficients;
use crate::random::{hash64, point_hash, unit_f64};
use crate::shading;
use crate::shape::Shape;
use crate::world::World;

mod media;
pub mod options;
pub mod state;

use media::Media;
pub use options::{TraceOptions, ADAPTIVE_MIN_SAMPLES, PROBES, RTRACE_AMBIENT_FACTOR};
pub use state::{RayStats, TraceState};

/// Traces rays through a world.
pub struct Integrator<'w> {
    world: &'w World,
    opts: TraceOptions,
    /// The surface coefficients of each material, derived once when the integrator is made.
    coefficients: Vec<Coefficients>,
    /// The world's geometry, with the buffers the options ask for.
    accel: SceneAccel<'w>,
    /// Some light is jittered (see [`Integrator::uses_seeds`]).
    uses_seeds: bool,
    /// The sample spiral of the sphere lights.
    spiral: SphereSpiral,
}

/// Salt of the per-point turn of a sphere light's spiral in [`point_hash`] ("SPIN").
const SPIN_SALT: u64 = 0x5350_494e;

impl<'w> Integrator<'w> {
    /// Creates an integrator.
    pub fn new(world: &'w World, opts: TraceOptions) -> Self {
        let coefficients = world
            .materials
            .iter()
            .map(|m| Coefficients::of(&m.surface))
            .collect();
        let buffers = match (opts.light_buffers, opts.shadows) {
            (false, _) => Buffers::None,
            (true, false) => Buffers::Eye,
            (true, true) => Buffers::EyeAndLights,
        };
        Integrator {
            world,
            opts,
            coefficients,
            accel: SceneAccel::new(&world.root, world.camera.eye(), &world.lights, buffers),
            uses_seeds: world.lights.iter().any(|l| l.is_jittered()),
            spiral: SphereSpiral::new(&world.lights),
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
        let Some(hit) = self.accel.intersect(ray) else {
            return world.background;
        };
        // A flat leaf cannot shadow its own surface: shadow rays need not test it. (Asked
        // first: a call made later, with many numbers live, spills them all around it.)
        let flat_leaf = (hit.xf.is_none() && hit.leaf.is_flat()).then_some(hit.leaf as &dyn Shape);
        let s = hit.surface(ray);
        let (Some(mat), Some(k)) = (
            world.materials.get(s.material.0 as usize),
            self.coefficients.get(s.material.0 as usize),
        ) else {
            return world.background;
        };
        let dir = ray.dir.normalize();
        // Signs from the ray's own direction: the unit one waits on a square root and a
        // division, and only specular light and secondary rays need it.
        let shading::Facing {
            from_outside,
            ng,
            ns,
        } = shading::facing(s.ng, s.ns, ray.dir);

        let mut color = shading::ambient(world.ambient, k, self.opts.ambient_factor);
        let mut at = ShadePoint {
            p: s.p,
            p_err: s.p_err,
            ng,
            ns,
            view: -dir,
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
            at.spin = if matches!(light.kind, LightKind::Sphere { .. }) {
                SphereSpiral::turn(unit_f64(point_hash(seed, depth, li, SPIN_SALT)))
            } else {
                (1.0, 0.0)
            };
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
            match shading::refract(dir, ns, n1 / n2) {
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
            let r = robust::spawn(s.p, s.p_err, ng, shading::mirror(dir, ns, ng));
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
        let lp = if light.is_jittered() {
            let h = point_hash(at.seed, at.depth, li, i as u64);
            // (A sphere light's longitude comes from the spiral: no second jitter value.)
            let jv = if matches!(light.kind, LightKind::Planar { .. }) {
                unit_f64(hash64(h))
            } else {
                0.0
            };
            light.sample_point(i, unit_f64(h), jv, self.spiral.longitude(i, at.spin))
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
            if self
                .accel
                .occluded(&sray, tmax, li, at.flat_leaf, &mut st.shadows)
            {
                return None;
            }
        }
        let dist = to_light.length();
        // One division: three would wait on the square root three times.
        let l = to_light * (1.0 / dist);
        let ndl = at.ns.dot(l);
        if ndl.is_nan() || ndl <= 0.0 {
            return None;
        }
        let fall = light.falloff(dist, &self.world.attenuation);
        let c = shading::direct(at.k, at.has_spec, at.ns, at.view, l, ndl);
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
