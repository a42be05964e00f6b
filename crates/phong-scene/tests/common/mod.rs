//! Helpers shared by the integration tests: loading TOML text under a fixed name, and finding
//! the test data and the shared assets.

#![allow(dead_code)]

use phong_scene::{load_str, LoadOptions, Loaded, SceneError};
use std::path::{Path, PathBuf};

/// Loads `text` as if it were the file `scene.toml` in the current folder.
pub fn load_text(text: &str) -> Result<Loaded, SceneError> {
    load_str(text, Path::new("scene.toml"), &LoadOptions::default())
}

/// Loads `text` expecting an error, and returns it.
pub fn error_of(text: &str) -> SceneError {
    match load_text(text) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => e,
    }
}

/// `(line, column)` of an error.
pub fn line_col(e: &SceneError) -> (Option<u32>, Option<u32>) {
    let l = e.location().expect("the error has a location");
    (l.line, l.column)
}

/// This crate's `tests/data` folder.
pub fn data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("data")
}

/// The workspace root (two levels above this crate).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join("..")
}

/// `<workspace root>/../shared/assets`, or `None` (with a message) where it is not there.
pub fn assets() -> Option<PathBuf> {
    let dir = workspace().join("..").join("shared").join("assets");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("skipped: {} is not there", dir.display());
        None
    }
}

/// Whether two vectors agree to `eps` in every component.
pub fn close(a: glam::Vec3, b: glam::Vec3, eps: f32) -> bool {
    (a - b).abs().max_element() <= eps
}
