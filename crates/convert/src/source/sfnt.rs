//! TrueType and OpenType (CFF, CFF2) fonts and collections, through ttf-parser (skrifa for the
//! outlines ttf-parser cannot read); layout tables
//! (GPOS, kern) and named instances through read-fonts (skrifa's parser).

use skrifa::raw::{FontRef, TableProvider};
use ttf_parser::{Face, GlyphId, OutlineBuilder, Tag};

use super::{RawKerning, Source, SourceInfo};
use crate::options::VariationSetting;
use crate::outline::OutlineCollector;
use crate::Error;

/// An opened SFNT font, possibly at a variation location.
pub(crate) struct SfntSource<'a> {
    bytes: &'a [u8],
    index: u32,
    /// skrifa's scaler at the same variation location, built on first need: the second
    /// opinion on glyphs ttf-parser draws nothing for (ttf-parser cannot tell an empty glyph
    /// from a broken one), and the reader of outlines ttf-parser cannot read (ttf-parser 0.25
    /// reads no CFF2 charstring of a font without an item variation store).
    second: std::cell::OnceCell<Option<skrifa::ScalerFont>>,
    /// The axis values applied to `face`, user space, for the second reader.
    location: Vec<(skrifa::raw::types::Tag, f32)>,
    face: Face<'a>,
    raw: Option<FontRef<'a>>,
    info: SourceInfo,
    /// Names of a format 2 `post` table, by glyph id, read once: ttf-parser looks each custom
    /// name up by walking the string list from its start, which is quadratic over a font.
    post_names: Option<Vec<Option<&'a str>>>,
}

/// All glyph names of a format 2 `post` table in one pass (`None` for other formats).
fn post_names<'a>(face: &Face<'a>) -> Option<Vec<Option<&'a str>>> {
    let data = face.raw_face().table(Tag::from_bytes(b"post"))?;
    let be16 = |at: usize| {
        data.get(at..at + 2)
            .map(|b| u16::from_be_bytes([b[0], b[1]]))
    };
    if data.get(..4)? != [0, 2, 0, 0] {
        return None;
    }
    let n = usize::from(be16(32)?);
    let post = face.tables().post?;
    let custom: Vec<&'a str> = post.names().collect();
    let mut out = Vec::with_capacity(n);
    for gid in 0..n {
        let index = usize::from(be16(34 + 2 * gid)?);
        out.push(if index < 258 {
            // Macintosh standard names: ttf-parser finds these directly.
            post.glyph_name(GlyphId(gid as u16))
        } else {
            custom.get(index - 258).copied()
        });
    }
    Some(out)
}

const FORMAT: &str = "SFNT";
/// The format name of CFF2 fonts (the only ones skrifa draws in ttf-parser's place).
const CFF2: &str = "OpenType CFF2";

fn malformed(detail: impl Into<String>) -> Error {
    Error::Malformed {
        format: FORMAT,
        detail: detail.into(),
    }
}

/// The best string for a name id: a Unicode record in English if there is one, else any
/// decodable record.
fn name_string(face: &Face<'_>, id: u16) -> Option<String> {
    let mut fallback = None;
    for n in face.names() {
        if n.name_id != id {
            continue;
        }
        let s = n.to_string().or_else(|| {
            // Macintosh Roman records: keep ASCII, which is what family names use.
            (n.platform_id == ttf_parser::PlatformId::Macintosh && n.name.is_ascii())
                .then(|| String::from_utf8_lossy(n.name).into_owned())
        });
        let Some(s) = s.filter(|s| !s.trim().is_empty()) else {
            continue;
        };
        if n.language_id == 0x409 || n.language_id == 0 {
            return Some(s);
        }
        fallback.get_or_insert(s);
    }
    fallback
}

impl<'a> SfntSource<'a> {
    pub(crate) fn open(
        bytes: &'a [u8],
        index: u32,
        variations: &[VariationSetting],
        instance: Option<&str>,
    ) -> Result<Self, Error> {
        let count = ttf_parser::fonts_in_collection(bytes).unwrap_or(1);
        if index >= count {
            return Err(Error::IndexOutOfRange { index, count });
        }
        let mut face = Face::parse(bytes, index).map_err(|e| malformed(e.to_string()))?;
        let raw = FontRef::from_index(bytes, index).ok();
        let tables = face.tables();
        let format = if tables.glyf.is_some() {
            "TrueType (glyf)"
        } else if tables.cff.is_some() {
            "OpenType CFF"
        } else if tables.cff2.is_some() {
            CFF2
        } else {
            return Err(malformed(
                "no outline table (glyf, CFF or CFF2): bitmap-only and SVG-only fonts cannot be converted",
            ));
        };
        let upem = face.units_per_em();
        if upem == 0 {
            return Err(malformed("units per em is 0"));
        }
        let names_from = if tables.post.and_then(|p| p.names().next()).is_some() {
            "post table"
        } else if tables.cff.is_some() {
            "CFF charset"
        } else {
            "none in the font"
        };
        let mut style = name_string(&face, 17).or_else(|| name_string(&face, 2));
        let mut axis_values = Vec::new();
        if let Some(which) = instance {
            let (coords, name) = named_instance(&face, raw.as_ref(), which)?;
            for (tag, value) in coords {
                face.set_variation(tag, value);
                axis_values.push((skrifa::raw::types::Tag::new(&tag.to_bytes()), value));
            }
            style = Some(name);
        }
        for v in variations {
            let tag = Tag::from_bytes_lossy(v.axis.as_bytes());
            let axis = face
                .variation_axes()
                .into_iter()
                .find(|a| a.tag == tag)
                .ok_or_else(|| {
                    let have: Vec<String> = face
                        .variation_axes()
                        .into_iter()
                        .map(|a| format!("{} {}..{}", a.tag, a.min_value, a.max_value))
                        .collect();
                    Error::Variation(if have.is_empty() {
                        format!("the font is not variable (no axis '{}')", v.axis)
                    } else {
                        format!("no axis '{}'; the font has {}", v.axis, have.join(", "))
                    })
                })?;
            if !(axis.min_value..=axis.max_value).contains(&v.value) {
                return Err(Error::Variation(format!(
                    "{}={} is outside the axis range {}..{}",
                    v.axis, v.value, axis.min_value, axis.max_value
                )));
            }
            face.set_variation(tag, v.value);
            axis_values.push((skrifa::raw::types::Tag::new(&tag.to_bytes()), v.value));
        }
        let info = SourceInfo {
            format: format.into(),
            family: name_string(&face, 16).or_else(|| name_string(&face, 1)),
            style,
            version: name_string(&face, 5),
            units_per_em: f64::from(upem),
            ascender: Some(f64::from(face.ascender())),
            descender: Some(f64::from(face.descender())),
            line_gap: Some(f64::from(face.line_gap())),
            names_from,
            instance: (!axis_values.is_empty()).then(|| {
                let location: Vec<String> = axis_values
                    .iter()
                    .map(|(tag, value)| format!("{tag}={value}"))
                    .collect();
                location.join(" ")
            }),
        };
        let post_names = post_names(&face);
        Ok(SfntSource {
            post_names,
            bytes,
            index,
            second: std::cell::OnceCell::new(),
            location: axis_values,
            face,
            raw,
            info,
        })
    }
}

/// Finds a named instance by its subfamily name (case-insensitive) or its 0-based index.
fn named_instance(
    face: &Face<'_>,
    raw: Option<&FontRef<'_>>,
    which: &str,
) -> Result<(Vec<(Tag, f32)>, String), Error> {
    let fvar = raw
        .and_then(|r| r.fvar().ok())
        .ok_or_else(|| Error::Variation("the font is not variable (no fvar table)".into()))?;
    let axes = fvar
        .axes()
        .map_err(|e| Error::Variation(format!("bad fvar axes: {e}")))?;
    let instances = fvar
        .instances()
        .map_err(|e| Error::Variation(format!("bad fvar instances: {e}")))?;
    let mut names = Vec::new();
    for (i, inst) in instances.iter().enumerate() {
        let Ok(inst) = inst else { continue };
        let name = name_string(face, inst.subfamily_name_id.to_u16())
            .unwrap_or_else(|| format!("instance {i}"));
        if name.eq_ignore_ascii_case(which) || which.parse::<usize>() == Ok(i) {
            let coords = axes
                .iter()
                .zip(inst.coordinates)
                .map(|(a, c)| {
                    let tag = Tag::from_bytes(&a.axis_tag().into_bytes());
                    (tag, c.get().to_f32())
                })
                .collect();
            return Ok((coords, name));
        }
        names.push(format!("{i}: {name}"));
    }
    Err(Error::Variation(format!(
        "no named instance '{which}'; the font has [{}]",
        names.join(", ")
    )))
}

/// Adapts ttf-parser's (and skrifa's) callbacks (f32, exact font-unit values) to the collector
/// (f64).
struct Adapter<'c>(&'c mut OutlineCollector);

impl OutlineBuilder for Adapter<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        self.0.move_to(x.into(), y.into());
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.0.line_to(x.into(), y.into());
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.0.quad_to(x1.into(), y1.into(), x.into(), y.into());
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.0.curve_to(
            x1.into(),
            y1.into(),
            x2.into(),
            y2.into(),
            x.into(),
            y.into(),
        );
    }
    fn close(&mut self) {
        self.0.close();
    }
}

fn gid16(gid: u32) -> GlyphId {
    GlyphId(u16::try_from(gid).unwrap_or(u16::MAX))
}

impl Source for SfntSource<'_> {
    fn info(&self) -> &SourceInfo {
        &self.info
    }

    fn glyph_count(&self) -> u32 {
        u32::from(self.face.number_of_glyphs())
    }

    fn glyph_name(&self, gid: u32) -> Option<&str> {
        if let Some(names) = &self.post_names {
            if let Some(name) = names.get(gid as usize).copied().flatten() {
                return Some(name);
            }
        }
        self.face.glyph_name(gid16(gid))
    }

    fn unicode_map(&self) -> Vec<(u32, u32)> {
        let mut out = Vec::new();
        let Some(cmap) = self.face.tables().cmap else {
            return out;
        };
        for sub in cmap.subtables {
            if !sub.is_unicode() {
                continue;
            }
            sub.codepoints(|cp| {
                if let Some(g) = sub.glyph_index(cp) {
                    if g.0 != 0 && char::from_u32(cp).is_some() {
                        out.push((cp, u32::from(g.0)));
                    }
                }
            });
        }
        out.sort_unstable();
        out.dedup_by_key(|&mut (cp, _)| cp);
        out
    }

    fn advance(&self, gid: u32) -> Option<f64> {
        self.face.glyph_hor_advance(gid16(gid)).map(f64::from)
    }

    fn outline(&self, gid: u32, sink: &mut OutlineCollector) -> Result<(), String> {
        let found = self.face.outline_glyph(gid16(gid), &mut Adapter(sink));
        // ttf-parser answers None both for an empty glyph (a space) and for an error.
        if found.is_some() {
            return Ok(());
        }
        if !sink.is_empty() {
            return Err("the outline data is malformed".into());
        }
        self.second_reading(gid, sink)
    }

    fn kerning(&self, wanted: &[bool]) -> RawKerning {
        match &self.raw {
            Some(raw) => crate::kerning::sfnt_kerning(raw, wanted, self.face.is_variable()),
            None => RawKerning::default(),
        }
    }

    fn builtin_encoding(&self) -> Option<Vec<(u32, u32)>> {
        // A symbol font's (3,0) cmap maps 0xF020..0xF0FF (or 0x20..0xFF): its byte encoding.
        let cmap = self.face.tables().cmap?;
        let sub = cmap
            .subtables
            .into_iter()
            .find(|s| s.platform_id == ttf_parser::PlatformId::Windows && s.encoding_id == 0)?;
        let mut out = Vec::new();
        for code in 0u32..256 {
            let g = sub
                .glyph_index(0xF000 + code)
                .or_else(|| sub.glyph_index(code));
            if let Some(g) = g.filter(|g| g.0 != 0) {
                out.push((code, u32::from(g.0)));
            }
        }
        Some(out)
    }
}

/// skrifa's path commands are the same f32 font-unit callbacks as ttf-parser's.
impl skrifa::PathSink for Adapter<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        OutlineBuilder::move_to(self, x, y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        OutlineBuilder::line_to(self, x, y);
    }
    fn quad_to(&mut self, cx: f32, cy: f32, x: f32, y: f32) {
        OutlineBuilder::quad_to(self, cx, cy, x, y);
    }
    fn curve_to(&mut self, c1x: f32, c1y: f32, c2x: f32, c2y: f32, x: f32, y: f32) {
        OutlineBuilder::curve_to(self, c1x, c1y, c2x, c2y, x, y);
    }
    fn close(&mut self) {
        OutlineBuilder::close(self);
    }
}

impl SfntSource<'_> {
    /// Asks skrifa about a glyph ttf-parser drew nothing for: really empty (`Ok`, nothing
    /// drawn), a CFF2 outline only skrifa can read (drawn into `sink`), or unreadable.
    fn second_reading(&self, gid: u32, sink: &mut OutlineCollector) -> Result<(), String> {
        let scaler = self.second.get_or_init(|| {
            let font = skrifa::font::Font::new(self.bytes.to_vec(), self.index)?;
            let font = if self.location.is_empty() {
                font
            } else {
                font.instance_builder()
                    .variations(self.location.iter())
                    .build()
            };
            Some(skrifa::ScalerFont::unhinted(font, None))
        });
        let Some(scaler) = scaler else {
            return Ok(());
        };
        let Some(outline) = scaler.outline(skrifa::GlyphId::new(gid)) else {
            return Ok(());
        };
        let mut count = Count(0);
        match outline.draw(skrifa::DrawMemory::Scratch, &mut count) {
            Err(e) => Err(format!("the outline data is malformed ({e})")),
            // ttf-parser's one known gap is CFF2 without an item variation store; elsewhere
            // an outline only skrifa reads is damaged data (skrifa draws garbage glyf bytes
            // leniently), so it is skipped with the reason.
            Ok(_) if count.0 > 0 && self.info.format != CFF2 => {
                Err("ttf-parser cannot read this outline".into())
            }
            Ok(_) if count.0 > 0 => {
                sink.clear();
                outline
                    .draw(skrifa::DrawMemory::Scratch, &mut Adapter(sink))
                    .map(|_| ())
                    .map_err(|e| format!("the outline data is malformed ({e})"))
            }
            Ok(_) => Ok(()),
        }
    }
}

/// Counts drawing commands.
struct Count(usize);

impl skrifa::PathSink for Count {
    fn move_to(&mut self, _: f32, _: f32) {
        self.0 += 1;
    }
    fn line_to(&mut self, _: f32, _: f32) {
        self.0 += 1;
    }
    fn quad_to(&mut self, _: f32, _: f32, _: f32, _: f32) {
        self.0 += 1;
    }
    fn curve_to(&mut self, _: f32, _: f32, _: f32, _: f32, _: f32, _: f32) {
        self.0 += 1;
    }
    fn close(&mut self) {}
}
