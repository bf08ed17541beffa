//! What to convert: font in a collection, variation location, glyph selection, renames.

use std::ops::RangeInclusive;
use std::str::FromStr;

use crate::Error;

/// One `axis=value` variation setting, in the axis' user units (e.g. `wght=700`).
#[derive(Clone, Debug, PartialEq)]
pub struct VariationSetting {
    /// Four-letter axis tag, e.g. `wght`.
    pub axis: String,
    /// Axis value in user units.
    pub value: f32,
}

impl FromStr for VariationSetting {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let (axis, value) = s.split_once('=').ok_or_else(|| {
            Error::Variation(format!("'{s}': expected AXIS=VALUE, e.g. wght=700"))
        })?;
        let axis = axis.trim();
        if axis.is_empty() || axis.len() > 4 || !axis.is_ascii() {
            return Err(Error::Variation(format!(
                "'{axis}' is not an axis tag (1 to 4 ASCII characters, e.g. wght)"
            )));
        }
        let value: f32 = value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f32| v.is_finite())
            .ok_or_else(|| Error::Variation(format!("'{s}': the value is not a number")))?;
        Ok(VariationSetting {
            axis: format!("{axis:<4}"),
            value,
        })
    }
}

/// `old=new`: write glyph `old` under the name `new` (e.g. `u1D11E=Clave_sol`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rename {
    /// The glyph's name as the converter would write it.
    pub from: String,
    /// The name to write instead.
    pub to: String,
}

impl FromStr for Rename {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        let (from, to) = s
            .split_once('=')
            .ok_or_else(|| Error::Selection(format!("rename '{s}': expected OLD=NEW")))?;
        let (from, to) = (from.trim(), to.trim());
        if !crate::names::is_valid_name(to) || !crate::names::is_valid_name(from) {
            return Err(Error::Selection(format!(
                "rename '{s}': names must be non-empty, without white space, '/' or '#'"
            )));
        }
        Ok(Rename {
            from: from.into(),
            to: to.into(),
        })
    }
}

/// Which glyphs to write. Empty = every glyph of the font. Otherwise the union of the parts.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Selection {
    /// Characters whose glyphs are wanted (`--chars`).
    pub chars: Vec<char>,
    /// Code point ranges whose glyphs are wanted (`--unicodes`).
    pub unicodes: Vec<RangeInclusive<u32>>,
    /// Glyph names wanted (`--glyphs`): names as the converter writes them, or the font's own.
    pub glyphs: Vec<String>,
}

impl Selection {
    /// Whether nothing is selected explicitly (then everything is converted).
    pub fn is_all(&self) -> bool {
        self.chars.is_empty() && self.unicodes.is_empty() && self.glyphs.is_empty()
    }
}

fn parse_code(s: &str) -> Result<u32, Error> {
    let t = s.trim();
    let hex = t
        .strip_prefix("U+")
        .or_else(|| t.strip_prefix("u+"))
        .or_else(|| t.strip_prefix("0x"))
        .unwrap_or(t);
    u32::from_str_radix(hex, 16)
        .ok()
        .filter(|&v| v <= 0x10FFFF)
        .ok_or_else(|| {
            Error::Selection(format!(
                "'{t}' is not a code point (hexadecimal, e.g. U+0041 or 41)"
            ))
        })
}

/// Parses `U+0020-007E,U+00A0,20AC`: hexadecimal code points and ranges, comma-separated.
pub fn parse_unicode_ranges(s: &str) -> Result<Vec<RangeInclusive<u32>>, Error> {
    let mut out = Vec::new();
    for part in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let r = match part.split_once('-') {
            Some((a, b)) => {
                let (a, b) = (parse_code(a)?, parse_code(b)?);
                if a > b {
                    return Err(Error::Selection(format!("range '{part}' is reversed")));
                }
                a..=b
            }
            None => {
                let a = parse_code(part)?;
                a..=a
            }
        };
        out.push(r);
    }
    if out.is_empty() {
        return Err(Error::Selection("empty --unicodes list".into()));
    }
    Ok(out)
}

/// Everything that steers a conversion. Build it with `ConvertOptions::default()` and set fields.
#[derive(Clone, Debug, Default)]
#[non_exhaustive]
pub struct ConvertOptions {
    /// Font index in a collection (`.ttc`/`.otc`); 0 otherwise.
    pub index: u32,
    /// Variation axis values (variable fonts), applied after `instance`.
    pub variations: Vec<VariationSetting>,
    /// A named instance of a variable font: its subfamily name (e.g. `Bold`) or index.
    pub instance: Option<String>,
    /// AFM bytes supplying kerning and line metrics for a Type 1 font.
    pub afm: Option<Vec<u8>>,
    /// Which glyphs to write.
    pub selection: Selection,
    /// Names to change in the output.
    pub renames: Vec<Rename>,
    /// Leave kerning out.
    pub no_kerning: bool,
    /// The source file's name, recorded in the `source` metadata.
    pub source_name: Option<String>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_settings() {
        let v: VariationSetting = "wght=700".parse().unwrap();
        assert_eq!(v.axis, "wght");
        assert_eq!(v.value, 700.0);
        let v: VariationSetting = "op=12".parse().unwrap();
        assert_eq!(v.axis, "op  ");
        assert!("wght".parse::<VariationSetting>().is_err());
        assert!("wght=x".parse::<VariationSetting>().is_err());
        assert!("toolong=1".parse::<VariationSetting>().is_err());
        let r: Rename = "u1D11E=Clave_sol".parse().unwrap();
        assert_eq!(r.to, "Clave_sol");
        assert!("a=b c".parse::<Rename>().is_err());
        assert_eq!(
            parse_unicode_ranges("U+0020-007E, U+00A0,20ac").unwrap(),
            vec![0x20..=0x7E, 0xA0..=0xA0, 0x20AC..=0x20AC]
        );
        assert!(parse_unicode_ranges("U+7E-20").is_err());
        assert!(parse_unicode_ranges("zz").is_err());
        assert!(parse_unicode_ranges("110000").is_err());
    }
}
