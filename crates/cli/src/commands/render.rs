//! `prismtext render SCENE.sff -o OUT.png`: ray trace an RTrace SFF scene.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use indicatif::{ProgressBar, ProgressStyle};
use prismtext_render::build::{build_world, BuildOptions};
use prismtext_render::picture::Encoding;
use prismtext_render::sampler::AaOptions;
use prismtext_render::text::{FontLibrary, SearchPaths};
use prismtext_render::{render, RenderOptions, RenderStats, World};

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
    #[command(flatten)]
    pub common: CommonArgs,
}

/// Options shared by `render`, `text` and `sheet`.
#[derive(clap::Args, Debug, Clone)]
pub struct CommonArgs {
    /// Image width in pixels [default: 640, or from --height and the view's aspect].
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height in pixels [default: from the width and the view angles (square pixels)].
    #[arg(long)]
    pub height: Option<u32>,
    /// Anti-aliasing: 0 = one ray per pixel centre; N = adaptive supersampling of the pixel
    /// corners, splitting up to N times where they differ.
    #[arg(long, default_value_t = 2, value_name = "LEVEL")]
    pub aa: u32,
    /// Colour difference (0..1, per channel) that makes adaptive anti-aliasing split a square.
    #[arg(long, default_value_t = 0.05, value_name = "T")]
    pub aa_threshold: f64,
    /// Worker threads (0 = one per core). The image is identical for any count.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub threads: usize,
    /// Maximum depth of reflected/refracted rays.
    #[arg(long, default_value_t = 8, value_name = "N")]
    pub max_depth: u32,
    /// Do not trace shadow rays.
    #[arg(long)]
    pub no_shadows: bool,

    /// Trace every sample of area lights (default: 4 probe samples first; when they agree, fully
    /// lit or fully shadowed, the rest are skipped)
    #[arg(long)]
    pub all_light_samples: bool,
    /// No progress bar and no closing statistics line.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Runs the subcommand.
pub fn run(args: &Args) -> anyhow::Result<ExitCode> {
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
        ..Default::default()
    };
    let (world, report) = match build_world(&scene, &mut fonts, &opts) {
        Ok(w) => w,
        Err(e) => {
            eprintln!("error: {:#}", anyhow::Error::from(e));
            return Ok(ExitCode::from(1));
        }
    };
    for w in &report.warnings {
        eprintln!("{w}");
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
    let size = image_size(&world, &args.common, None);
    trace_and_save(&world, &args.common, size, enc, &args.output, |_| ())?;
    Ok(ExitCode::SUCCESS)
}

/// Picks the image size: explicit sizes win; a missing one follows from the view's aspect.
pub(crate) fn image_size(world: &World, c: &CommonArgs, default: Option<(u32, u32)>) -> (u32, u32) {
    match (c.width, c.height) {
        (Some(w), Some(h)) => (w, h),
        (Some(w), None) => (w, world.camera.natural_height(w)),
        (None, Some(h)) => (world.camera.natural_width(h), h),
        (None, None) => default.unwrap_or_else(|| (640, world.camera.natural_height(640))),
    }
}

/// Renders with a progress bar (stderr, only on a terminal and without --quiet), saves the
/// picture atomically and prints the closing line.
/// `overlay` may draw on the picture before it is saved (sheet labels).
pub(crate) fn trace_and_save(
    world: &World,
    c: &CommonArgs,
    (width, height): (u32, u32),
    enc: Encoding,
    output: &Path,
    overlay: impl FnOnce(&mut prismtext_render::Picture),
) -> anyhow::Result<RenderStats> {
    let mut opts = RenderOptions::new(width, height);
    opts.aa = AaOptions {
        level: c.aa,
        threshold: c.aa_threshold,
    };
    opts.threads = c.threads;
    opts.encoding = enc;
    opts.trace.max_depth = c.max_depth.max(1);
    opts.trace.shadows = !c.no_shadows;
    opts.trace.adaptive_area_lights = !c.all_light_samples;
    let bar = if c.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(1);
        b.set_style(
            ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} tiles, eta {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b
    };
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    };
    let (mut pic, stats) = render(world, &opts, &progress)?;
    bar.finish_and_clear();
    overlay(&mut pic);
    pic.save(output)?;
    if !c.quiet {
        eprintln!(
            "{}: {width}x{height} in {:.2} s{}, {} rays ({} camera, {} shadow, {} secondary), {:.2} Mrays/s, {} thread{}",
            output.display(),
            stats.elapsed.as_secs_f64(),
            stats
                .cpu
                .map(|c| format!(" (cpu {:.2} s)", c.as_secs_f64()))
                .unwrap_or_default(),
            stats.rays.total(),
            stats.rays.primary,
            stats.rays.shadow,
            stats.rays.secondary,
            stats.rays_per_second() / 1e6,
            stats.threads,
            if stats.threads == 1 { "" } else { "s" }
        );
    }
    Ok(stats)
}
