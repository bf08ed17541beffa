//! The driver: splits the image into bands of rows, traces them on a rayon pool, and assembles the
//! picture. The result does not depend on the number of threads (every sample's value depends
//! only on its image position).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::error::RenderError;
use crate::integrator::{Integrator, RayStats, TraceOptions, TraceState};
use crate::picture::{Encoding, Picture};
use crate::sampler::{AaOptions, TileSampler};
use crate::world::World;

/// Everything that controls one rendering.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Anti-aliasing.
    pub aa: AaOptions,
    /// Integrator settings.
    pub trace: TraceOptions,
    /// Worker threads; 0 = one per core.
    pub threads: usize,
    /// Height of the bands of rows traced as one task, pixels (each band is the full width:
    /// the corner rays on a band's last row are traced again by the next band, so taller bands
    /// trace fewer rays twice).
    pub band: u32,
    /// How computed colours become the picture's bytes.
    pub encoding: Encoding,
}

impl RenderOptions {
    /// Defaults for an image size.
    pub fn new(width: u32, height: u32) -> Self {
        RenderOptions {
            width,
            height,
            aa: AaOptions::default(),
            trace: TraceOptions::default(),
            threads: 0,
            band: 64,
            encoding: Encoding::Direct,
        }
    }
}

/// What a rendering did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderStats {
    /// Ray counts.
    pub rays: RayStats,
    /// Wall-clock time of the tracing (scene building excluded).
    pub elapsed: Duration,
    /// Threads used.
    pub threads: usize,
    /// CPU time of the whole process during the tracing (all threads; Linux only).
    pub cpu: Option<Duration>,
}

impl RenderStats {
    /// Rays per second of wall-clock time.
    pub fn rays_per_second(&self) -> f64 {
        self.rays.total() as f64 / self.elapsed.as_secs_f64().max(1e-9)
    }
}

/// The longest side of a picture, pixels.
pub const MAX_IMAGE_SIDE: u32 = 65_535;

/// The most pixels of a picture: 2²⁸ (268 million; 805 MB of 8-bit RGB).
pub const MAX_IMAGE_PIXELS: u64 = 1 << 28;

/// Checks a picture size against [`MAX_IMAGE_SIDE`] and [`MAX_IMAGE_PIXELS`] (callers check it
/// before building a scene; [`render`] checks it again).
pub fn check_image_size(width: u32, height: u32) -> Result<(), RenderError> {
    let ok = (1..=MAX_IMAGE_SIDE).contains(&width)
        && (1..=MAX_IMAGE_SIDE).contains(&height)
        && u64::from(width) * u64::from(height) <= MAX_IMAGE_PIXELS;
    if ok {
        Ok(())
    } else {
        Err(RenderError::ImageSize { width, height })
    }
}

/// Renders a world. `progress(done, total)` is called after each band (from worker threads).
pub fn render(
    world: &World,
    opts: &RenderOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<(Picture, RenderStats), RenderError> {
    check_image_size(opts.width, opts.height)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads)
        .build()
        .map_err(RenderError::Threads)?;
    let threads = pool.current_num_threads();
    let gaze = match opts.trace.focal_distance {
        Some(f) if f > 0.0 => f,
        _ => world.falloff.gaze_distance,
    };
    let pixel_distance = world.camera.pixel_diagonal(gaze, opts.width, opts.height);
    let integrator = Integrator::new(world, opts.trace, pixel_distance);
    let sampler = TileSampler {
        cam: &world.camera,
        integrator: &integrator,
        width: opts.width,
        height: opts.height,
        aa: opts.aa,
        focus: gaze,
        random: opts.aa.jitter || opts.aa.aperture > 1e-12 || integrator.uses_seeds(),
    };
    let bh = opts.band.max(1);
    let total = opts.height.div_ceil(bh) as usize;
    let done = AtomicUsize::new(0);
    let cpu0 = process_cpu_time();
    let start = Instant::now();
    // Each band of rows writes straight into its rows of the picture, encoded: no second copy of
    // the image is ever held.
    let mut pic = Picture::new(opts.width, opts.height, opts.encoding);
    let w = opts.width as usize;
    let rays = pool.install(|| {
        pic.bytes_mut()
            .par_chunks_mut(3 * w * bh as usize)
            .enumerate()
            .map(|(band_index, band)| {
                let y0 = band_index as u32 * bh;
                let y1 = (y0 + bh).min(opts.height);
                let mut st = TraceState::new(world);
                sampler.rows(0, y0, opts.width, y1, &mut st, |row, line| {
                    let at = 3 * row * w;
                    opts.encoding.encode_row(line, &mut band[at..at + 3 * w]);
                });
                progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
                st.stats
            })
            .reduce(RayStats::default, |mut a, b| {
                a.add(&b);
                a
            })
    });
    let elapsed = start.elapsed();
    let cpu = process_cpu_time()
        .zip(cpu0)
        .map(|(b, a)| b.saturating_sub(a));
    Ok((
        pic,
        RenderStats {
            rays,
            elapsed,
            threads,
            cpu,
        },
    ))
}

/// User + system CPU time of this process so far, from `/proc/self/stat` (Linux; `None`
/// elsewhere). Resolution: one clock tick (10 ms).
pub fn process_cpu_time() -> Option<Duration> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15.
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let utime: u64 = f.get(11)?.parse().ok()?;
    let stime: u64 = f.get(12)?.parse().ok()?;
    // The kernel reports USER_HZ ticks, 100 per second on every Linux platform.
    Some(Duration::from_millis((utime + stime) * 10))
}
