//! Helpers shared by the unit tests: font locations and a small random generator.

use std::path::PathBuf;

/// The given fonts of the repository's `fonts/` that exist (none: the caller skips, visibly).
pub(crate) fn shipped_fonts(names: &[&str]) -> Vec<PathBuf> {
    let dir = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../fonts"));
    let paths: Vec<_> = names
        .iter()
        .map(|f| dir.join(f))
        .filter(|p| p.exists())
        .collect();
    if paths.is_empty() {
        eprintln!("SKIPPED: no shipped fonts in {}", dir.display());
    }
    paths
}

/// Every `.ppf` of the legacy fonts in `../shared/rtrace/fonts`, sorted; empty (and a visible
/// SKIPPED line) when the directory is absent.
pub(crate) fn legacy_fonts() -> Vec<PathBuf> {
    let dir = std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/rtrace/fonts"
    ));
    let Ok(entries) = std::fs::read_dir(dir) else {
        eprintln!("SKIPPED: {} not found", dir.display());
        return Vec::new();
    };
    let mut paths: Vec<_> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ppf"))
        .collect();
    paths.sort();
    paths
}

/// Uniform numbers in [0, 1) from a xorshift64 generator seeded with `seed` (non-zero).
pub(crate) fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Calls `f(path, glyph name, figure)` for every glyph of the given fonts that prepares.
pub(crate) fn for_each_figure(
    paths: &[PathBuf],
    mut f: impl FnMut(&std::path::Path, &str, &crate::PreparedFigure),
) {
    for path in paths {
        let font = prismtext_ppf::read_ppf(path).expect("font");
        for g in &font.glyphs {
            if let Ok(fig) = crate::PreparedFigure::new(g, font.info.fill_rule) {
                f(path, &g.name, &fig);
            }
        }
    }
}
