//! The brightness a light brings to a surface point (spec §5): its fall-off, its samples
//! (RTrace's grids for extended and planar lights, the spiral of generated scenes' lights),
//! and the shadow rays of each sample, opaque or translucent.

use glam::DVec3;

use super::{Integrator, LightMode, ShadePoint, ADAPTIVE_MIN_SAMPLES, PROBES};
use crate::geometry::{robust, Ray};
use crate::integrator::TraceState;
use crate::light::{cell_offset, square_frame, Light, LightKind, Sampling, SphereSpiral};
use crate::material::Rgb;
use crate::random::{point_hash, unit_f64};
use crate::shading::{any_above, EPSILON};
use crate::shape::{Hit, Shape};

/// Salt of the per-point turn of a spiral light in [`point_hash`] ("SPIN").
const SPIN_SALT: u64 = 0x5350_494e;

impl<'w> Integrator<'w> {
    /// The brightness of light `li` at the point, toward whose centre the unit direction is
    /// `l` at distance `dist`: fall-off and shadows included, averaged over the light's
    /// samples.
    pub(super) fn brightness(
        &self,
        at: &ShadePoint<'w>,
        li: usize,
        l: DVec3,
        dist: f64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let light = &self.world.lights[li];
        let to = l * dist;
        // The jitter of sample (i, j), RTrace's `JITTER` (a uniform number minus ½, so a
        // sample stays within half a cell of its grid point): one hash of the point's sample
        // seed, level and light.
        let jitter = |i: u32, j: u32| -> f64 {
            unit_f64(point_hash(
                at.seed,
                at.level,
                li,
                (u64::from(i) << 32) | u64::from(j),
            )) - 0.5
        };
        match self.sampling[li] {
            Sampling::Point => self.point_brightness(at, li, light, l, dist, st),
            Sampling::Square { n } => {
                // A square of side D facing the point, corners skipped; every sample keeps the
                // centre's distance as its shadow length and fall-off.
                let LightKind::Extended { radius, .. } = light.kind else {
                    return Rgb::ZERO;
                };
                let d = 2.0 * radius;
                let (u_axis, v_axis) = square_frame(l);
                let k = 1.0 / f64::from(n);
                let mut sum = Rgb::ZERO;
                for i in 0..=n {
                    let u = cell_offset(i, k, jitter(i, u32::MAX)) * d;
                    let lu = to + u_axis * u;
                    for j in 0..=n {
                        if (i == 0 || i == n) && (j == 0 || j == n) {
                            continue;
                        }
                        let v = cell_offset(j, k, jitter(i, j)) * d;
                        let dir = (lu + v_axis * v).normalize();
                        sum += self.point_brightness(at, li, light, dir, dist, st);
                    }
                }
                let b = sum / (f64::from(n + 1) * f64::from(n + 1) - 4.0);
                if any_above(b, EPSILON) {
                    b
                } else {
                    Rgb::ZERO
                }
            }
            Sampling::Grid { n_u, n_v } => {
                // The parallelogram centred on the position.
                let LightKind::Planar { u: eu, v: ev, .. } = light.kind else {
                    return Rgb::ZERO;
                };
                let k1 = 1.0 / f64::from(n_u.max(1));
                let mut sum = Rgb::ZERO;
                for i in 0..=n_u {
                    let u = cell_offset(i, k1, jitter(i, u32::MAX));
                    let lu = to + eu * u;
                    if n_v == 0 {
                        sum += self.point_brightness(at, li, light, lu.normalize(), dist, st);
                        continue;
                    }
                    let k2 = 1.0 / f64::from(n_v);
                    for j in 0..=n_v {
                        let v = cell_offset(j, k2, jitter(i, j));
                        let dir = (lu + ev * v).normalize();
                        sum += self.point_brightness(at, li, light, dir, dist, st);
                    }
                }
                let count = if n_v == 0 {
                    f64::from(n_u + 1)
                } else {
                    f64::from(n_u + 1) * f64::from(n_v + 1)
                };
                let b = sum / count;
                if any_above(b, EPSILON) {
                    b
                } else {
                    Rgb::ZERO
                }
            }
            Sampling::Spiral { n } => self.spiral_brightness(at, li, light, n, st),
        }
    }

    /// One shadow ray along unit `dir` up to `dist`: the light's brightness at `dist`, zero
    /// when an object blocks it (light mode 0), or reduced by the transmission of each object
    /// it crosses (modes 1, 2).
    fn point_brightness(
        &self,
        at: &ShadePoint<'w>,
        li: usize,
        light: &Light,
        dir: DVec3,
        dist: f64,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let b = light.brightness_at(dist, &self.falloff);
        if at.no_shadow || !self.opts.shadows {
            return b;
        }
        st.stats.shadow += 1;
        let ray = robust::spawn(at.p, at.p_err, at.ng, dir);
        let t_max = dist * (1.0 - 1e-9);
        match self.opts.light_mode {
            LightMode::Opaque => {
                let blocked = match at.moved_from {
                    Some(skip) => self.accel.occluded_skipping(&ray, t_max, skip),
                    None => self
                        .accel
                        .occluded(&ray, t_max, li, at.flat_leaf, &mut st.shadows),
                };
                if blocked {
                    Rgb::ZERO
                } else {
                    b
                }
            }
            LightMode::Translucent | LightMode::Refractive => self.translucent(&ray, t_max, b),
        }
    }

    /// `b` reduced by the transmission of every object the ray crosses before `t_max`, once
    /// per object; zero once no channel exceeds the shading threshold.
    ///
    /// RTrace's light cache (spec §5.6) is deliberately not replayed: there, a translucent
    /// sphere, box or cone that attenuated the previous shadow ray of the same light and level
    /// (in RTrace's serpentine pixel order) is tested first and then met again by the scene
    /// walk, so it attenuates twice (Kt² instead of Kt). Which points get Kt² depends on the
    /// order the picture is traced in, which a parallel renderer must not depend on.
    fn translucent(&self, ray: &Ray, t_max: f64, mut b: Rgb) -> Rgb {
        let mut hits: Vec<Hit<'_>> = Vec::new();
        self.world.root.intersect_all(ray, 0.0, t_max, &mut hits);
        let mut seen: Vec<*const ()> = Vec::with_capacity(hits.len());
        for h in &hits {
            let id = h.leaf as *const dyn crate::shape::Leaf as *const ();
            if seen.contains(&id) {
                continue;
            }
            seen.push(id);
            let kt = self
                .world
                .materials
                .get(h.leaf.material().0 as usize)
                .map_or(Rgb::ZERO, |m| m.surface.transmission);
            b *= kt;
            if !any_above(b, self.opts.shading_threshold) {
                return Rgb::ZERO;
            }
        }
        b
    }

    /// A spiral light (generated scenes): `n` samples on the sphere, each shadowed toward its
    /// own point; with adaptive sampling, probes first.
    fn spiral_brightness(
        &self,
        at: &ShadePoint<'w>,
        li: usize,
        light: &Light,
        n: u32,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let spin = SphereSpiral::turn(unit_f64(point_hash(at.seed, at.level, li, SPIN_SALT)));
        let sample = |i: u32, trace: bool, st: &mut TraceState<'w>| -> Option<Rgb> {
            let ju = unit_f64(point_hash(at.seed, at.level, li, u64::from(i)));
            let lp = light.spiral_point(i, ju, self.spiral.longitude(i, spin));
            let to = lp - at.p;
            if at.n.dot(to).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            let dist = to.length();
            if trace && self.opts.shadows && !at.no_shadow {
                st.stats.shadow += 1;
                let (sray, tmax) = robust::spawn_to(at.p, at.p_err, at.ng, lp);
                if self
                    .accel
                    .occluded(&sray, tmax, li, at.flat_leaf, &mut st.shadows)
                {
                    return None;
                }
            }
            Some(light.brightness_at(dist, &self.falloff))
        };
        let mut sum = Rgb::ZERO;
        let adaptive = self.opts.adaptive_area_lights && n >= ADAPTIVE_MIN_SAMPLES;
        let probe = |k: u32| k * (n - 1) / (PROBES - 1);
        let mut trace = true;
        if adaptive {
            let mut lit = 0;
            for k in 0..PROBES {
                if let Some(c) = sample(probe(k), true, st) {
                    sum += c;
                    lit += 1;
                }
            }
            if lit == 0 {
                return Rgb::ZERO;
            }
            trace = lit < PROBES;
        }
        let mut next_probe = 0;
        for i in 0..n {
            if adaptive && next_probe < PROBES && i == probe(next_probe) {
                next_probe += 1;
                continue;
            }
            if let Some(c) = sample(i, trace, st) {
                sum += c;
            }
        }
        sum / f64::from(n)
    }
}
