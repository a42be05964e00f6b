//! Helpers shared by the binary-level tests: where things are, running `phong`, reading EXRs,
//! and how two back ends' images are compared.

// Each test crate (reference, golden) uses a different subset of these helpers.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The largest difference, in 8-bit steps, that counts as two back ends agreeing on a pixel.
pub const TOLERANCE: u8 = 2;
/// The fraction of pixels two back ends that should agree must agree on (the rest are at
/// silhouettes, where a sample falls on one side of an edge in one back end and on the other
/// in the other).
pub const MIN_AGREEING: f64 = 0.99;

/// The fraction of pixels where every channel of `a` is within [`TOLERANCE`] of `b`'s.
pub fn agreement(a: &image::RgbImage, b: &image::RgbImage) -> f64 {
    assert_eq!(a.dimensions(), b.dimensions(), "images of different sizes");
    let total = (a.width() * a.height()) as usize;
    let bad = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > TOLERANCE))
        .count();
    1.0 - bad as f64 / total as f64
}

/// Prints `fraction` (of [`agreement`]) for `what` and fails the test below [`MIN_AGREEING`].
pub fn assert_agreement(what: &str, fraction: f64) {
    println!("{what}: {:.4} % of pixels agree", 100.0 * fraction);
    assert!(
        fraction >= MIN_AGREEING,
        "{what}: only {:.3} % of pixels within {TOLERANCE}/255",
        100.0 * fraction
    );
}

/// The directory of this crate (`crates/phong-cli`).
pub fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The `tests/<name>` folder of this crate.
pub fn tests_dir(name: &str) -> PathBuf {
    crate_dir().join("tests").join(name)
}

/// Every `*.toml` file in `dir`, sorted by name so the order is stable.
pub fn scene_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .filter_map(|entry| entry.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|ext| ext == "toml"))
        .collect();
    files.sort();
    files
}

/// Runs `phong render SCENE -o OUT --backend trace --quiet EXTRA…` and fails the test with the
/// command's output if it does not exit 0.
pub fn render_with_phong(scene: &Path, out: &Path, extra: &[&str]) {
    let output = Command::new(env!("CARGO_BIN_EXE_phong"))
        .arg("render")
        .arg(scene)
        .arg("-o")
        .arg(out)
        .args(["--backend", "trace", "--quiet"])
        .args(extra)
        .output()
        .unwrap_or_else(|e| panic!("cannot run phong: {e}"));
    assert!(
        output.status.success(),
        "phong render {} failed ({}):\nstdout: {}\nstderr: {}",
        scene.display(),
        output.status,
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr),
    );
    assert!(
        out.is_file(),
        "phong exited 0 but wrote no {}",
        out.display()
    );
}

/// A linear float image read back from an EXR.
pub struct FloatImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// RGB, row by row from the top-left.
    pub pixels: Vec<[f32; 3]>,
}

/// Reads the first RGB(A) layer of an EXR file as `f32`.
pub fn read_exr(path: &Path) -> FloatImage {
    use exr::prelude::read_first_rgba_layer_from_file;
    let image = read_first_rgba_layer_from_file(
        path,
        |size, _channels| FloatImage {
            width: size.width(),
            height: size.height(),
            pixels: vec![[0.0; 3]; size.width() * size.height()],
        },
        |img: &mut FloatImage, pos, (r, g, b, _a): (f32, f32, f32, f32)| {
            let w = img.width;
            img.pixels[pos.y() * w + pos.x()] = [r, g, b];
        },
    )
    .unwrap_or_else(|e| panic!("cannot read {} as EXR: {e}", path.display()));
    image.layer_data.channel_data.pixels
}
