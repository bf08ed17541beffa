//! Why a texture cannot be prepared.

use std::path::PathBuf;

/// What can go wrong when preparing a texture (its matrix, its colour map, its image file).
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
}
