//! Tracing a world to an image file, shared by `render`, `text` and `sheet`: their common flags,
//! the progress bar, the atomic save and the closing statistics line.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use prismtext_render::picture::Encoding;
use prismtext_render::sampler::AaOptions;
use prismtext_render::{render, RenderOptions, RenderStats, World};

/// The tracing options `render`, `text` and `sheet` share (each has its own size flags: their
/// defaults differ).
#[derive(clap::Args, Debug, Clone)]
pub struct CommonArgs {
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
