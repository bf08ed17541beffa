//! Surfaces (SFF "Surfaces" list) and materials (a surface plus a refraction index, as each SFF
//! object gives both).

use glam::DVec3;

/// An RGB triple of linear factors (0..1 for reflectances; lights may exceed 1).
pub type Rgb = DVec3;

/// How a surface reflects and transmits light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Surface {
    /// SFF surface type 1.
    Phong {
        /// Base colour.
        color: Rgb,
        /// Diffuse factor per channel.
        diffuse: Rgb,
        /// Specular factor per channel (also the weight of the mirror reflection).
        specular: Rgb,
        /// Phong exponent of the highlight.
        phong: f64,
        /// Metalness 0..1: how much the highlight and reflection take the base colour.
        metal: f64,
        /// Transmission factor per channel.
        transmission: Rgb,
    },
    /// SFF surface type 2 (smoothness/metalness model after Strauss).
    Strauss {
        /// Base colour.
        color: Rgb,
        /// Smoothness 0..1 per channel.
        smoothness: Rgb,
        /// Metalness 0..1 per channel.
        metalness: Rgb,
        /// Transmission factor per channel.
        transmission: Rgb,
    },
}

impl Surface {
    /// A plain diffuse surface of a colour (for generated scenes).
    pub fn matte(color: Rgb) -> Self {
        Surface::Phong {
            color,
            diffuse: Rgb::splat(0.9),
            specular: Rgb::ZERO,
            phong: 1.0,
            metal: 0.0,
            transmission: Rgb::ZERO,
        }
    }

    /// The coefficients the shading uses. The integrator derives them once per material when it
    /// is made ([`crate::integrator::Integrator::new`]), not at each hit.
    pub fn coefficients(&self) -> Coefficients {
        match *self {
            Surface::Phong {
                color,
                diffuse,
                specular,
                phong,
                metal,
                transmission,
            } => {
                let m = metal.clamp(0.0, 1.0);
                // A metal's highlight and reflection take the base colour.
                let tint = Rgb::ONE * (1.0 - m) + color * m;
                Coefficients {
                    // A metal reflects instead of diffusing (this reproduces RTrace's metallic
                    // surfaces, whose diffuse part vanishes at metalness 1).
                    diffuse: color * diffuse * (1.0 - m),
                    specular: specular * tint,
                    exponent: phong.max(0.0),
                    reflection: specular * tint,
                    transmission,
                }
            }
            Surface::Strauss {
                color,
                smoothness,
                metalness,
                transmission,
            } => {
                let s = smoothness.clamp(Rgb::ZERO, Rgb::ONE);
                let m = metalness.clamp(Rgb::ZERO, Rgb::ONE);
                let t = transmission.clamp(Rgb::ZERO, Rgb::ONE);
                // Strauss (1990): diffuse reflectivity (1 - s^3)(1 - t) reduced by metalness,
                // specular the rest, tinted by the base colour in proportion to metalness.
                let rd = (Rgb::ONE - s * s * s) * (Rgb::ONE - t);
                let d = Rgb::ONE - m * s;
                let rs = (Rgb::ONE - t) - rd;
                let tint = Rgb::ONE + m * (color - Rgb::ONE);
                let savg = (s.x + s.y + s.z) / 3.0;
                Coefficients {
                    diffuse: color * rd * d,
                    specular: rs * tint,
                    exponent: 3.0 / (1.0 - savg).max(1e-3),
                    reflection: rs * tint,
                    transmission: t,
                }
            }
        }
    }
}

/// A material's shading coefficients (all linear RGB factors), read by [`crate::shading`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// Diffuse reflectance (colour × diffuse factor); also scales the ambient light.
    pub diffuse: Rgb,
    /// Highlight colour.
    pub specular: Rgb,
    /// Highlight exponent.
    pub exponent: f64,
    /// Weight of the mirror-reflected ray.
    pub reflection: Rgb,
    /// Weight of the refracted ray.
    pub transmission: Rgb,
}

/// A surface with the refraction index of the object that carries it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Reflection model.
    pub surface: Surface,
    /// Refraction index of the object's inside (1 = no bending).
    pub ior: f64,
}
