//! A scene ready to trace: camera, colours, lights, materials and one aggregate of shapes.

use crate::accel::Bvh;
use crate::camera::Camera;
use crate::light::{Falloff, Light};
use crate::material::{Material, Rgb, Surface};
use crate::shape::Shape;
use crate::texture::TextureTables;

/// Everything the integrator needs.
pub struct World {
    /// The view.
    pub camera: Camera,
    /// Colour of rays that hit nothing.
    pub background: Rgb,
    /// Ambient light.
    pub ambient: Rgb,
    /// Light sources.
    pub lights: Vec<Light>,
    /// Materials, indexed by [`crate::shape::MaterialId`].
    pub materials: Vec<Material>,
    /// The scene's surfaces in file order (textures name them by number).
    pub surfaces: Vec<Surface>,
    /// The noise tables of the scene's textures.
    pub texture_tables: TextureTables,
    /// All shapes.
    pub root: Bvh,
    /// Distance fall-off of rays and lights.
    pub falloff: Falloff,
}

impl World {
    /// Number of leaf primitives (each glyph counts as one).
    pub fn primitive_count(&self) -> usize {
        self.root.leaf_count()
    }

    /// Bytes owned by the geometry (BVH nodes and shapes; shared glyph figures not included).
    pub fn geometry_bytes(&self) -> usize {
        self.root.memory_bytes()
    }
}
