//! Basic geometry shared by every shape: rays, boxes, affine transforms, and the error bounds
//! used to spawn secondary rays robustly.

mod aabb;
mod affine;
mod ray;
pub mod robust;

pub use aabb::Aabb;
pub use affine::Affine;
pub use ray::Ray;
