//! Why a texture cannot be prepared.

use std::path::PathBuf;

/// What can go wrong when preparing a texture (its matrix, its colour map, its image file).
/// RTrace stops on each of these.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TextureError {
    /// The texture's matrix cannot be inverted.
    #[error("the texture matrix is singular")]
    SingularMatrix,
    /// An image map's file cannot be read.
    #[error("cannot read image map {}", path.display())]
    ImageRead {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// An image map's file is not a picture RTrace reads (PPM `P6` with maxval 255, or PIC),
    /// or is smaller than 2x2.
    #[error("image map {}: {reason}", path.display())]
    ImageFormat {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// An image map names the same axis (or an axis beyond z) for u and v.
    #[error("image map axes u = {u}, v = {v} must be two different axes of 0 (x), 1 (y), 2 (z)")]
    ImageAxes {
        /// The u axis.
        u: u8,
        /// The v axis.
        v: u8,
    },
    /// A texture names a colour map that could not be read (the parser warned why); RTrace
    /// stops there.
    #[error("colour map {name} could not be read")]
    ColorMapUnreadable {
        /// The map's file name as written.
        name: String,
    },
}
