//! Generates `.ppe` encodings: fixed PostScript and Windows tables, a Type 1 font's built-in
//! encoding, and the Unicode map of a font.
//!
//! Codes are bytes for the byte encodings (`ascii`, `latin1`, `cp1252`, `standard`,
//! `isolatin1`, `builtin`) and Unicode scalar values for `unicode` (`latin1` is both).

mod tables;

use std::collections::HashMap;
use std::str::FromStr;

use prismtext_ppf::{Encoding, EncodingEntry, Font};
use skrifa::raw::ps::PredefinedEncoding;

use crate::{ConvertOptions, Error};

/// Which encoding to generate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum EncodingKind {
    /// Codes 33..=126 with the names of the original RTrace `ascii.ppe` (PostScript
    /// ISOLatin1Encoding's: `quoteright` at 39, `minus` at 45, `quoteleft` at 96).
    Ascii,
    /// ISO 8859-1: codes 32..=126 and 160..=255, each its own Unicode code point.
    Latin1,
    /// Windows code page 1252: bytes 32..=255 except the five undefined ones.
    Cp1252,
    /// PostScript StandardEncoding.
    Standard,
    /// PostScript ISOLatin1Encoding (PLRM, appendix E).
    IsoLatin1,
    /// A font's own encoding: a Type 1 font's `Encoding`, or a symbol TrueType font's (3,0)
    /// cmap. Needs the source font.
    Builtin,
    /// Every code point of a font's Unicode map, codes above 255 included. Needs a font.
    Unicode,
}

impl EncodingKind {
    /// All kinds, in documentation order.
    pub const ALL: [EncodingKind; 7] = [
        EncodingKind::Ascii,
        EncodingKind::Latin1,
        EncodingKind::Cp1252,
        EncodingKind::Standard,
        EncodingKind::IsoLatin1,
        EncodingKind::Builtin,
        EncodingKind::Unicode,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            EncodingKind::Ascii => "ascii",
            EncodingKind::Latin1 => "latin1",
            EncodingKind::Cp1252 => "cp1252",
            EncodingKind::Standard => "standard",
            EncodingKind::IsoLatin1 => "isolatin1",
            EncodingKind::Builtin => "builtin",
            EncodingKind::Unicode => "unicode",
        }
    }
}

impl FromStr for EncodingKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        EncodingKind::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| {
                let names: Vec<&str> = EncodingKind::ALL.iter().map(|k| k.name()).collect();
                Error::Encoding(format!(
                    "unknown encoding '{s}'; expected one of {}",
                    names.join(", ")
                ))
            })
    }
}

/// The font an encoding is generated for.
#[derive(Clone, Copy, Debug)]
pub enum EncodingFont<'a> {
    /// A prism font (a `.ppf` already converted).
    Ppf(&'a Font),
    /// A source font file's bytes (TrueType, OpenType, Type 1), converted in memory.
    Source(&'a [u8], &'a ConvertOptions),
}

/// What [`generate`] did.
#[derive(Clone, Debug, Default, PartialEq)]
#[non_exhaustive]
pub struct EncodingReport {
    /// Entries written.
    pub entries: usize,
    /// Codes left out because the font lacks their glyph: (code, name or `U+XXXX`).
    pub left_out: Vec<(u32, String)>,
}

/// What a code stands for before a font is consulted.
enum Want {
    Name(String),
    Char(u32),
}

fn standard(code: u8) -> Option<String> {
    let n = PredefinedEncoding::Standard.name(code);
    (!n.is_empty() && n != ".notdef").then(|| n.to_string())
}

fn iso_latin1(code: u8) -> Option<String> {
    match code {
        0x2D => Some("minus".into()),
        0x20..=0x7E => standard(code),
        0x90..=0xFF => tables::ISO_LATIN1_HIGH[usize::from(code - 0x90)].map(str::to_string),
        _ => None,
    }
}

fn wants(kind: EncodingKind) -> Vec<(u32, Want)> {
    let bytes = 0u8..=255;
    match kind {
        EncodingKind::Ascii => (33u8..=126)
            .filter_map(|c| iso_latin1(c).map(|n| (u32::from(c), Want::Name(n))))
            .collect(),
        EncodingKind::Standard => bytes
            .filter_map(|c| standard(c).map(|n| (u32::from(c), Want::Name(n))))
            .collect(),
        EncodingKind::IsoLatin1 => bytes
            .filter_map(|c| iso_latin1(c).map(|n| (u32::from(c), Want::Name(n))))
            .collect(),
        EncodingKind::Latin1 => (32u32..=126)
            .chain(160..=255)
            .map(|c| (c, Want::Char(c)))
            .collect(),
        EncodingKind::Cp1252 => (32u32..=255)
            .filter_map(|c| {
                let cp = match c {
                    0x80..=0x9F => tables::CP1252_HIGH[(c - 0x80) as usize]?,
                    0x7F => return None,
                    _ => c,
                };
                Some((c, Want::Char(cp)))
            })
            .collect(),
        EncodingKind::Builtin | EncodingKind::Unicode => Vec::new(),
    }
}

fn fallback_name(cp: u32) -> String {
    crate::names::agl_name(cp).unwrap_or_else(|| crate::names::uni_name(cp))
}

/// Generates an encoding. With a font, codes whose glyph the font lacks are left out and
/// reported; characters are looked up through the font's Unicode values (the `unicode`
/// extension) when it has them, else by their Adobe Glyph List name.
pub fn generate(
    kind: EncodingKind,
    font: Option<EncodingFont<'_>>,
) -> Result<(Encoding, EncodingReport), Error> {
    if kind == EncodingKind::Builtin {
        return builtin(font);
    }
    let converted;
    let ppf: Option<&Font> = match font {
        None => None,
        Some(EncodingFont::Ppf(f)) => Some(f),
        Some(EncodingFont::Source(bytes, opts)) => {
            converted = crate::convert(bytes, opts)?.font;
            Some(&converted)
        }
    };
    let mut report = EncodingReport::default();
    let mut entries = Vec::new();
    if kind == EncodingKind::Unicode {
        let f = ppf.ok_or_else(|| {
            Error::Encoding(
                "'unicode' needs a font (--font): it lists the font's code points".into(),
            )
        })?;
        let mut seen = std::collections::HashSet::new();
        let mut all: Vec<(u32, &str)> = Vec::new();
        for g in &f.glyphs {
            for &u in &g.unicodes {
                if seen.insert(u) {
                    all.push((u, &g.name));
                }
            }
        }
        if all.is_empty() {
            return Err(Error::Encoding(
                "the font declares no Unicode values (a legacy font?); use ascii or latin1".into(),
            ));
        }
        all.sort_by_key(|&(u, _)| u);
        entries = all
            .into_iter()
            .map(|(code, name)| EncodingEntry {
                code,
                name: name.to_string(),
            })
            .collect();
    } else {
        let by_char: HashMap<u32, &str> = ppf
            .map(|f| {
                let mut m = HashMap::new();
                for g in &f.glyphs {
                    for &u in &g.unicodes {
                        m.entry(u).or_insert(g.name.as_str());
                    }
                }
                m
            })
            .unwrap_or_default();
        for (code, want) in wants(kind) {
            let name = match (&want, ppf) {
                (Want::Name(n), None) => Some(n.clone()),
                (Want::Name(n), Some(f)) => f.glyph(n).map(|_| n.clone()),
                (Want::Char(cp), None) => Some(fallback_name(*cp)),
                (Want::Char(cp), Some(f)) => {
                    if by_char.is_empty() {
                        let n = fallback_name(*cp);
                        f.glyph(&n).map(|_| n)
                    } else {
                        by_char.get(cp).map(|s| s.to_string())
                    }
                }
            };
            match name {
                Some(name) => entries.push(EncodingEntry { code, name }),
                None => report.left_out.push((
                    code,
                    match want {
                        Want::Name(n) => n,
                        Want::Char(cp) => format!("U+{cp:04X}"),
                    },
                )),
            }
        }
    }
    report.entries = entries.len();
    Ok((Encoding { entries }, report))
}

fn builtin(font: Option<EncodingFont<'_>>) -> Result<(Encoding, EncodingReport), Error> {
    let Some(EncodingFont::Source(bytes, opts)) = font else {
        return Err(Error::Encoding(
            "'builtin' needs the source font (--font FONT.pfb/.t1/.ttf), not a .ppf".into(),
        ));
    };
    let src = crate::open(bytes, opts)?;
    let table = src.builtin_encoding().ok_or_else(|| {
        Error::Encoding(
            "the font has no built-in encoding (only Type 1 fonts and symbol TrueType fonts do); use 'unicode'"
                .into(),
        )
    })?;
    // The names the converter gives these glyphs, so the encoding matches its output.
    let cat = crate::build::catalog(src.as_ref());
    let entries: Vec<EncodingEntry> = table
        .into_iter()
        .filter_map(|(code, gid)| {
            cat.names.get(gid as usize).map(|n| EncodingEntry {
                code,
                name: n.clone(),
            })
        })
        .collect();
    let report = EncodingReport {
        entries: entries.len(),
        left_out: Vec::new(),
    };
    Ok((Encoding { entries }, report))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_tables() {
        let (ascii, _) = generate(EncodingKind::Ascii, None).unwrap();
        assert_eq!(ascii.entries.len(), 94);
        assert_eq!(ascii.name_for(39), Some("quoteright"));
        assert_eq!(ascii.name_for(45), Some("minus"));
        assert_eq!(ascii.name_for(96), Some("quoteleft"));
        assert_eq!(ascii.name_for(65), Some("A"));
        let (std, _) = generate(EncodingKind::Standard, None).unwrap();
        assert_eq!(std.name_for(45), Some("hyphen"));
        assert_eq!(std.name_for(0xA1), Some("exclamdown"));
        assert_eq!(std.name_for(0xE1), Some("AE"));
        assert_eq!(std.entries.len(), 149);
        let (iso, _) = generate(EncodingKind::IsoLatin1, None).unwrap();
        assert_eq!(iso.name_for(0xAD), Some("hyphen"));
        assert_eq!(iso.name_for(0x90), Some("dotlessi"));
        assert_eq!(iso.name_for(0xFF), Some("ydieresis"));
        let (l1, _) = generate(EncodingKind::Latin1, None).unwrap();
        assert_eq!(l1.entries.len(), 95 + 96);
        assert_eq!(l1.name_for(0xE9), Some("eacute"));
        let (w, _) = generate(EncodingKind::Cp1252, None).unwrap();
        assert_eq!(w.name_for(0x80), Some("Euro"));
        assert_eq!(w.name_for(0x81), None);
        assert_eq!(w.entries.len(), 224 - 1 - 5);
        assert!(generate(EncodingKind::Unicode, None).is_err());
        assert!(generate(EncodingKind::Builtin, None).is_err());
        assert!("nope".parse::<EncodingKind>().is_err());
        assert_eq!(
            "CP1252".parse::<EncodingKind>().unwrap(),
            EncodingKind::Cp1252
        );
    }
}
