//! The one error type of this crate.

use std::path::PathBuf;

/// What can go wrong while building a scene or rendering it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The image size is zero or absurdly large.
    #[error("bad image size {width}x{height}")]
    ImageSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The thread pool could not be created.
    #[error("cannot start worker threads: {0}")]
    Threads(String),
    /// Writing the picture failed.
    #[error("cannot write {path}: {message}")]
    Write {
        /// The output file.
        path: PathBuf,
        /// Why.
        message: String,
    },
    /// The output file name has an extension we cannot write.
    #[error("{path}: unknown image format (use .png or .ppm)")]
    Format {
        /// The output file.
        path: PathBuf,
    },
    /// The scene's view is degenerate (null gaze, gaze parallel to up, bad angles).
    #[error("{location}bad view: {message}")]
    View {
        /// "file:line:col: " or empty.
        location: String,
        /// What is wrong.
        message: String,
    },
    /// A font or encoding file could not be found or read.
    #[error("{location}{message}")]
    Font {
        /// "file:line:col: " of the text object, or empty.
        location: String,
        /// What is wrong (names the file, glyph and string).
        message: String,
    },
    /// Some object of the scene is unusable.
    #[error("{location}{message}")]
    Object {
        /// "file:line:col: " of the object, or empty.
        location: String,
        /// What is wrong.
        message: String,
    },
}
