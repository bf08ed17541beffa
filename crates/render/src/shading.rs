//! The shading rules, in one place: which way the normals face, the ambient and direct terms of
//! a surface's [`Coefficients`], the directions of mirror and refracted rays. The integrator
//! decides which rays to trace; what a surface does with the light they bring is here.

use glam::DVec3;

use crate::material::{Rgb, Surface};

/// A material's shading coefficients (all linear RGB factors).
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

impl Coefficients {
    /// The Phong-like coefficients of a surface.
    pub fn of(s: &Surface) -> Self {
        let tint = Rgb::ONE - s.metal + s.color * s.metal;
        Coefficients {
            diffuse: s.color * s.diffuse * s.diffuse_factor,
            specular: s.specular * tint,
            exponent: s.exponent,
            reflection: s.specular * tint,
            transmission: s.transmission,
        }
    }
}

/// The normals of a hit turned toward the incoming ray (RTrace normal mode 0).
#[derive(Clone, Copy, Debug)]
pub struct Facing {
    /// The ray arrives from the side the outward geometric normal points to.
    pub from_outside: bool,
    /// Geometric normal, facing the ray's origin.
    pub ng: DVec3,
    /// Shading normal, facing the ray's origin (the geometric one when the interpolated
    /// normal faces away from the ray).
    pub ns: DVec3,
}

/// Turns the outward normals `ng`, `ns` of a hit toward the ray of direction `dir` (any
/// length). The side is decided by the geometric normal, robust for open surfaces.
#[inline]
pub fn facing(ng: DVec3, ns: DVec3, dir: DVec3) -> Facing {
    let from_outside = ng.dot(dir) < 0.0;
    let (ng, mut ns) = if from_outside { (ng, ns) } else { (-ng, -ns) };
    if ns.dot(dir) > 0.0 {
        ns = ng;
    }
    Facing {
        from_outside,
        ng,
        ns,
    }
}

/// The ambient term: ambient light × diffuse reflectance × the ambient factor.
#[inline]
pub fn ambient(light: Rgb, k: &Coefficients, factor: f64) -> Rgb {
    light * k.diffuse * factor
}

/// The light a surface reflects toward the viewer from one light sample of unit direction `l`
/// (`ndl = ns · l > 0`): Lambert's diffuse term plus, when the surface has one, a Phong
/// highlight around the mirror direction (`view`: unit, toward the viewer).
#[inline]
pub fn direct(
    k: &Coefficients,
    has_specular: bool,
    ns: DVec3,
    view: DVec3,
    l: DVec3,
    ndl: f64,
) -> Rgb {
    let mut c = k.diffuse * ndl;
    if has_specular {
        let r = reflect(-l, ns);
        let rv = r.dot(view);
        if rv > 0.0 {
            c += k.specular * rv.powf(k.exponent);
        }
    }
    c
}

/// The direction of the mirror ray of unit `dir` at a surface with facing normals `ns`, `ng`:
/// mirrored about the shading normal, or about the geometric one when that would go below the
/// surface.
#[inline]
pub fn mirror(dir: DVec3, ns: DVec3, ng: DVec3) -> DVec3 {
    let rd = reflect(dir, ns);
    if rd.dot(ng) <= 0.0 {
        reflect(dir, ng)
    } else {
        rd
    }
}

/// Mirror `d` about the plane of unit normal `n`.
#[inline]
pub fn reflect(d: DVec3, n: DVec3) -> DVec3 {
    d - n * (2.0 * d.dot(n))
}

/// Refracts unit `d` through a surface with unit normal `n` facing the incoming ray, with
/// `eta = n1 / n2`; `None` on total internal reflection (the caller then adds the transmitted
/// weight to the mirror ray's).
#[inline]
pub fn refract(d: DVec3, n: DVec3, eta: f64) -> Option<DVec3> {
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

    #[test]
    fn normals_face_the_ray() {
        let f = facing(DVec3::Z, DVec3::Z, DVec3::new(0.0, 0.3, 1.0));
        assert!(!f.from_outside);
        assert_eq!(f.ng, -DVec3::Z);
        // A shading normal facing away from the ray falls back to the geometric one.
        let tilted = DVec3::new(0.0, 0.9, 0.1).normalize();
        let f = facing(DVec3::Z, tilted, DVec3::new(0.0, 1.0, -0.2));
        assert!(f.from_outside);
        assert_eq!(f.ns, DVec3::Z);
    }
}
