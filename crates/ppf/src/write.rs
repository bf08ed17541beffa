//! Canonical, deterministic `.ppf` / `.ppe` output.
//!
//! Numbers are written in their shortest round-trip form, so `parse(write(font)) == font`
//! exactly. Everything written is also read correctly by the original program: extension text
//! sits after a glyph's last record and contains no `/` (a `/` inside a string is escaped as
//! `\x2f`).

use std::fmt::Write as _;

use crate::model::{Element, Encoding, Font, Glyph};
use crate::Error;

/// Name of the pseudo-glyph carrying font-level metadata. It has zero contours, so the original
/// program would draw nothing even if asked for it, and no text ever asks for it.
pub const INFO_GLYPH: &str = ".fontinfo";

/// Appends `v` in shortest round-trip form: `0.5`, `-2`, `1e-7`, `1.5e300`.
///
/// Plain decimal when the exponent is moderate, else scientific; both are read by C's `%lf`.
pub fn push_number(out: &mut String, v: f64) {
    debug_assert!(v.is_finite());
    let a = v.abs();
    if a == 0.0 || (1e-5..1e16).contains(&a) {
        let _ = write!(out, "{v}");
    } else {
        let _ = write!(out, "{v:e}");
    }
}

/// Appends a quoted string, escaping `\`, `"`, `/`, and control characters as `\xHH`.
pub fn push_string(out: &mut String, s: &str) {
    out.push('"');
    for ch in s.chars() {
        match ch {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            '/' => out.push_str("\\x2f"),
            c if (c as u32) < 0x20 || c as u32 == 0x7f => {
                let _ = write!(out, "\\x{:02x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

fn check_name(name: &str) -> Result<(), Error> {
    if name.is_empty()
        || name
            .chars()
            .any(|c| c.is_whitespace() || c == '/' || c == '#')
    {
        return Err(Error::InvalidName(name.to_string()));
    }
    Ok(())
}

fn check_finite(glyph: &str, v: f64) -> Result<(), Error> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(Error::NonFinite {
            glyph: glyph.to_string(),
            value: v,
        })
    }
}

fn write_glyph(out: &mut String, g: &Glyph, kerning: &[&crate::KernPair]) -> Result<(), Error> {
    check_name(&g.name)?;
    out.push('/');
    out.push_str(&g.name);
    out.push('\n');
    let _ = writeln!(out, "{}", g.contours.len());
    for contour in &g.contours {
        let _ = writeln!(out, "{}", contour.elements.len());
        for e in &contour.elements {
            out.push(e.letter());
            for p in e.points() {
                check_finite(&g.name, p.x)?;
                check_finite(&g.name, p.y)?;
                out.push(' ');
                push_number(out, p.x);
                out.push(' ');
                push_number(out, p.y);
            }
            out.push('\n');
        }
    }
    if let Some(adv) = g.advance {
        check_finite(&g.name, adv)?;
        out.push_str("advance ");
        push_number(out, adv);
        out.push('\n');
    }
    if !g.unicodes.is_empty() {
        out.push_str("unicode");
        for u in &g.unicodes {
            let _ = write!(out, " U+{u:04X}");
        }
        out.push('\n');
    }
    let mut first = true;
    for k in kerning {
        check_name(&k.right)?;
        check_finite(&g.name, k.value)?;
        out.push_str(if first { "kern" } else { "" });
        first = false;
        out.push(' ');
        out.push_str(&k.right);
        out.push(' ');
        push_number(out, k.value);
    }
    if !first {
        out.push('\n');
    }
    out.push('\n');
    Ok(())
}

/// Writes a font as `.ppf` text.
///
/// Kerning pairs are written with their left glyph (the first glyph of that name), so each pair's
/// left name must name a glyph of the font; pairs are grouped by left glyph in glyph order and
/// keep their relative order otherwise. `parse(write(font)) == font` holds for fonts whose kerning
/// is already in that order (as the parser produces it).
pub fn write_ppf(font: &Font) -> Result<String, Error> {
    let mut out = String::with_capacity(64 * font.glyphs.len() + 256);
    let info = &font.info;
    if !info.is_default() {
        out.push('/');
        out.push_str(INFO_GLYPH);
        out.push_str("\n0\n");
        let strings = [
            ("family", &info.family),
            ("style", &info.style),
            ("source", &info.source),
        ];
        for (key, value) in strings {
            if let Some(v) = value {
                out.push_str(key);
                out.push(' ');
                push_string(&mut out, v);
                out.push('\n');
            }
        }
        let numbers = [
            ("units-per-em", info.units_per_em),
            ("ascender", info.ascender),
            ("descender", info.descender),
            ("line-gap", info.line_gap),
        ];
        for (key, value) in numbers {
            if let Some(v) = value {
                check_finite(INFO_GLYPH, v)?;
                out.push_str(key);
                out.push(' ');
                push_number(&mut out, v);
                out.push('\n');
            }
        }
        if info.fill_rule != crate::FillRule::EvenOdd {
            out.push_str("fill ");
            out.push_str(info.fill_rule.keyword());
            out.push('\n');
        }
        out.push('\n');
    }
    // Kerning is written with the first glyph of its left name: group the pairs once.
    let mut by_left: std::collections::HashMap<&str, Vec<&crate::KernPair>> =
        std::collections::HashMap::new();
    for k in &font.kerning {
        by_left.entry(k.left.as_str()).or_default().push(k);
    }
    for g in &font.glyphs {
        let pairs = by_left.remove(g.name.as_str()).unwrap_or_default();
        write_glyph(&mut out, g, &pairs)?;
    }
    if let Some(k) = by_left.values().flatten().next() {
        return Err(Error::KernWithoutGlyph {
            left: k.left.clone(),
            right: k.right.clone(),
        });
    }
    Ok(out)
}

/// Writes an encoding as `.ppe` text: one `CODE/NAME` line per entry, newline-terminated (the
/// original needs a newline after the last line).
pub fn write_ppe(encoding: &Encoding) -> Result<String, Error> {
    let mut out = String::with_capacity(16 * encoding.entries.len());
    for e in &encoding.entries {
        check_name(&e.name)?;
        if e.code > 255 && char::from_u32(e.code).is_none() {
            return Err(Error::InvalidCode(e.code));
        }
        let _ = writeln!(out, "{}/{}", e.code, e.name);
    }
    Ok(out)
}

/// Writes a single element record (`l x y` / `c ...`) without newline; used by diagnostics.
pub fn element_record(e: &Element) -> String {
    let mut out = String::new();
    out.push(e.letter());
    for p in e.points() {
        out.push(' ');
        push_number(&mut out, p.x);
        out.push(' ');
        push_number(&mut out, p.y);
    }
    out
}
