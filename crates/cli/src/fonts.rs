//! `--font` lookup for `text` and `sheet`: a path, a name in the project's fonts/, or the default
//! font.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use prismtext_render::text::{data_dirs, FontLibrary, LoadedFont, SearchPaths};

/// Loads `--font` (a path or a name in the project's fonts/), or the default font.
pub(crate) fn load_font(name: Option<&str>) -> anyhow::Result<Arc<LoadedFont>> {
    let mut lib = FontLibrary::new(SearchPaths::for_scene(None));
    match name {
        Some(n) if Path::new(n).is_file() => lib.font_at(Path::new(n)).map_err(anyhow::Error::from),
        Some(n) => lib.font(n).map_err(anyhow::Error::from),
        None => {
            let path = default_font().ok_or_else(|| {
                anyhow::anyhow!(
                    "no default font: no .ppf in the project's fonts/ (looked in {}); pass --font",
                    data_dirs()
                        .iter()
                        .map(|d| d.join("fonts").display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })?;
            lib.font_at(&path).map_err(anyhow::Error::from)
        }
    }
}

/// fonts/DejaVuSans.ppf of the first data directory that has it, else the first .ppf there.
fn default_font() -> Option<PathBuf> {
    for d in data_dirs() {
        let dir = d.join("fonts");
        let preferred = dir.join("DejaVuSans.ppf");
        if preferred.is_file() {
            return Some(preferred);
        }
        let mut all: Vec<PathBuf> = std::fs::read_dir(&dir)
            .into_iter()
            .flatten()
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "ppf"))
            .collect();
        all.sort();
        if let Some(p) = all.into_iter().next() {
            return Some(p);
        }
    }
    None
}
