//! RTrace's 20 procedural textures (`../shared/spec/rtrace-semantics.md` §8): their noise
//! tables and random generator, colour maps, image maps, and [`apply`], which runs an object's
//! texture list at a hit.
//!
//! Frames: textures work in **world space** (the hit point before any object transform), each
//! texture first mapping the working point through the inverse of its own matrix; the working
//! point, its matrices and its displacements carry over along the list (spec §8.1).
//!
//! Files: `random` (the random stream), `seeding` (RTrace's draws before seeding), `tables`
//! (hash, value and sine tables), `noise` (the noise functions), `color_map`, `image_map`,
//! `matrix` (the inverse texture matrix), `kinds` (the 20 kinds as prepared), `evaluate` (what
//! each does at a hit). `tests/reference.rs` checks the whole against RTrace's own results,
//! bit for bit.

use std::path::Path;

use glam::DVec3;
use prismtext_scene as sff;

use crate::material::Surface;

mod color_map;
mod error;
mod evaluate;
mod image_map;
mod kinds;
mod matrix;
mod noise;
mod random;
mod seeding;
mod tables;

#[cfg(test)]
mod tests;

pub use error::TextureError;
pub use image_map::ImageFormat;

use evaluate::Hit;
use kinds::Kind;
use matrix::TextureMatrix;
use noise::{Noise, Waves};
use random::RtraceRandom;

/// One texture of an object, ready to evaluate: its kind with the constants RTrace derives when
/// reading, and the inverse of its matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    kind: Kind,
    /// The inverse of the written matrix (RTrace maps points through it); `None`: no matrix.
    inverse: Option<TextureMatrix>,
}

impl Texture {
    /// Prepares a scene texture: inverts its matrix, checks its colour map and reads its image
    /// file (image names relative to `scene_dir`, then to the working directory; the format
    /// told by the file's content).
    pub fn prepare(t: &sff::Texture, scene_dir: &Path) -> Result<Self, TextureError> {
        Texture::prepare_with(t, scene_dir, ImageFormat::Detect)
    }

    /// [`Texture::prepare`], reading image maps as `image_format` says (RTrace reads them in
    /// the format of its output picture, [`ImageFormat::Pic`] or [`ImageFormat::Ppm`]).
    pub fn prepare_with(
        t: &sff::Texture,
        scene_dir: &Path,
        image_format: ImageFormat,
    ) -> Result<Self, TextureError> {
        // RTrace's "no transform": every entry below ε (the parser already drops all zeros).
        let inverse = t
            .transform
            .as_ref()
            .filter(|m| m.rows.iter().flatten().any(|x| x.abs() >= 1e-12))
            .map(|m| TextureMatrix::from_written(&m.rows))
            .transpose()?;
        Ok(Texture {
            kind: Kind::prepare(&t.kind, scene_dir, image_format)?,
            inverse,
        })
    }

    /// Whether the texture perturbs the normal (RTrace's "normal-modifying" textures: bump,
    /// fbm bump, round, ripples, waves, dents, wrinkles, bump3).
    pub fn modifies_normal(&self) -> bool {
        matches!(
            self.kind,
            Kind::Bump { .. }
                | Kind::FbmBump { .. }
                | Kind::Round { .. }
                | Kind::Ripples { .. }
                | Kind::Waves { .. }
                | Kind::Dents { .. }
                | Kind::Wrinkles { .. }
                | Kind::Bump3 { .. }
        )
    }
}

/// The tables every texture shares: RTrace's hash permutation, value table, sine table and wave
/// sources, built once per world from RTrace's random stream.
#[derive(Clone, Debug)]
pub struct TextureTables {
    noise: Noise,
    waves: Waves,
}

impl TextureTables {
    /// The tables RTrace builds for a scene, after `draws_before_seed` draws of its generator
    /// made while reading the scene (usually 0; [`TextureTables::for_scene`] finds the number).
    ///
    /// Draws before seeding come from an unseeded generator, which yields zeros, so they fill
    /// RTrace's shuffle table with zeros: every count from 1 on gives the same tables, which
    /// differ from those of 0.
    pub fn rtrace(draws_before_seed: u32) -> Self {
        let mut random = RtraceRandom::unseeded();
        for _ in 0..draws_before_seed.min(1) {
            random.next_f64();
        }
        random.seed(1);
        let noise = Noise::new(&mut random);
        let waves = noise.waves(&mut random);
        TextureTables { noise, waves }
    }

    /// The tables RTrace builds for `scene`: [`TextureTables::rtrace`] with the draws reading
    /// the scene makes before seeding (CSG sides of more than two operands with CSG operands
    /// where RTrace looks for the place of a union; see `seeding.rs`).
    pub fn for_scene(scene: &sff::Scene) -> Self {
        TextureTables::rtrace(seeding::draws_before_seed(scene))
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

impl TexturePoint {
    /// The state at a hit before any texture: `q = P`.
    pub fn at(p: DVec3, n: DVec3) -> Self {
        TexturePoint { q: p, p, n }
    }
}

/// Applies `textures` in order at a hit: changes the working copy `surface` of the hit's
/// surface, the normal and the points of `at`. `surfaces` is the scene's surface list (checker
/// and blotch name a second surface by its 1-based number; a number beyond the list leaves the
/// surface as it is). The working point `at.q` should start at `at.p` ([`TexturePoint::at`]).
pub fn apply(
    textures: &[Texture],
    tables: &TextureTables,
    surfaces: &[Surface],
    at: &mut TexturePoint,
    surface: &mut Surface,
) {
    for t in textures {
        if let Some(m) = &t.inverse {
            at.q = m.apply(at.q);
        }
        t.kind.apply(Hit {
            noise: &tables.noise,
            waves: &tables.waves,
            surfaces,
            q: &mut at.q,
            p: &mut at.p,
            n: &mut at.n,
            surface,
        });
    }
}
