//! The Whitted integrator of RTrace (`../shared/spec/rtrace-semantics.md` §4–6): at every hit,
//! refraction, mirror reflection, ambient and the lights, in that order; every segment that
//! hits is darkened by the fall-off of its length. Which rays are traced is decided here; what
//! a surface does with the light is [`crate::shading`]'s, and how a ray finds the geometry
//! [`SceneAccel`]'s.
//!
//! Submodules: `options` ([`TraceOptions`] and RTrace's modes), `state` (per-thread
//! [`TraceState`] and [`RayStats`]), `lights` (the brightness a light brings to a point:
//! sampling, shadows, translucent shadows).

use glam::DVec3;

use crate::accel::{Buffers, SceneAccel};
use crate::geometry::{robust, Ray};
use crate::light::{Falloff, Sampling, SphereSpiral};
use crate::material::{Rgb, Surface};
use crate::shading::{self, any_above, Shader, EPSILON};
use crate::shape::Shape;
use crate::texture::{self, TexturePoint};
use crate::world::World;

mod ambient;
mod lights;
pub mod options;
pub mod state;

pub use options::{
    LightMode, NormalMode, ShadingModel, TraceOptions, ADAPTIVE_MIN_SAMPLES, PROBES,
};
pub use state::{RayStats, TraceState};

/// Traces rays through a world.
pub struct Integrator<'w> {
    world: &'w World,
    opts: TraceOptions,
    /// The fall-off in force (the world's, or the focal distance's).
    falloff: Falloff,
    /// How each light is sampled in this picture.
    sampling: Vec<Sampling>,
    /// Per material: whether one of its textures perturbs normals.
    modifies_normal: Vec<bool>,
    /// Per material without mirror, transmission or textures (a matte surface): what its
    /// diffuse term is per light, for the short path of [`Integrator::shade`].
    matte: Vec<Option<Matte>>,
    /// The world's geometry, with the buffers the options ask for.
    accel: SceneAccel<'w>,
    /// Some light is sampled at random points, or ambient light by random rays (see
    /// [`Integrator::uses_seeds`]).
    uses_seeds: bool,
    /// The sample spiral of the spiral lights.
    spiral: SphereSpiral,
}

/// The shading of a matte surface (no mirror, no transmission, no textures, not an emitter),
/// which most hits of text scenes are: the terms of the general path that do not vanish,
/// computed once per material.
#[derive(Clone, Copy, Debug)]
struct Matte {
    /// `A·Kd·C`.
    ambient: Rgb,
    /// `Kd·C·dfac`, the diffuse coefficient of a light.
    kd: Rgb,
    /// The diffuse factor's extra power: `dfac` (Phong-like model), 1 (Strauss).
    factor: Rgb,
    /// `Kd` has a channel above ε (else no light adds anything).
    diffuse: bool,
}

impl Matte {
    fn of(m: &crate::material::Material, model: ShadingModel, ambient: Rgb) -> Option<Self> {
        let s = &m.surface;
        let matte = !any_above(s.specular, EPSILON)
            && !any_above(s.transmission, EPSILON)
            && m.textures.is_empty()
            && !s.emitter;
        matte.then(|| Matte {
            ambient: ambient * s.diffuse * s.color,
            kd: s.diffuse * s.color * s.diffuse_factor,
            factor: match model {
                ShadingModel::Phong => s.diffuse_factor,
                ShadingModel::Strauss => Rgb::ONE,
            },
            diffuse: any_above(s.diffuse, EPSILON),
        })
    }
}

/// A surface point being shaded, with what every light needs.
struct ShadePoint<'w> {
    /// The shading point (moved by a bump3 texture).
    p: DVec3,
    p_err: DVec3,
    /// Geometric normal (either side): shadow and secondary rays are offset along it.
    ng: DVec3,
    /// The shading normal, oriented (and textured).
    n: DVec3,
    /// The leaf hit, when it is flat (it cannot shadow itself).
    flat_leaf: Option<&'w dyn Shape>,
    /// The leaf hit, when it is a convex solid or flat and a texture moved the shading point or
    /// bent its normal: its own rays must not meet it (RTrace's rule for such leaves; without
    /// textures the geometry already guarantees it).
    moved_from: Option<&'w dyn Shape>,
    no_shadow: bool,
    level: u32,
    seed: u64,
}

impl<'w> Integrator<'w> {
    /// Creates an integrator for pictures whose pixel diagonal, on the plane at the gaze
    /// distance, is `pixel_distance` world units (it decides area lights' sample counts).
    pub fn new(world: &'w World, opts: TraceOptions, pixel_distance: f64) -> Self {
        let falloff = match opts.focal_distance {
            Some(f) if f > 0.0 => Falloff::rtrace(f),
            _ => world.falloff,
        };
        let buffers = match (opts.light_buffers, opts.shadows) {
            (false, _) => Buffers::None,
            (true, false) => Buffers::Eye,
            (true, true) => Buffers::EyeAndLights,
        };
        let sampling: Vec<Sampling> = world
            .lights
            .iter()
            .map(|l| l.sampling(pixel_distance, &falloff))
            .collect();
        Integrator {
            world,
            opts,
            falloff,
            uses_seeds: sampling.iter().any(|s| *s != Sampling::Point)
                || (opts.ambient_levels > 0 && opts.ambient_rays > 0),
            sampling,
            modifies_normal: world
                .materials
                .iter()
                .map(|m| m.textures.iter().any(|t| t.modifies_normal()))
                .collect(),
            matte: world
                .materials
                .iter()
                .map(|m| Matte::of(m, opts.model, world.ambient))
                .collect(),
            accel: SceneAccel::new(&world.root, world.camera.eye(), &world.lights, buffers),
            spiral: SphereSpiral::new(&world.lights),
        }
    }

    /// Whether the picture depends on the samples' seeds (some light is sampled at random
    /// points, or ambient light by random rays); when not, a sampler may pass any seed.
    #[inline]
    pub fn uses_seeds(&self) -> bool {
        self.uses_seeds
    }

    /// The colour seen along a camera ray; `seed` identifies the sample (for area-light
    /// jitter).
    pub fn trace_primary(&self, ray: &Ray, seed: u64, st: &mut TraceState<'w>) -> Rgb {
        st.stats.primary += 1;
        self.trace(ray, 0, Rgb::ONE, false, seed, st)
    }

    /// The colour along a ray: the background on a miss, else the hit's shade darkened by the
    /// fall-off of the segment's length. `weight`: the ray's per-channel weight in the pixel;
    /// `inside`: RTrace's inside flag (toggled by each refraction).
    fn trace(
        &self,
        ray: &Ray,
        level: u32,
        weight: Rgb,
        inside: bool,
        seed: u64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let hit = self.accel.intersect(ray);
        self.colour_of(ray, hit, level, weight, inside, seed, st)
    }

    /// The colour along `ray` whose nearest hit is `hit`: the background on a miss, else the
    /// hit's shade times the fall-off of the segment's length.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn colour_of(
        &self,
        ray: &Ray,
        hit: Option<crate::shape::Hit<'w>>,
        level: u32,
        weight: Rgb,
        inside: bool,
        seed: u64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let Some(hit) = hit else {
            return self.world.background;
        };
        let len = ray.dir.length();
        let c = self.shade(ray, &hit, len, level, weight, inside, seed, st);
        c * self.falloff.factor(hit.t * len)
    }

    /// The general path of [`Integrator::shade`] reduced to what a matte surface keeps: the
    /// ambient term and each light's diffuse term (the same values, in the same order).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn shade_matte(
        &self,
        m: &Matte,
        s: &crate::shape::SurfacePoint,
        n0: DVec3,
        v: DVec3,
        flat_leaf: Option<&'w dyn Shape>,
        level: u32,
        inside: bool,
        seed: u64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let flip = match self.opts.normal_mode {
            NormalMode::FaceRay => v.dot(n0) > 0.0,
            NormalMode::InsideOnly => v.dot(n0) > 0.0 && inside,
        };
        let n = if flip { -n0 } else { n0 };
        let mut color = m.ambient;
        if !m.diffuse {
            return color;
        }
        let at = ShadePoint {
            p: s.p,
            p_err: s.p_err,
            ng: s.ng,
            n,
            flat_leaf,
            moved_from: None,
            no_shadow: self.world.materials[s.material.0 as usize]
                .surface
                .no_shadow,
            level,
            seed,
        };
        let eps = Rgb::splat(EPSILON);
        for (li, light) in self.world.lights.iter().enumerate() {
            let to = light.position - s.p;
            let dist = to.length();
            let l = to / dist;
            let c = n.dot(l);
            if c <= EPSILON {
                continue;
            }
            let diffuse = c * light.intensity(l);
            if diffuse < EPSILON {
                continue;
            }
            let b = self.brightness(&at, li, l, dist, st);
            let dfac = m.factor * diffuse;
            let term = Rgb::select(dfac.cmpgt(eps), dfac * m.kd, Rgb::ZERO);
            color += Rgb::select(b.cmpgt(eps), term * b, Rgb::ZERO);
        }
        color
    }

    #[allow(clippy::too_many_arguments)]
    fn shade(
        &self,
        ray: &Ray,
        hit: &crate::shape::Hit<'w>,
        len: f64,
        level: u32,
        weight: Rgb,
        inside: bool,
        seed: u64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let world = self.world;
        let opts = &self.opts;
        // A flat leaf cannot shadow its own surface: shadow rays need not test it.
        let flat_leaf = (hit.xf.is_none() && hit.leaf.is_flat()).then_some(hit.leaf as &dyn Shape);
        let s = hit.surface(ray);
        let mid = s.material.0 as usize;
        let Some(mat) = world.materials.get(mid) else {
            return world.background;
        };
        let v = ray.dir / len;
        // The mirror direction and the orientation come from the raw normal.
        let n0 = s.ns;
        if let Some(m) = self.matte[mid] {
            if !matches!(hit.local, crate::shape::LocalHit::Barycentric { .. })
                && opts.ambient_levels <= level
            {
                return self.shade_matte(&m, &s, n0, v, flat_leaf, level, inside, seed, st);
            }
        }
        let mut k = -2.0 * v.dot(n0);
        // (The mirror direction costs a square root: only surfaces with a mirror or a refraction
        // need it, for highlights, reflections and total internal reflection.)
        let specular_or_clear = any_above(mat.surface.specular, 0.0)
            || any_above(mat.surface.transmission, 0.0)
            || !mat.textures.is_empty()
            || matches!(hit.local, crate::shape::LocalHit::Barycentric { .. });
        let mut r = if specular_or_clear {
            (v + n0 * k).normalize()
        } else {
            DVec3::ZERO
        };
        let flip = match opts.normal_mode {
            NormalMode::FaceRay => k < 0.0,
            NormalMode::InsideOnly => k < 0.0 && inside,
        };
        let n_o = if flip { -n0 } else { n0 };
        let mut n = n_o;
        let mut p = s.p;
        // The hit's surface, copied only where the hit changes it (blended vertex surfaces,
        // textures): the copy is 200 bytes.
        let blended;
        let mut surface: &Surface = &mat.surface;
        if let crate::shape::LocalHit::Barycentric { u, v } = hit.local {
            if let Some(ms) = hit.leaf.vertex_materials() {
                let get = |m: crate::shape::MaterialId| {
                    world
                        .materials
                        .get(m.0 as usize)
                        .map_or(mat.surface, |x| x.surface)
                };
                blended =
                    Surface::blend([&get(ms[0]), &get(ms[1]), &get(ms[2])], [1.0 - u - v, u, v]);
                surface = &blended;
            }
        }
        let textured = opts.textures && !mat.textures.is_empty();
        let check_normals = textured && opts.texture_normals && self.modifies_normal[mid];
        let mut textured_copy;
        if textured {
            textured_copy = *surface;
            // Textures see the point where the ray meets the surface (RTrace's P = origin +
            // t·V), not the leaf's refined point: at a texture's discontinuity (a checker cell
            // boundary at an integer coordinate) the refinement's rounding would pick cells
            // at random along a line the ray computation hits exactly.
            let mut at = TexturePoint {
                q: ray.at(hit.t),
                p,
                n,
            };
            texture::apply(
                &mat.textures,
                &world.texture_tables,
                &world.surfaces,
                &mut at,
                &mut textured_copy,
            );
            surface = &textured_copy;
            p = at.p;
            n = at.n;
            if check_normals {
                k = -2.0 * v.dot(n);
                let r2 = (v + n * k).normalize();
                if r2.dot(n_o) < EPSILON {
                    n = n_o;
                } else {
                    r = r2;
                }
            }
        }
        if surface.emitter {
            return surface.color * -v.dot(n);
        }
        let mut sh = Shader::new(opts.model, surface, 0.5 * k);
        let at = ShadePoint {
            p,
            p_err: s.p_err,
            ng: s.ng,
            n,

            flat_leaf,
            moved_from: ((p != s.p || (textured && self.modifies_normal[mid]))
                && (hit.leaf.is_convex() || hit.leaf.is_flat()))
            .then_some(hit.leaf as &dyn Shape),
            no_shadow: surface.no_shadow,
            level,
            seed,
        };
        let mut color = Rgb::ZERO;
        let deeper = level + 1 < opts.shading_levels;
        // Refraction (total internal reflection moves the transmitted weight to the mirror).
        let kt = surface.transmission;
        let mut refracted = None;
        if deeper && any_above(kt, EPSILON) {
            let w = weight * kt;
            if any_above(w, opts.shading_threshold) {
                match shading::refract(v, n, inside, mat.ior) {
                    Some(t) => {
                        let t = t.normalize();
                        refracted = Some(t);
                        st.stats.secondary += 1;
                        let ray_t = robust::spawn(p, s.p_err, s.ng, t);
                        let c = self.trace(&ray_t, level + 1, w, !inside, child(seed, 1), st);
                        color += c * sh.refraction_weight(v, n, t);
                    }
                    None => sh.total_internal_reflection(),
                }
            }
        }
        // Mirror reflection.
        if deeper && any_above(sh.ks_raw, EPSILON) {
            let w = weight * sh.ks_raw;
            if any_above(w, opts.shading_threshold) {
                st.stats.secondary += 1;
                let ray_r = robust::spawn(p, s.p_err, s.ng, r);
                let c = match at.moved_from {
                    Some(skip) if !inside => {
                        let hit = self.accel.intersect_skipping(&ray_r, skip);
                        self.colour_of(&ray_r, hit, level + 1, w, inside, child(seed, 2), st)
                    }
                    _ => self.trace(&ray_r, level + 1, w, inside, child(seed, 2), st),
                };
                color += c * sh.mirror_weight(n, r);
            }
        }
        if level < opts.ambient_levels && opts.ambient_rays > 0 {
            color += self.distributed_ambient(&at, &sh, r, weight, inside, st);
        } else {
            color += sh.ambient(world.ambient);
        }
        // The lights.
        let kd_raw = surface.diffuse;
        for (li, light) in world.lights.iter().enumerate() {
            let to = light.position - p;
            let dist = to.length();
            let l = to / dist;
            let mut c = n.dot(l);
            if check_normals && ((n_o.dot(l) < 0.0) == (c > 0.0)) {
                c = -c;
            }
            let opposite = c < 0.0;
            let lit_behind = refracted.is_some() && opts.light_mode == LightMode::Refractive;
            if opposite && lit_behind {
                c = -c;
            }
            let mut intensity = None;
            let diffuse = if c > EPSILON && any_above(kd_raw, EPSILON) {
                let i = light.intensity(l);
                intensity = Some(i);
                c * i
            } else {
                0.0
            };
            let mut h = 0.0;
            if any_above(sh.ks_raw, EPSILON) {
                h = match (opposite, refracted) {
                    (false, _) => r.dot(l),
                    (true, Some(t)) if lit_behind => t.dot(l),
                    _ => 0.0,
                };
                if h > EPSILON {
                    let i = intensity.unwrap_or_else(|| light.intensity(l));
                    h = if i > EPSILON {
                        h.powf(surface.exponent) * i
                    } else {
                        0.0
                    };
                } else {
                    h = 0.0;
                }
            }
            if diffuse < EPSILON && h < EPSILON {
                continue;
            }
            let b = self.brightness(&at, li, l, dist, st);
            let (dfac, kd) = sh.diffuse(diffuse);
            // (The Strauss highlight's factors cost an arc cosine: only for a highlight.)
            let spec = if h > EPSILON {
                sh.highlight(diffuse)
            } else {
                Rgb::ZERO
            };
            // Per channel, as RTrace adds them: only where the light's brightness is positive,
            // the diffuse term where its factor is, the highlight where there is one.
            let eps = Rgb::splat(EPSILON);
            let mut term = Rgb::select(dfac.cmpgt(eps), dfac * kd, Rgb::ZERO);
            if h > EPSILON {
                term += spec * h;
            }
            color += Rgb::select(b.cmpgt(eps), term * b, Rgb::ZERO);
        }
        color
    }
}

/// The seed of a child ray of the sample `seed` (1: refracted, 2: reflected).
#[inline]
pub(super) fn child(seed: u64, which: u64) -> u64 {
    crate::random::hash64(seed ^ which.wrapping_mul(0x9e37_79b9_7f4a_7c15))
}
