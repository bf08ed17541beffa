//! Adobe Font Metrics (`.afm`): the line metrics and the `KPX` pair kerning of a Type 1 font.
//!
//! Only what the converter uses is read: `FamilyName`, `Weight`, `Ascender`, `Descender`, and
//! the `KPX a b dx` (and `KP a b dx dy`, of which dx) lines of the `StartKernPairs` sections.
//! Other keys are ignored, as the AFM specification asks of readers.

use std::collections::HashMap;

use crate::source::RawKerning;
use crate::Error;

/// The parts of an AFM file the converter uses; numbers in font units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Afm {
    /// `FamilyName`.
    pub family: Option<String>,
    /// `Weight`.
    pub weight: Option<String>,
    /// `Ascender`.
    pub ascender: Option<f64>,
    /// `Descender`.
    pub descender: Option<f64>,
    /// `KPX` pairs: left name, right name, x adjustment.
    pub pairs: Vec<(String, String, f64)>,
}

fn number(s: Option<&str>, line: usize, what: &str) -> Result<f64, Error> {
    s.and_then(|t| t.parse::<f64>().ok())
        .filter(|v| v.is_finite())
        .ok_or_else(|| Error::Afm {
            line,
            detail: format!("expected a number for {what}"),
        })
}

/// Parses AFM text (any bytes: non-UTF-8 is replaced; AFM is ASCII).
pub fn parse_afm(bytes: &[u8]) -> Result<Afm, Error> {
    let text = String::from_utf8_lossy(bytes);
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
    match lines.next() {
        Some((_, l)) if l.trim_start().starts_with("StartFontMetrics") => {}
        _ => {
            return Err(Error::Afm {
                line: 1,
                detail: "not an AFM file: it must start with 'StartFontMetrics'".into(),
            })
        }
    }
    let mut afm = Afm::default();
    let mut in_kern = false;
    for (n, line) in lines {
        let mut words = line.split_whitespace();
        let Some(key) = words.next() else { continue };
        let rest = || line.trim_start()[key.len()..].trim().to_string();
        match key {
            "FamilyName" => afm.family = Some(rest()),
            "Weight" => afm.weight = Some(rest()),
            "Ascender" => afm.ascender = Some(number(words.next(), n, "Ascender")?),
            "Descender" => afm.descender = Some(number(words.next(), n, "Descender")?),
            "StartKernPairs" | "StartKernPairs0" => in_kern = true,
            "EndKernPairs" => in_kern = false,
            "KPX" | "KP" if in_kern => {
                let (Some(a), Some(b)) = (words.next(), words.next()) else {
                    return Err(Error::Afm {
                        line: n,
                        detail: format!("{key} needs two glyph names and a value"),
                    });
                };
                let v = number(words.next(), n, key)?;
                afm.pairs.push((a.to_string(), b.to_string(), v));
            }
            _ => {}
        }
    }
    Ok(afm)
}

/// Resolves AFM pairs to glyph ids; pairs naming glyphs the font lacks are counted in a note.
pub(crate) fn pairs_to_gids(afm: &Afm, index: &HashMap<&str, u32>, wanted: &[bool]) -> RawKerning {
    let is_wanted = |g: u32| wanted.get(g as usize).copied().unwrap_or(false);
    let mut unknown = 0;
    let mut pairs = Vec::new();
    let mut seen = std::collections::HashSet::new();
    for (a, b, v) in &afm.pairs {
        let (Some(&l), Some(&r)) = (index.get(a.as_str()), index.get(b.as_str())) else {
            unknown += 1;
            continue;
        };
        // AFM readers take the first of repeated pairs.
        if is_wanted(l) && is_wanted(r) && *v != 0.0 && seen.insert((l, r)) {
            pairs.push((l, r, *v));
        }
    }
    let mut notes = Vec::new();
    if unknown > 0 {
        notes.push(format!(
            "{unknown} AFM kerning pair(s) name glyphs the font lacks; ignored"
        ));
    }
    RawKerning {
        from: Some("AFM KPX"),
        pairs,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_metrics_and_pairs() {
        let afm = parse_afm(
            b"StartFontMetrics 4.1\nFamilyName Nimbus Sans\nAscender 729\nDescender -218\n\
              StartKernPairs 2\nKPX A V -70\nKP T o -50 0\nEndKernPairs\nKPX x y 5\n",
        )
        .unwrap();
        assert_eq!(afm.family.as_deref(), Some("Nimbus Sans"));
        assert_eq!(afm.ascender, Some(729.0));
        assert_eq!(afm.descender, Some(-218.0));
        assert_eq!(
            afm.pairs,
            vec![
                ("A".into(), "V".into(), -70.0),
                ("T".into(), "o".into(), -50.0)
            ]
        );
    }

    #[test]
    fn bad_lines_are_errors_with_line_numbers() {
        let e = parse_afm(b"StartFontMetrics 2\nStartKernPairs 1\nKPX A\n").unwrap_err();
        assert!(matches!(e, Error::Afm { line: 3, .. }), "{e}");
        assert!(parse_afm(b"hello").is_err());
        assert!(parse_afm(b"").is_err());
    }
}
