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

/// Which eye of a stereo pair a picture is for (RTrace's `v1`, `v2`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StereoEye {
    /// The left eye: moved by half the separation to the left.
    Left,
    /// The right eye.
    Right,
}

impl World {
    /// Turns the camera into one eye of a stereo pair, as RTrace does: the eye moves by half the
    /// separation along the picture's horizontal axis and turns toward the look point (the
    /// cameras toe in), and the gaze distance of the fall-off is the moved eye's. A negative
    /// `separation` is a fraction of the gaze distance. `view` is the scene's view.
    pub fn set_stereo(
        &mut self,
        view: &prismtext_scene::View,
        eye: StereoEye,
        separation: f64,
    ) -> Result<(), crate::RenderError> {
        let gaze = view.look - view.eye;
        let s = if separation < 0.0 {
            -separation * gaze.length()
        } else {
            separation
        };
        let right = gaze.cross(view.up).normalize_or_zero();
        let k = match eye {
            StereoEye::Left => -0.5 * s,
            StereoEye::Right => 0.5 * s,
        };
        let moved = view.eye + right * k;
        self.camera = Camera::new(
            moved,
            view.look,
            view.up,
            view.half_angle_x_deg,
            view.half_angle_y_deg,
        )
        .ok_or(crate::RenderError::View {
            file: None,
            reason: "the stereo eye equals the look point or sees along the up vector",
        })?;
        self.falloff = Falloff::rtrace((view.look - moved).length());
        Ok(())
    }

    /// Number of leaf primitives (each glyph counts as one).
    pub fn primitive_count(&self) -> usize {
        self.root.leaf_count()
    }

    /// Bytes owned by the geometry (BVH nodes and shapes; shared glyph figures not included).
    pub fn geometry_bytes(&self) -> usize {
        self.root.memory_bytes()
    }
}
