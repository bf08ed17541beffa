//! Where fonts and encodings are looked for: next to the scene file, then the working
//! directory, then the project's `fonts/` and `encodings/` directories.
//!
//! The project directory is, in order: `$PRISMTEXT_DATA`; the first ancestor (up to four levels)
//! of the running executable that has a `fonts/` directory (an installed or `cargo run`
//! binary); the workspace this crate was compiled in (`CARGO_MANIFEST_DIR/../..`).

use std::path::{Path, PathBuf};

/// The project data directories that exist, most specific first (see the module docs).
pub fn data_dirs() -> Vec<PathBuf> {
    let mut dirs = Vec::new();
    if let Some(d) = std::env::var_os("PRISMTEXT_DATA") {
        dirs.push(PathBuf::from(d));
    }
    if let Ok(exe) = std::env::current_exe() {
        let mut p = exe.parent().map(Path::to_path_buf);
        for _ in 0..4 {
            let Some(dir) = p else { break };
            if dir.join("fonts").is_dir() {
                dirs.push(dir.clone());
                break;
            }
            p = dir.parent().map(Path::to_path_buf);
        }
    }
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    if let Some(root) = manifest.parent().and_then(Path::parent) {
        dirs.push(root.to_path_buf());
    }
    let mut seen = Vec::new();
    dirs.retain(|d| {
        let key = d.canonicalize().unwrap_or_else(|_| d.clone());
        let fresh = d.is_dir() && !seen.contains(&key);
        seen.push(key);
        fresh
    });
    dirs
}

/// The directories searched for a scene's fonts and encodings.
#[derive(Clone, Debug, Default)]
pub struct SearchPaths {
    /// The scene file's directory, searched first.
    pub scene_dir: Option<PathBuf>,
    /// Project data directories (their `fonts/` and `encodings/` are searched last).
    pub data_dirs: Vec<PathBuf>,
}

impl SearchPaths {
    /// Scene directory plus the default project directories.
    pub fn for_scene(scene_dir: Option<&Path>) -> Self {
        SearchPaths {
            scene_dir: scene_dir.map(Path::to_path_buf),
            data_dirs: data_dirs(),
        }
    }

    /// Finds a font file by the name a scene gives.
    pub fn font(&self, name: &str) -> Option<PathBuf> {
        self.find(name, "fonts")
    }

    /// Finds an encoding file by the name a scene gives.
    pub fn encoding(&self, name: &str) -> Option<PathBuf> {
        self.find(name, "encodings")
    }

    /// Every place `name` was looked for (for error messages).
    pub fn tried(&self, name: &str, sub: &str) -> Vec<PathBuf> {
        let mut v = Vec::new();
        if Path::new(name).is_absolute() {
            v.push(PathBuf::from(name));
            return v;
        }
        if let Some(d) = &self.scene_dir {
            v.push(d.join(name));
        }
        v.push(PathBuf::from(name));
        for d in &self.data_dirs {
            v.push(d.join(sub).join(name));
        }
        v
    }

    fn find(&self, name: &str, sub: &str) -> Option<PathBuf> {
        if let Some(p) = prismtext_scene::resolve_data_file(name, self.scene_dir.as_deref()) {
            return Some(p);
        }
        if Path::new(name).is_absolute() {
            return None;
        }
        self.data_dirs
            .iter()
            .map(|d| d.join(sub).join(name))
            .find(|p| p.is_file())
    }
}
