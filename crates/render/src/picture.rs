//! The rendered picture and its encoding to PNG or PPM, written atomically.

use std::path::Path;

use crate::error::RenderError;
use crate::material::Rgb;

/// How computed colours become 8-bit values.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Encoding {
    /// Computed values written directly (no transfer curve), as RTrace does, so an RTrace scene
    /// looks as its author tuned it: `min(255, round(256 v))`, RTrace's own quantisation (its
    /// pictures show the background 0.196 0.6 0.8 as 50 154 205).
    #[default]
    Direct,
    /// Linear values encoded with the sRGB transfer curve (linear workflow).
    Srgb,
}

/// A picture of linear (computed) colours, row-major, top row first, stored as f32 (plenty for
/// 8-bit output, half the memory of f64).
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    width: u32,
    height: u32,
    pixels: Vec<[f32; 3]>,
}

/// An f32 pixel from a colour.
#[inline]
pub fn to_pixel(c: Rgb) -> [f32; 3] {
    [c.x as f32, c.y as f32, c.z as f32]
}

impl Picture {
    /// A black picture.
    pub fn new(width: u32, height: u32) -> Self {
        Picture {
            width,
            height,
            pixels: vec![[0.0; 3]; width as usize * height as usize],
        }
    }

    /// Width, pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height, pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The colour at (x, y).
    pub fn get(&self, x: u32, y: u32) -> Rgb {
        let p = self.pixels[y as usize * self.width as usize + x as usize];
        Rgb::new(p[0] as f64, p[1] as f64, p[2] as f64)
    }

    /// Sets the colour at (x, y).
    pub fn set(&mut self, x: u32, y: u32, c: Rgb) {
        self.pixels[y as usize * self.width as usize + x as usize] = to_pixel(c);
    }

    /// All pixels, row-major.
    pub fn pixels(&self) -> &[[f32; 3]] {
        &self.pixels
    }

    /// All pixels, row-major, for writing.
    pub fn pixels_mut(&mut self) -> &mut [[f32; 3]] {
        &mut self.pixels
    }

    /// 8-bit RGB bytes, row-major.
    pub fn to_rgb8(&self, enc: Encoding) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() * 3);
        match enc {
            // Round half up of `256 v`, clamped, exactly, in f32 lanes and without a
            // conversion instruction (a saturating cast is scalar code): `max` sends NaN to 0;
            // adding 2^23 to x in [0, 255] rounds it to the nearest integer, ties to even, whose
            // value is then the low bits of the sum; `x - r` is exact and is 0.5 exactly at the
            // ties that went down. The loop vectorises (11 instructions per value in f64
            // before, 13 as a saturating cast).
            Encoding::Direct => {
                out.resize(self.pixels.len() * 3, 0);
                for (o, &v) in out.iter_mut().zip(self.pixels.as_flattened()) {
                    // (Not `clamp`: it keeps NaN.)
                    #[allow(clippy::manual_clamp)]
                    let x = (v * 256.0).max(0.0).min(255.0);
                    let y = x + 8_388_608.0;
                    let r = y - 8_388_608.0;
                    *o = (y.to_bits() as u8).wrapping_add(u8::from(x - r == 0.5));
                }
            }
            Encoding::Srgb => out.extend(self.pixels.iter().flatten().map(|&v| {
                let v = f64::from(v);
                let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
                (srgb_encode(v) * 255.0 + 0.5) as u8
            })),
        }
        out
    }

    /// Encodes as PNG.
    pub fn to_png(&self, enc: Encoding) -> Result<Vec<u8>, String> {
        let mut buf = Vec::new();
        // Fast deflate with the Paeth filter on every row: on the 1920x1080 benchmark picture
        // 7.6 ms and 1.08 MB, against 20.7 ms and 1.07 MB for the default per-row adaptive
        // filter choice (and 111 ms, 0.68 MB, for the balanced deflate level).
        let encoder = ::image::codecs::png::PngEncoder::new_with_quality(
            &mut buf,
            ::image::codecs::png::CompressionType::Fast,
            ::image::codecs::png::FilterType::Paeth,
        );
        ::image::ImageEncoder::write_image(
            encoder,
            &self.to_rgb8(enc),
            self.width,
            self.height,
            ::image::ExtendedColorType::Rgb8,
        )
        .map_err(|e| e.to_string())?;
        Ok(buf)
    }

    /// Encodes as binary PPM (P6).
    pub fn to_ppm(&self, enc: Encoding) -> Vec<u8> {
        let mut buf = format!("P6\n{} {}\n255\n", self.width, self.height).into_bytes();
        buf.extend_from_slice(&self.to_rgb8(enc));
        buf
    }

    /// Writes the picture to `path` (format from the extension: `.png` or `.ppm`), through a
    /// temporary file and a rename, so no half-written image is ever left behind.
    pub fn save(&self, path: &Path, enc: Encoding) -> Result<(), RenderError> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        let bytes = match ext.as_str() {
            "png" => self.to_png(enc).map_err(|message| RenderError::Write {
                path: path.to_path_buf(),
                message,
            })?,
            "ppm" => self.to_ppm(enc),
            _ => {
                return Err(RenderError::Format {
                    path: path.to_path_buf(),
                })
            }
        };
        prismtext_ppf::save_atomic(path, &bytes).map_err(|e| RenderError::Write {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }
}

/// The sRGB transfer curve (linear → encoded), for values in [0, 1].
pub fn srgb_encode(v: f64) -> f64 {
    if v <= 0.003_130_8 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

/// The inverse sRGB curve (encoded → linear), for values in [0, 1].
pub fn srgb_decode(v: f64) -> f64 {
    if v <= 0.040_45 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips() {
        for i in 0..=100 {
            let v = i as f64 / 100.0;
            assert!((srgb_decode(srgb_encode(v)) - v).abs() < 1e-12);
        }
    }

    #[test]
    fn direct_quantisation_rounds_half_up_at_every_boundary() {
        // Round half up of 256 v, clamped, by integer arithmetic on the exact value.
        let exact = |v: f32| -> u8 {
            if v.is_nan() || v <= 0.0 {
                return 0;
            }
            let x = f64::from(v) * 256.0; // exact
            let f = x.floor();
            (if x - f >= 0.5 { f + 1.0 } else { f }).min(255.0) as u8
        };
        let mut values: Vec<f32> = (0..=1_100_000u32)
            .map(|i| f32::from_bits(i * 1000))
            .filter(|v| *v <= 1.1)
            .collect();
        // Around every rounding boundary (k + 0.5) / 256, a few ulps either side.
        for k in 0..=256 {
            let b = (k as f32 + 0.5) / 256.0;
            for d in -8i32..=8 {
                values.push(f32::from_bits((b.to_bits() as i32 + d) as u32));
            }
        }
        values.extend([f32::NAN, -0.0, -1.0, f32::INFINITY, f32::MIN_POSITIVE]);
        let pic = Picture {
            width: values.len() as u32,
            height: 1,
            pixels: values.iter().map(|&v| [v, v, v]).collect(),
        };
        let bytes = pic.to_rgb8(Encoding::Direct);
        for (i, &v) in values.iter().enumerate() {
            assert_eq!(bytes[3 * i], exact(v), "{v:e}");
        }
    }

    #[test]
    fn ppm_has_header_and_bytes() {
        let mut p = Picture::new(2, 1);
        p.set(1, 0, Rgb::new(1.0, 0.5, 2.0));
        let b = p.to_ppm(Encoding::Direct);
        assert_eq!(&b[..11], b"P6\n2 1\n255\n");
        assert_eq!(&b[11..], &[0, 0, 0, 255, 128, 255]);
        let mut p = Picture::new(1, 1);
        p.set(0, 0, Rgb::new(0.196, 0.6, 0.8));
        assert_eq!(p.to_rgb8(Encoding::Direct), vec![50, 154, 205]);
    }
}
