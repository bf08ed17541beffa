//! The TrueType `kern` table, format 0 subtables (the only format in practical use for
//! horizontal kerning); subtables add up.

use std::collections::HashMap;

use skrifa::raw::tables::kern::SubtableKind;
use skrifa::raw::{FontRef, TableProvider};

use crate::source::RawKerning;

pub(crate) fn pairs(font: &FontRef<'_>, wanted: &[bool]) -> Option<RawKerning> {
    let kern = font.kern().ok()?;
    let is_wanted = |g: u32| wanted.get(g as usize).copied().unwrap_or(false);
    let mut totals: HashMap<(u32, u32), i32> = HashMap::new();
    let mut order = Vec::new();
    let mut notes = Vec::new();
    for sub in kern.subtables() {
        let Ok(sub) = sub else {
            notes.push("a malformed kern subtable was ignored".to_string());
            continue;
        };
        if !sub.is_horizontal() || sub.is_cross_stream() || sub.is_variable() {
            continue;
        }
        match sub.kind() {
            Ok(SubtableKind::Format0(t)) => {
                for p in t.pairs() {
                    let (l, r) = (u32::from(p.left().to_u16()), u32::from(p.right().to_u16()));
                    if !is_wanted(l) || !is_wanted(r) || p.value() == 0 {
                        continue;
                    }
                    let e = totals.entry((l, r)).or_insert_with(|| {
                        order.push((l, r));
                        0
                    });
                    *e += i32::from(p.value());
                }
            }
            Ok(_) => notes.push("a kern subtable of format 1, 2 or 3 was ignored".to_string()),
            Err(_) => notes.push("a malformed kern subtable was ignored".to_string()),
        }
    }
    let pairs = order
        .into_iter()
        .filter_map(|k| {
            let v = totals[&k];
            (v != 0).then_some((k.0, k.1, f64::from(v)))
        })
        .collect();
    Some(RawKerning {
        from: Some("kern table"),
        pairs,
        notes,
    })
}
