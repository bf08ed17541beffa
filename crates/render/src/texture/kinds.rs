//! The 20 texture kinds (spec §8.6) as RTrace stores them after reading: parameters with their
//! derived constants, colour maps checked, image files read. `evaluate` applies them.

use std::path::Path;

use glam::DVec3;
use prismtext_scene as sff;

use super::color_map::ColorMap;
use super::error::TextureError;
use super::image_map::{Image, ImageFormat};

/// RTrace's ε (`ROUNDOFF`).
const EPSILON: f64 = 1e-12;

/// A texture kind with its parameters as RTrace stores them after reading.
#[derive(Clone, Debug, PartialEq)]
pub enum Kind {
    /// 0: nothing (its matrix still moves the working point).
    Null,
    /// 1: the named surface (0-based index) on odd cells.
    Checker {
        /// Index into the scene's surfaces; `None` for id 0.
        surface: Option<usize>,
    },
    /// 2: blend toward the named surface's colour where the noise exceeds `scale`.
    Blotch {
        /// Threshold in `[0, 1]`.
        scale: f64,
        /// Index into the scene's surfaces.
        surface: Option<usize>,
    },
    /// 3: normal += scale·noise2.
    Bump {
        /// Scale.
        scale: f64,
    },
    /// 4: marble colour.
    Marble {
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 5: fBm colour.
    Fbm {
        /// Value below the threshold.
        offset: f64,
        /// Gain above the threshold.
        scale: f64,
        /// Octave weight `λ^(−½ − ω)`.
        omega: f64,
        /// Octave frequency factor.
        lambda: f64,
        /// Threshold.
        threshold: f64,
        /// Octaves.
        octaves: u32,
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 6: normal += scale·(fbm2 + offset).
    FbmBump {
        /// Added to each component.
        offset: f64,
        /// Scale.
        scale: f64,
        /// Octave weight `λ^(−½ − ω)`.
        omega: f64,
        /// Octave frequency factor.
        lambda: f64,
        /// Octaves.
        octaves: u32,
    },
    /// 7: wood colour.
    Wood {
        /// Wood colour (0.5, 0.5, 0.35 by default).
        color: DVec3,
    },
    /// 8: rounded normal; moves the working point.
    Round {
        /// `σ = 1 − scale`.
        sigma: f64,
    },
    /// 9: bozo colour; moves the working point by turbulence.
    Bozo {
        /// Turbulence.
        turbulence: f64,
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 10: ripples from the wave sources.
    Ripples {
        /// Frequency.
        frequency: f64,
        /// Phase.
        phase: f64,
        /// Scale.
        scale: f64,
    },
    /// 11: waves (ripples with per-source weights).
    Waves {
        /// Frequency.
        frequency: f64,
        /// Phase.
        phase: f64,
        /// Scale.
        scale: f64,
    },
    /// 12: noise colour.
    Spotted {
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 13: dented normal.
    Dents {
        /// Scale.
        scale: f64,
    },
    /// 14: agate colour.
    Agate {
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 15: wrinkled normal.
    Wrinkles {
        /// Scale.
        scale: f64,
    },
    /// 16: granite colour.
    Granite {
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 17: gradient colour; moves the working point by turbulence.
    Gradient {
        /// Turbulence.
        turbulence: f64,
        /// Direction.
        direction: DVec3,
        /// Colour map.
        map: Option<ColorMap>,
    },
    /// 18: image colour; moves the working point by turbulence.
    ImageMap {
        /// Turbulence.
        turbulence: f64,
        /// Map once (outside `[0, 1]` nothing) instead of tiling.
        once: bool,
        /// Axis (0 x, 1 y, 2 z) of the image's u.
        u_axis: usize,
        /// Axis of the image's v.
        v_axis: usize,
        /// The picture.
        image: Image,
    },
    /// 19: trades diffuse for specular by noise.
    Gloss {
        /// Scale.
        scale: f64,
    },
    /// 20: bumps the normal and moves the shading point.
    Bump3 {
        /// Displacement scale.
        scale: f64,
        /// Neighbour distance.
        size: f64,
    },
}

fn map(m: &Option<sff::ColorMap>) -> Result<Option<ColorMap>, TextureError> {
    let Some(m) = m else { return Ok(None) };
    // RTrace stops when a named map cannot be read; so does the preparation.
    let colors = m
        .colors
        .as_deref()
        .ok_or_else(|| TextureError::ColorMapUnreadable {
            name: m.name.clone(),
        })?;
    ColorMap::new(colors)
        .map(Some)
        .ok_or_else(|| TextureError::ColorMapUnreadable {
            name: m.name.clone(),
        })
}

fn surface_index(id: u32) -> Option<usize> {
    (id as usize).checked_sub(1)
}

impl Kind {
    /// The kind RTrace stores for a parsed texture (derived constants computed, colour maps
    /// checked, the image file of an image map read next to the scene).
    pub fn prepare(
        kind: &sff::TextureKind,
        scene_dir: &Path,
        image_format: ImageFormat,
    ) -> Result<Self, TextureError> {
        use sff::TextureKind as T;
        Ok(match kind {
            T::Null => Kind::Null,
            T::Checker { surface } => Kind::Checker {
                surface: surface_index(*surface),
            },
            T::Blotch { scale, surface, .. } => {
                // RTrace does not even read a blotch's map name (it skips the rest of the
                // record), so an unreadable map is no error here.
                Kind::Blotch {
                    scale: *scale,
                    surface: surface_index(*surface),
                }
            }
            T::Bump { scale } => Kind::Bump { scale: *scale },
            T::Marble { color_map } => Kind::Marble {
                map: map(color_map)?,
            },
            T::Fbm {
                offset,
                scale,
                omega,
                lambda,
                threshold,
                octaves,
                color_map,
            } => Kind::Fbm {
                offset: *offset,
                scale: *scale,
                omega: lambda.powf(-0.5 - omega),
                lambda: *lambda,
                threshold: *threshold,
                octaves: *octaves,
                map: map(color_map)?,
            },
            T::FbmBump {
                offset,
                scale,
                omega,
                lambda,
                octaves,
            } => Kind::FbmBump {
                offset: *offset,
                scale: *scale,
                omega: lambda.powf(-0.5 - omega),
                lambda: *lambda,
                octaves: *octaves,
            },
            T::Wood { color } => Kind::Wood {
                color: color.unwrap_or(DVec3::new(0.5, 0.5, 0.35)),
            },
            T::Round { scale } => Kind::Round { sigma: 1.0 - scale },
            T::Bozo {
                turbulence,
                color_map,
            } => Kind::Bozo {
                turbulence: *turbulence,
                map: map(color_map)?,
            },
            T::Ripples {
                frequency,
                phase,
                scale,
            } => Kind::Ripples {
                frequency: *frequency,
                phase: *phase,
                scale: *scale,
            },
            T::Waves {
                frequency,
                phase,
                scale,
            } => Kind::Waves {
                frequency: *frequency,
                phase: *phase,
                scale: *scale,
            },
            T::Spotted { color_map } => Kind::Spotted {
                map: map(color_map)?,
            },
            T::Dents { scale } => Kind::Dents { scale: *scale },
            T::Agate { color_map } => Kind::Agate {
                map: map(color_map)?,
            },
            T::Wrinkles { scale } => Kind::Wrinkles { scale: *scale },
            T::Granite { color_map } => Kind::Granite {
                map: map(color_map)?,
            },
            T::Gradient {
                turbulence,
                direction,
                color_map,
            } => Kind::Gradient {
                turbulence: *turbulence,
                direction: *direction,
                map: map(color_map)?,
            },
            T::ImageMap {
                turbulence,
                mode,
                u_axis,
                v_axis,
                file,
            } => {
                if u_axis == v_axis || *u_axis > 2 || *v_axis > 2 {
                    return Err(TextureError::ImageAxes {
                        u: *u_axis,
                        v: *v_axis,
                    });
                }
                Kind::ImageMap {
                    turbulence: *turbulence,
                    once: *mode > EPSILON,
                    u_axis: usize::from(*u_axis),
                    v_axis: usize::from(*v_axis),
                    image: Image::open(file, scene_dir, image_format)?,
                }
            }
            T::Gloss { scale } => Kind::Gloss { scale: *scale },
            T::Bump3 { scale, size } => Kind::Bump3 {
                scale: *scale,
                size: *size,
            },
        })
    }
}
