//! Glyph names: the font's own where it has them, else Adobe Glyph List names from the Unicode
//! mapping, else `uniXXXX` / `uXXXXX`, else `glyphNNNNN`; always valid `.ppf` names and unique.

use std::collections::HashSet;

use crate::source::Source;

/// The name of the pseudo-glyph of font metadata in `.ppf` files; no glyph may take it.
const RESERVED: &str = ".fontinfo";

/// How the names of a conversion were obtained (counts over all glyphs of the font).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NameStats {
    /// The font's own name, used unchanged.
    pub from_font: usize,
    /// The font's own name with characters a `.ppf` name cannot hold replaced by `_`.
    pub sanitized: usize,
    /// Adobe Glyph List name of the glyph's first code point (the font had no name).
    pub agl: usize,
    /// `uniXXXX` / `uXXXXX` from the glyph's first code point (no name, no AGL name).
    pub uni: usize,
    /// `glyphNNNNN` from the glyph id (no name, no code point).
    pub generic: usize,
    /// Names that were taken already and got a `.N` suffix.
    pub deduplicated: usize,
}

/// Whether `name` can be written as a `.ppf` glyph name: non-empty, no white space, no `/`
/// (which starts a glyph), no `#` (which starts a comment), no control characters.
pub fn is_valid_name(name: &str) -> bool {
    !name.is_empty()
        && !name
            .chars()
            .any(|c| c.is_whitespace() || c.is_control() || c == '/' || c == '#')
}

fn sanitize(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_whitespace() || c.is_control() || c == '/' || c == '#' {
                '_'
            } else {
                c
            }
        })
        .collect()
}

/// The Adobe Glyph List name of a code point, skipping the ITC Zapf Dingbats names (`a12`),
/// which are not character names.
pub fn agl_name(cp: u32) -> Option<String> {
    let mut buf = [0u8; 64];
    for n in 0.. {
        let name = skrifa::raw::ps::agl::char_to_nth_name(cp, n, &mut buf)?;
        let dingbat = name.len() > 1
            && name.starts_with('a')
            && name[1..].bytes().all(|b| b.is_ascii_digit());
        if !dingbat {
            return Some(name.to_string());
        }
    }
    None
}

/// `uniXXXX` for the BMP, `uXXXXX` beyond (the AGL specification's forms).
pub fn uni_name(cp: u32) -> String {
    if cp <= 0xFFFF {
        format!("uni{cp:04X}")
    } else {
        format!("u{cp:X}")
    }
}

/// Final names for every glyph id of `src`; `first_cp[gid]` is the glyph's lowest code point.
pub(crate) fn assign(src: &dyn Source, first_cp: &[Option<u32>]) -> (Vec<String>, NameStats) {
    let n = src.glyph_count() as usize;
    let mut stats = NameStats::default();
    // Pass 1: the font's own valid names claim themselves, first glyph first.
    let mut wanted: Vec<Option<String>> = Vec::with_capacity(n);
    for gid in 0..n {
        let own = src.glyph_name(gid as u32).filter(|s| !s.is_empty());
        wanted.push(own.map(|s| {
            if is_valid_name(s) {
                stats.from_font += 1;
                s.to_string()
            } else {
                stats.sanitized += 1;
                sanitize(s)
            }
        }));
    }
    let mut taken: HashSet<String> = HashSet::with_capacity(n + 1);
    taken.insert(RESERVED.to_string());
    let mut names: Vec<Option<String>> = vec![None; n];
    for gid in 0..n {
        if let Some(w) = &wanted[gid] {
            if !taken.contains(w) {
                taken.insert(w.clone());
                names[gid] = wanted[gid].take();
            }
        }
    }
    // Pass 2: duplicates get a suffix, unnamed glyphs a derived name; neither may steal a name
    // claimed in pass 1.
    let mut out = Vec::with_capacity(n);
    for gid in 0..n {
        if let Some(name) = names[gid].take() {
            out.push(name);
            continue;
        }
        let was_dup = wanted[gid].is_some();
        let base = if let Some(dup) = wanted[gid].take() {
            dup
        } else if gid == 0 {
            stats.generic += 1;
            ".notdef".to_string()
        } else if let Some(cp) = first_cp.get(gid).copied().flatten() {
            match agl_name(cp) {
                Some(a) => {
                    stats.agl += 1;
                    a
                }
                None => {
                    stats.uni += 1;
                    uni_name(cp)
                }
            }
        } else {
            stats.generic += 1;
            format!("glyph{gid:05}")
        };
        let mut name = base.clone();
        let mut k = 1;
        while taken.contains(&name) {
            name = format!("{base}.{k}");
            k += 1;
        }
        if was_dup || k > 1 {
            stats.deduplicated += 1;
        }
        taken.insert(name.clone());
        out.push(name);
    }
    (out, stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validity() {
        assert!(is_valid_name("A"));
        assert!(is_valid_name("uni00A0"));
        assert!(!is_valid_name(""));
        assert!(!is_valid_name("a b"));
        assert!(!is_valid_name("a/b"));
        assert!(!is_valid_name("a#b"));
        assert_eq!(sanitize("a b/c#d"), "a_b_c_d");
    }

    #[test]
    fn agl_and_uni() {
        assert_eq!(agl_name(0x41).as_deref(), Some("A"));
        assert_eq!(agl_name(0x2192).as_deref(), Some("arrowright"));
        assert_eq!(uni_name(0x1D11E), "u1D11E");
        assert_eq!(uni_name(0x20AC), "uni20AC");
    }
}
