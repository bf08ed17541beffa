//! Tracing a world to an image file, shared by `render`, `text` and `sheet`: their common flags,
//! the progress bar, the atomic save and the closing statistics line.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};
use prismtext_render::integrator::{LightMode, NormalMode, ShadingModel};
use prismtext_render::picture::Encoding;
use prismtext_render::sampler::{AaMode, AaOptions};
use prismtext_render::{render, RenderOptions, RenderStats, World};

/// The tracing options `render`, `text` and `sheet` share (each has its own size flags: their
/// defaults differ). RTrace's option letter is given for each of its picture-changing options.
#[derive(clap::Args, Debug, Clone)]
pub struct CommonArgs {
    /// Supersampling levels 0..3 [RTrace p]: 0 = each pixel is the mean of the rays through its
    /// four corners; N = corners that differ are refined up to N times (see --aa-mode)
    /// [default: 0 for render, 2 for text and sheet].
    #[arg(long, value_name = "LEVEL", value_parser = clap::value_parser!(u32).range(0..=3))]
    pub aa: Option<u32>,
    /// How supersampling refines a pixel [RTrace a]: adaptive (a0) splits squares whose
    /// corners differ, semi (a1) gives a differing pixel a full grid, full (a2) every pixel.
    #[arg(long, value_enum, default_value = "adaptive", value_name = "MODE")]
    pub aa_mode: AaModeArg,
    /// Colour-change threshold of supersampling [RTrace A]: corners differ when their RGB
    /// distance exceeds √3·T; negative T compares contrasts; |T| > 0.9 turns supersampling off.
    #[arg(
        long,
        default_value_t = 0.05,
        value_name = "T",
        allow_negative_numbers = true
    )]
    pub aa_threshold: f64,
    /// Jitter every eye ray within its cell [RTrace j1].
    #[arg(long)]
    pub jitter: bool,
    /// Shading model for every surface [RTrace m]: strauss (m1) or phong (m0)
    /// [default: strauss for render, phong for text and sheet].
    #[arg(long, value_enum, value_name = "MODEL")]
    pub shading_model: Option<ModelArg>,
    /// Shading levels: the eye ray's hit plus up to N − 1 bounces [RTrace s].
    #[arg(long, default_value_t = 8, value_name = "N", alias = "max-depth",
          value_parser = clap::value_parser!(u32).range(1..=64))]
    pub shading_levels: u32,
    /// Secondary rays and translucent shadows stop when their weight falls below T [RTrace S].
    #[arg(long, default_value_t = 0.01, value_name = "T")]
    pub shading_threshold: f64,
    /// Shadows through transparent objects [RTrace l]: 0 every object blocks, 1 transparent
    /// objects filter the light, 2 also light refractive surfaces from behind.
    #[arg(long, default_value_t = 0, value_name = "MODE",
          value_parser = clap::value_parser!(u8).range(0..=2))]
    pub light_mode: u8,
    /// Normal orientation [RTrace n]: 0 normals face the ray, 1 only inside objects.
    #[arg(long, default_value_t = 0, value_name = "MODE",
          value_parser = clap::value_parser!(u8).range(0..=1))]
    pub normal_mode: u8,
    /// Normals perturbed by textures also move highlights and mirror rays [RTrace z1].
    #[arg(long)]
    pub texture_normals: bool,
    /// Do not apply the scene's textures [RTrace t0] (they apply by default, from both the
    /// objects list and a Textures section).
    #[arg(long)]
    pub no_textures: bool,
    /// Shading levels below N use distributed ambient light (bundles of diffuse and glossy
    /// rays) instead of the constant ambient term [RTrace d].
    #[arg(long, default_value_t = 0, value_name = "N",
          value_parser = clap::value_parser!(u32).range(0..=64))]
    pub ambient_levels: u32,
    /// Rays of distributed ambient light per hit [RTrace D].
    #[arg(long, default_value_t = 16, value_name = "N",
          value_parser = clap::value_parser!(u32).range(0..=4096))]
    pub ambient_rays: u32,
    /// Lens aperture 0..1, a fraction of the field's size at the focal distance [RTrace P].
    #[arg(long, default_value_t = 0.0, value_name = "P")]
    pub aperture: f64,
    /// Focal distance, world units; replaces the eye–look distance in the fall-off
    /// [RTrace F] [default: the eye–look distance].
    #[arg(long, value_name = "F")]
    pub focal_distance: Option<f64>,
    /// Worker threads, 0..=1024 (0 = one per core). The image is identical for any count.
    #[arg(long, default_value_t = 0, value_name = "N",
          value_parser = clap::value_parser!(u16).range(0..=1024))]
    pub threads: u16,
    /// Do not trace shadow rays.
    #[arg(long)]
    pub no_shadows: bool,
    /// Trace every sample of spiral lights (default: 4 probe samples first; when they agree,
    /// fully lit or fully shadowed, the rest are skipped)
    #[arg(long)]
    pub all_light_samples: bool,
    /// No progress bar and no closing statistics line.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `--aa-mode` values.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum AaModeArg {
    /// RTrace a0.
    Adaptive,
    /// RTrace a1.
    Semi,
    /// RTrace a2.
    Full,
}

/// `--shading-model` values.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelArg {
    /// Strauss's model (RTrace m1).
    Strauss,
    /// The Phong-like model (RTrace m0).
    Phong,
}

/// What a subcommand's scenes are shaded with when the flags leave it open.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Defaults {
    /// Supersampling levels.
    pub aa: u32,
    /// Shading model.
    pub model: ShadingModel,
}

impl CommonArgs {
    /// The render options these flags give for a picture size, or what is wrong with them.
    pub(crate) fn render_options(
        &self,
        (width, height): (u32, u32),
        d: Defaults,
    ) -> anyhow::Result<RenderOptions> {
        let finite = |name: &str, v: f64| -> anyhow::Result<f64> {
            anyhow::ensure!(v.is_finite(), "{name} must be a finite number, not {v}");
            Ok(v)
        };
        finite("--aa-threshold", self.aa_threshold)?;
        let st = finite("--shading-threshold", self.shading_threshold)?;
        anyhow::ensure!(
            st >= 0.0,
            "--shading-threshold must be at least 0, not {st}"
        );
        let ap = finite("--aperture", self.aperture)?;
        anyhow::ensure!(
            (0.0..=1.0).contains(&ap),
            "--aperture must be in 0..1, not {ap}"
        );
        if let Some(f) = self.focal_distance {
            anyhow::ensure!(
                f.is_finite() && f > 0.0,
                "--focal-distance must be a positive number, not {f}"
            );
        }
        let mut opts = RenderOptions::new(width, height);
        opts.aa = AaOptions {
            level: self.aa.unwrap_or(d.aa),
            mode: match self.aa_mode {
                AaModeArg::Adaptive => AaMode::Adaptive,
                AaModeArg::Semi => AaMode::Semi,
                AaModeArg::Full => AaMode::Full,
            },
            threshold: self.aa_threshold,
            jitter: self.jitter,
            aperture: ap,
        };
        opts.threads = usize::from(self.threads);
        let t = &mut opts.trace;
        t.shading_levels = self.shading_levels;
        t.shading_threshold = st;
        t.model = match self.shading_model {
            Some(ModelArg::Strauss) => ShadingModel::Strauss,
            Some(ModelArg::Phong) => ShadingModel::Phong,
            None => d.model,
        };
        t.light_mode = match self.light_mode {
            0 => LightMode::Opaque,
            1 => LightMode::Translucent,
            _ => LightMode::Refractive,
        };
        t.normal_mode = if self.normal_mode == 0 {
            NormalMode::FaceRay
        } else {
            NormalMode::InsideOnly
        };
        t.texture_normals = self.texture_normals;
        t.ambient_levels = self.ambient_levels;
        t.ambient_rays = self.ambient_rays;
        t.textures = !self.no_textures;
        t.focal_distance = self.focal_distance;
        t.shadows = !self.no_shadows;
        t.adaptive_area_lights = !self.all_light_samples;
        Ok(opts)
    }
}

/// Renders with a progress bar (stderr, only on a terminal and without --quiet), saves the
/// picture atomically and prints the closing line.
/// `overlay` may draw on the picture before it is saved (sheet labels).
pub(crate) fn trace_and_save(
    world: &World,
    c: &CommonArgs,
    (width, height): (u32, u32),
    defaults: Defaults,
    enc: Encoding,
    output: &Path,
    overlay: impl FnOnce(&mut prismtext_render::Picture),
) -> anyhow::Result<RenderStats> {
    let mut opts = c.render_options((width, height), defaults)?;
    opts.encoding = enc;
    let bar = if c.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(1);
        b.set_style(
            ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} bands, eta {eta}",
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
