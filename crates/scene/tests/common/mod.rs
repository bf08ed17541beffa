//! Shared helpers of the integration tests.
#![allow(dead_code)]

use prismtext_scene::*;
use std::path::Path;

/// A complete scene around an Objects list body (lines 17.. of the result).
pub fn scene_with_objects(objects: &str) -> String {
    format!(
        "View\n25 25 7\n0 0 0\n0 1 0\n30 30\nColors\n0.2 0.6 0.8\n0.1 0.1 0.1\nLights\n\
         1 0 60 60 0.9 0.9 0.9\n\nSurfaces\n1 0.9 0.2 0.2 0.99 0.99 0.99 0 0 0 0 0 0 0 0\n\
         1 0.9 0.9 0.9 0.5 0.5 0.5 0.5 0.5 0.5 50 1 0 0 0\n\nObjects\n{objects}"
    )
}

/// Line number of the first object line in [`scene_with_objects`].
pub const FIRST_OBJECT_LINE: u32 = 17;

/// Parses with the file name `scene.sff`.
pub fn parse(text: &str) -> Result<(Scene, Vec<Warning>), Error> {
    parse_scene(text, Some(Path::new("scene.sff")))
}

/// The error message of a scene that must fail.
pub fn error_of(text: &str) -> String {
    match parse(text) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// The text runs of the `n`-th top-level object.
pub fn runs(scene: &Scene, n: usize) -> &[TextRun] {
    match &scene.objects[n].kind {
        ObjectKind::Text(r) => r,
        k => panic!("object {n} is not text: {k:?}"),
    }
}
