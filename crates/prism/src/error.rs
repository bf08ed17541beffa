//! The one error type of this crate.

/// Everything that can go wrong when preparing a figure or placing an instance.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A placement vector or scale is NaN or infinite.
    #[error("placement has a non-finite {what}")]
    NonFinitePlacement {
        /// Which input was bad (`origin`, `x_axis`, `advance`, `depth`, ...).
        what: &'static str,
    },
    /// A direction given to [`crate::Placement::from_text`] has zero length.
    #[error("placement direction `{what}` has zero length")]
    ZeroDirection {
        /// Which direction (`advance`, `up`, `extrusion`).
        what: &'static str,
    },
    /// The three placement axes are (nearly) linearly dependent: the prism would be flat.
    #[error("placement axes are linearly dependent (|det| / (|x||y||z|) = {relative_det:e})")]
    DependentAxes {
        /// |det(x, y, z)| divided by the product of the axis lengths (0 = flat, 1 = orthogonal).
        relative_det: f64,
    },
    /// A glyph point is NaN or infinite.
    #[error("figure has a non-finite coordinate in contour {contour}, element {element}")]
    NonFiniteFigure {
        /// Contour index.
        contour: u32,
        /// Element index within the contour.
        element: u32,
    },
    /// The outline's size or coordinates (em units) lie outside the range the exact arithmetic
    /// is checked for: squared distances of its tolerances would under- or overflow.
    #[error(
        "figure out of range: size {size:e} em at coordinates up to {magnitude:e} em (supported: \
         size at least {min:e}, coordinates below {max:e})"
    )]
    FigureOutOfRange {
        /// Largest extent of the outline's box.
        size: f64,
        /// Largest absolute coordinate of the box.
        magnitude: f64,
        /// Smallest supported size.
        min: f64,
        /// Largest supported coordinate.
        max: f64,
    },
    /// The figure is too large to be indexed (more than `u32::MAX` contours or pieces).
    #[error("figure too large: {what}")]
    FigureTooLarge {
        /// What overflowed.
        what: &'static str,
    },
}
