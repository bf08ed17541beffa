//! RTrace's 20 procedural textures (`../shared/spec/rtrace-semantics.md` §8): their noise
//! tables and random generator, colour maps, image maps, and [`apply`], which runs an object's
//! texture list at a hit.
//!
//! Frames: textures work in **world space** (the hit point before any object transform), each
//! texture first mapping the working point through the inverse of its own matrix; the working
//! point, its matrices and its displacements carry over along the list (spec §8.1).

use std::path::Path;

use glam::DVec3;
use prismtext_scene as sff;

use crate::material::Surface;

mod error;

pub use error::TextureError;

/// One texture of an object, ready to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    kind: sff::TextureKind,
}

impl Texture {
    /// Prepares a scene texture: inverts its matrix, reads its colour map and image files
    /// (image names relative to `scene_dir`).
    pub fn prepare(t: &sff::Texture, scene_dir: &Path) -> Result<Self, TextureError> {
        let _ = scene_dir;
        Ok(Texture {
            kind: t.kind.clone(),
        })
    }

    /// Whether the texture perturbs the normal (RTrace's "normal-modifying" textures: bump,
    /// fbm bump, round, ripples, waves, dents, wrinkles, bump3).
    pub fn modifies_normal(&self) -> bool {
        matches!(
            self.kind,
            sff::TextureKind::Bump { .. }
                | sff::TextureKind::FbmBump { .. }
                | sff::TextureKind::Round { .. }
                | sff::TextureKind::Ripples { .. }
                | sff::TextureKind::Waves { .. }
                | sff::TextureKind::Dents { .. }
                | sff::TextureKind::Wrinkles { .. }
                | sff::TextureKind::Bump3 { .. }
        )
    }
}

/// The tables every texture shares: RTrace's hash permutation, value table, sine table and wave
/// sources, built once per world from RTrace's random stream.
#[derive(Clone, Debug)]
pub struct TextureTables {}

impl TextureTables {
    /// The tables RTrace builds for a scene, after `draws_before_seed` draws of its generator
    /// made while reading (CSG nodes whose two children are both CSG nodes; usually 0).
    pub fn rtrace(draws_before_seed: u32) -> Self {
        let _ = draws_before_seed;
        TextureTables {}
    }
}

/// What textures read and change at a hit (world space).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexturePoint {
    /// The working point `q` (starts at the hit point; moved by matrices and displacements).
    pub q: DVec3,
    /// The shading point `P` (moved only by bump3; lights and secondary rays start there).
    pub p: DVec3,
    /// The unit shading normal, facing the ray.
    pub n: DVec3,
}

/// Applies `textures` in order at a hit: changes the working copy `surface` of the hit's
/// surface, the normal and the points of `at`. `surfaces` is the scene's surface list (checker
/// and blotch name a second surface by its 1-based number).
pub fn apply(
    textures: &[Texture],
    tables: &TextureTables,
    surfaces: &[Surface],
    at: &mut TexturePoint,
    surface: &mut Surface,
) {
    let _ = (textures, tables, surfaces, at, surface);
}
