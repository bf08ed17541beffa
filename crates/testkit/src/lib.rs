//! Test support shared by the workspace's crates (a dev-dependency only).
//!
//! Tests run on material committed in the repository ([`repo_path`]); material in `../shared`
//! beside the repository ([`shared_path`]) adds to it. When that material is absent a test says
//! so in `cargo test`'s output ([`skip`] writes past libtest's output capture), and fails
//! instead when `PRISMTEXT_REQUIRE_SHARED=1` is set (CI sets it: CI always has `../shared`).

use std::io::Write;
use std::path::{Path, PathBuf};

/// The environment variable that turns a missing `../shared` into a test failure.
pub const REQUIRE_SHARED_VAR: &str = "PRISMTEXT_REQUIRE_SHARED";

/// The repository's root folder (canonical, so messages name plain paths).
pub fn repo_root() -> &'static Path {
    static ROOT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    ROOT.get_or_init(|| {
        // This crate lives at `crates/testkit`.
        let p = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        p.canonicalize().unwrap_or_else(|_| p.to_path_buf())
    })
}

/// A file or folder committed in the repository (`rel` relative to its root). Panics when it is
/// missing: a test must not pass on a broken checkout.
pub fn repo_path(rel: &str) -> PathBuf {
    let p = repo_root().join(rel);
    assert!(
        p.exists(),
        "{} is missing: the checkout is incomplete (it is committed in the repository)",
        p.display()
    );
    p
}

/// The `.ppf` fonts committed in `fonts/`, sorted (at least one, or a panic).
pub fn shipped_fonts() -> Vec<PathBuf> {
    let fonts = files_with_extension(&repo_path("fonts"), "ppf");
    assert!(
        !fonts.is_empty(),
        "no .ppf fonts in the repository's fonts/"
    );
    fonts
}

/// Whether `PRISMTEXT_REQUIRE_SHARED=1` is set.
pub fn shared_required() -> bool {
    std::env::var(REQUIRE_SHARED_VAR).is_ok_and(|v| v == "1")
}

/// The `../shared` folder beside the repository, if it is there.
pub fn shared_root() -> Option<PathBuf> {
    let p = repo_root().parent()?.join("shared");
    p.is_dir().then_some(p)
}

/// A path inside `../shared` (`rel` relative to it) for the test or check named `what`.
///
/// Absent: fails when `PRISMTEXT_REQUIRE_SHARED=1`, else prints a visible `SKIPPED` line and
/// returns `None`.
pub fn shared_path(rel: &str, what: &str) -> Option<PathBuf> {
    let shared = match repo_root().parent() {
        Some(parent) => parent.join("shared"),
        None => repo_root().join("../shared"),
    };
    let p = shared.join(rel);
    if p.exists() {
        return Some(p);
    }
    assert!(
        !shared_required(),
        "{what}: {} is missing and {REQUIRE_SHARED_VAR}=1",
        p.display()
    );
    skip(
        what,
        &format!(
            "{} not found (no ../shared beside the project)",
            p.display()
        ),
    );
    None
}

/// The legacy RTrace fonts (`../shared/rtrace/fonts/*.ppf`), sorted; empty (after a visible
/// skip, or a failure under `PRISMTEXT_REQUIRE_SHARED=1`) when absent, a failure when the
/// folder is there but holds no font.
pub fn legacy_fonts(what: &str) -> Vec<PathBuf> {
    let Some(dir) = shared_path("rtrace/fonts", what) else {
        return Vec::new();
    };
    let fonts = files_with_extension(&dir, "ppf");
    assert!(
        !fonts.is_empty(),
        "{what}: no .ppf fonts in {}",
        dir.display()
    );
    fonts
}

/// Writes `SKIPPED <what>: <why>` to the process's standard error directly, not through
/// `eprintln!`, which libtest captures and hides for passing tests.
pub fn skip(what: &str, why: &str) {
    let mut err = std::io::stderr().lock();
    let _ = writeln!(err, "SKIPPED {what}: {why}");
}

/// Asserts that a test checked at least `min` items (`unit`: "rays", "glyphs", ...) and returns
/// the count, so a test cannot pass having checked nothing.
#[track_caller]
pub fn assert_checked(count: usize, min: usize, unit: &str) -> usize {
    assert!(
        count >= min,
        "checked {count} {unit}, expected at least {min}: the test ran on too little material"
    );
    count
}

/// The files in `dir` ending in `.ext`, sorted.
pub fn files_with_extension(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    v.sort();
    v
}
