//! The renderer of prismtext: a Whitted ray tracer for RTrace SFF scenes with prism text.
//!
//! Pipeline (one module each): [`build`] turns a parsed scene ([`prismtext_scene::Scene`]) into a
//! [`World`] (shapes in a [`accel::Bvh`], materials, lights, [`Camera`]); [`text`] lays strings
//! out into glyph prisms; [`render()`] traces the world on all cores into a [`Picture`], which is
//! saved as PNG or PPM. [`quick`] builds the generated scenes of `prismtext text` and
//! `prismtext sheet`.
//!
//! Layers of the tracing, each using only those below it: [`sampler`] (rays per pixel) →
//! [`integrator`] (which rays to trace) → [`shading`] (what a surface does with light, from
//! [`material`] coefficients and [`light`]s) and [`accel::SceneAccel`] (how a ray finds the
//! geometry) → [`shape`] (the [`shape::Shape`] queries and [`shape::Leaf`] surfaces) →
//! [`geometry`] (rays, boxes, transforms, robust offsets).
//!
//! Frames and units: world space is the scene's space; colours are linear RGB factors written
//! directly by default ([`picture::Encoding::Direct`], as RTrace does).

pub mod accel;
pub mod build;
pub mod camera;
mod error;
pub mod geometry;
pub mod integrator;
pub mod light;
pub mod material;
pub mod picture;
pub mod quick;
pub mod random;
mod render;
pub mod sampler;
pub mod shading;
pub mod shape;
pub mod text;
pub mod texture;
mod world;

pub use camera::Camera;
pub use error::{BuildWarning, BuildWarningKind, ObjectError, RenderError};
pub use picture::Picture;
pub use render::{
    check_image_size, process_cpu_time, render, RenderOptions, RenderStats, MAX_IMAGE_PIXELS,
    MAX_IMAGE_SIDE,
};
pub use world::{StereoEye, World};
