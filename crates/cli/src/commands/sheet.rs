//! `prismtext sheet FONT.ppf -o SHEET.png`: every glyph of a font in a labelled grid.

use std::path::PathBuf;
use std::process::ExitCode;

use prismtext_render::material::Rgb;
use prismtext_render::picture::Encoding;
use prismtext_render::quick::{draw_label, label_width, sheet_world, SheetOptions};

use crate::fonts::load_font;
use prismtext_render::integrator::ShadingModel;

use crate::trace::{trace_and_save, CommonArgs, Defaults};

/// Render every glyph of a font in a grid, each labelled with its name.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The font (.ppf): a path or a name in the project's fonts/.
    pub font: String,
    /// Output image (.png or .ppm).
    #[arg(short, long, value_name = "SHEET.png")]
    pub output: PathBuf,
    /// Cell size, pixels, 8..=2048 [default: 96, smaller for fonts with many glyphs].
    #[arg(long, value_name = "PX", value_parser = clap::value_parser!(u32).range(8..=2048))]
    pub cell: Option<u32>,
    /// Columns [default: about a square grid].
    #[arg(long, default_value_t = 0)]
    pub columns: usize,
    /// First glyph shown (index in the file).
    #[arg(long, default_value_t = 0)]
    pub first: usize,
    /// Most glyphs shown (0 = all).
    #[arg(long, default_value_t = 0)]
    pub count: usize,
    /// Font for the labels [default: the project's default font, else the sheet's font].
    #[arg(long, value_name = "F.ppf")]
    pub label_font: Option<String>,
    /// Not used: a sheet's size follows from --cell, --columns and the number of glyphs.
    #[arg(long)]
    pub width: Option<u32>,
    /// Not used: a sheet's size follows from --cell, --columns and the number of glyphs.
    #[arg(long)]
    pub height: Option<u32>,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    crate::paths::output_is_not_an_input(&args.output, &[std::path::Path::new(&args.font)])?;
    let font = match load_font(Some(&args.font)) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e:#}");
            return Ok(ExitCode::from(2));
        }
    };
    let labels = load_font(args.label_font.as_deref()).unwrap_or_else(|_| font.clone());
    let shown = if args.count == 0 {
        font.font.glyphs.len().saturating_sub(args.first)
    } else {
        args.count
    };
    // Keep the picture under about 16 megapixels unless a cell size is given.
    let cell = args
        .cell
        .unwrap_or_else(|| {
            let max_cell = (16.0e6 / (shown.max(1) as f64 * 1.25)).sqrt();
            (max_cell as u32).clamp(40, 96)
        })
        .max(16);
    let opts = SheetOptions {
        cell_px: cell,
        columns: args.columns,
        first: args.first,
        count: args.count,
    };
    let sheet = match sheet_world(&font, &opts) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {:#}", anyhow::Error::from(e));
            return Ok(ExitCode::from(1));
        }
    };
    let size = (sheet.width, sheet.height);
    let em = sheet.label_em_px;
    trace_and_save(
        &sheet.world,
        &args.common,
        size,
        Defaults {
            aa: 2,
            model: ShadingModel::Phong,
        },
        Encoding::Direct,
        &args.output,
        |pic| {
            for c in &sheet.cells {
                // Shrink long names to the cell.
                let w = label_width(&labels, &c.label, em);
                let em_fit = if w > c.width { em * c.width / w } else { em };
                draw_label(
                    pic,
                    &labels,
                    &c.label,
                    c.x,
                    c.baseline,
                    em_fit,
                    Rgb::splat(0.3),
                );
            }
        },
    )?;
    Ok(ExitCode::SUCCESS)
}
