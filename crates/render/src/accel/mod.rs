//! Acceleration structures.

mod build;
mod bvh;
mod wide;

pub use bvh::Bvh;
