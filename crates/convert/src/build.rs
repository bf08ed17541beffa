//! Assembles a `.ppf` font from a source: selection, names, outlines, metrics, kerning.

use std::collections::HashMap;

use prismtext_ppf::{FillRule, Font, FontInfo, Glyph, KernPair};

use crate::options::ConvertOptions;
use crate::outline::OutlineCollector;
use crate::report::{Report, SkippedGlyph};
use crate::source::Source;
use crate::{Conversion, Error, Progress};

/// Per-glyph Unicode values and final names of a source (shared with the encoding generator).
pub(crate) struct Catalog {
    pub unicodes: Vec<Vec<u32>>,
    pub cmap: Vec<(u32, u32)>,
    pub names: Vec<String>,
    pub stats: crate::names::NameStats,
}

pub(crate) fn catalog(src: &dyn Source) -> Catalog {
    let n = src.glyph_count() as usize;
    let cmap = src.unicode_map();
    let mut unicodes = vec![Vec::new(); n];
    for &(cp, g) in &cmap {
        if let Some(u) = unicodes.get_mut(g as usize) {
            u.push(cp);
        }
    }
    let first: Vec<Option<u32>> = unicodes.iter().map(|u| u.first().copied()).collect();
    let (names, stats) = crate::names::assign(src, &first);
    Catalog {
        unicodes,
        cmap,
        names,
        stats,
    }
}

fn select(src: &dyn Source, cat: &Catalog, opts: &ConvertOptions) -> (Vec<bool>, Vec<String>) {
    let n = cat.names.len();
    let sel = &opts.selection;
    if sel.is_all() {
        return (vec![true; n], Vec::new());
    }
    let mut wanted = vec![false; n];
    let mut missing = Vec::new();
    let lookup = |cp: u32| {
        cat.cmap
            .binary_search_by_key(&cp, |&(c, _)| c)
            .ok()
            .map(|i| cat.cmap[i].1 as usize)
    };
    for &ch in &sel.chars {
        match lookup(ch as u32) {
            Some(g) => wanted[g] = true,
            None => missing.push(format!("{ch:?} (U+{:04X})", ch as u32)),
        }
    }
    for r in &sel.unicodes {
        let lo = cat.cmap.partition_point(|&(c, _)| c < *r.start());
        let hi = cat.cmap.partition_point(|&(c, _)| c <= *r.end());
        for &(_, g) in &cat.cmap[lo..hi] {
            wanted[g as usize] = true;
        }
        if r.start() == r.end() && lo == hi {
            missing.push(format!("U+{:04X}", r.start()));
        } else if lo == hi {
            missing.push(format!("U+{:04X}-{:04X} (none)", r.start(), r.end()));
        }
    }
    if !sel.glyphs.is_empty() {
        let mut by_name: HashMap<&str, usize> = HashMap::with_capacity(2 * n);
        for gid in (0..n).rev() {
            if let Some(own) = src.glyph_name(gid as u32) {
                by_name.insert(own, gid);
            }
        }
        for (gid, name) in cat.names.iter().enumerate().rev() {
            by_name.insert(name, gid);
        }
        for name in &sel.glyphs {
            match by_name.get(name.as_str()) {
                Some(&g) => wanted[g] = true,
                None => missing.push(format!("/{name}")),
            }
        }
    }
    (wanted, missing)
}

pub(crate) fn build(
    src: &dyn Source,
    opts: &ConvertOptions,
    progress: &mut dyn FnMut(Progress),
) -> Result<Conversion, Error> {
    let info = src.info();
    let upem = info.units_per_em;
    let cat = catalog(src);
    let n = cat.names.len();
    let (wanted, missing) = select(src, &cat, opts);
    let selected = wanted.iter().filter(|&&w| w).count();
    if selected == 0 {
        return Err(Error::NothingSelected(if missing.is_empty() {
            "the font has no glyphs".into()
        } else {
            format!("the font has none of {}", missing.join(", "))
        }));
    }
    let mut names = cat.names.clone();
    for r in &opts.renames {
        let gid = names
            .iter()
            .enumerate()
            .position(|(g, nm)| wanted[g] && *nm == r.from)
            .ok_or_else(|| {
                Error::Selection(format!(
                    "rename {}={}: no selected glyph is named '{}'",
                    r.from, r.to, r.from
                ))
            })?;
        if names
            .iter()
            .enumerate()
            .any(|(g, nm)| g != gid && wanted[g] && *nm == r.to)
        {
            return Err(Error::Selection(format!(
                "rename {}={}: another selected glyph is already named '{}'",
                r.from, r.to, r.to
            )));
        }
        names[gid] = r.to.clone();
    }

    let mut report = Report {
        format: info.format.clone(),
        glyphs_in_font: n,
        not_selected: n - selected,
        missing,
        names: cat.stats,
        names_from: info.names_from.to_string(),
        ..Report::default()
    };
    let mut glyphs = Vec::with_capacity(selected);
    let mut written = vec![false; n];
    let mut collector = OutlineCollector::new();
    let mut no_advance = 0;
    let step = (selected / 100).max(64);
    let mut done = 0;
    for gid in 0..n {
        if !wanted[gid] {
            continue;
        }
        done += 1;
        if done % step == 0 {
            progress(Progress {
                done,
                total: selected,
            });
        }
        collector.clear();
        let skip = |reason: String| SkippedGlyph {
            gid: gid as u32,
            name: names[gid].clone(),
            reason,
        };
        if let Err(reason) = src.outline(gid as u32, &mut collector) {
            report.skipped.push(skip(reason));
            continue;
        }
        if collector.non_finite {
            report
                .skipped
                .push(skip("non-finite coordinates in the outline".into()));
            continue;
        }
        if collector.drew_without_move {
            report
                .skipped
                .push(skip("the outline draws before its first move".into()));
            continue;
        }
        let (contours, cleanup) = collector.finish(upem);
        report.cleanup += cleanup;
        let advance = src.advance(gid as u32).map(|a| a / upem);
        if advance.is_none() {
            no_advance += 1;
        }
        if contours.is_empty() {
            report.empty += 1;
        }
        glyphs.push(Glyph {
            name: names[gid].clone(),
            contours,
            advance,
            unicodes: cat.unicodes[gid].clone(),
        });
        written[gid] = true;
    }
    progress(Progress {
        done: selected,
        total: selected,
    });
    report.written = glyphs.len();
    if no_advance > 0 {
        report.notes.push(format!(
            "{no_advance} glyph(s) have no advance width in the font; readers use the largest x"
        ));
    }

    let mut kerning = Vec::new();
    if !opts.no_kerning {
        let mut raw = src.kerning(&written);
        // The writer stores pairs with their left glyph, in glyph order: keep that order so a
        // written font parses back equal.
        raw.pairs.sort_by_key(|&(l, _, _)| l);
        kerning.reserve(raw.pairs.len());
        for (l, r, v) in raw.pairs {
            kerning.push(KernPair {
                left: names[l as usize].clone(),
                right: names[r as usize].clone(),
                value: v / upem,
            });
        }
        report.kerning_pairs = kerning.len();
        report.kerning_from = raw.from.map(str::to_string);
        report.notes.extend(raw.notes);
    }

    let mut source = opts.source_name.clone().unwrap_or_default();
    let mut push = |s: &str| {
        if !source.is_empty() {
            source.push_str(", ");
        }
        source.push_str(s);
    };
    if let Some(v) = &info.version {
        push(v);
    }
    if let Some(loc) = &info.instance {
        push(&format!("at {loc}"));
    }
    push(&format!("{}, converted by prismtext", info.format));
    let font = Font {
        info: FontInfo {
            family: info.family.clone(),
            style: info.style.clone(),
            source: Some(source),
            units_per_em: Some(upem),
            ascender: info.ascender.map(|a| a / upem),
            descender: info.descender.map(|d| d / upem),
            line_gap: info.line_gap.map(|g| g / upem),
            fill_rule: FillRule::NonZero,
        },
        glyphs,
        kerning,
    };
    Ok(Conversion { font, report })
}
