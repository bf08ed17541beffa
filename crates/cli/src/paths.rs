//! Checks on the paths a command is given, made before any work.

use std::path::{Path, PathBuf};

/// The file a path names once it exists: the canonical path, or for a file not yet there its
/// canonical folder joined with its name.
fn resolved(p: &Path) -> Option<PathBuf> {
    if let Ok(c) = p.canonicalize() {
        return Some(c);
    }
    let name = p.file_name()?;
    let parent = match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    Some(parent.canonicalize().ok()?.join(name))
}

/// Refuses an output path that names one of the inputs (writing it would destroy the input).
pub(crate) fn output_is_not_an_input(output: &Path, inputs: &[&Path]) -> anyhow::Result<()> {
    let Some(out) = resolved(output) else {
        return Ok(());
    };
    for input in inputs {
        if input.canonicalize().ok().as_deref() == Some(out.as_path()) {
            anyhow::bail!(
                "{}: the output is the input {}; refusing to overwrite it",
                output.display(),
                input.display()
            );
        }
    }
    Ok(())
}
