//! Basic geometry shared by every shape: rays and boxes (the prism core's [`Ray`] and [`Aabb`],
//! one vocabulary for both crates), affine transforms, and the error bounds used to spawn
//! secondary rays robustly.

mod affine;
pub mod robust;

pub use affine::Affine;
pub use prismtext_prism::{Aabb, Ray};
