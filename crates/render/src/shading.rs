//! The shading rules, in one place: RTrace's two shading models (the Phong-like `m0` and
//! Strauss's `m1`, `../shared/spec/rtrace-semantics.md` §4), the normal's orientation and the
//! directions of mirror and refracted rays. The integrator decides which rays to trace; what a
//! surface does with the light they bring is here.

use glam::DVec3;

use crate::integrator::ShadingModel;
use crate::material::{Rgb, Surface};

/// RTrace's `ROUNDOFF`: the threshold of its "is positive" tests.
pub const EPSILON: f64 = 1e-12;

/// Whether some channel of `c` exceeds `t` (RTrace's `COLOR_BIG`).
#[inline]
pub fn any_above(c: Rgb, t: f64) -> bool {
    // (One comparison: the chained `||` cost 50 instructions per hit on the benchmark.)
    c.max_element() > t
}

/// Mirror `d` about the plane of unit normal `n`.
#[inline]
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - n * (2.0 * d.dot(n))
}

/// RTrace's refraction of unit `v` through a surface whose unit normal `n` faces the ray: the
/// index ratio is `ior` for a ray inside an object and `1/ior` outside (there is no stack of
/// media: leaving any object goes into air). `None` on total internal reflection or a grazing
/// ray.
#[inline]
pub fn refract(v: DVec3, n: DVec3, inside: bool, ior: f64) -> Option<DVec3> {
    let c0 = -v.dot(n);
    if c0.abs() < EPSILON {
        return None;
    }
    let eta = if inside { ior } else { 1.0 / ior };
    let k = 1.0 - eta * eta * (1.0 - c0 * c0);
    if k < EPSILON {
        return None;
    }
    Some(v * eta + n * (eta * c0 - k.sqrt()))
}

/// Strauss's geometric attenuation of an angle given as a fraction `x` of 90°.
pub fn geometric(x: f64) -> f64 {
    const KG: f64 = 1.01;
    let a = 1.0 / ((1.0 - KG) * (1.0 - KG));
    let t = (a - 1.0 / ((x - KG) * (x - KG))) / (a - 1.0 / (KG * KG));
    if t < EPSILON {
        0.0
    } else {
        t
    }
}

/// Strauss's Fresnel term of an angle given as a fraction `x` of 90°.
pub fn fresnel(x: f64) -> f64 {
    const KF: f64 = 1.12;
    let b = 1.0 / (KF * KF);
    let t = (1.0 / ((x - KF) * (x - KF)) - b) / (1.0 / ((1.0 - KF) * (1.0 - KF)) - b);
    if t < EPSILON {
        0.0
    } else {
        t
    }
}

/// The incidence factor of a hit from `c_i = −V·N₀` (the raw normal, unoriented): 1 head-on,
/// 0 from behind, the geometric term between.
pub fn incidence(c_i: f64) -> f64 {
    if c_i > 1.0 - EPSILON {
        1.0
    } else if c_i < EPSILON {
        0.0
    } else {
        geometric(c_i.min(1.0).acos() * std::f64::consts::FRAC_2_PI)
    }
}

/// The highlight boost `b` and Fresnel value `F` of a cosine `c` (Strauss).
pub fn boost(c: f64, incidence: f64) -> (f64, f64) {
    if c < EPSILON {
        return (0.0, 1.0);
    }
    if c > 1.0 - EPSILON {
        return (0.0, 0.0);
    }
    let x = c.min(1.0).acos() * std::f64::consts::FRAC_2_PI;
    let f = fresnel(x);
    if incidence < EPSILON {
        (0.0, f)
    } else {
        (f * incidence * geometric(x), f)
    }
}

/// What shading a hit needs of its surface under one model: the per-model factors of
/// section 4.2 of the spec, from the (textured) surface and its raw coefficients.
#[derive(Clone, Copy, Debug)]
pub struct Shader<'s> {
    model: ShadingModel,
    surface: &'s Surface,
    /// Raw specular coefficient (increased by total internal reflection).
    pub ks_raw: Rgb,
    /// Incidence factor of the hit (Strauss).
    incidence: f64,
}

impl<'s> Shader<'s> {
    /// A shader for the (textured) surface hit at `c_i = −V·N₀`.
    pub fn new(model: ShadingModel, surface: &'s Surface, c_i: f64) -> Self {
        // The incidence factor (an arc cosine) only matters to Strauss's specular and
        // transmitted terms.
        let needs_incidence = model == ShadingModel::Strauss
            && (any_above(surface.specular, EPSILON) || any_above(surface.transmission, EPSILON));
        Shader {
            model,
            surface,
            ks_raw: surface.specular,
            incidence: if needs_incidence { incidence(c_i) } else { 0.0 },
        }
    }

    /// The surface being shaded.
    pub fn surface(&self) -> &Surface {
        self.surface
    }

    /// Total internal reflection: the transmitted weight goes to the mirror.
    pub fn total_internal_reflection(&mut self) {
        self.ks_raw += self.surface.transmission;
    }

    /// The ambient term `A · Kd · C` (raw Kd, both models).
    #[inline]
    pub fn ambient(&self, ambient: Rgb) -> Rgb {
        ambient * self.surface.diffuse * self.surface.color
    }

    fn tint(&self) -> Rgb {
        let s = self.surface;
        s.color * (Rgb::ONE - s.metal) + s.metal
    }

    /// Strauss's boosted specular `S(c)` and metal tint `T` for a cosine `c`.
    fn strauss(&self, c: f64) -> (Rgb, Rgb) {
        let (b, f) = boost(c, self.incidence);
        let ks = self.ks_raw;
        let spec = (ks + (ks + 0.1) * b).min(Rgb::ONE);
        let s = self.surface;
        let tint = Rgb::ONE + s.metal * (1.0 - f) * (s.color - Rgb::ONE);
        (spec, tint)
    }

    /// The weight of the mirror ray along `r` (unit) at normal `n`.
    pub fn mirror_weight(&self, n: DVec3, r: DVec3) -> Rgb {
        match self.model {
            ShadingModel::Phong => self.ks_raw * self.tint(),
            ShadingModel::Strauss => {
                let (s, t) = self.strauss(n.dot(r));
                s * t
            }
        }
    }

    /// The weight of the refracted ray `t` (unit) of unit ray `v` at normal `n`.
    pub fn refraction_weight(&self, v: DVec3, n: DVec3, t: DVec3) -> Rgb {
        let s = self.surface;
        match self.model {
            ShadingModel::Phong => s.transmission * s.color,
            ShadingModel::Strauss => {
                let (b, f) = boost(-n.dot(t), self.incidence);
                let ks = s.specular;
                let spec = (ks + (ks + 0.1) * b).min(Rgb::ONE);
                let vt = v.dot(t);
                let q = if vt > EPSILON {
                    vt.powf(s.exponent)
                } else {
                    0.0
                };
                let w = (s.transmission * (Rgb::ONE - spec * q) / (Rgb::splat(1.0 + EPSILON) - ks))
                    .min(Rgb::ONE);
                w * (Rgb::ONE + s.metal * (1.0 - f) * (s.color - Rgb::ONE))
            }
        }
    }

    /// The diffuse factor of a light at cosine `c` per channel (`c · dfac` for Phong, whose
    /// diffuse coefficient carries dfac once more; `c` for Strauss), and the coefficient it
    /// multiplies.
    #[inline]
    pub fn diffuse(&self, c: f64) -> (Rgb, Rgb) {
        let s = self.surface;
        let kd = s.diffuse * s.color * s.diffuse_factor;
        match self.model {
            ShadingModel::Phong => (s.diffuse_factor * c, kd),
            ShadingModel::Strauss => (Rgb::splat(c), kd),
        }
    }

    /// The highlight coefficient of a light whose diffuse cosine is `c`.
    #[inline]
    pub fn highlight(&self, c: f64) -> Rgb {
        match self.model {
            ShadingModel::Phong => self.ks_raw * self.tint(),
            ShadingModel::Strauss => {
                let (s, t) = self.strauss(c);
                s * t
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refraction_obeys_snell() {
        let d = DVec3::new(0.6, -0.8, 0.0);
        let t = refract(d, DVec3::Y, false, 1.5).unwrap().normalize();
        assert!((0.6 / t.x - 1.5).abs() < 1e-12);
        // From inside at a steep angle: total internal reflection.
        assert!(refract(
            DVec3::new(0.9, -0.435_889_894_354_067_4, 0.0),
            DVec3::Y,
            true,
            1.5
        )
        .is_none());
    }

    /// The Strauss terms at the spec's sample points (§4.3): Fresnel 0 at x = 0, about 0.026
    /// at 0.5 and 0.13 at 0.8, 1 at 1; the geometric term about 1 away from grazing.
    #[test]
    fn strauss_terms() {
        assert!(fresnel(0.0) < 1e-12);
        assert!((fresnel(0.5) - 0.026).abs() < 0.002, "{}", fresnel(0.5));
        assert!((fresnel(0.8) - 0.13).abs() < 0.01, "{}", fresnel(0.8));
        assert!((fresnel(1.0) - 1.0).abs() < 1e-12);
        assert!((geometric(0.0) - 1.0).abs() < 1e-12);
        assert!(geometric(0.5) > 0.99);
        assert_eq!(boost(0.0, 1.0), (0.0, 1.0));
        assert_eq!(boost(1.0, 1.0), (0.0, 0.0));
    }

    /// At normal incidence both models weight the mirror by Ks·(1 − m + m·C).
    #[test]
    fn models_agree_head_on() {
        let s = Surface::type1(
            Rgb::new(0.8, 0.4, 0.2),
            Rgb::splat(0.5),
            Rgb::splat(0.5),
            30.0,
            0.5,
            Rgb::ZERO,
        );
        let p = Shader::new(ShadingModel::Phong, &s, 1.0);
        let st = Shader::new(ShadingModel::Strauss, &s, 1.0);
        let a = p.mirror_weight(DVec3::Z, DVec3::Z);
        let b = st.mirror_weight(DVec3::Z, DVec3::Z);
        assert!((a - b).abs().max_element() < 1e-12, "{a} {b}");
    }
}
