//! `prismtext text "STRING" -o OUT.png`: a string as 3D text on a ground plane, no scene file.

use std::path::PathBuf;
use std::process::ExitCode;

use prismtext_render::material::Rgb;
use prismtext_render::picture::{srgb_decode, Encoding};
use prismtext_render::quick::{text_world, TextSceneOptions};

use crate::fonts::load_font;
use prismtext_render::integrator::ShadingModel;

use crate::trace::{trace_and_save, CommonArgs, Defaults};

/// Render a string as extruded 3D text standing on a ground plane, camera framed automatically.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The text; `\n` (a real newline) starts a new line, `/name/` inserts a glyph by name.
    pub text: String,
    /// Output image (.png or .ppm).
    #[arg(short, long, value_name = "OUT.png")]
    pub output: PathBuf,
    /// Font (.ppf): a path, or a name looked up in the working directory and the project's
    /// fonts/ [default: fonts/DejaVuSans.ppf, else the first font there].
    #[arg(long, value_name = "F.ppf")]
    pub font: Option<String>,
    /// Extrusion depth, em units.
    #[arg(long, default_value_t = 0.3, value_name = "D")]
    pub depth: f64,
    /// Text colour: #rrggbb, r,g,b (0..1 or 0..255), or a name (blue, red, green, gold,
    /// silver, white, black, orange, purple, teal).
    #[arg(long, default_value = "#2050c0", value_name = "COLOR")]
    pub color: String,
    /// Italic shear: em of lean per em of height (0.2 is a usual oblique).
    #[arg(long, default_value_t = 0.0)]
    pub slant: f64,
    /// No ground plane.
    #[arg(long)]
    pub no_ground: bool,
    /// Image width in pixels [default: 1200, or from --height and the text's aspect].
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height in pixels [default: from the width and the text's aspect].
    #[arg(long)]
    pub height: Option<u32>,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    if let Some(f) = &args.font {
        crate::paths::output_is_not_an_input(&args.output, &[std::path::Path::new(f)])?;
    }
    let color = match parse_color(&args.color) {
        Some(c) => c,
        None => {
            eprintln!(
                "error: cannot read colour '{}' (use #rrggbb, r,g,b or a name)",
                args.color
            );
            return Ok(ExitCode::from(2));
        }
    };
    let font = match load_font(args.font.as_deref()) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e:#}");
            return Ok(ExitCode::from(2));
        }
    };
    let opts = TextSceneOptions {
        depth: args.depth,
        // Colours are given as sRGB (what colour pickers show); the scene is linear.
        color: color.map(srgb_decode),
        slant: args.slant,
        ground: !args.no_ground,
    };
    let scene = match text_world(&font, &args.text, &opts) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {:#}", anyhow::Error::from(e));
            return Ok(ExitCode::from(1));
        }
    };
    let size = match (args.width, args.height) {
        (Some(w), Some(h)) => (w, h),
        (Some(w), None) => (w, ((w as f64 / scene.aspect).round() as u32).max(1)),
        (None, Some(h)) => (((h as f64 * scene.aspect).round() as u32).max(1), h),
        (None, None) => (1200, (1200.0 / scene.aspect).round() as u32),
    };
    trace_and_save(
        &scene.world,
        &args.common,
        size,
        Defaults {
            aa: 2,
            model: ShadingModel::Phong,
        },
        Encoding::Srgb,
        &args.output,
        |_| (),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// Parses `#rrggbb`, `r,g,b` (0..1, or 0..255 when any exceeds 1) or a colour name; the result
/// is sRGB-encoded 0..1.
fn parse_color(s: &str) -> Option<Rgb> {
    let s = s.trim();
    if let Some(hex) = s.strip_prefix('#') {
        if hex.len() != 6 {
            return None;
        }
        let v = u32::from_str_radix(hex, 16).ok()?;
        let c = |sh: u32| ((v >> sh) & 0xff) as f64 / 255.0;
        return Some(Rgb::new(c(16), c(8), c(0)));
    }
    if s.contains(',') {
        let v: Vec<f64> = s
            .split(',')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .ok()?;
        if v.len() != 3 || v.iter().any(|x| !x.is_finite() || *x < 0.0) {
            return None;
        }
        let k = if v.iter().any(|x| *x > 1.0) {
            255.0
        } else {
            1.0
        };
        return Some(Rgb::new(v[0] / k, v[1] / k, v[2] / k).min(Rgb::ONE));
    }
    let hex = match s.to_ascii_lowercase().as_str() {
        "blue" => "#2050c0",
        "red" => "#c02020",
        "green" => "#208040",
        "gold" => "#d4a017",
        "silver" => "#b8bcc4",
        "white" => "#f0f0f0",
        "black" => "#181818",
        "orange" => "#e07010",
        "purple" => "#6a2c9a",
        "teal" => "#138a8a",
        _ => return None,
    };
    parse_color(hex)
}
