//! Where an instance sits in world space, and the inverse map to the glyph's local frame.
//!
//! Local frame: `(u, v)` in em units of the glyph outline, `w` the depth fraction in `[0, 1]`
//! (0 = base cap, 1 = top cap). In that frame every prism is a *right* prism along +w, whatever
//! the shear or obliqueness of the world placement; the map is affine, so ray parameters `t` are
//! the same in both frames.

use glam::{DMat3, DVec3};

use crate::{Error, Ray};

/// Where an instance sits: the glyph's local point (u, v) em and depth fraction w in [0,1] maps to
///   `origin + u * x_axis + v * y_axis + w * z_axis`.
///
/// `x_axis` / `y_axis` already include the glyph scale (em -> world), `z_axis` is the full
/// extrusion vector (direction * depth). The three axes must be linearly independent but need NOT
/// be orthogonal (italic shear, oblique extrusion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// World position of the local origin (u = v = w = 0).
    pub origin: DVec3,
    /// World vector of one em along the glyph's x (advance) axis.
    pub x_axis: DVec3,
    /// World vector of one em along the glyph's y (up) axis.
    pub y_axis: DVec3,
    /// World extrusion vector, base cap to top cap.
    pub z_axis: DVec3,
}

/// Smallest accepted |det(x, y, z)| / (|x| |y| |z|): below it the prism is numerically flat.
pub const MIN_RELATIVE_DET: f64 = 1e-12;

fn finite(v: DVec3, what: &'static str) -> Result<DVec3, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NonFinitePlacement { what })
    }
}

fn unit(v: DVec3, what: &'static str) -> Result<DVec3, Error> {
    let v = finite(v, what)?;
    let len = v.length();
    if len == 0.0 || !len.is_finite() {
        // A vector so large its length overflows: scale first.
        let m = v.abs().max_element();
        if m == 0.0 {
            return Err(Error::ZeroDirection { what });
        }
        return Ok((v / m).normalize());
    }
    Ok(v / len)
}

impl Placement {
    /// RTrace text semantics: advance/up/extrusion directions are normalised here, then
    /// `x_axis = A*sx`, `y_axis = U*sy`, `z_axis = E*depth`.
    pub fn from_text(
        origin: DVec3,
        advance: DVec3,
        up: DVec3,
        extrusion: DVec3,
        sx: f64,
        sy: f64,
        depth: f64,
    ) -> Result<Self, Error> {
        let origin = finite(origin, "origin")?;
        let a = unit(advance, "advance")?;
        let u = unit(up, "up")?;
        let e = unit(extrusion, "extrusion")?;
        for (s, what) in [(sx, "sx"), (sy, "sy"), (depth, "depth")] {
            if !s.is_finite() {
                return Err(Error::NonFinitePlacement { what });
            }
        }
        let p = Placement {
            origin,
            x_axis: a * sx,
            y_axis: u * sy,
            z_axis: e * depth,
        };
        p.validate()?;
        Ok(p)
    }

    /// Checks finiteness and linear independence of the axes.
    pub fn validate(&self) -> Result<(), Error> {
        finite(self.origin, "origin")?;
        finite(self.x_axis, "x_axis")?;
        finite(self.y_axis, "y_axis")?;
        finite(self.z_axis, "z_axis")?;
        let relative_det = self.relative_det();
        if relative_det.is_nan() || relative_det < MIN_RELATIVE_DET {
            return Err(Error::DependentAxes { relative_det });
        }
        Ok(())
    }

    /// |det(x, y, z)| / (|x| |y| |z|), computed on axes scaled to unit length (scale-free):
    /// 1 for orthogonal axes, 0 for dependent ones.
    pub fn relative_det(&self) -> f64 {
        let n = |v: DVec3| {
            let m = v.abs().max_element();
            if m == 0.0 || !m.is_finite() {
                DVec3::ZERO
            } else {
                (v / m).normalize_or_zero()
            }
        };
        let (x, y, z) = (n(self.x_axis), n(self.y_axis), n(self.z_axis));
        x.cross(y).dot(z).abs()
    }

    /// The forward linear part as a matrix with columns x, y, z.
    pub fn matrix(&self) -> DMat3 {
        DMat3::from_cols(self.x_axis, self.y_axis, self.z_axis)
    }

    /// World point of local `(u, v, w)`.
    pub fn to_world(&self, local: DVec3) -> DVec3 {
        self.origin + self.matrix() * local
    }
}

/// The inverse of a placement, stored as the rows of the inverse matrix: local = rows · (p − origin).
///
/// Row `k` is also the world normal direction of the local plane `coordinate k = const` (normals
/// transform with the inverse transpose), which [`crate::PrismInstance::normal`] uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LocalFrame {
    /// World origin of the placement.
    pub origin: DVec3,
    /// Rows of the inverse linear map: `u = row_u · (p − origin)`, etc.
    pub row_u: DVec3,
    /// Row giving v.
    pub row_v: DVec3,
    /// Row giving w.
    pub row_w: DVec3,
}

impl LocalFrame {
    /// The inverse of a validated placement.
    pub fn new(p: &Placement) -> Self {
        let inv = p.matrix().inverse().transpose();
        LocalFrame {
            origin: p.origin,
            row_u: inv.x_axis,
            row_v: inv.y_axis,
            row_w: inv.z_axis,
        }
    }

    /// Local coordinates of a world vector (a direction: no translation).
    #[inline]
    pub fn vector(&self, d: DVec3) -> DVec3 {
        DVec3::new(self.row_u.dot(d), self.row_v.dot(d), self.row_w.dot(d))
    }

    /// Local coordinates `(u, v, w)` of a world point.
    #[inline]
    pub fn point(&self, p: DVec3) -> DVec3 {
        self.vector(p - self.origin)
    }

    /// The ray in the local frame (same parameter t).
    #[inline]
    pub fn ray(&self, ray: &Ray) -> Ray {
        Ray {
            origin: self.point(ray.origin),
            dir: self.vector(ray.dir),
        }
    }
}
