//! Reader for RTrace 8.4.2 SFF scenes, text objects included.
//!
//! [`parse_scene`] turns scene text into a [`Scene`] (see [`model`] for the data model and its
//! conventions) plus [`Warning`]s; [`read_scene`] reads a file. Data files named by the scene
//! (patches, polygons, triangles, text commands, colour maps) are looked up relative to the scene
//! file's directory, then the working directory ([`resolve_data_file`]). Fonts and encodings are
//! *not* opened here: text runs carry their file names for the renderer to resolve.
//!
//! The accepted dialect, and where it is more lenient than the original, is described in the
//! crate's README.

mod cursor;
pub mod error;
mod files;
pub mod model;
mod parse;
mod warning;

pub use error::{Error, Found, Note};
pub use model::*;
pub use warning::{Warning, WarningKind};

use std::path::{Path, PathBuf};

/// Parses scene text. `path` names the file for messages and is the base for data files (its
/// directory); `None` reports positions as `<input>` and looks data files up in the working
/// directory only.
pub fn parse_scene(text: &str, path: Option<&Path>) -> Result<(Scene, Vec<Warning>), Error> {
    parse::parse(text, path)
}

/// Reads and parses a scene file. A file that is not valid UTF-8 is read as Latin-1 (one byte,
/// one character, as the original's byte codes mean), with a warning.
pub fn read_scene(path: &Path) -> Result<(Scene, Vec<Warning>), Error> {
    let (text, latin1) = files::read_text(path).map_err(|source| Error::Io {
        location: Location {
            file: path.into(),
            line: 0,
            column: 0,
        },
        what: "scene",
        path: path.to_path_buf(),
        source,
    })?;
    let (scene, mut warnings) = parse_scene(&text, Some(path))?;
    if latin1 {
        warnings.insert(
            0,
            Warning {
                location: Location {
                    file: path.into(),
                    line: 1,
                    column: 1,
                },
                kind: WarningKind::Latin1,
            },
        );
    }
    Ok((scene, warnings))
}

/// Finds a file named in a scene: `name` itself if absolute, else `base_dir/name` if that
/// exists, else `name` relative to the working directory if that exists. Returns `None` when
/// neither exists (the renderer then tries its own directories, e.g. the project's `fonts/`).
pub fn resolve_data_file(name: &str, base_dir: Option<&Path>) -> Option<PathBuf> {
    let p = Path::new(name);
    if p.is_absolute() {
        return p.exists().then(|| p.to_path_buf());
    }
    if let Some(dir) = base_dir {
        let q = dir.join(p);
        if q.exists() {
            return Some(q);
        }
    }
    p.exists().then(|| p.to_path_buf())
}
