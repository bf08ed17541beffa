//! The scene of `prismtext text`: a string extruded from the default font, standing on a
//! ground plane, lit by a soft key light and a fill light, the camera framed on it.

use std::sync::Arc;

use glam::DVec3;

use crate::accel::Bvh;
use crate::camera::Camera;
use crate::geometry::Aabb;
use crate::light::Falloff;
use crate::texture::TextureTables;
use crate::light::{Light, LightKind};
use crate::material::{Material, Rgb, Surface};
use crate::shape::{GlyphPrism, MaterialId, Polygon, Shape};
use crate::text::{layout_run, LoadedFont, TextError, TextSettings};
use crate::world::World;
use crate::RenderError;

use super::items::parse_items;

/// Options of the generated text scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextSceneOptions {
    /// Extrusion depth, em units.
    pub depth: f64,
    /// Text colour, linear RGB.
    pub color: Rgb,
    /// Italic shear: the up axis leans by this many em per em.
    pub slant: f64,
    /// Whether the ground plane is drawn.
    pub ground: bool,
}

impl Default for TextSceneOptions {
    fn default() -> Self {
        TextSceneOptions {
            depth: 0.3,
            color: Rgb::new(0.05, 0.22, 0.7),
            slant: 0.0,
            ground: true,
        }
    }
}

/// The generated world and what it holds.
pub struct TextScene {
    /// The world.
    pub world: World,
    /// A pleasant image size for a given width: (width, height).
    pub aspect: f64,
    /// Glyph prisms placed.
    pub glyphs: usize,
}

/// Builds the scene. Lines are separated by `\n`; `/name/` inserts a glyph by name.
pub fn text_world(
    font: &Arc<LoadedFont>,
    text: &str,
    opts: &TextSceneOptions,
) -> Result<TextScene, RenderError> {
    let text_err = |source: TextError| RenderError::Text {
        string: text.to_string(),
        source: Box::new(source),
    };
    let info = &font.font.info;
    let line_height = match (info.ascender, info.descender) {
        (Some(a), Some(d)) => a - d + info.line_gap.unwrap_or(0.0),
        _ => 1.2,
    };
    let depth = opts.depth.max(1e-3);
    let settings = TextSettings {
        advance: DVec3::X,
        up: DVec3::new(opts.slant, 1.0, 0.0),
        // Extrude away from the camera: the front cap faces the viewer.
        extrusion: DVec3::NEG_Z,
        scale: DVec3::new(1.0, 1.0, depth),
        spacing: if font.has_metrics() { 0.0 } else { 0.08 },
    };
    let text_mat = MaterialId(0);
    let ground_mat = MaterialId(1);
    let mut shapes: Vec<Box<dyn Shape>> = Vec::new();
    let mut bounds = Aabb::EMPTY;
    // Lay out every line, then centre each line on x = 0.
    for (i, line) in text.split('\n').enumerate() {
        let items = parse_items(line).map_err(|source| RenderError::TextItems {
            string: text.to_string(),
            source,
        })?;
        let y = -(i as f64) * line_height;
        let layout =
            layout_run(font, None, &settings, DVec3::new(0.0, y, 0.0), &items).map_err(text_err)?;
        let shift = DVec3::new(-layout.end.x * 0.5, 0.0, 0.0);
        for g in layout.glyphs {
            let mut pl = g.placement;
            pl.origin += shift;
            let inst = font.instance(g.glyph, pl).map_err(text_err)?;
            let gp = GlyphPrism::new(inst, text_mat);
            bounds = bounds.union(&gp.bounds());
            shapes.push(Box::new(gp));
        }
    }
    let glyphs = shapes.len();
    if bounds.is_empty() {
        return Err(RenderError::NothingToDraw {
            string: text.to_string(),
        });
    }
    let size = bounds.size();
    let span = size.x.max(size.y).max(0.5);
    let center = bounds.center();
    // The ground touches the lowest point of the text, so that descenders and commas stay
    // visible (letters without descenders then stand a little above it, casting a shadow).
    let floor = bounds.min.y;
    if opts.ground {
        let r = span * 60.0;
        let c = DVec3::new(center.x, floor, center.z);
        let quad = [
            c + DVec3::new(-r, 0.0, -r),
            c + DVec3::new(-r, 0.0, r),
            c + DVec3::new(r, 0.0, r),
            c + DVec3::new(r, 0.0, -r),
        ];
        if let Some(p) = Polygon::new(&quad, ground_mat) {
            shapes.push(Box::new(p));
        }
    }
    // Frame: look at the text from the front, a little above; fit its box with a margin.
    let aspect = (size.x * 1.15 / (size.y * 2.2)).clamp(1.3, 3.0);
    let half_h = 22.0f64;
    let half_v = (half_h.to_radians().tan() / aspect).atan().to_degrees();
    let dir = DVec3::new(0.0, 0.32, 1.0).normalize();
    let fit_w = (size.x * 0.5 + 0.08 * span) / half_h.to_radians().tan();
    let fit_h = (size.y * 1.25) / half_v.to_radians().tan();
    let dist = fit_w.max(fit_h) + size.z;
    let look = center + DVec3::new(0.0, -0.05 * size.y, 0.0);
    let eye = look + dir * dist;
    let camera = Camera::new(eye, look, DVec3::Y, half_h, half_v).ok_or(RenderError::View {
        file: None,
        reason: "cannot frame the text",
    })?;
    let s = span.max(size.x);
    let lights = vec![
        // Key: a soft sphere light above, left and in front.
        Light::new(
            center + DVec3::new(-0.45 * s, 1.1 * s, 1.3 * s),
            Rgb::splat(0.85),
            LightKind::Spiral {
                radius: 0.12 * s,
                samples: 16,
            },
        ),
        // Fill from the right, dimmer, so shadows are not black.
        Light::new(
            center + DVec3::new(0.9 * s, 0.5 * s, 1.4 * s),
            Rgb::splat(0.3),
            LightKind::Point,
        ),
    ];
    let materials = vec![
        Material::plain(
            Surface::type1(
                opts.color,
                Rgb::splat(0.9),
                Rgb::splat(0.12),
                60.0,
                0.3,
                Rgb::ZERO,
            ),
            1.0,
        ),
        Material::plain(
            Surface::type1(
                Rgb::new(0.78, 0.76, 0.72),
                Rgb::splat(0.9),
                Rgb::splat(0.08),
                20.0,
                0.0,
                Rgb::ZERO,
            ),
            1.0,
        ),
    ];
    let world = World {
        camera,
        background: Rgb::new(0.55, 0.62, 0.72),
        ambient: Rgb::splat(0.18),
        lights,
        materials,
        root: Bvh::new(shapes),
        falloff: Falloff::none(),
        surfaces: Vec::new(),
        texture_tables: TextureTables::rtrace(0),
    };
    Ok(TextScene {
        world,
        aspect,
        glyphs,
    })
}
