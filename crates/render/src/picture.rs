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

/// A picture as it is written: 8-bit RGB, row-major, top row first, with the encoding that
/// turned computed colours into bytes. Colours are encoded as soon as a tile is traced: a
/// floating-point copy of a 1920x1080 picture would be 25 MB of fresh pages, and on this kind
/// of machine first-touch page faults cost about 15 ms for that much.
#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    width: u32,
    height: u32,
    encoding: Encoding,
    rgb: Vec<u8>,
}

impl Encoding {
    /// The bytes of a computed colour. Values pass through f32 first, as pictures always
    /// have (they were stored so), so that a value rounds to the same byte in every version.
    #[inline]
    pub fn encode(self, c: Rgb) -> [u8; 3] {
        let v = [c.x as f32, c.y as f32, c.z as f32];
        match self {
            Encoding::Direct => v.map(direct_byte),
            Encoding::Srgb => v.map(srgb_byte),
        }
    }

    /// Encodes a row of colours into `out` (3 bytes each).
    #[inline]
    pub fn encode_row(self, colours: &[Rgb], out: &mut [u8]) {
        for (o, &c) in out.chunks_exact_mut(3).zip(colours) {
            o.copy_from_slice(&self.encode(c));
        }
    }

    /// A computed colour that encodes to these bytes (the middle of the range that does, for
    /// drawing over a picture).
    pub fn decode(self, b: [u8; 3]) -> Rgb {
        let d = b.map(|v| match self {
            Encoding::Direct => f64::from(v) / 256.0,
            Encoding::Srgb => srgb_decode(f64::from(v) / 255.0),
        });
        Rgb::new(d[0], d[1], d[2])
    }
}

/// Round half up of `256 v`, clamped to 0..=255, exactly, without a conversion instruction (a
/// saturating cast is a branchy sequence per value): `max` sends NaN to 0; adding 2^23 to x in
/// [0, 255] rounds it to the nearest integer, ties to even, whose value is then the low bits of
/// the sum; `x - r` is exact and is 0.5 exactly at the ties that went down.
#[inline(always)]
fn direct_byte(v: f32) -> u8 {
    // (Not `clamp`: it keeps NaN.)
    #[allow(clippy::manual_clamp)]
    let x = (v * 256.0).max(0.0).min(255.0);
    let y = x + 8_388_608.0;
    let r = y - 8_388_608.0;
    (y.to_bits() as u8).wrapping_add(u8::from(x - r == 0.5))
}

/// A value clamped to [0, 1] (NaN to 0) through the sRGB curve, rounded to 0..=255.
fn srgb_byte(v: f32) -> u8 {
    let v = f64::from(v);
    let v = if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
    (srgb_encode(v) * 255.0 + 0.5) as u8
}

impl Picture {
    /// A black picture.
    pub fn new(width: u32, height: u32, encoding: Encoding) -> Self {
        Picture {
            width,
            height,
            encoding,
            rgb: vec![0; width as usize * height as usize * 3],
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

    /// How colours became bytes.
    pub fn encoding(&self) -> Encoding {
        self.encoding
    }

    /// The bytes at (x, y).
    pub fn get(&self, x: u32, y: u32) -> [u8; 3] {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// A computed colour that gives the bytes at (x, y) (see [`Encoding::decode`]).
    pub fn colour(&self, x: u32, y: u32) -> Rgb {
        self.encoding.decode(self.get(x, y))
    }

    /// Sets the colour at (x, y).
    pub fn set(&mut self, x: u32, y: u32, c: Rgb) {
        let i = 3 * (y as usize * self.width as usize + x as usize);
        self.rgb[i..i + 3].copy_from_slice(&self.encoding.encode(c));
    }

    /// 8-bit RGB bytes, row-major.
    pub fn bytes(&self) -> &[u8] {
        &self.rgb
    }

    /// 8-bit RGB bytes, row-major, for writing.
    pub fn bytes_mut(&mut self) -> &mut [u8] {
        &mut self.rgb
    }

    /// Encodes as PNG.
    pub fn to_png(&self) -> Result<Vec<u8>, ::image::ImageError> {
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
            &self.rgb,
            self.width,
            self.height,
            ::image::ExtendedColorType::Rgb8,
        )?;
        Ok(buf)
    }

    /// Encodes as binary PPM (P6).
    pub fn to_ppm(&self) -> Vec<u8> {
        let mut buf = format!("P6\n{} {}\n255\n", self.width, self.height).into_bytes();
        buf.extend_from_slice(&self.rgb);
        buf
    }

    /// Writes the picture to `path` (format from the extension: `.png` or `.ppm`), through a
    /// temporary file and a rename, so no half-written image is ever left behind.
    pub fn save(&self, path: &Path) -> Result<(), RenderError> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        let bytes = match ext.as_str() {
            "png" => self.to_png().map_err(|source| RenderError::Encode {
                path: path.to_path_buf(),
                source,
            })?,
            "ppm" => self.to_ppm(),
            _ => {
                return Err(RenderError::Format {
                    path: path.to_path_buf(),
                })
            }
        };
        prismtext_ppf::save_atomic(path, &bytes).map_err(|e| RenderError::Write {
            path: path.to_path_buf(),
            source: match e {
                prismtext_ppf::Error::Io { source, .. } => source,
                other => std::io::Error::other(other.to_string()),
            },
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
        let colours: Vec<Rgb> = values.iter().map(|&v| Rgb::splat(f64::from(v))).collect();
        let mut bytes = vec![0; 3 * colours.len()];
        Encoding::Direct.encode_row(&colours, &mut bytes);
        for (i, &v) in values.iter().enumerate() {
            assert_eq!(bytes[3 * i], exact(v), "{v:e}");
            assert_eq!(direct_byte(v), exact(v), "{v:e}");
        }
    }

    #[test]
    fn ppm_has_header_and_bytes() {
        let mut p = Picture::new(2, 1, Encoding::Direct);
        p.set(1, 0, Rgb::new(1.0, 0.5, 2.0));
        let b = p.to_ppm();
        assert_eq!(&b[..11], b"P6\n2 1\n255\n");
        assert_eq!(&b[11..], &[0, 0, 0, 255, 128, 255]);
        let mut p = Picture::new(1, 1, Encoding::Direct);
        p.set(0, 0, Rgb::new(0.196, 0.6, 0.8));
        assert_eq!(p.bytes(), &[50, 154, 205]);
        // Decoding gives a colour that encodes back to the same bytes, in both encodings.
        for enc in [Encoding::Direct, Encoding::Srgb] {
            for v in 0..=255u8 {
                assert_eq!(enc.encode(enc.decode([v, v, v])), [v, v, v], "{enc:?} {v}");
            }
        }
    }
}
