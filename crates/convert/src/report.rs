//! What a conversion wrote, what it skipped and why.

use std::fmt::Write as _;

use crate::names::NameStats;
use crate::outline::Cleanup;

/// A glyph that was selected but not written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SkippedGlyph {
    /// Glyph id in the source font.
    pub gid: u32,
    /// The name it would have had.
    pub name: String,
    /// Why it was skipped.
    pub reason: String,
}

/// The account of one conversion. `written + skipped.len() + not_selected == glyphs_in_font`.
#[derive(Clone, Debug, Default, PartialEq)]
#[non_exhaustive]
pub struct Report {
    /// Detected format, e.g. "TrueType (glyf)".
    pub format: String,
    /// Number of glyphs in the source font.
    pub glyphs_in_font: usize,
    /// Glyphs written.
    pub written: usize,
    /// Of those, glyphs with no contours (spaces and other blanks; written with their advance).
    pub empty: usize,
    /// Glyphs left out because the selection did not ask for them.
    pub not_selected: usize,
    /// Glyphs selected but not written, with reasons.
    pub skipped: Vec<SkippedGlyph>,
    /// Requested characters, code points or names the font does not have.
    pub missing: Vec<String>,
    /// Where names came from.
    pub names: NameStats,
    /// Where the font's own names come from (e.g. "post table").
    pub names_from: String,
    /// Geometry cleaning totals.
    pub cleanup: Cleanup,
    /// Kerning pairs written.
    pub kerning_pairs: usize,
    /// Where the kerning came from ("GPOS kern feature", "kern table", "AFM KPX").
    pub kerning_from: Option<String>,
    /// Anything else worth knowing (ignored kerning records, missing advances...).
    pub notes: Vec<String>,
}

impl Report {
    /// One line: glyphs written, skipped and why, kerning.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "{}: wrote {} of {} glyphs ({} empty)",
            self.format, self.written, self.glyphs_in_font, self.empty
        );
        if self.not_selected > 0 {
            let _ = write!(s, ", {} not selected", self.not_selected);
        }
        let _ = write!(s, ", skipped {}", self.skipped.len());
        if !self.skipped.is_empty() {
            let mut reasons: Vec<(&str, usize)> = Vec::new();
            for k in &self.skipped {
                match reasons.iter_mut().find(|(r, _)| *r == k.reason) {
                    Some(e) => e.1 += 1,
                    None => reasons.push((&k.reason, 1)),
                }
            }
            let list: Vec<String> = reasons.iter().map(|(r, n)| format!("{n} {r}")).collect();
            let _ = write!(s, " ({})", list.join("; "));
        }
        match &self.kerning_from {
            Some(from) => {
                let _ = write!(s, "; {} kerning pairs from the {from}", self.kerning_pairs);
            }
            None => s.push_str("; no kerning"),
        }
        if !self.missing.is_empty() {
            let _ = write!(s, "; {} requested not in the font", self.missing.len());
        }
        s
    }
}
