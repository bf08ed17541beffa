//! The scene of `prismtext sheet`: every glyph of a font, each in its own grid cell, seen
//! almost head-on from far away (so the grid stays a grid), with room under each for a label.

use std::sync::Arc;

use glam::DVec3;

use crate::accel::Bvh;
use crate::camera::Camera;
use crate::light::Falloff;
use crate::texture::TextureTables;
use crate::light::{Light, LightKind};
use crate::material::{Material, Rgb, Surface};
use crate::shape::{GlyphPrism, MaterialId, Shape};
use crate::text::LoadedFont;
use crate::world::World;
use crate::RenderError;

/// Options of the sheet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SheetOptions {
    /// Cell size, pixels.
    pub cell_px: u32,
    /// Columns (0 = about square overall).
    pub columns: usize,
    /// Index of the first glyph shown.
    pub first: usize,
    /// Largest number of glyphs shown (0 = all).
    pub count: usize,
}

impl Default for SheetOptions {
    fn default() -> Self {
        SheetOptions {
            cell_px: 96,
            columns: 0,
            first: 0,
            count: 0,
        }
    }
}

/// Where a cell's label goes.
#[derive(Clone, Debug, PartialEq)]
pub struct SheetCell {
    /// Glyph index in the font.
    pub glyph: usize,
    /// Label text (the glyph name).
    pub label: String,
    /// Left edge of the label area, pixels.
    pub x: f64,
    /// Baseline of the label, pixels.
    pub baseline: f64,
    /// Width available to the label, pixels.
    pub width: f64,
}

/// The sheet: its world, image size and label positions.
pub struct SheetLayout {
    /// The world.
    pub world: World,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// One per shown glyph, in font order.
    pub cells: Vec<SheetCell>,
    /// Suggested label size, pixels per em.
    pub label_em_px: f64,
}

/// Builds the sheet of a font's glyphs.
pub fn sheet_world(
    font: &Arc<LoadedFont>,
    opts: &SheetOptions,
) -> Result<SheetLayout, RenderError> {
    let all = font.font.glyphs.len();
    let first = opts.first.min(all);
    let n = if opts.count == 0 {
        all - first
    } else {
        opts.count.min(all - first)
    };
    if n == 0 {
        return Err(RenderError::NoGlyphs {
            font: font.path.clone(),
        });
    }
    let cols = if opts.columns > 0 {
        opts.columns
    } else {
        ((n as f64).sqrt() * 1.15).ceil() as usize
    }
    .max(1);
    let rows = n.div_ceil(cols);
    // One font-wide scale so that relative sizes stay visible: the largest glyph box fits
    // 80% of the glyph area of a cell (1 unit wide, 1 unit tall above a 0.25 label strip).
    let boxes: Vec<Option<kurbo::Rect>> = (first..first + n)
        .map(|i| font.glyph(i).map(|g| g.bounding_box()))
        .collect::<Result<_, _>>()?;
    let (mut ymin, mut ymax, mut wmax) = (0.0f64, 0.0f64, 0.0f64);
    for b in boxes.iter().flatten() {
        ymin = ymin.min(b.y0);
        ymax = ymax.max(b.y1);
        wmax = wmax.max(b.width());
    }
    let glyph_h = (ymax - ymin).max(1e-6);
    let scale = 0.8 / glyph_h.max(wmax).max(1e-6);
    let label_h = 0.25;
    let cell_h = 1.0 + label_h;
    let grid_w = cols as f64;
    let grid_h = rows as f64 * cell_h;
    let width = (cols as u32) * opts.cell_px;
    let height = ((grid_h * opts.cell_px as f64).round() as u32).max(1);
    let mat = MaterialId(0);
    let mut shapes: Vec<Box<dyn Shape>> = Vec::new();
    let mut cells = Vec::new();
    for (k, b) in boxes.iter().enumerate() {
        let gi = first + k;
        let (c, r) = (k % cols, k / cols);
        let cell_x = c as f64;
        let cell_top = grid_h - r as f64 * cell_h;
        // Baseline so that the font's lowest point sits 10% above the label strip.
        let base_y = cell_top - cell_h + label_h + 0.1 - ymin * scale;
        if let Some(b) = b {
            let x = cell_x + 0.5 - (b.x0 + b.x1) * 0.5 * scale;
            let pl = prismtext_prism::Placement {
                origin: DVec3::new(x, base_y, 0.0),
                x_axis: DVec3::X * scale,
                y_axis: DVec3::Y * scale,
                z_axis: DVec3::NEG_Z * 0.12,
            };
            let inst = font.instance(gi, pl)?;
            if !inst.figure().is_empty() {
                shapes.push(Box::new(GlyphPrism::new(inst, mat)));
            }
        }
        let px = opts.cell_px as f64;
        cells.push(SheetCell {
            glyph: gi,
            label: font.font.glyphs[gi].name.clone(),
            x: (cell_x + 0.06) * px,
            baseline: (grid_h - (cell_top - cell_h + 0.07)) * px,
            width: 0.88 * px,
        });
    }
    // A far camera with a tiny field: the front plane z = 0 maps to the image exactly.
    let center = DVec3::new(grid_w * 0.5, grid_h * 0.5, 0.0);
    let dist = 40.0 * grid_w.max(grid_h);
    let eye = center + DVec3::new(0.0, 0.0, dist);
    let half_h = (grid_w * 0.5 / dist).atan().to_degrees();
    let half_v = (grid_h * 0.5 / dist).atan().to_degrees();
    let camera = Camera::new(eye, center, DVec3::Y, half_h, half_v).ok_or(RenderError::View {
        file: None,
        reason: "cannot frame the sheet",
    })?;
    // Light from the upper left, in front: caps lit evenly, walls of the extrusion shaded.
    let s = grid_w.max(grid_h);
    let lights = vec![Light::new(
        center + DVec3::new(-0.4 * s, 0.6 * s, 1.2 * s),
        Rgb::splat(0.9),
        LightKind::Point,
    )];
    let materials = vec![Material::plain(
        Surface::type1(
            Rgb::new(0.12, 0.2, 0.42),
            Rgb::splat(0.9),
            Rgb::splat(0.2),
            30.0,
            0.0,
            Rgb::ZERO,
        ),
        1.0,
    )];
    let world = World {
        camera,
        background: Rgb::splat(1.0),
        ambient: Rgb::splat(0.25),
        lights,
        materials,
        root: Bvh::new(shapes),
        falloff: Falloff::none(),
        surfaces: Vec::new(),
        texture_tables: TextureTables::rtrace(0),
    };
    Ok(SheetLayout {
        world,
        width,
        height,
        cells,
        label_em_px: opts.cell_px as f64 * 0.16,
    })
}
