//! Image maps (spec §8.6, kind 18): the picture file RTrace reads pixel bytes from, and the
//! bilinear lookup with RTrace's neighbour rules.
//!
//! Two file formats are accepted, as RTrace writes them: PPM (`P6`, width, height, maxval 255,
//! one whitespace byte, then RGB bytes) and PIC (width and height as 16-bit little-endian
//! numbers, then RGB bytes). RTrace reads image maps in the format of its own output (option
//! `O`) and, for PPM, takes the pixel data to start where it would in RTrace's header for the
//! **output** picture; [`ImageFormat`] selects that behaviour or detection by content.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::DVec3;

use super::error::TextureError;
use super::noise::frac;

/// The byte RTrace gets when it reads past the end of the file (`getc`'s EOF as a byte).
const PAST_END: u8 = 255;

/// How image-map files are read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ImageFormat {
    /// By content: a file starting with `P6` is PPM, anything else PIC; pixel data right after
    /// the file's own header.
    #[default]
    Detect,
    /// As RTrace with PIC output (`O0`, its default): every file is PIC.
    Pic,
    /// As RTrace with PPM output (`O1`) of a `width` × `height` picture: the file must have a
    /// `P6` header, and its pixel data is read from the length of RTrace's own header for the
    /// output picture (`P6\n{width}\n{height}\n255\n`), whatever the file's header length.
    Ppm {
        /// Output picture width.
        width: u32,
        /// Output picture height.
        height: u32,
    },
}

/// A picture's pixel bytes (RGB, rows from the top of the file) and size.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    width: usize,
    height: usize,
    /// Every byte of the file after its header; a lookup may read past the pixels' end.
    data: Arc<[u8]>,
}

impl Image {
    /// Finds `name` next to the scene (`scene_dir`), then in the working directory, and reads it.
    pub fn open(name: &str, scene_dir: &Path, format: ImageFormat) -> Result<Self, TextureError> {
        let beside = scene_dir.join(name);
        let path = if beside.is_file() || !Path::new(name).is_file() {
            beside
        } else {
            PathBuf::from(name)
        };
        let meta = std::fs::metadata(&path).map_err(|source| TextureError::ImageRead {
            path: path.clone(),
            source,
        })?;
        if !meta.is_file() {
            return Err(TextureError::ImageFormat {
                path,
                reason: "not a regular file".into(),
            });
        }
        let bytes = std::fs::read(&path).map_err(|source| TextureError::ImageRead {
            path: path.clone(),
            source,
        })?;
        Image::parse_as(&bytes, format).map_err(|reason| TextureError::ImageFormat { path, reason })
    }

    /// Reads a PPM (`P6`, maxval 255) or PIC picture from its bytes, telling them apart by
    /// content.
    #[cfg(test)]
    pub fn parse(bytes: &[u8]) -> Result<Self, String> {
        Image::parse_as(bytes, ImageFormat::Detect)
    }

    /// Reads a picture from its bytes in `format`.
    pub fn parse_as(bytes: &[u8], format: ImageFormat) -> Result<Self, String> {
        let ppm = match format {
            ImageFormat::Detect => bytes.starts_with(b"P6"),
            ImageFormat::Pic => false,
            ImageFormat::Ppm { .. } => true,
        };
        let (width, height, start) = if ppm {
            let (w, h, start) = ppm_header(bytes)?;
            match format {
                ImageFormat::Ppm { width, height } => {
                    (w, h, format!("P6\n{width}\n{height}\n255\n").len())
                }
                _ => (w, h, start),
            }
        } else {
            if bytes.len() < 4 {
                return Err("the PIC header (4 bytes) is missing".into());
            }
            let w = usize::from(u16::from_le_bytes([bytes[0], bytes[1]]));
            let h = usize::from(u16::from_le_bytes([bytes[2], bytes[3]]));
            (w, h, 4)
        };
        if width < 2 || height < 2 {
            return Err(format!(
                "the picture is {width}x{height}; width and height must be at least 2"
            ));
        }
        Ok(Image {
            width,
            height,
            data: Arc::from(bytes.get(start..).unwrap_or_default()),
        })
    }

    /// Width in pixels.
    #[cfg(test)]
    pub fn width(&self) -> usize {
        self.width
    }

    /// Height in pixels.
    #[cfg(test)]
    pub fn height(&self) -> usize {
        self.height
    }

    /// Byte `i` of the pixel data; past the end of the file, 255.
    fn byte(&self, i: usize) -> u8 {
        self.data.get(i).copied().unwrap_or(PAST_END)
    }

    /// The colour at texture coordinates `(s, t)` (the working point's u and v axes), in the
    /// tiling form: `u = (1 − frac(s))·(w − 1)`, `v = (1 − frac(t))·(h − 1)`; `None` where
    /// RTrace aborts (non-finite coordinates).
    ///
    /// With `(a, b) = (int u, int v)`, `φ = frac(u)`, `ψ = frac(v)`, the colour is
    /// `Σ bytes·weights / 256`: weight `(1−φ)(1−ψ)` for pixel `(a, b)`, `φ(1−ψ)` for the next
    /// pixel **in file order** (the first of the next row at the right edge), and `(1−φ)ψ`,
    /// `φψ` for the same two one row lower (past the end of the file they read 255).
    pub fn sample(&self, s: f64, t: f64) -> Option<DVec3> {
        let u = (1.0 - frac(s)) * (self.width - 1) as f64;
        let v = (1.0 - frac(t)) * (self.height - 1) as f64;
        if !(u >= 0.0 && u < self.width as f64 && v >= 0.0 && v < self.height as f64) {
            return None;
        }
        let (u1, v1) = (frac(u), frac(v));
        let (u0, v0) = (1.0 - u1, 1.0 - v1);
        let (a, b) = (u as usize, v as usize);
        let row = b * self.width + a;
        let below = (b + 1) * self.width + a;
        let mut c = DVec3::ZERO;
        for (k, (start, weight)) in [
            (row * 3, u0 * v0),
            (row * 3 + 3, u1 * v0),
            (below * 3, u0 * v1),
            (below * 3 + 3, u1 * v1),
        ]
        .into_iter()
        .enumerate()
        {
            let px = DVec3::new(
                f64::from(self.byte(start)),
                f64::from(self.byte(start + 1)),
                f64::from(self.byte(start + 2)),
            );
            c = if k == 0 { px * weight } else { c + px * weight };
        }
        Some(c * (1.0 / 256.0))
    }
}

/// Width, height and pixel-data offset of a `P6` header: four whitespace-separated words
/// (`P6`, width, height, `255`) and one whitespace byte.
fn ppm_header(bytes: &[u8]) -> Result<(usize, usize, usize), String> {
    if !bytes.starts_with(b"P6") {
        return Err("not a PPM picture (no P6 header)".into());
    }
    let mut at = 0;
    let mut words = Vec::with_capacity(4);
    while words.len() < 4 {
        while at < bytes.len() && bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        let start = at;
        while at < bytes.len() && !bytes[at].is_ascii_whitespace() {
            at += 1;
        }
        if start == at {
            return Err("the PPM header ends early".into());
        }
        words.push(String::from_utf8_lossy(&bytes[start..at]).into_owned());
    }
    let number = |w: &str, what: &str| {
        w.parse::<usize>()
            .map_err(|_| format!("bad PPM {what} '{w}'"))
    };
    let width = number(&words[1], "width")?;
    let height = number(&words[2], "height")?;
    if words[3] != "255" {
        return Err(format!("the PPM maxval is {}, not 255", words[3]));
    }
    Ok((width, height, (at + 1).min(bytes.len())))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3x2 picture whose pixel k (file order) is (10k, 10k + 1, 10k + 2).
    fn pixels() -> Vec<u8> {
        (0..6u8)
            .flat_map(|k| [10 * k, 10 * k + 1, 10 * k + 2])
            .collect()
    }

    fn ppm() -> Vec<u8> {
        let mut f = b"P6\n3 2\n255\n".to_vec();
        f.extend(pixels());
        f
    }

    fn pic() -> Vec<u8> {
        let mut f = vec![3, 0, 2, 0];
        f.extend(pixels());
        f
    }

    #[test]
    fn both_formats_read_the_same_picture() {
        let a = Image::parse(&ppm()).unwrap();
        let b = Image::parse(&pic()).unwrap();
        assert_eq!(a, b);
        assert_eq!((a.width(), a.height()), (3, 2));
        assert_eq!(&a.data[..], &pixels()[..]);
    }

    #[test]
    fn bad_headers_are_refused() {
        assert!(Image::parse(b"P6\n3 2\n65535\n").is_err());
        assert!(Image::parse(b"P6\n1 2\n255\n\0\0\0\0\0\0").is_err());
        assert!(Image::parse(&[1, 0, 5, 0]).is_err());
        assert!(Image::parse(b"P6 3").is_err());
        assert!(Image::parse(&[3, 0]).is_err());
    }

    fn px(k: usize) -> DVec3 {
        let k = k as f64;
        DVec3::new(10.0 * k, 10.0 * k + 1.0, 10.0 * k + 2.0)
    }

    #[test]
    fn exact_pixel_centres_give_the_pixel_over_256() {
        let img = Image::parse(&pic()).unwrap();
        // frac(s) = 0.5: u = 0.5·2 = 1 (column 1); frac(t) = 0.5: v = 0.5 (between rows).
        // s with frac 0.5 and t = 0.75: v = 0.25·1 = 0.25.
        let c = img.sample(0.5, 0.75).unwrap();
        let want = (px(1) * 0.75 + px(4) * 0.25) / 256.0;
        assert!((c - want).abs().max_element() < 1e-12);
    }

    #[test]
    fn image_runs_backwards_and_wraps_in_file_order() {
        let img = Image::parse(&pic()).unwrap();
        // frac(s) = 0, frac(t) = 0: u = 2, v = 1, the last pixel (5). Its file-order neighbour and
        // the row below are past the end (255) with weight 0.
        assert_eq!(img.sample(0.0, 0.0).unwrap(), px(5) / 256.0);
        // u = 2 (right edge), v = 0.5: the neighbour in file order of pixel 2 is pixel 3 (next
        // row), weight φ = 0; below is pixel 5.
        let c = img.sample(3.0, 0.5).unwrap();
        assert!(
            (c - (px(2) * 0.5 + px(5) * 0.5) / 256.0)
                .abs()
                .max_element()
                < 1e-12
        );
        // u = 1.5 at row 0 (t → 1): pixels 1 and 2 half each, below 4 and 5 at weight 0.
        let t = 1.0 - 1e-9;
        let c = img.sample(0.25, t).unwrap();
        let v1 = frac((1.0 - frac(t)) * 1.0);
        let want = ((px(1) + px(2)) * 0.5 * (1.0 - v1) + (px(4) + px(5)) * 0.5 * v1) / 256.0;
        assert!((c - want).abs().max_element() < 1e-9);
    }

    #[test]
    fn reading_past_the_end_gives_255() {
        // A file one byte short: the last pixel's blue byte is read past the end.
        let mut short = pic();
        short.pop();
        let img = Image::parse(&short).unwrap();
        let c = img.sample(0.0, 0.0).unwrap();
        assert_eq!(c, DVec3::new(50.0, 51.0, 255.0) / 256.0);
    }

    #[test]
    fn rtrace_formats_follow_the_output() {
        // A 3x2 PPM whose header is 2 bytes longer than RTrace's for a 9x9 output: RTrace reads
        // its pixel data from byte 11 ("P6\n9\n9\n255\n"), 2 bytes early.
        let mut f = b"P6\n3\n2\n  255\n".to_vec();
        f.extend(pixels());
        let img = Image::parse_as(
            &f,
            ImageFormat::Ppm {
                width: 9,
                height: 9,
            },
        )
        .unwrap();
        assert_eq!(&img.data[..4], b"5\n\0\x01");
        assert_eq!(
            Image::parse_as(&f, ImageFormat::Detect).unwrap().data[..],
            pixels()[..]
        );
        // The same header length as the output's: the pixels themselves.
        let img = Image::parse_as(
            &ppm(),
            ImageFormat::Ppm {
                width: 3,
                height: 2,
            },
        )
        .unwrap();
        assert_eq!(&img.data[..], &pixels()[..]);
        let mut f = b"P6\n3\n2\n255\n".to_vec();
        f.extend(pixels());
        let img = Image::parse_as(
            &f,
            ImageFormat::Ppm {
                width: 4,
                height: 7,
            },
        )
        .unwrap();
        assert_eq!(&img.data[..], &pixels()[..]);
        // PIC output: a PPM file is read as PIC ("P6" = 13904 wide).
        let img = Image::parse_as(&f, ImageFormat::Pic).unwrap();
        assert_eq!(img.width(), usize::from(u16::from_le_bytes(*b"P6")));
        // PPM output and a PIC file: refused, as RTrace does.
        assert!(Image::parse_as(
            &pic(),
            ImageFormat::Ppm {
                width: 3,
                height: 2
            }
        )
        .is_err());
    }

    #[test]
    fn missing_file_names_the_file() {
        let e = Image::open(
            "no-such-picture.ppm",
            Path::new("/nonexistent-dir"),
            ImageFormat::Detect,
        )
        .unwrap_err();
        assert!(e.to_string().contains("no-such-picture.ppm"), "{e}");
    }
}
