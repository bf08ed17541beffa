//! Pixel sampling as RTrace does it (`../shared/spec/rtrace-semantics.md` §2.3–2.7): one eye ray
//! at every corner of the pixel grid, each pixel the mean of its four corners (level 0, the
//! default); with supersampling levels, squares whose corners differ are refined adaptively,
//! semi-adaptively or always. Optional jitter moves each eye ray within its cell.
//!
//! A sample's value depends only on its image position (its seed and jitter are hashes of the
//! position), so every thread computes the same picture.

use crate::camera::{screen_x, screen_y, Camera};
use crate::integrator::{Integrator, TraceState};
use crate::material::Rgb;
use crate::random::{hash64, unit_f64};

/// The most supersampling levels (RTrace's limit).
pub const MAX_LEVEL: u32 = 3;

/// How supersampling refines a pixel (RTrace's `a`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AaMode {
    /// `a0`: squares whose corners differ are split in four, recursively, up to the level.
    #[default]
    Adaptive,
    /// `a1`: a pixel whose corners differ gets a full grid of `2^level × 2^level` interior
    /// samples.
    Semi,
    /// `a2`: every pixel gets the interior grid.
    Full,
}

/// Anti-aliasing settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AaOptions {
    /// Supersampling levels 0..=[`MAX_LEVEL`] (RTrace's `p`); 0 = the mean of the corners.
    pub level: u32,
    /// Refinement scheme (RTrace's `a`).
    pub mode: AaMode,
    /// Colour-change threshold (RTrace's `A`): corners differ when their RGB distance exceeds
    /// `√3·threshold`; a negative threshold compares contrasts; above 0.9 in magnitude,
    /// supersampling is off.
    pub threshold: f64,
    /// Jitter every eye ray within its cell (RTrace's `j`).
    pub jitter: bool,
    /// Lens aperture 0..1 as a fraction of the field's size at the focal distance (RTrace's
    /// `P`); 0 = a pinhole.
    pub aperture: f64,
}

impl Default for AaOptions {
    fn default() -> Self {
        AaOptions {
            level: 0,
            mode: AaMode::Adaptive,
            threshold: 0.05,
            jitter: false,
            aperture: 0.0,
        }
    }
}

/// Whether two colours differ by RTrace's test.
#[inline]
fn differ(a: Rgb, b: Rgb, threshold: f64) -> bool {
    let mut d = a - b;
    if threshold < 0.0 {
        d /= a + b + Rgb::splat(1e-12);
    }
    d.length_squared() > 3.0 * threshold * threshold
}

/// Whether any pair of the four corners differs.
#[inline]
fn corners_differ(c: &[Rgb; 4], threshold: f64) -> bool {
    const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    PAIRS.iter().any(|&(i, j)| differ(c[i], c[j], threshold))
}

/// Traces samples of one tile.
pub(crate) struct TileSampler<'a, 'w> {
    pub cam: &'a Camera,
    pub integrator: &'a Integrator<'w>,
    pub width: u32,
    pub height: u32,
    pub aa: AaOptions,
    /// Focal distance of the lens (world units).
    pub focus: f64,
    /// Some sample takes random numbers: jitter, a lens, or the integrator's
    /// ([`Integrator::uses_seeds`]).
    pub random: bool,
}

impl<'w> TileSampler<'_, 'w> {
    /// The colour of the eye ray through grid point (x, y) (pixels, y down), jittered by up
    /// to `±delta/2` when jitter is on.
    #[inline]
    fn sample(&self, x: f64, y: f64, delta: f64, st: &mut TraceState<'w>) -> Rgb {
        // The position's hash seeds every random choice of the sample (jitter, lens, area-light
        // jitter, distributed ambient rays); a picture without any needs none.
        if !self.random {
            let ray = self.cam.ray(x, y, self.width, self.height);
            return self.integrator.trace_primary(&ray, 0, st);
        }
        let h = hash64(x.to_bits() ^ hash64(y.to_bits()));
        let (jx, jy) = if self.aa.jitter {
            (
                x + (unit_f64(hash64(h ^ 0x6a78)) - 0.5) * delta,
                y + (unit_f64(hash64(h ^ 0x6a79)) - 0.5) * delta,
            )
        } else {
            (x, y)
        };
        let mut ray = self.cam.ray(jx, jy, self.width, self.height);
        if self.aa.aperture > 1e-12 {
            // RTrace's lens point: u uniform, v uniform within the disc's chord at u.
            let u = 2.0 * unit_f64(hash64(h ^ 0x6c65)) - 1.0;
            let v = (1.0 - u * u).sqrt() * (2.0 * unit_f64(hash64(h ^ 0x6c66)) - 1.0);
            ray = self.cam.lens_ray(&ray, u, v, self.aa.aperture, self.focus);
        }
        self.integrator.trace_primary(&ray, h, st)
    }

    /// Renders the pixels `[x0, x1) × [y0, y1)`, row-major (tests; the renderer takes
    /// [`TileSampler::rows`]).
    #[cfg(test)]
    pub fn tile(&self, x0: u32, y0: u32, x1: u32, y1: u32, st: &mut TraceState<'w>) -> Vec<Rgb> {
        let mut out = Vec::with_capacity(((x1 - x0) * (y1 - y0)) as usize);
        self.rows(x0, y0, x1, y1, st, |_, row| out.extend_from_slice(row));
        out
    }

    /// The corner samples of grid row `y`, columns `x0..=x1`, into `row`.
    fn corner_row(
        &self,
        x0: u32,
        x1: u32,
        y: u32,
        sxs: &[f64],
        row: &mut Vec<Rgb>,
        st: &mut TraceState<'w>,
    ) {
        row.clear();
        if self.random {
            for x in x0..=x1 {
                row.push(self.sample(x as f64, y as f64, 1.0, st));
            }
        } else {
            let sy = screen_y(y as f64, self.height);
            for &sx in sxs {
                let ray = self.cam.ray_through(sx, sy);
                row.push(self.integrator.trace_primary(&ray, 0, st));
            }
        }
    }

    /// Renders the pixels `[x0, x1) × [y0, y1)` row by row, giving each finished row to
    /// `emit(row index from y0, pixels)`. Only two rows of corner samples are held at a time.
    pub fn rows(
        &self,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
        st: &mut TraceState<'w>,
        mut emit: impl FnMut(usize, &[Rgb]),
    ) {
        let tw = (x1 - x0) as usize;
        // Screen coordinates once per column: two divisions fewer per ray (the same
        // expressions as `Camera::ray`, so the same rays).
        let sxs: Vec<f64> = if self.random {
            Vec::new()
        } else {
            (x0..=x1).map(|x| screen_x(x as f64, self.width)).collect()
        };
        let level = if self.aa.threshold.abs() > 0.9 {
            0
        } else {
            self.aa.level.min(MAX_LEVEL)
        };
        let mut above = Vec::with_capacity(tw + 1);
        let mut below = Vec::with_capacity(tw + 1);
        let mut out = Vec::with_capacity(tw);
        self.corner_row(x0, x1, y0, &sxs, &mut above, st);
        for (j, y) in (y0..y1).enumerate() {
            self.corner_row(x0, x1, y + 1, &sxs, &mut below, st);
            out.clear();
            for i in 0..tw {
                let c = [above[i], above[i + 1], below[i], below[i + 1]];
                let (x, yf) = ((x0 as usize + i) as f64, y as f64);
                let mean = (c[0] + c[1] + c[2] + c[3]) * 0.25;
                out.push(match (level, self.aa.mode) {
                    (0, _) => mean,
                    (l, AaMode::Adaptive) => self.square(x, yf, 1.0, c, l, st),
                    (l, AaMode::Semi) if corners_differ(&c, self.aa.threshold) => {
                        self.interior(x, yf, c, l, st)
                    }
                    (_, AaMode::Semi) => mean,
                    (l, AaMode::Full) => self.interior(x, yf, c, l, st),
                });
            }
            emit(j, &out);
            std::mem::swap(&mut above, &mut below);
        }
    }

    /// Mean colour of the square at (x, y) (its top-left corner) of side `size` with corner
    /// colours `c` (top-left, top-right, bottom-left, bottom-right), split while its corners
    /// differ and `levels` remain.
    fn square(
        &self,
        x: f64,
        y: f64,
        size: f64,
        c: [Rgb; 4],
        levels: u32,
        st: &mut TraceState<'w>,
    ) -> Rgb {
        if levels == 0 || !corners_differ(&c, self.aa.threshold) {
            return (c[0] + c[1] + c[2] + c[3]) * 0.25;
        }
        let h = size * 0.5;
        let top = self.sample(x + h, y, h, st);
        let left = self.sample(x, y + h, h, st);
        let mid = self.sample(x + h, y + h, h, st);
        let right = self.sample(x + size, y + h, h, st);
        let bottom = self.sample(x + h, y + size, h, st);
        let l = levels - 1;
        (self.square(x, y, h, [c[0], top, left, mid], l, st)
            + self.square(x + h, y, h, [top, c[1], mid, right], l, st)
            + self.square(x, y + h, h, [left, mid, c[2], bottom], l, st)
            + self.square(x + h, y + h, h, [mid, right, bottom, c[3]], l, st))
            * 0.25
    }

    /// The pixel at (x, y) as the mean of its four corners and a `2^levels`-square grid of
    /// interior samples at the cells' centres.
    fn interior(&self, x: f64, y: f64, c: [Rgb; 4], levels: u32, st: &mut TraceState<'w>) -> Rgb {
        let div = 1u32 << levels;
        let step = 1.0 / f64::from(div);
        let mut sum = c[0] + c[1] + c[2] + c[3];
        for i in 0..div {
            for j in 0..div {
                let sx = x + (f64::from(i) + 0.5) * step;
                let sy = y + (f64::from(j) + 0.5) * step;
                sum += self.sample(sx, sy, 0.5 * step, st);
            }
        }
        sum / f64::from(div * div + 4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accel::Bvh;
    use crate::integrator::TraceOptions;
    use crate::light::Falloff;
    use crate::material::{Material, Surface};
    use crate::shape::{MaterialId, Polygon, Shape};
    use crate::texture::TextureTables;
    use crate::World;
    use glam::DVec3;

    /// A white diffuse floor (y = 0) under a wide emitting ceiling (y = 1), seen from between
    /// them, with no lights: with distributed ambient (`d1`) each floor point is the mean of
    /// its diffuse rays' cos θ (the ceiling's emission C·(−V·N)), whose expectation over the
    /// cosine distribution is ∫cos θ · 2 cos θ sin θ dθ = 2/3.
    fn ambient_world() -> World {
        let quad = |y: f64, r: f64, m: u32| -> Box<dyn Shape> {
            Box::new(
                Polygon::new(
                    &[
                        DVec3::new(-r, y, -r),
                        DVec3::new(-r, y, r),
                        DVec3::new(r, y, r),
                        DVec3::new(r, y, -r),
                    ],
                    MaterialId(m),
                )
                .expect("quad"),
            )
        };
        let white = Surface::type1(Rgb::ONE, Rgb::ONE, Rgb::ZERO, 3.0, 0.0, Rgb::ZERO);
        let mut glow = white;
        glow.emitter = true;
        World {
            camera: Camera::new(DVec3::new(0.0, 0.5, 0.0), DVec3::ZERO, DVec3::Z, 20.0, 20.0)
                .expect("camera"),
            background: Rgb::ZERO,
            ambient: Rgb::ZERO,
            lights: Vec::new(),
            materials: vec![Material::plain(white, 1.0), Material::plain(glow, 1.0)],
            root: Bvh::new(vec![quad(0.0, 20.0, 0), quad(1.0, 1e4, 1)]),
            falloff: Falloff::none(),
            surfaces: Vec::new(),
            texture_tables: TextureTables::rtrace(0),
        }
    }

    /// Every eye sample draws its own distributed-ambient rays (its seed is its image
    /// position's hash, also without area lights): pixels scatter about the expectation 2/3
    /// instead of all repeating one set of directions, and their mean converges to it.
    #[test]
    fn distributed_ambient_rays_differ_per_sample() {
        let world = ambient_world();
        let opts = TraceOptions {
            ambient_levels: 1,
            ambient_rays: 16,
            ..Default::default()
        };
        let integrator = Integrator::new(&world, opts, 1.0);
        let sampler = TileSampler {
            cam: &world.camera,
            integrator: &integrator,
            width: 16,
            height: 16,
            aa: AaOptions::default(),
            focus: 0.5,
            random: integrator.uses_seeds(),
        };
        assert!(
            integrator.uses_seeds(),
            "distributed ambient takes random numbers"
        );
        let mut st = TraceState::new(&world);
        let px = sampler.tile(0, 0, 16, 16, &mut st);
        let vals: Vec<f64> = px.iter().map(|c| c.x).collect();
        let n = vals.len() as f64;
        let mean = vals.iter().sum::<f64>() / n;
        let sd = (vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
        // 289 corner samples of 16 rays, each ray's cos θ with variance 1/2 − 4/9 = 1/18: the
        // mean's standard error is about 0.0035, a pixel's spread about 0.03.
        assert!((mean - 2.0 / 3.0).abs() < 0.02, "mean {mean}");
        assert!(
            sd > 0.01,
            "pixels do not scatter (sd {sd}): one seed for every sample?"
        );
        assert!(px.iter().all(|c| c.x == c.y && c.y == c.z));
    }

    /// RTrace's test: a Euclidean RGB distance above √3·A (spec §2.7).
    #[test]
    fn colour_change_test() {
        let a = Rgb::splat(0.5);
        // Distance 0.086 < √3 · 0.05 = 0.0866: no split.
        assert!(!differ(a, a + Rgb::new(0.086, 0.0, 0.0), 0.05));
        assert!(differ(a, a + Rgb::new(0.087, 0.0, 0.0), 0.05));
        // Spread over the channels, 0.05 each is exactly the threshold: no split.
        assert!(!differ(a, a + Rgb::splat(0.0499), 0.05));
        let c = [a, a, a, a + Rgb::new(0.0, 0.2, 0.0)];
        assert!(corners_differ(&c, 0.05));
        assert!(!corners_differ(&[a; 4], 0.05));
    }
}
