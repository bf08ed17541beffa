//! Helpers shared by the unit tests: font locations and a small random generator.

use std::path::PathBuf;

/// The given fonts of the repository's `fonts/` (a panic when one is missing: the checkout is
/// broken).
pub(crate) fn shipped_fonts(names: &[&str]) -> Vec<PathBuf> {
    names
        .iter()
        .map(|f| prismtext_testkit::repo_path(&format!("fonts/{f}")))
        .collect()
}

/// Every `.ppf` of the legacy fonts in `../shared/rtrace/fonts`, sorted; empty when that folder
/// is absent, after a visible skip naming the running test (libtest names each test's thread
/// after it), or a failure under `PRISMTEXT_REQUIRE_SHARED=1`.
pub(crate) fn legacy_fonts() -> Vec<PathBuf> {
    let thread = std::thread::current();
    prismtext_testkit::legacy_fonts(thread.name().unwrap_or("a unit test on legacy fonts"))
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
