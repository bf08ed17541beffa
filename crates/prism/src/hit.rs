//! The record of one ray–prism crossing.

/// Which surface a hit lies on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HitPart {
    /// Cap at w = 0.
    BaseCap,
    /// Cap at w = 1.
    TopCap,
    /// Side wall: contour index, element index within the contour, curve parameter in [0,1].
    Side {
        /// Contour index in the glyph.
        contour: u32,
        /// Element index within the contour.
        element: u32,
        /// Parameter of the element's curve (0 = its start, 1 = its end).
        param: f64,
    },
}

/// The cheap result of an intersection; surface details on demand via
/// [`crate::PrismInstance::normal`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Ray parameter (world point = `ray.origin + t * ray.dir`).
    pub t: f64,
    /// True if the ray goes from outside to inside the solid here.
    pub entering: bool,
    /// The surface hit.
    pub part: HitPart,
}
