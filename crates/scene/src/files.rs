//! Opening the files a scene names: lookup order and text decoding.

use std::path::{Path, PathBuf};

use crate::error::Error;
use crate::model::Location;

/// The largest scene file, or file a scene names, that is read: 256 MiB.
pub(crate) const MAX_FILE_BYTES: u64 = 256 << 20;

/// Reads a text file. Valid UTF-8 is taken as is; anything else is decoded as Latin-1 (each byte
/// one character, which is what the 1990s files and the original's byte codes mean) and the
/// second value says so, for a warning.
pub(crate) fn read_text(path: &Path) -> std::io::Result<(String, bool)> {
    // Only regular files: a scene naming /dev/zero or a FIFO must not hang or exhaust memory.
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "not a regular file",
        ));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "{} bytes, more than the {MAX_FILE_BYTES} a scene file may have",
                meta.len()
            ),
        ));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // (Bounded even if the file grows while it is read.)
    std::io::Read::read_to_end(
        &mut std::io::Read::take(std::fs::File::open(path)?, MAX_FILE_BYTES),
        &mut bytes,
    )?;
    match String::from_utf8(bytes) {
        Ok(s) => Ok((s, false)),
        Err(e) => Ok((e.into_bytes().iter().map(|&b| b as char).collect(), true)),
    }
}

/// Looks `name` up next to the scene, then in the working directory, and reads it. The error
/// names the record (`at`) and every place that was tried.
pub(crate) fn open_named(
    name: &str,
    base_dir: Option<&Path>,
    what: &'static str,
    at: &Location,
) -> Result<(PathBuf, String, bool), Error> {
    let tried = candidates(name, base_dir);
    let mut last_err = None;
    for path in &tried {
        match read_text(path) {
            Ok((text, latin1)) => return Ok((path.clone(), text, latin1)),
            Err(e) => last_err = Some((path.clone(), e)),
        }
    }
    let (path, source) = last_err.unwrap_or_else(|| {
        (
            PathBuf::from(name),
            std::io::Error::new(std::io::ErrorKind::NotFound, "empty file name"),
        )
    });
    let source = if tried.len() > 1 {
        let list: Vec<String> = tried.iter().map(|p| p.display().to_string()).collect();
        std::io::Error::new(
            source.kind(),
            format!("{source} (tried {})", list.join(", ")),
        )
    } else {
        source
    };
    Err(Error::Io {
        location: at.clone(),
        what,
        path,
        source,
    })
}

/// The paths tried for `name`, in order (duplicates removed).
pub(crate) fn candidates(name: &str, base_dir: Option<&Path>) -> Vec<PathBuf> {
    let p = Path::new(name);
    if p.is_absolute() {
        return vec![p.to_path_buf()];
    }
    let mut out = Vec::new();
    if let Some(dir) = base_dir {
        if dir != Path::new(".") {
            out.push(dir.join(p));
        }
    }
    let here = p.to_path_buf();
    if !out.contains(&here) {
        out.push(here);
    }
    out
}
