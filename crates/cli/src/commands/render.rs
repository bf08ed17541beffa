//! `prismtext render SCENE.sff -o OUT.png`: ray trace an RTrace SFF scene.

use std::path::PathBuf;
use std::process::ExitCode;

use prismtext_render::build::{build_world, BackFaces, BuildOptions};
use prismtext_render::picture::Encoding;
use prismtext_render::text::{FontLibrary, SearchPaths};
use prismtext_render::StereoEye;

use prismtext_render::integrator::ShadingModel;

use crate::trace::{trace_and_save, CommonArgs, Defaults};

/// Render an RTrace SFF scene to PNG or PPM (by the output's extension).
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The scene file (.sff).
    pub scene: PathBuf,
    /// Output image (.png or .ppm); written atomically.
    #[arg(short, long, value_name = "OUT.png")]
    pub output: PathBuf,
    /// Linear workflow: decode the scene's colours from sRGB and encode the image with the sRGB
    /// curve (default: computed values are written directly, as RTrace does).
    #[arg(long)]
    pub srgb: bool,
    /// Print scene statistics: primitives, glyph instances, shared figures, memory.
    #[arg(long)]
    pub stats: bool,
    /// Image width in pixels [RTrace w] [default: 256, or the height when only that is given].
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height in pixels [RTrace h] [default: 256, or the width when only that is given].
    /// The view's two angles span the width and the height whatever their ratio, as in RTrace.
    #[arg(long)]
    pub height: Option<u32>,
    /// Back faces of polygons and triangles [RTrace b]: 0 visible, 1 rays pass through faces
    /// seen from behind, 2 faces turned away from the gaze are dropped (any --light-mode but
    /// 0 forces 0, as in RTrace).
    #[arg(long, default_value_t = 0, value_name = "MODE",
          value_parser = clap::value_parser!(u8).range(0..=2))]
    pub back_faces: u8,
    /// Set text with its fonts' advance widths and kerning (fonts converted by prismtext carry
    /// them) instead of RTrace's rule: every glyph advances by its largest x plus SPACING, a
    /// space by 0.5 plus SPACING (RTrace does not read the metrics).
    #[arg(long)]
    pub font_metrics: bool,
    /// Render one eye of a stereo pair [RTrace v]: the eye moves half of --eye-separation
    /// sideways and turns toward the look point.
    #[arg(long, value_enum, value_name = "EYE", requires = "eye_separation")]
    pub stereo: Option<StereoArg>,
    /// Distance between the two eyes of --stereo, world units; negative: a fraction of the
    /// eye–look distance [RTrace E].
    #[arg(
        long,
        value_name = "E",
        allow_negative_numbers = true,
        requires = "stereo"
    )]
    pub eye_separation: Option<f64>,
    #[command(flatten)]
    pub common: CommonArgs,
}

/// `--stereo` values.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum StereoArg {
    /// RTrace v1.
    Left,
    /// RTrace v2.
    Right,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
    crate::paths::output_is_not_an_input(&args.output, &[args.scene.as_path()])?;
    // The picture size first: a size beyond the limits is refused before any work.
    let size = image_size(args.width, args.height);
    if let Err(e) = prismtext_render::check_image_size(size.0, size.1) {
        eprintln!("error: {e}");
        return Ok(ExitCode::from(2));
    }
    let (scene, warnings) = match prismtext_scene::read_scene(&args.scene) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {:#}", anyhow::Error::from(e));
            return Ok(ExitCode::from(1));
        }
    };
    for w in &warnings {
        eprintln!("{w}");
    }
    let mut fonts = FontLibrary::new(SearchPaths::for_scene(scene.base_dir.as_deref()));
    let opts = BuildOptions {
        srgb: args.srgb,
        back_faces: match (args.back_faces, args.common.light_mode) {
            (1, 0) => BackFaces::Cull,
            (2, 0) => BackFaces::Discard,
            _ => BackFaces::Keep,
        },
        font_metrics: args.font_metrics,
        ..Default::default()
    };
    if let Some(e) = args.eye_separation {
        if !e.is_finite() || e == 0.0 {
            eprintln!("error: --eye-separation must be a non-zero number, not {e}");
            return Ok(ExitCode::from(2));
        }
    }
    let (mut world, report) = match build_world(&scene, &mut fonts, &opts) {
        Ok(w) => w,
        Err(e) => {
            eprintln!("error: {:#}", anyhow::Error::from(e));
            return Ok(ExitCode::from(1));
        }
    };
    for w in &report.warnings {
        eprintln!("{w}");
    }
    if let (Some(eye), Some(sep)) = (args.stereo, args.eye_separation) {
        let eye = match eye {
            StereoArg::Left => StereoEye::Left,
            StereoArg::Right => StereoEye::Right,
        };
        if let Err(e) = world.set_stereo(&scene.view, eye, sep) {
            eprintln!(
                "error: {}: {:#}",
                args.scene.display(),
                anyhow::Error::from(e)
            );
            return Ok(ExitCode::from(1));
        }
    }
    if args.stats {
        let geometry = world.geometry_bytes();
        eprintln!(
            "scene: {} primitives, {} glyph prisms of {} distinct glyphs; shared figures {:.1} KiB, \
             geometry {:.1} KiB (shapes + BVH), {:.0} bytes per primitive",
            world.primitive_count(),
            report.glyph_instances,
            report.distinct_glyphs,
            report.figure_bytes as f64 / 1024.0,
            geometry as f64 / 1024.0,
            geometry as f64 / world.primitive_count().max(1) as f64,
        );
    }
    let enc = if args.srgb {
        Encoding::Srgb
    } else {
        Encoding::Direct
    };
    trace_and_save(
        &world,
        &args.common,
        size,
        Defaults {
            aa: 0,
            model: ShadingModel::Strauss,
        },
        enc,
        &args.output,
        |_| (),
    )?;
    Ok(ExitCode::SUCCESS)
}

/// The image size as RTrace chooses it: 256×256 by default, square when only one side is given.
fn image_size(width: Option<u32>, height: Option<u32>) -> (u32, u32) {
    match (width, height) {
        (Some(w), Some(h)) => (w, h),
        (Some(s), None) | (None, Some(s)) => (s, s),
        (None, None) => (256, 256),
    }
}
