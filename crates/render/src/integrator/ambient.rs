//! RTrace's distributed ambient light (spec §4.4, options `d` and `D`): instead of the constant
//! ambient term, bundles of diffuse rays about the normal and glossy rays about the mirror
//! direction.

use glam::DVec3;

use super::{child, Integrator, ShadePoint, TraceState};
use crate::geometry::robust;
use crate::material::Rgb;
use crate::random::{point_hash, unit_f64};
use crate::shading::{any_above, Shader, EPSILON};

impl<'w> Integrator<'w> {
    /// RTrace's distributed ambient (spec §4.4): bundles of diffuse rays about the normal and
    /// glossy rays about the mirror direction `r`, their mean colours weighted by the
    /// surface's shares of diffuse and specular reflection.
    pub(super) fn distributed_ambient(
        &self,
        at: &ShadePoint<'w>,
        sh: &Shader,
        r: DVec3,
        weight: Rgb,
        inside: bool,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        let s = sh.surface();
        let mean = |c: Rgb| (c.x + c.y + c.z) / 3.0;
        let (mut a, mut sp) = (mean(s.diffuse), mean(sh.ks_raw));
        if a + sp <= EPSILON {
            return Rgb::ZERO;
        }
        if (a + sp - 1.0).abs() > EPSILON {
            let k = a + sp;
            a /= k;
            sp /= k;
        }
        let n = f64::from(self.opts.ambient_rays);
        let p = s.exponent;
        let n_d = (n * a + 0.5).floor() as u32;
        let n_s = if sp < 0.5 {
            (n * sp + 0.5).floor()
        } else {
            (n / (1.0 + p) * (sp + p * (1.0 - sp)) + 0.5).floor()
        } as u32;
        let rnd = |k: u32, j: u64| {
            unit_f64(point_hash(
                at.seed,
                at.level,
                0xa0 + j as usize,
                u64::from(k),
            ))
        };
        let mut color = Rgb::ZERO;
        let bundle =
            |dirs: &mut dyn FnMut(u32) -> DVec3, count: u32, w: Rgb, st: &mut TraceState<'w>| {
                let mut sum = Rgb::ZERO;
                for k in 0..count {
                    st.stats.secondary += 1;
                    let d = dirs(k);
                    let ray = robust::spawn(at.p, at.p_err, at.ng, d);
                    sum += self.trace(
                        &ray,
                        at.level + 1,
                        w,
                        inside,
                        child(at.seed, 16 + u64::from(k)),
                        st,
                    );
                }
                sum / f64::from(count)
            };
        let wd = weight * s.diffuse;
        if n_d > 0 && any_above(s.diffuse, EPSILON) && any_above(wd, EPSILON) {
            let mut dirs = |k: u32| cosine_about(at.n, rnd(k, 0), rnd(k, 1), 0.0);
            let m = bundle(&mut dirs, n_d, wd, st);
            color += m * a * s.diffuse * s.color;
        }
        let ws = weight * sh.ks_raw;
        if n_s > 0 && any_above(sh.ks_raw, EPSILON) && any_above(ws, EPSILON) && p > EPSILON {
            let mut dirs = |k: u32| {
                // Redrawn until above the surface (bounded: a last draw straight along r).
                for attempt in 0..64u64 {
                    let d = cosine_about(r, rnd(k, 2 + 2 * attempt), rnd(k, 3 + 2 * attempt), p);
                    if d.dot(at.n) >= EPSILON {
                        return d;
                    }
                }
                r
            };
            let m = bundle(&mut dirs, n_s, ws, st);
            let tint = s.color * (Rgb::ONE - s.metal) + s.metal;
            color += m * sp * sh.ks_raw * tint;
        }
        color
    }
}

/// A direction about unit `axis` with `cos θ = √r₁^(p + 1)` (`p = 0`: cosine-distributed) and
/// azimuth `2π r₂` (RTrace's frame: `axis × x̂`, or `× ŷ` along x̂).
fn cosine_about(axis: DVec3, r1: f64, r2: f64, p: f64) -> DVec3 {
    let cos2 = r1.sqrt().powf(p + 1.0);
    let sin2 = (1.0 - cos2 * cos2).max(0.0).sqrt();
    let (s1, c1) = (std::f64::consts::TAU * r2).sin_cos();
    let x = if axis.x.abs() > 1.0 - EPSILON {
        DVec3::Y
    } else {
        DVec3::X
    };
    let u = axis.cross(x).normalize();
    let v = u.cross(axis);
    (u * (c1 * sin2) + v * (s1 * sin2) + axis * cos2).normalize()
}
