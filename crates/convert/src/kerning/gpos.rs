//! GPOS pair adjustment (lookup type 2, formats 1 and 2) of the `kern` feature of the default
//! language systems, flattened to glyph pairs.
//!
//! OpenType semantics kept: within one lookup the first subtable that applies to a pair wins (a
//! format 1 subtable applies when the pair is listed; a format 2 subtable applies to every pair
//! whose first glyph it covers, class 0 included); the lookups of the feature add up. Only the
//! first glyph's x advance (`ValueRecord1.XAdvance`) moves the pen in horizontal text, so that
//! is the kerning value; placement adjustments cannot be expressed as pair kerning and are
//! counted in a note.

use std::collections::{BTreeSet, HashMap, HashSet};

use skrifa::raw::tables::gpos::{PairPos, PositionSubtables, ValueRecord};
use skrifa::raw::types::Tag;
use skrifa::raw::{FontRef, TableProvider};

use crate::source::RawKerning;

const KERN: Tag = Tag::new(b"kern");

/// Feature indices of the default language systems of every script (a font keeps each
/// script's kerning in its own feature, e.g. DejaVu's `latn` kern has lookups its `DFLT` kern
/// lacks); the whole feature list when the font has no scripts.
fn default_feature_indices(gpos: &skrifa::raw::tables::gpos::Gpos<'_>) -> Vec<u16> {
    let mut v = Vec::new();
    if let Ok(scripts) = gpos.script_list() {
        for rec in scripts.script_records() {
            let Ok(script) = rec.script(scripts.offset_data()) else {
                continue;
            };
            if let Some(Ok(ls)) = script.default_lang_sys() {
                v.extend(ls.feature_indices().iter().map(|i| i.get()));
                if ls.required_feature_index() != 0xFFFF {
                    v.push(ls.required_feature_index());
                }
            }
        }
    }
    if v.is_empty() {
        if let Ok(f) = gpos.feature_list() {
            v.extend(0..f.feature_records().len() as u16);
        }
    }
    v.sort_unstable();
    v.dedup();
    v
}

fn x_advance(v: &ValueRecord<'_>) -> i16 {
    v.x_advance().unwrap_or(0)
}

fn has_device(v: &ValueRecord<'_>) -> bool {
    v.x_advance_device().is_some()
}

fn has_second_effect(v: &ValueRecord<'_>) -> bool {
    v.x_placement().unwrap_or(0) != 0 || v.x_advance().unwrap_or(0) != 0
}

#[derive(Default)]
struct Tally {
    second_adjustments: usize,
    device_values: usize,
    other_formats: usize,
    errors: usize,
}

/// `None` when the font has no GPOS `kern` feature with pair lookups.
pub(crate) fn kern_feature_pairs(
    font: &FontRef<'_>,
    wanted: &[bool],
    variable: bool,
) -> Option<RawKerning> {
    let gpos = font.gpos().ok()?;
    let features = gpos.feature_list().ok()?;
    let records = features.feature_records();
    let mut lookup_indices = BTreeSet::new();
    for fi in default_feature_indices(&gpos) {
        let Some(rec) = records.get(usize::from(fi)) else {
            continue;
        };
        if rec.feature_tag() != KERN {
            continue;
        }
        if let Ok(feature) = rec.feature(features.offset_data()) {
            lookup_indices.extend(feature.lookup_list_indices().iter().map(|i| i.get()));
        }
    }
    if lookup_indices.is_empty() {
        return None;
    }
    let lookups = gpos.lookup_list().ok()?.lookups();
    let is_wanted = |g: u32| wanted.get(g as usize).copied().unwrap_or(false);
    let wanted_glyphs: Vec<u32> = (0..wanted.len() as u32).filter(|&g| is_wanted(g)).collect();
    let mut totals: HashMap<(u32, u32), i32> = HashMap::new();
    let mut order: Vec<(u32, u32)> = Vec::new();
    let mut add = |g1: u32, g2: u32, v: i16, totals: &mut HashMap<(u32, u32), i32>| {
        let e = totals.entry((g1, g2)).or_insert_with(|| {
            order.push((g1, g2));
            0
        });
        *e += i32::from(v);
    };
    let mut tally = Tally::default();
    let mut any_pair_lookup = false;
    for li in lookup_indices {
        let Ok(lookup) = lookups.get(usize::from(li)) else {
            tally.errors += 1;
            continue;
        };
        let Ok(PositionSubtables::Pair(subtables)) = lookup.subtables() else {
            continue;
        };
        any_pair_lookup = true;
        // Pairs (and whole first glyphs, for format 2) already handled by an earlier subtable
        // of this lookup.
        let mut claimed_pairs: HashSet<(u32, u32)> = HashSet::new();
        let mut claimed_first: HashSet<u32> = HashSet::new();
        for sub in subtables.iter() {
            let Ok(sub) = sub else {
                tally.errors += 1;
                continue;
            };
            match sub {
                PairPos::Format1(t) => {
                    let Ok(coverage) = t.coverage() else {
                        tally.errors += 1;
                        continue;
                    };
                    let sets = t.pair_sets();
                    for (ci, g1) in coverage.iter().enumerate() {
                        let g1 = g1.to_u32();
                        if !is_wanted(g1) || claimed_first.contains(&g1) {
                            continue;
                        }
                        let Ok(set) = sets.get(ci) else {
                            tally.errors += 1;
                            continue;
                        };
                        for rec in set.pair_value_records().iter() {
                            let Ok(rec) = rec else {
                                tally.errors += 1;
                                continue;
                            };
                            let g2 = u32::from(rec.second_glyph().to_u16());
                            if !is_wanted(g2) || !claimed_pairs.insert((g1, g2)) {
                                continue;
                            }
                            let v1 = rec.value_record1();
                            if has_second_effect(rec.value_record2()) {
                                tally.second_adjustments += 1;
                            }
                            if has_device(v1) {
                                tally.device_values += 1;
                            }
                            if x_advance(v1) != 0 {
                                add(g1, g2, x_advance(v1), &mut totals);
                            }
                        }
                    }
                }
                PairPos::Format2(t) => {
                    let (Ok(coverage), Ok(cd1), Ok(cd2)) =
                        (t.coverage(), t.class_def1(), t.class_def2())
                    else {
                        tally.errors += 1;
                        continue;
                    };
                    let n2 = usize::from(t.class2_count());
                    let mut members: Vec<Vec<u32>> = vec![Vec::new(); n2];
                    for &g in &wanted_glyphs {
                        let c = cd2.get(skrifa::raw::types::GlyphId::new(g)) as usize;
                        if let Some(m) = members.get_mut(c) {
                            m.push(g);
                        }
                    }
                    let class1 = t.class1_records();
                    for g1 in coverage.iter() {
                        let g1u = g1.to_u32();
                        if !is_wanted(g1u) || claimed_first.contains(&g1u) {
                            continue;
                        }
                        let c1 = cd1.get(g1) as usize;
                        let Ok(row) = class1.get(c1) else {
                            tally.errors += 1;
                            continue;
                        };
                        for (c2, m) in members.iter().enumerate() {
                            let Ok(cell) = row.class2_records().get(c2) else {
                                tally.errors += 1;
                                continue;
                            };
                            let v1 = cell.value_record1();
                            let v = x_advance(v1);
                            let second = has_second_effect(cell.value_record2());
                            if v == 0 && !second {
                                continue;
                            }
                            for &g2 in m {
                                if claimed_pairs.contains(&(g1u, g2)) {
                                    continue;
                                }
                                if second {
                                    tally.second_adjustments += 1;
                                }
                                if has_device(v1) {
                                    tally.device_values += 1;
                                }
                                if v != 0 {
                                    add(g1u, g2, v, &mut totals);
                                }
                            }
                        }
                        claimed_first.insert(g1u);
                    }
                }
                _ => tally.other_formats += 1,
            }
        }
    }
    if !any_pair_lookup {
        return None;
    }
    let mut notes = Vec::new();
    if tally.second_adjustments > 0 {
        notes.push(format!(
            "{} GPOS pair value(s) adjust the second glyph; pair kerning cannot express that, ignored",
            tally.second_adjustments
        ));
    }
    if tally.device_values > 0 && variable {
        notes.push(format!(
            "{} GPOS kerning value(s) carry variation deltas; the default-location values were used",
            tally.device_values
        ));
    }
    if tally.other_formats > 0 {
        notes.push(format!(
            "{} GPOS pair subtable(s) of formats 3/4 ignored",
            tally.other_formats
        ));
    }
    if tally.errors > 0 {
        notes.push(format!("{} malformed GPOS record(s) ignored", tally.errors));
    }
    let pairs = order
        .into_iter()
        .filter_map(|k| {
            let v = totals[&k];
            (v != 0).then_some((k.0, k.1, f64::from(v)))
        })
        .collect();
    Some(RawKerning {
        from: Some("GPOS kern feature"),
        pairs,
        notes,
    })
}
