//! Laying out one `AT` string: glyph lookup and pen movement.
//!
//! The original's rule (see `spec/formats.md`): with `A`, `U`, `E` the normalised orientation
//! vectors, a glyph lands at pen `P` as `P + A·(u·sx) + U·(v·sy) + E·w`; after it the pen moves
//! `A·sx·(width + spacing)`, `width` the glyph's largest x (Bézier extrema included); a space
//! moves it `A·sx·(0.5 + spacing)`. Fonts with advance widths (converted fonts) use the glyph's
//! advance instead of its largest x, their `space` glyph's advance for spaces, and their kerning
//! pairs.

use glam::DVec3;
use prismtext_ppf::Encoding;
use prismtext_prism::Placement;
use prismtext_scene::TextItem;

use super::error::TextError;
use super::fonts::LoadedFont;

/// The settings in force for a string (all persist across text objects in a scene).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextSettings {
    /// Advance direction (any length, normalised here).
    pub advance: DVec3,
    /// Up direction (any length).
    pub up: DVec3,
    /// Extrusion direction (any length).
    pub extrusion: DVec3,
    /// Glyph x scale, glyph y scale (em → world), extrusion depth (world).
    pub scale: DVec3,
    /// Extra advance after each glyph, em units.
    pub spacing: f64,
    /// Set the glyphs with the font's advance widths and kerning when it has them (prismtext's
    /// metrics extension); off, every glyph advances by its largest x and a space by 0.5, as
    /// RTrace does (it does not read the extension).
    pub metrics: bool,
}

/// One placed glyph.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlyphPlacement {
    /// Glyph index in the font.
    pub glyph: usize,
    /// Its placement.
    pub placement: Placement,
}

/// The glyphs of a string, and where the pen ended.
#[derive(Clone, Debug, PartialEq)]
pub struct RunLayout {
    /// Placed glyphs with outlines (empty glyphs only advance the pen).
    pub glyphs: Vec<GlyphPlacement>,
    /// Pen position after the last item, world units.
    pub end: DVec3,
}

/// Lays out `items` starting at `position`. Characters map through `encoding` when given (codes
/// are Unicode scalar values, which equal the legacy byte codes for ASCII and Latin-1), else (or
/// when the encoding lacks the code) through the font's Unicode values and standard names. The
/// error says which item failed and why; the caller adds the text object's location and string.
pub fn layout_run(
    font: &LoadedFont,
    encoding: Option<&Encoding>,
    settings: &TextSettings,
    position: DVec3,
    items: &[TextItem],
) -> Result<RunLayout, TextError> {
    let a = settings
        .advance
        .try_normalize()
        .ok_or(TextError::ZeroAdvance)?;
    let sx = settings.scale.x;
    let metrics = settings.metrics && font.has_metrics();
    let mut pen = position;
    let mut prev: Option<usize> = None;
    let mut glyphs = Vec::new();
    for item in items {
        let index = match item {
            TextItem::Space => {
                let w = if metrics {
                    font.glyph_by_name("space")
                        .and_then(|i| font.font.glyphs[i].advance)
                        .unwrap_or(0.5)
                } else {
                    0.5
                };
                pen += a * (sx * (w + settings.spacing));
                prev = None;
                continue;
            }
            TextItem::Named(name) => {
                font.glyph_by_name(name)
                    .ok_or_else(|| TextError::NamedGlyphMissing {
                        name: name.clone(),
                        font: font.path.clone(),
                    })?
            }
            TextItem::Char(c) => {
                let by_encoding = encoding.and_then(|e| e.name_for(*c));
                match by_encoding {
                    Some(name) => {
                        font.glyph_by_name(name)
                            .ok_or_else(|| TextError::EncodedGlyphMissing {
                                name: name.to_string(),
                                code: *c,
                                font: font.path.clone(),
                            })?
                    }
                    None => font
                        .glyph_for_char(*c)
                        .ok_or_else(|| TextError::CharMissing {
                            code: *c,
                            encoding: encoding.is_some(),
                            font: font.path.clone(),
                        })?,
                }
            }
        };
        let g = font.glyph(index)?;
        if metrics {
            if let Some(p) = prev {
                pen += a * (sx * font.kerning(p, index));
            }
        }
        if !g.contours.is_empty() {
            let placement = Placement::from_text(
                pen,
                settings.advance,
                settings.up,
                settings.extrusion,
                sx,
                settings.scale.y,
                settings.scale.z,
            )
            .map_err(|source| TextError::Placement {
                glyph: g.name.clone(),
                source,
            })?;
            glyphs.push(GlyphPlacement {
                glyph: index,
                placement,
            });
        }
        let width = if metrics {
            g.effective_advance()
        } else {
            g.legacy_advance()
        };
        pen += a * (sx * (width + settings.spacing));
        prev = Some(index);
    }
    Ok(RunLayout { glyphs, end: pen })
}
