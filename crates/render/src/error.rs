//! The error type of this crate, and the warnings of the scene conversion.
//!
//! Errors about a scene record carry its [`Location`]; a failure with a cause (an I/O error, a
//! font that cannot be read, a glyph that cannot be placed) keeps it as the error's `source`,
//! which the message does not repeat: print the chain (`anyhow`'s `{:#}`) for the whole story.
//! Text errors are boxed: they are large, and errors are rare.

use std::fmt;
use std::path::PathBuf;

use prismtext_scene::Location;

use crate::quick::ItemError;
use crate::text::TextError;

/// What can go wrong while building a scene or rendering it.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The image size is zero or beyond the limits ([`crate::MAX_IMAGE_SIDE`] pixels a side,
    /// [`crate::MAX_IMAGE_PIXELS`] in all).
    #[error(
        "bad image size {width}x{height}: each side must be 1..={} pixels and the picture at most {} pixels",
        crate::MAX_IMAGE_SIDE,
        crate::MAX_IMAGE_PIXELS
    )]
    ImageSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// The thread pool could not be created.
    #[error("cannot start worker threads")]
    Threads(#[source] rayon::ThreadPoolBuildError),
    /// Writing the picture failed.
    #[error("cannot write {}", path.display())]
    Write {
        /// The output file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// Encoding the picture as PNG failed.
    #[error("cannot write {}", path.display())]
    Encode {
        /// The output file.
        path: PathBuf,
        /// Why.
        #[source]
        source: image::ImageError,
    },
    /// The output file name has an extension we cannot write.
    #[error("{}: unknown image format (use .png or .ppm)", path.display())]
    Format {
        /// The output file.
        path: PathBuf,
    },
    /// The view is degenerate (null gaze, gaze parallel to up, bad angles).
    #[error("{}bad view: {reason}", file_prefix(file))]
    View {
        /// The scene file, when the view comes from one.
        file: Option<PathBuf>,
        /// What is wrong.
        reason: &'static str,
    },
    /// Some object of the scene is unusable.
    #[error("{location}: {kind}")]
    Object {
        /// The object's record.
        location: Location,
        /// What is wrong.
        kind: ObjectError,
    },
    /// A text object of the scene cannot be drawn: its font, its encoding or one of its glyphs.
    #[error("{location}: text \"{string}\"")]
    SceneText {
        /// The `AT` command.
        location: Location,
        /// The string.
        string: String,
        /// What failed.
        #[source]
        source: Box<TextError>,
    },
    /// The string of a generated text scene cannot be drawn.
    #[error("text \"{string}\"")]
    Text {
        /// The string.
        string: String,
        /// What failed.
        #[source]
        source: Box<TextError>,
    },
    /// The string of a generated text scene has a malformed `/name/`.
    #[error("text \"{string}\"")]
    TextItems {
        /// The string.
        string: String,
        /// What is malformed.
        #[source]
        source: ItemError,
    },
    /// The string of a generated text scene holds only spaces or empty glyphs.
    #[error("text \"{string}\": nothing to draw (only spaces or empty glyphs)")]
    NothingToDraw {
        /// The string.
        string: String,
    },
    /// A glyph sheet's range holds no glyph.
    #[error("{}: no glyphs to show", font.display())]
    NoGlyphs {
        /// The font file.
        font: PathBuf,
    },
    /// A texture of the scene cannot be used (its matrix, colour map or image file).
    #[error("{location}: {kind} texture")]
    Texture {
        /// The texture record.
        location: Location,
        /// The texture kind's name.
        kind: &'static str,
        /// What is wrong.
        #[source]
        source: crate::texture::TextureError,
    },
    /// A font, or a glyph of it, cannot be used (the message names the file and glyph).
    #[error(transparent)]
    Font(Box<TextError>),
}

impl From<TextError> for RenderError {
    fn from(e: TextError) -> Self {
        RenderError::Font(Box::new(e))
    }
}

fn file_prefix(file: &Option<PathBuf>) -> String {
    file.as_ref()
        .map(|p| format!("{}: ", p.display()))
        .unwrap_or_default()
}

/// Why an object of the scene cannot be converted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ObjectError {
    /// The object names a surface the scene does not define.
    #[error("surface {surface} does not exist (the scene defines {defined})")]
    MissingSurface {
        /// The 1-based surface id.
        surface: u32,
        /// Surfaces the scene defines.
        defined: usize,
    },
    /// The object's own transform is singular or projective.
    #[error("the transform is singular or projective (its last row must be 0 0 0 w, w != 0)")]
    BadTransform,
    /// The object's transform composed with its parents' is singular.
    #[error("the composed transform is singular")]
    SingularComposedTransform,
    /// A sphere radius that is not positive.
    #[error("sphere radius must be positive, got {radius}")]
    SphereRadius {
        /// The radius.
        radius: f64,
    },
    /// A box with a size that is not positive.
    #[error("box sizes must be positive")]
    BoxSize,
    /// A cone whose base and apex coincide or whose radii are both 0.
    #[error("degenerate cone: base and apex coincide or both radii are 0")]
    DegenerateCone,
}

/// A remark of the scene conversion about something it leaves out.
#[derive(Clone, Debug, PartialEq)]
pub struct BuildWarning {
    /// The record concerned.
    pub location: Location,
    /// What.
    pub kind: BuildWarningKind,
}

impl fmt::Display for BuildWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: warning: {}", self.location, self.kind)
    }
}

/// What a [`BuildWarning`] is about. Codes `W04xx` follow the scene reader's `W03xx`;
/// `Display` gives the message.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum BuildWarningKind {
    /// Polygons of an object that have no area, left out.
    DegeneratePolygons {
        /// How many.
        count: usize,
    },
    /// Triangles of an object that have no area, left out.
    DegenerateTriangles {
        /// How many.
        count: usize,
    },
}

impl fmt::Display for BuildWarningKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildWarningKind::DegeneratePolygons { count } => {
                write!(f, "{count} degenerate polygon(s) skipped")
            }
            BuildWarningKind::DegenerateTriangles { count } => {
                write!(f, "{count} degenerate triangle(s) skipped")
            }
        }
    }
}

impl BuildWarningKind {
    /// Stable code, e.g. `W0402`.
    pub fn code(&self) -> &'static str {
        match self {
            BuildWarningKind::DegeneratePolygons { .. } => "W0402",
            BuildWarningKind::DegenerateTriangles { .. } => "W0403",
        }
    }

    /// Kebab-case name of the code, e.g. `degenerate-polygons`.
    pub fn name(&self) -> &'static str {
        match self {
            BuildWarningKind::DegeneratePolygons { .. } => "degenerate-polygons",
            BuildWarningKind::DegenerateTriangles { .. } => "degenerate-triangles",
        }
    }
}
