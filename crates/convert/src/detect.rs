//! Format detection from the bytes (never from the file name).

use crate::Error;

/// A font format the converter reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SourceFormat {
    /// A single SFNT font: TrueType (`glyf`) or OpenType (`CFF`/`CFF2`); which outlines it
    /// holds is decided when it is opened.
    Sfnt,
    /// An SFNT collection (`.ttc`/`.otc`) holding this many fonts.
    Collection(u32),
    /// A Type 1 font, ASCII (`.pfa`, `.t1`) or binary segments (`.pfb`).
    Type1,
}

impl SourceFormat {
    /// A short human name of the format.
    pub fn name(self) -> &'static str {
        match self {
            SourceFormat::Sfnt => "SFNT",
            SourceFormat::Collection(_) => "SFNT collection",
            SourceFormat::Type1 => "Type 1",
        }
    }
}

fn starts_type1(d: &[u8]) -> bool {
    d.starts_with(b"%!PS-AdobeFont") || d.starts_with(b"%!FontType1")
}

/// Decides the format of `bytes`, or says what they look like instead.
pub fn detect(bytes: &[u8]) -> Result<SourceFormat, Error> {
    if bytes.is_empty() {
        return Err(Error::Empty);
    }
    let tag = bytes.get(..4);
    match tag {
        Some([0, 1, 0, 0]) | Some(b"OTTO") | Some(b"true") => return Ok(SourceFormat::Sfnt),
        Some(b"ttcf") => {
            let count = bytes
                .get(8..12)
                .map(|b| u32::from_be_bytes([b[0], b[1], b[2], b[3]]))
                .ok_or_else(|| Error::Malformed {
                    format: "SFNT collection",
                    detail: "header is truncated".into(),
                })?;
            // The offset table must fit: guards the parsers against absurd counts.
            if count == 0 || 12 + 4 * u64::from(count) > bytes.len() as u64 {
                return Err(Error::Malformed {
                    format: "SFNT collection",
                    detail: format!("the header lists {count} fonts, which the file cannot hold"),
                });
            }
            return Ok(SourceFormat::Collection(count));
        }
        Some(b"typ1") => {
            return Err(Error::UnknownFormat {
                found: "an old Macintosh 'typ1' SFNT-wrapped Type 1 font".into(),
            })
        }
        Some(b"wOFF") => {
            return Err(Error::UnknownFormat {
                found: "a WOFF web font; decompress it to .ttf/.otf first".into(),
            })
        }
        Some(b"wOF2") => {
            return Err(Error::UnknownFormat {
                found: "a WOFF2 web font; decompress it to .ttf/.otf first".into(),
            })
        }
        _ => {}
    }
    if starts_type1(bytes) {
        return Ok(SourceFormat::Type1);
    }
    // PFB: segment marker 0x80, type 1 (ASCII), 4-byte little-endian length, then the text.
    if bytes.len() >= 6 && bytes[0] == 0x80 && bytes[1] == 1 {
        if starts_type1(&bytes[6..]) {
            return Ok(SourceFormat::Type1);
        }
        return Err(Error::Malformed {
            format: "Type 1",
            detail: "a PFB segment header not followed by '%!PS-AdobeFont' or '%!FontType1'".into(),
        });
    }
    Err(Error::UnknownFormat {
        found: describe(bytes),
    })
}

/// A short description of unknown bytes for the error message.
fn describe(bytes: &[u8]) -> String {
    let text = bytes
        .iter()
        .take(512)
        .all(|&b| b.is_ascii_graphic() || b.is_ascii_whitespace());
    if bytes.starts_with(b"StartFontMetrics") {
        return "an AFM metrics file; convert the .pfa/.pfb it belongs to (give the AFM with --afm)"
            .into();
    }
    if bytes.starts_with(b"%!PS-Adobe-3.0 Resource-CIDFont") {
        return "a CID-keyed Type 1 font, which is not supported".into();
    }
    if bytes.starts_with(b"%!") {
        return "a PostScript file that is not a Type 1 font".into();
    }
    if text {
        let head: String = String::from_utf8_lossy(&bytes[..bytes.len().min(24)])
            .lines()
            .next()
            .unwrap_or("")
            .to_string();
        return format!("text starting with {head:?}");
    }
    let n = bytes.len().min(4);
    let hex: Vec<String> = bytes[..n].iter().map(|b| format!("{b:02x}")).collect();
    format!("binary data starting with bytes {}", hex.join(" "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detects_by_magic() {
        assert_eq!(detect(&[0, 1, 0, 0, 9]).unwrap(), SourceFormat::Sfnt);
        assert_eq!(detect(b"OTTO....").unwrap(), SourceFormat::Sfnt);
        assert_eq!(
            detect(b"ttcf\0\x01\0\0\0\0\0\x02\0\0\0\x14\0\0\0\x20").unwrap(),
            SourceFormat::Collection(2)
        );
        assert_eq!(
            detect(b"%!PS-AdobeFont-1.0: X").unwrap(),
            SourceFormat::Type1
        );
        let mut pfb = vec![0x80, 1, 20, 0, 0, 0];
        pfb.extend_from_slice(b"%!FontType1-1.0: X");
        assert_eq!(detect(&pfb).unwrap(), SourceFormat::Type1);
    }

    #[test]
    fn refuses_others_clearly() {
        assert!(matches!(detect(b""), Err(Error::Empty)));
        assert!(matches!(
            detect(b"ttcf\0\x01\0\0\xff\xff\xff\xff"),
            Err(Error::Malformed { .. })
        ));
        let e = detect(b"hello world").unwrap_err().to_string();
        assert!(e.contains("text starting with \"hello world\""), "{e}");
        let e = detect(b"wOF2abcd").unwrap_err().to_string();
        assert!(e.contains("WOFF2"), "{e}");
        let e = detect(&[0x89, b'P', b'N', b'G']).unwrap_err().to_string();
        assert!(e.contains("89 50 4e 47"), "{e}");
    }
}
