//! Pixel sampling: one ray through each pixel centre, or adaptive supersampling (RTrace's
//! default scheme): the pixel's four corners are traced (shared with the neighbours), and a
//! square whose corners differ by more than a threshold is split in four, recursively, up to a
//! depth; the pixel is the area-weighted mean of its squares.

use crate::camera::{screen_x, screen_y, Camera};
use crate::geometry::Ray;
use crate::integrator::{Integrator, TraceState};
use crate::material::Rgb;
use crate::random::hash64;

/// Anti-aliasing settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AaOptions {
    /// 0: one sample per pixel at its centre. n > 0: adaptive, splitting up to n times.
    pub level: u32,
    /// Largest per-channel difference between corners that does not cause a split.
    pub threshold: f64,
}

impl Default for AaOptions {
    fn default() -> Self {
        AaOptions {
            level: 2,
            threshold: 0.05,
        }
    }
}

/// Traces samples of one tile.
pub(crate) struct TileSampler<'a, 'w> {
    pub cam: &'a Camera,
    pub integrator: &'a Integrator<'w>,
    pub width: u32,
    pub height: u32,
    pub aa: AaOptions,
}

impl<'w> TileSampler<'_, 'w> {
    /// The colour at image point (x, y) (pixels, y down). The sample's seed depends only on the
    /// point, so every thread computes the same value.
    #[inline]
    fn sample(&self, x: f64, y: f64, stats: &mut TraceState<'w>) -> Rgb {
        let ray = self.cam.ray(x, y, self.width, self.height);
        self.sample_ray(&ray, x, y, stats)
    }

    /// [`TileSampler::sample`] with the camera ray through (x, y) given.
    #[inline]
    fn sample_ray(&self, ray: &Ray, x: f64, y: f64, stats: &mut TraceState<'w>) -> Rgb {
        // Seeds only drive the jitter of area lights: without one, no hashing per sample.
        let seed = if self.integrator.uses_seeds() {
            hash64(x.to_bits() ^ hash64(y.to_bits()))
        } else {
            0
        };
        self.integrator.trace_primary(ray, seed, stats)
    }

    /// Renders the pixels `[x0, x1) × [y0, y1)`, row-major.
    pub fn tile(&self, x0: u32, y0: u32, x1: u32, y1: u32, stats: &mut TraceState<'w>) -> Vec<Rgb> {
        let (tw, th) = ((x1 - x0) as usize, (y1 - y0) as usize);
        let mut out = Vec::with_capacity(tw * th);
        if self.aa.level == 0 {
            // Screen coordinates once per column and row: two divisions fewer per ray (the
            // same expressions, so the same rays).
            let sxs: Vec<f64> = (x0..x1)
                .map(|x| screen_x(x as f64 + 0.5, self.width))
                .collect();
            for y in y0..y1 {
                let fy = y as f64 + 0.5;
                let sy = screen_y(fy, self.height);
                for (x, &sx) in (x0..x1).zip(&sxs) {
                    let ray = self.cam.ray_through(sx, sy);
                    out.push(self.sample_ray(&ray, x as f64 + 0.5, fy, stats));
                }
            }
            return out;
        }
        // Corner grid of the tile.
        let gw = tw + 1;
        let mut corners = Vec::with_capacity(gw * (th + 1));
        for y in y0..=y1 {
            for x in x0..=x1 {
                corners.push(self.sample(x as f64, y as f64, stats));
            }
        }
        for j in 0..th {
            for i in 0..tw {
                let c = [
                    corners[j * gw + i],
                    corners[j * gw + i + 1],
                    corners[(j + 1) * gw + i],
                    corners[(j + 1) * gw + i + 1],
                ];
                let (x, y) = ((x0 as usize + i) as f64, (y0 as usize + j) as f64);
                out.push(self.square(x, y, 1.0, c, self.aa.level, stats));
            }
        }
        out
    }

    /// Mean colour of the square at (x, y) of side `size` with corner colours `c`
    /// (top-left, top-right, bottom-left, bottom-right).
    fn square(
        &self,
        x: f64,
        y: f64,
        size: f64,
        c: [Rgb; 4],
        levels: u32,
        stats: &mut TraceState<'w>,
    ) -> Rgb {
        let lo = c[0].min(c[1]).min(c[2]).min(c[3]);
        let hi = c[0].max(c[1]).max(c[2]).max(c[3]);
        if levels == 0 || (hi - lo).max_element() <= self.aa.threshold {
            return (c[0] + c[1] + c[2] + c[3]) * 0.25;
        }
        let h = size * 0.5;
        let top = self.sample(x + h, y, stats);
        let left = self.sample(x, y + h, stats);
        let mid = self.sample(x + h, y + h, stats);
        let right = self.sample(x + size, y + h, stats);
        let bottom = self.sample(x + h, y + size, stats);
        let l = levels - 1;
        (self.square(x, y, h, [c[0], top, left, mid], l, stats)
            + self.square(x + h, y, h, [top, c[1], mid, right], l, stats)
            + self.square(x, y + h, h, [left, mid, c[2], bottom], l, stats)
            + self.square(x + h, y + h, h, [mid, right, bottom, c[3]], l, stats))
            * 0.25
    }
}
