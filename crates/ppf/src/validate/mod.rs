//! Validation of fonts and encodings: diagnostics with codes, severities and source positions.
//!
//! Parse errors are the `E` codes ([`crate::ParseErrorKind::code`]); the checks here produce
//! warnings (`W` codes) about files that parse but would surprise a user or the original program.

mod geometry;

use std::collections::HashMap;

use crate::model::{Element, Encoding, Font, Segment};
use crate::parse::{EncodingSourceMap, FontSourceMap};
use crate::ParseError;

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// The file cannot be used.
    Error,
    /// The file works but something is probably wrong or differs from the original program.
    Warning,
}

impl Severity {
    /// `"error"` or `"warning"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// One finding, located in the source text by byte offset.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// Stable code, e.g. `W0101`.
    pub code: &'static str,
    /// Short kebab-case name of the code, e.g. `duplicate-glyph`.
    pub kind: &'static str,
    /// The glyph concerned, if any.
    pub glyph: Option<String>,
    /// What is wrong, in a sentence.
    pub message: String,
    /// Byte offset of the span in the source.
    pub offset: usize,
    /// Byte length of the span (at least 1).
    pub len: usize,
    /// Optional short label shown under the caret.
    pub label: Option<String>,
    /// A related place (byte offset and what it is), e.g. the first definition of a duplicate.
    pub related: Option<(usize, String)>,
}

/// Every warning code with its name and meaning, for documentation and `--explain`-style help.
pub const WARNING_CODES: &[(&str, &str, &str)] = &[
    (
        "W0101",
        "duplicate-glyph",
        "a glyph name is defined again; the first definition is used",
    ),
    (
        "W0102",
        "zero-length-segment",
        "a segment or cubic starts and ends at the same point with no extent",
    ),
    (
        "W0103",
        "degenerate-cubic",
        "a cubic whose control points all lie on its chord: it is a straight line",
    ),
    (
        "W0104",
        "zero-area-contour",
        "a contour that encloses no area",
    ),
    (
        "W0105",
        "self-intersecting-contour",
        "a contour crosses itself",
    ),
    (
        "W0106",
        "fill-rule-overlap",
        "contours overlap so that even-odd and non-zero fills differ",
    ),
    (
        "W0107",
        "outside-em-box",
        "coordinates far outside the em box (beyond -2..3 em)",
    ),
    (
        "W0108",
        "kern-unknown-glyph",
        "a kerning pair names a glyph the font lacks",
    ),
    (
        "W0109",
        "tiny-outline",
        "an outline smaller than 1e-30 em across: the renderer refuses it",
    ),
    (
        "W0110",
        "huge-outline",
        "an outline with a coordinate beyond ±1e30 em: the renderer refuses it",
    ),
    (
        "W0201",
        "duplicate-code",
        "an encoding maps a code twice; the first mapping is used",
    ),
    (
        "W0202",
        "missing-glyph",
        "an encoding maps a code to a glyph the font lacks",
    ),
    (
        "W0203",
        "whitespace-in-name",
        "white space after a name that the original program keeps as part of it",
    ),
    (
        "W0204",
        "missing-final-newline",
        "the last line has no newline; the original program needs one",
    ),
];

impl Diagnostic {
    fn warning(
        code: &'static str,
        glyph: Option<&str>,
        message: String,
        offset: usize,
        len: usize,
    ) -> Self {
        let kind = WARNING_CODES
            .iter()
            .find(|(c, _, _)| *c == code)
            .map_or("warning", |(_, k, _)| k);
        Diagnostic {
            severity: Severity::Warning,
            code,
            kind,
            glyph: glyph.map(str::to_string),
            message,
            offset,
            len: len.max(1),
            label: None,
            related: None,
        }
    }

    fn with_related(mut self, offset: usize, what: &str) -> Self {
        self.related = Some((offset, what.to_string()));
        self
    }

    fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }

    /// The diagnostic for a parse error.
    pub fn from_parse_error(e: &ParseError) -> Self {
        use crate::ParseErrorKind as K;
        let kind = match &e.kind {
            K::Expected { .. } => "syntax",
            K::Truncated { .. } => "truncated",
            K::CountMismatch(_) => "count-mismatch",
            K::UnknownRecord(_) => "unknown-record",
            K::NonFinite(_) => "non-finite-number",
            K::EmptyName => "empty-name",
            K::BadCount(_) => "bad-count",
            K::BadString(_) => "bad-string",
            K::Duplicate(_) => "duplicate-key",
        };
        Diagnostic {
            severity: Severity::Error,
            code: e.kind.code(),
            kind,
            glyph: None,
            message: e.kind.to_string(),
            offset: e.location.offset,
            len: e.len,
            label: None,
            related: None,
        }
    }
}

/// Bounds beyond which coordinates are "far outside the em box", em units.
const EM_BOX_MIN: f64 = -2.0;
const EM_BOX_MAX: f64 = 3.0;
/// The smallest outline size (em, the larger of its box's width and height) the prism core
/// accepts: below it, the core's relative tolerances' squares would underflow. The core's
/// `MIN_FIGURE_SIZE` is this constant; [`check_font`] warns (W0109, tiny-outline) for a smaller
/// glyph.
pub const TINY_OUTLINE_EM: f64 = 1e-30;
/// The largest coordinate magnitude (em) the prism core accepts (its `MAX_FIGURE_COORDINATE` is
/// this constant); [`check_font`] warns (W0110, huge-outline) beyond it and leaves such a glyph's
/// geometric checks out (their squares would overflow).
pub const HUGE_OUTLINE_EM: f64 = 1e30;

/// Checks a parsed font. `map` must come from parsing the same text.
pub fn check_font(font: &Font, map: &FontSourceMap) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut first_of: HashMap<&str, usize> = HashMap::new();
    for (gi, (glyph, spans)) in font.glyphs.iter().zip(&map.glyphs).enumerate() {
        let name = glyph.name.as_str();
        if let Some(&first) = first_of.get(name) {
            let first_line = map.glyphs[first].name;
            out.push(
                Diagnostic::warning(
                    "W0101",
                    Some(name),
                    format!("glyph '{name}' is defined again; the first definition is used (as the original program does)"),
                    spans.name,
                    spans.name_len,
                )
                .with_related(first_line, "the first definition, which is used"),
            );
        } else {
            first_of.insert(name, gi);
        }
        let mut outside_reported = false;
        for (ci, (contour, cspans)) in glyph.contours.iter().zip(&spans.contours).enumerate() {
            for (ei, (seg, elem)) in contour.segments().zip(&contour.elements).enumerate() {
                let off = cspans.elements.get(ei).copied().unwrap_or(cspans.count);
                let rec_len = record_len(elem);
                match seg {
                    Segment::Line(l) if l.p0 == l.p1 && contour.elements.len() > 1 => {
                        out.push(Diagnostic::warning(
                            "W0102",
                            Some(name),
                            format!("glyph '{name}' contour {}: element {} is a zero-length segment", ci + 1, ei + 1),
                            off,
                            rec_len,
                        ).with_label("ends where it starts"));
                    }
                    Segment::Cubic(c) => {
                        if c.p0 == c.p1 && c.p1 == c.p2 && c.p2 == c.p3 {
                            out.push(Diagnostic::warning(
                                "W0102",
                                Some(name),
                                format!("glyph '{name}' contour {}: element {} is a cubic collapsed to a point", ci + 1, ei + 1),
                                off,
                                rec_len,
                            ));
                        } else if geometry::cubic_is_flat(&c) {
                            out.push(Diagnostic::warning(
                                "W0103",
                                Some(name),
                                format!("glyph '{name}' contour {}: element {} is a degenerate cubic (its control points lie on its chord); write it as 'l'", ci + 1, ei + 1),
                                off,
                                rec_len,
                            ));
                        }
                    }
                    _ => {}
                }
                if !outside_reported
                    && elem.points().any(|p| {
                        !(EM_BOX_MIN..=EM_BOX_MAX).contains(&p.x)
                            || !(EM_BOX_MIN..=EM_BOX_MAX).contains(&p.y)
                    })
                {
                    outside_reported = true;
                    out.push(Diagnostic::warning(
                        "W0107",
                        Some(name),
                        format!("glyph '{name}' has coordinates far outside the em box ({EM_BOX_MIN}..{EM_BOX_MAX} em); is the font scaled to em units?"),
                        off,
                        rec_len,
                    ));
                }
            }
        }
        if let Some(b) = glyph.bounding_box() {
            let size = b.width().max(b.height());
            if size > 0.0 && size < TINY_OUTLINE_EM {
                out.push(Diagnostic::warning(
                    "W0109",
                    Some(name),
                    format!("glyph '{name}' is only {size:e} em across: below {TINY_OUTLINE_EM:e} em the renderer refuses it"),
                    spans.name,
                    spans.name_len,
                ));
            }
        }
        let magnitude = glyph.bounding_box().map_or(0.0, |b| {
            b.x0.abs().max(b.x1.abs()).max(b.y0.abs()).max(b.y1.abs())
        });
        if magnitude > HUGE_OUTLINE_EM || magnitude.is_nan() {
            out.push(Diagnostic::warning(
                "W0110",
                Some(name),
                format!("glyph '{name}' has coordinates up to {magnitude:e} em: beyond {HUGE_OUTLINE_EM:e} em the renderer refuses it"),
                spans.name,
                spans.name_len,
            ));
            continue;
        }
        let polys: Vec<geometry::Polyline> = glyph.contours.iter().map(geometry::flatten).collect();
        for (ci, (contour, cspans)) in glyph.contours.iter().zip(&spans.contours).enumerate() {
            // Zero area first: a contour folded onto itself also "meets itself". A bow tie has
            // zero net area but encloses some, so the enclosed area decides, not the signed one.
            let scale = contour
                .bounding_box()
                .map_or(0.0, |b| b.width().max(b.height()));
            if scale == 0.0 || geometry::enclosed_area(&polys[ci]) <= 1e-9 * scale * scale {
                out.push(Diagnostic::warning(
                    "W0104",
                    Some(name),
                    format!("glyph '{name}' contour {} encloses no area", ci + 1),
                    cspans.count,
                    1,
                ));
            } else if geometry::contour_self_intersects(contour) {
                out.push(Diagnostic::warning(
                    "W0105",
                    Some(name),
                    format!(
                        "glyph '{name}' contour {} crosses or touches itself",
                        ci + 1
                    ),
                    cspans.count,
                    1,
                ));
            }
        }
        if let Some(contours) = geometry::fill_rule_difference(
            &glyph.contours,
            &polys,
            font.info.fill_rule == crate::FillRule::EvenOdd,
        ) {
            let list = contours
                .iter()
                .map(|c| (c + 1).to_string())
                .collect::<Vec<_>>()
                .join(", ");
            out.push(Diagnostic::warning(
                "W0106",
                Some(name),
                format!("glyph '{name}': contours {list} overlap, so even-odd and non-zero fills differ (this file is filled {})", font.info.fill_rule.keyword()),
                spans.name,
                spans.name_len,
            ));
        }
    }
    for (k, &off) in font.kerning.iter().zip(&map.kerning) {
        if font.glyph(&k.right).is_none() {
            out.push(Diagnostic::warning(
                "W0108",
                Some(&k.left),
                format!(
                    "kerning pair '{}' '{}': the font has no glyph '{}'",
                    k.left, k.right, k.right
                ),
                off,
                k.right.len(),
            ));
        }
    }
    out
}

/// The caret marks the record's letter.
fn record_len(_e: &Element) -> usize {
    1
}

/// Checks a parsed encoding; with `font`, also that every name exists in it.
pub fn check_encoding(
    enc: &Encoding,
    map: &EncodingSourceMap,
    font: Option<&Font>,
) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut seen: HashMap<u32, usize> = HashMap::new();
    let names: Option<std::collections::HashSet<&str>> =
        font.map(|f| f.glyphs.iter().map(|g| g.name.as_str()).collect());
    for (i, (e, s)) in enc.entries.iter().zip(&map.entries).enumerate() {
        if let Some(&first) = seen.get(&e.code) {
            out.push(Diagnostic::warning(
                "W0201",
                Some(&e.name),
                format!(
                    "code {} is mapped again (to '{}'); the first mapping ('{}') is used",
                    e.code, e.name, enc.entries[first].name
                ),
                s.code,
                e.code.to_string().len(),
            ));
        } else {
            seen.insert(e.code, i);
        }
        if s.kept_whitespace {
            out.push(Diagnostic::warning(
                "W0203",
                Some(&e.name),
                format!("white space around '{}' would be kept as part of the name by the original program; it is trimmed here", e.name),
                s.name,
                s.raw_name_len.max(1),
            ));
        }
        if let Some(names) = &names {
            if !names.contains(e.name.as_str()) {
                out.push(Diagnostic::warning(
                    "W0202",
                    Some(&e.name),
                    format!("code {} maps to '{}', which the font lacks", e.code, e.name),
                    s.name,
                    e.name.len(),
                ));
            }
        }
    }
    if map.missing_final_newline {
        if let Some(s) = map.entries.last() {
            out.push(Diagnostic::warning(
                "W0204",
                None,
                "the last line has no newline; the original program needs one".into(),
                s.name,
                s.raw_name_len.max(1),
            ));
        }
    }
    out
}
