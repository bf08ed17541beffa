//! Flat 2D text drawn onto a picture with a font's own outlines (exact point-in-glyph tests at
//! 4×4 samples per pixel), for the labels of a glyph sheet.

use glam::DVec3;
use kurbo::Point;

use crate::material::Rgb;
use crate::picture::Picture;
use crate::text::{layout_run, LoadedFont, TextSettings};

use super::items::parse_items;

/// The advance of `text` drawn at `em_px` pixels per em, pixels (see [`draw_label`]).
pub fn label_width(font: &LoadedFont, text: &str, em_px: f64) -> f64 {
    layout(font, text).map_or(0.0, |l| l.end.x * em_px)
}

fn layout(font: &LoadedFont, text: &str) -> Option<crate::text::RunLayout> {
    let settings = TextSettings {
        advance: DVec3::X,
        up: DVec3::Y,
        extrusion: DVec3::Z,
        scale: DVec3::ONE,
        spacing: if font.has_metrics() { 0.0 } else { 0.06 },
        metrics: true,
    };
    // Draw what the font has: unknown characters become spaces.
    let items: Vec<_> = parse_items(&text.replace('/', " "))
        .unwrap_or_default()
        .into_iter()
        .map(|it| {
            let ok = layout_run(
                font,
                None,
                &settings,
                DVec3::ZERO,
                std::slice::from_ref(&it),
            )
            .is_ok();
            if ok {
                it
            } else {
                prismtext_scene::TextItem::Space
            }
        })
        .collect();
    layout_run(font, None, &settings, DVec3::ZERO, &items).ok()
}

/// Draws `text` with its baseline at image row `baseline` (pixels), starting at column `left`,
/// one em being `em_px` pixels; glyphs are blended over the picture in `color`. Glyphs the
/// font lacks are skipped. Returns the pen advance, pixels.
pub fn draw_label(
    pic: &mut Picture,
    font: &LoadedFont,
    text: &str,
    left: f64,
    baseline: f64,
    em_px: f64,
    color: Rgb,
) -> f64 {
    let Some(layout) = layout(font, text) else {
        return 0.0;
    };
    const N: usize = 4;
    for g in &layout.glyphs {
        let Ok(fig) = font.figure(g.glyph) else {
            continue;
        };
        let pen = g.placement.origin.x;
        let b = fig.bounds_2d();
        let x0 = (left + (pen + b.x0) * em_px).floor().max(0.0) as i64;
        let x1 = (left + (pen + b.x1) * em_px).ceil() as i64;
        let y0 = (baseline - b.y1 * em_px).floor().max(0.0) as i64;
        let y1 = (baseline - b.y0 * em_px).ceil() as i64;
        for py in y0..y1.min(pic.height() as i64) {
            for px in x0..x1.min(pic.width() as i64) {
                let mut hits = 0;
                for sy in 0..N {
                    for sx in 0..N {
                        let fx = px as f64 + (sx as f64 + 0.5) / N as f64;
                        let fy = py as f64 + (sy as f64 + 0.5) / N as f64;
                        let u = (fx - left) / em_px - pen;
                        let v = (baseline - fy) / em_px;
                        if fig.contains_2d(Point::new(u, v)) {
                            hits += 1;
                        }
                    }
                }
                if hits > 0 {
                    let a = hits as f64 / (N * N) as f64;
                    let (x, y) = (px as u32, py as u32);
                    let c = pic.colour(x, y);
                    pic.set(x, y, c * (1.0 - a) + color * a);
                }
            }
        }
    }
    layout.end.x * em_px
}
