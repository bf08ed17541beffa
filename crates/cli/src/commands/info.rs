//! `prismtext info FONT.ppf`: metadata and per-glyph statistics.

use std::path::PathBuf;
use std::process::ExitCode;

use prismtext_ppf::Font;
use serde::Serialize;

/// Show a font's metadata and, per glyph, contours, elements, exact bounding box and advance.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The `.ppf` font.
    pub font: PathBuf,
    /// Print one JSON document instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Only the summary, no per-glyph table.
    #[arg(long)]
    pub summary: bool,
}

#[derive(Serialize)]
struct GlyphInfo<'a> {
    name: &'a str,
    contours: usize,
    elements: usize,
    lines: usize,
    cubics: usize,
    /// `[x_min, y_min, x_max, y_max]` in em, Bézier extrema included; null for empty glyphs.
    bbox: Option<[f64; 4]>,
    /// Declared advance, else the original's rule (largest x).
    advance: f64,
    advance_declared: bool,
    unicodes: Vec<String>,
}

#[derive(Serialize)]
struct FontSummary<'a> {
    file: String,
    glyphs: usize,
    unique_names: usize,
    contours: usize,
    elements: usize,
    kerning_pairs: usize,
    family: Option<&'a str>,
    style: Option<&'a str>,
    source: Option<&'a str>,
    units_per_em: Option<f64>,
    ascender: Option<f64>,
    descender: Option<f64>,
    line_gap: Option<f64>,
    fill_rule: &'static str,
    bbox: Option<[f64; 4]>,
    glyph_list: Vec<GlyphInfo<'a>>,
}

fn summarize<'a>(file: String, font: &'a Font) -> FontSummary<'a> {
    let glyph_list: Vec<GlyphInfo<'a>> = font
        .glyphs
        .iter()
        .map(|g| {
            let elements = g.element_count();
            let cubics = g
                .contours
                .iter()
                .flat_map(|c| &c.elements)
                .filter(|e| e.letter() == 'c')
                .count();
            GlyphInfo {
                name: &g.name,
                contours: g.contours.len(),
                elements,
                lines: elements - cubics,
                cubics,
                bbox: g
                    .bounding_box()
                    .map(|b| [b.x0 + 0.0, b.y0 + 0.0, b.x1 + 0.0, b.y1 + 0.0]),
                advance: g.effective_advance(),
                advance_declared: g.advance.is_some(),
                unicodes: g.unicodes.iter().map(|u| format!("U+{u:04X}")).collect(),
            }
        })
        .collect();
    let bbox = font
        .glyphs
        .iter()
        .filter_map(|g| g.bounding_box())
        .reduce(|a, b| a.union(b))
        .map(|b| [b.x0 + 0.0, b.y0 + 0.0, b.x1 + 0.0, b.y1 + 0.0]);
    let names: std::collections::HashSet<&str> =
        font.glyphs.iter().map(|g| g.name.as_str()).collect();
    let i = &font.info;
    FontSummary {
        file,
        glyphs: font.glyphs.len(),
        unique_names: names.len(),
        contours: glyph_list.iter().map(|g| g.contours).sum(),
        elements: glyph_list.iter().map(|g| g.elements).sum(),
        kerning_pairs: font.kerning.len(),
        family: i.family.as_deref(),
        style: i.style.as_deref(),
        source: i.source.as_deref(),
        units_per_em: i.units_per_em,
        ascender: i.ascender,
        descender: i.descender,
        line_gap: i.line_gap,
        fill_rule: i.fill_rule.keyword(),
        bbox,
        glyph_list,
    }
}

fn opt<T: std::fmt::Display>(v: Option<T>) -> String {
    v.map_or_else(|| "-".to_string(), |v| v.to_string())
}

/// Runs `info`.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    let font = prismtext_ppf::read_ppf(&args.font)?;
    let mut s = summarize(args.font.display().to_string(), &font);
    if args.summary {
        s.glyph_list.clear();
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&s)?);
        return Ok(ExitCode::SUCCESS);
    }
    outln!("file          {}", s.file);
    outln!("family        {}", opt(s.family));
    outln!("style         {}", opt(s.style));
    outln!("source        {}", opt(s.source));
    outln!("units per em  {}", opt(s.units_per_em));
    outln!("ascender      {}", opt(s.ascender));
    outln!("descender     {}", opt(s.descender));
    outln!("line gap      {}", opt(s.line_gap));
    outln!("fill rule     {}", s.fill_rule);
    outln!(
        "glyphs        {} ({} unique names), {} contours, {} elements, {} kerning pairs",
        s.glyphs,
        s.unique_names,
        s.contours,
        s.elements,
        s.kerning_pairs
    );
    if let Some(b) = s.bbox {
        outln!(
            "bbox (em)     x {:.6} .. {:.6}, y {:.6} .. {:.6}",
            b[0],
            b[2],
            b[1],
            b[3]
        );
    }
    if !s.glyph_list.is_empty() {
        outln!("");
        outln!(
            "{:<20} {:>8} {:>8} {:>10} {:>10} {:>10} {:>10} {:>10}  unicode",
            "glyph",
            "contours",
            "elements",
            "x_min",
            "y_min",
            "x_max",
            "y_max",
            "advance"
        );
        for g in &s.glyph_list {
            let b = g.bbox.unwrap_or([0.0; 4]);
            outln!(
                "{:<20} {:>8} {:>8} {:>10.6} {:>10.6} {:>10.6} {:>10.6} {:>10.6}{} {}",
                g.name,
                g.contours,
                g.elements,
                b[0],
                b[1],
                b[2],
                b[3],
                g.advance,
                if g.advance_declared { " " } else { "*" },
                g.unicodes.join(" ")
            );
        }
        outln!(
            "\n* advance not declared: the original's rule, largest x (Bézier extrema included)"
        );
    }
    Ok(ExitCode::SUCCESS)
}
