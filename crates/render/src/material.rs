//! Surfaces (SFF "Surfaces" list) and materials (a surface, a refraction index and the
//! textures of the object that carries them).
//!
//! Both SFF surface types are read into one [`Surface`] of RTrace's stored coefficients
//! (`../shared/spec/rtrace-semantics.md` §3); either shading model
//! ([`crate::integrator::ShadingModel`]) shades either type.

use std::sync::Arc;

use glam::DVec3;

use crate::texture::Texture;

/// An RGB triple of linear factors (0..1 for reflectances; lights may exceed 1).
pub type Rgb = DVec3;

/// How a surface reflects and transmits light: the coefficients RTrace derives from either SFF
/// surface type when it reads it, per channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Base colour `C` (the absolute values of the SFF numbers).
    pub color: Rgb,
    /// Diffuse coefficient `Kd`.
    pub diffuse: Rgb,
    /// Specular coefficient `Ks` (also the raw weight of mirror rays).
    pub specular: Rgb,
    /// Transmission coefficient `Kt` (also the raw weight of refracted rays).
    pub transmission: Rgb,
    /// Metalness `m`: how far highlights and reflections take the base colour.
    pub metal: Rgb,
    /// Diffuse factor `dfac = 1 − smoothness · m` (type 1: smoothness `1 − 3/p`).
    pub diffuse_factor: Rgb,
    /// Highlight exponent `p`.
    pub exponent: f64,
    /// The surface emits its colour and ignores lights (negative SFF red).
    pub emitter: bool,
    /// The surface receives light unshadowed (negative SFF green).
    pub no_shadow: bool,
}

/// Largest specular and transmission coefficient RTrace accepts (it clamps to it).
pub const MAX_COEFFICIENT: f64 = 0.95;

/// Smallest Phong exponent of a type 1 surface (RTrace raises it to this).
pub const MIN_EXPONENT: f64 = 3.0;

const EPSILON: f64 = 1e-12;

impl Surface {
    /// SFF surface type 1: `color kd ks phong metal kt` (`color` with its signs: negative red
    /// = emitter, negative green = no shadow).
    pub fn type1(color: Rgb, kd: Rgb, ks: Rgb, phong: f64, metal: f64, kt: Rgb) -> Self {
        let exponent = phong.max(MIN_EXPONENT);
        let mut smooth = 1.0 - 3.0 / exponent;
        if smooth < EPSILON {
            smooth = 0.0;
        }
        let metal = Rgb::splat(metal);
        Surface {
            color: color.abs(),
            diffuse: kd,
            specular: ks.min(Rgb::splat(MAX_COEFFICIENT)),
            transmission: kt.min(Rgb::splat(MAX_COEFFICIENT)),
            metal,
            diffuse_factor: Rgb::ONE - metal * smooth,
            exponent,
            emitter: color.x < 0.0,
            no_shadow: color.y < 0.0,
        }
    }

    /// SFF surface type 2: `color smoothness metalness kt`, per channel (Strauss's parameters).
    pub fn type2(color: Rgb, smoothness: Rgb, metalness: Rgb, kt: Rgb) -> Self {
        let kt = kt.min(Rgb::splat(MAX_COEFFICIENT));
        let opaque = Rgb::ONE - kt;
        let s3 = smoothness * smoothness * smoothness;
        let kd = (Rgb::ONE - s3) * opaque;
        Surface {
            color: color.abs(),
            diffuse: kd,
            specular: opaque - kd,
            transmission: kt,
            metal: metalness,
            diffuse_factor: Rgb::ONE - smoothness * metalness,
            exponent: 9.0 / (1e-4 + 3.0 - smoothness.x - smoothness.y - smoothness.z),
            emitter: color.x < 0.0,
            no_shadow: color.y < 0.0,
        }
    }

    /// A plain diffuse surface of a colour (for generated scenes).
    pub fn matte(color: Rgb) -> Self {
        Surface::type1(color, Rgb::splat(0.9), Rgb::ZERO, 3.0, 0.0, Rgb::ZERO)
    }

    /// Per-channel weighted blend `Σ wᵢ sᵢ` of three surfaces (a triangle with one surface per
    /// vertex, at barycentric weights `w`); flags come from the first.
    pub fn blend(s: [&Surface; 3], w: [f64; 3]) -> Self {
        let mix = |f: fn(&Surface) -> Rgb| f(s[0]) * w[0] + f(s[1]) * w[1] + f(s[2]) * w[2];
        Surface {
            color: mix(|s| s.color),
            diffuse: mix(|s| s.diffuse),
            specular: mix(|s| s.specular),
            transmission: mix(|s| s.transmission),
            metal: mix(|s| s.metal),
            diffuse_factor: mix(|s| s.diffuse_factor),
            exponent: s[0].exponent * w[0] + s[1].exponent * w[1] + s[2].exponent * w[2],
            emitter: s[0].emitter,
            no_shadow: s[0].no_shadow,
        }
    }
}

/// A surface with the refraction index and the textures of the object that carries it.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// Reflection model.
    pub surface: Surface,
    /// Refraction index of the object's inside (1 = no bending).
    pub ior: f64,
    /// Textures applied at every hit, in order (empty: none).
    pub textures: Arc<[Texture]>,
}

impl Material {
    /// A material without textures.
    pub fn plain(surface: Surface, ior: f64) -> Self {
        Material {
            surface,
            ior,
            textures: Arc::from(Vec::new()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Type 1's clamps and derived factors (spec §3): Ks, Kt ≤ 0.95, p ≥ 3, dfac = 1 − (1 − 3/p)m.
    #[test]
    fn type1_clamps_and_diffuse_factor() {
        let s = Surface::type1(
            Rgb::new(-0.5, -0.25, 1.0),
            Rgb::splat(0.7),
            Rgb::splat(0.99),
            30.0,
            0.8,
            Rgb::splat(1.0),
        );
        assert!(s.emitter && s.no_shadow);
        assert_eq!(s.color, Rgb::new(0.5, 0.25, 1.0));
        assert_eq!(s.specular, Rgb::splat(0.95));
        assert_eq!(s.transmission, Rgb::splat(0.95));
        assert!((s.diffuse_factor.x - 0.28).abs() < 1e-12);
        assert_eq!(
            Surface::type1(Rgb::ONE, Rgb::ONE, Rgb::ZERO, 1.0, 1.0, Rgb::ZERO).exponent,
            3.0
        );
    }

    /// Type 2 (spec §3): Kd = (1 − s³)(1 − Kt), Ks the rest, p = 9/(1e-4 + 3 − Σs).
    #[test]
    fn type2_coefficients() {
        let s = Surface::type2(Rgb::ONE, Rgb::splat(0.5), Rgb::splat(0.5), Rgb::splat(0.2));
        assert!((s.diffuse.x - 0.875 * 0.8).abs() < 1e-12);
        assert!((s.specular.x - 0.125 * 0.8).abs() < 1e-12);
        assert!((s.exponent - 9.0 / 1.5001).abs() < 1e-12);
        assert!((s.diffuse_factor.x - 0.75).abs() < 1e-12);
    }
}
