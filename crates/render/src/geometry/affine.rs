//! Affine transforms (object space → world space).

use glam::{DMat3, DVec3};

use super::Ray;

/// An affine map `p ↦ linear * p + translation`, with its inverse precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine {
    /// Linear part (object → world).
    pub linear: DMat3,
    /// Translation (world units).
    pub translation: DVec3,
    inv_linear: DMat3,
}

impl Affine {
    /// The identity.
    pub const IDENTITY: Affine = Affine {
        linear: DMat3::IDENTITY,
        translation: DVec3::ZERO,
        inv_linear: DMat3::IDENTITY,
    };

    /// Builds a transform; `None` when the linear part is singular or not finite.
    pub fn new(linear: DMat3, translation: DVec3) -> Option<Affine> {
        let det = linear.determinant();
        let scale = linear.x_axis.length() * linear.y_axis.length() * linear.z_axis.length();
        if !det.is_finite()
            || !translation.is_finite()
            || det.abs() <= 1e-14 * scale
            || scale == 0.0
        {
            return None;
        }
        Some(Affine {
            linear,
            translation,
            inv_linear: linear.inverse(),
        })
    }

    /// From a row-major 4x4 matrix `m[row][col]` acting on column vectors
    /// (`p' = M · (x, y, z, 1)`, translation in the last column). The bottom row must be
    /// `0 0 0 1` (checked by the caller).
    pub fn from_rows_column_vectors(m: [[f64; 4]; 4]) -> Option<Affine> {
        let linear = DMat3::from_cols(
            DVec3::new(m[0][0], m[1][0], m[2][0]),
            DVec3::new(m[0][1], m[1][1], m[2][1]),
            DVec3::new(m[0][2], m[1][2], m[2][2]),
        );
        Affine::new(linear, DVec3::new(m[0][3], m[1][3], m[2][3]))
    }

    /// From a row-major 4x4 matrix acting on row vectors (`p' = (x, y, z, 1) · M`, translation
    /// in the last row), the convention of RTrace's transformation records.
    pub fn from_rows_row_vectors(m: [[f64; 4]; 4]) -> Option<Affine> {
        let linear = DMat3::from_cols(
            DVec3::new(m[0][0], m[0][1], m[0][2]),
            DVec3::new(m[1][0], m[1][1], m[1][2]),
            DVec3::new(m[2][0], m[2][1], m[2][2]),
        );
        Affine::new(linear, DVec3::new(m[3][0], m[3][1], m[3][2]))
    }

    /// A pure translation.
    pub fn translate(t: DVec3) -> Affine {
        Affine {
            translation: t,
            ..Affine::IDENTITY
        }
    }

    /// `self ∘ inner`: first `inner`, then `self`.
    pub fn compose(&self, inner: &Affine) -> Option<Affine> {
        Affine::new(
            self.linear * inner.linear,
            self.linear * inner.translation + self.translation,
        )
    }

    /// Maps a point.
    #[inline]
    pub fn point(&self, p: DVec3) -> DVec3 {
        self.linear * p + self.translation
    }

    /// Maps a direction (no translation).
    #[inline]
    pub fn vector(&self, v: DVec3) -> DVec3 {
        self.linear * v
    }

    /// Maps a world point back to object space.
    #[inline]
    pub fn inv_point(&self, p: DVec3) -> DVec3 {
        self.inv_linear * (p - self.translation)
    }

    /// Maps a world direction back to object space.
    #[inline]
    pub fn inv_vector(&self, v: DVec3) -> DVec3 {
        self.inv_linear * v
    }

    /// Maps an object-space normal to world space (inverse transpose), normalised.
    #[inline]
    pub fn normal(&self, n: DVec3) -> DVec3 {
        (self.inv_linear.transpose() * n).normalize()
    }

    /// A world ray expressed in object space; `t` keeps its meaning (no renormalisation).
    #[inline]
    pub fn inv_ray(&self, r: &Ray) -> Ray {
        Ray::new(self.inv_point(r.origin), self.inv_vector(r.dir))
    }

    /// The largest factor by which the map can stretch a length (a bound, via the Frobenius
    /// norm), used to scale error bounds.
    pub fn max_stretch(&self) -> f64 {
        (self.linear.x_axis.length_squared()
            + self.linear.y_axis.length_squared()
            + self.linear.z_axis.length_squared())
        .sqrt()
    }
}
