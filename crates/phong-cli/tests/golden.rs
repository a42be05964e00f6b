//! Golden-image regression tests: `phong render --backend trace` to PNG against stored images.
//!
//! Each `tests/golden/<name>.toml` is rendered through the binary and compared with
//! `tests/golden/<name>.png`. Tolerance: every channel within `CHANNEL_TOL` (2/255) on at least
//! `MIN_FRACTION` (99.9 %) of the pixels, and no channel anywhere off by more than `MAX_DIFF`
//! (16/255). That absorbs `f32` rounding and libm differences between machines (a grazing ray
//! that flips at an edge) while still catching any change to the shading itself.
//!
//! On a mismatch `<name>.actual.png` and `<name>.diff.png` (absolute difference ×8) are written
//! to `golden-failures/` under Cargo's target tmp dir and the test fails with their paths. A
//! missing reference fails unless `PHONG_UPDATE_GOLDEN=1` is set, which (re)writes every
//! reference from the current binary: look at the new images before committing them.

mod common;

use image::{Rgb, RgbImage};
use std::path::{Path, PathBuf};

/// Per-channel difference (in 8-bit steps) that counts a pixel as equal.
const CHANNEL_TOL: u8 = 2;
/// The fraction of pixels that must be equal within `CHANNEL_TOL`.
const MIN_FRACTION: f64 = 0.999;
/// The largest per-channel difference allowed on any pixel.
const MAX_DIFF: u8 = 16;
/// How much the difference image amplifies `|actual − reference|`.
const DIFF_GAIN: u8 = 8;
/// The environment variable that (re)writes the references.
const UPDATE_VAR: &str = "PHONG_UPDATE_GOLDEN";

/// The scenes this file checks, one test each; `every_golden_scene_is_checked` keeps it complete.
const SCENES: [&str; 5] = ["antialias", "blinn", "lights", "mesh", "mirrors_glass"];

/// How an image compares with its reference.
#[derive(Debug)]
struct Comparison {
    /// Fraction of pixels with every channel within `CHANNEL_TOL`.
    fraction_equal: f64,
    /// The largest channel difference anywhere.
    max_diff: u8,
}

impl Comparison {
    fn passes(&self) -> bool {
        self.fraction_equal >= MIN_FRACTION && self.max_diff <= MAX_DIFF
    }
}

/// Compares two images of the same size channel by channel.
fn compare(actual: &RgbImage, reference: &RgbImage) -> Comparison {
    let mut equal = 0usize;
    let mut max_diff = 0u8;
    for (a, r) in actual.pixels().zip(reference.pixels()) {
        let worst =
            a.0.iter()
                .zip(r.0)
                .map(|(&x, y)| x.abs_diff(y))
                .max()
                .unwrap_or(0);
        max_diff = max_diff.max(worst);
        if worst <= CHANNEL_TOL {
            equal += 1;
        }
    }
    let total = (actual.width() * actual.height()) as usize;
    Comparison {
        fraction_equal: equal as f64 / total as f64,
        max_diff,
    }
}

/// `|actual − reference| × DIFF_GAIN`, saturating, per channel.
fn diff_image(actual: &RgbImage, reference: &RgbImage) -> RgbImage {
    RgbImage::from_fn(actual.width(), actual.height(), |x, y| {
        let (a, r) = (actual.get_pixel(x, y), reference.get_pixel(x, y));
        Rgb(std::array::from_fn(|c| {
            a.0[c].abs_diff(r.0[c]).saturating_mul(DIFF_GAIN)
        }))
    })
}

/// Where failure artefacts go: `<target tmp>/golden-failures/`.
fn failure_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("golden-failures")
}

fn load_rgb(path: &Path) -> RgbImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rgb8()
}

fn save(image: &RgbImage, path: &Path) {
    image
        .save(path)
        .unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
}

/// Renders `<name>.toml` to PNG and checks it against `<name>.png`.
fn check_golden(name: &str) {
    let golden = common::tests_dir("golden");
    let scene = golden.join(format!("{name}.toml"));
    let reference_path = golden.join(format!("{name}.png"));
    let dir = tempfile::tempdir().expect("temporary directory");
    let out = dir.path().join(format!("{name}.png"));
    common::render_with_phong(&scene, &out, &[]);
    let actual = load_rgb(&out);

    if std::env::var(UPDATE_VAR).is_ok_and(|v| v == "1") {
        save(&actual, &reference_path);
        println!("{name}: wrote {}", reference_path.display());
        return;
    }
    assert!(
        reference_path.is_file(),
        "{name}: no reference {} (run with {UPDATE_VAR}=1 to create it, then look at it)",
        reference_path.display()
    );
    let reference = load_rgb(&reference_path);

    let failures = failure_dir();
    let actual_path = failures.join(format!("{name}.actual.png"));
    let diff_path = failures.join(format!("{name}.diff.png"));
    if actual.dimensions() != reference.dimensions() {
        std::fs::create_dir_all(&failures).expect("create golden-failures dir");
        save(&actual, &actual_path);
        panic!(
            "{name}: size {:?} differs from the reference's {:?}; actual: {}",
            actual.dimensions(),
            reference.dimensions(),
            actual_path.display()
        );
    }
    let result = compare(&actual, &reference);
    println!("{name}: {result:?}");
    if !result.passes() {
        std::fs::create_dir_all(&failures).expect("create golden-failures dir");
        save(&actual, &actual_path);
        save(&diff_image(&actual, &reference), &diff_path);
        panic!(
            "{name}: {:.3} % of pixels within {CHANNEL_TOL}/255 (need {:.1} %), max diff \
             {}/255 (limit {MAX_DIFF}); actual: {}, diff ×{DIFF_GAIN}: {}",
            100.0 * result.fraction_equal,
            100.0 * MIN_FRACTION,
            result.max_diff,
            actual_path.display(),
            diff_path.display()
        );
    }
}

#[test]
fn every_golden_scene_is_checked() {
    // A scene added to tests/golden/ without a test here would silently check nothing.
    let on_disk: Vec<String> = common::scene_files(&common::tests_dir("golden"))
        .iter()
        .filter_map(|p| p.file_stem().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    assert_eq!(on_disk, SCENES);
}

#[test]
fn comparison_counts_a_pixel_off_by_three_as_unequal() {
    // One pixel of a 10×10 image off by 3 (> CHANNEL_TOL) in one channel: 99/100 are equal.
    let reference = RgbImage::from_pixel(10, 10, Rgb([100, 100, 100]));
    let mut one_off = reference.clone();
    one_off.put_pixel(3, 4, Rgb([100, 103, 100]));
    let fraction = compare(&one_off, &reference).fraction_equal;
    assert!((fraction - 0.99).abs() < 1e-12, "fraction {fraction}");
}

#[test]
fn comparison_rejects_one_pixel_beyond_max_diff() {
    // 1 pixel of 100×100 off by 17 > MAX_DIFF: 99.99 % are equal, but the outlier fails it.
    let reference = RgbImage::from_pixel(100, 100, Rgb([100, 100, 100]));
    let mut outlier = reference.clone();
    outlier.put_pixel(50, 50, Rgb([117, 100, 100]));
    assert!(!compare(&outlier, &reference).passes());
}

#[test]
fn comparison_accepts_a_uniform_two_step_offset() {
    // Every channel off by CHANNEL_TOL = 2 is within tolerance everywhere.
    let reference = RgbImage::from_pixel(10, 10, Rgb([100, 100, 100]));
    let shifted = RgbImage::from_pixel(10, 10, Rgb([102, 98, 102]));
    assert!(compare(&shifted, &reference).passes());
}

#[test]
fn diff_image_amplifies_by_eight_and_saturates() {
    // |103 − 100|·8 = 24; |0 − 255|·8 saturates at 255; equal channels give 0.
    let a = RgbImage::from_pixel(1, 1, Rgb([103, 0, 7]));
    let r = RgbImage::from_pixel(1, 1, Rgb([100, 255, 7]));
    assert_eq!(diff_image(&a, &r).get_pixel(0, 0).0, [24, 255, 0]);
}

#[test]
fn exr_bytes_do_not_depend_on_thread_count() {
    // The project promises the same bytes for any thread count; the 4-sample scene also
    // exercises the per-pixel sample pattern. The float EXR shows any difference an 8-bit PNG
    // would round away.
    let scene = common::tests_dir("golden").join("antialias.toml");
    let dir = tempfile::tempdir().expect("temporary directory");
    let render = |threads: &str| {
        let out = dir.path().join(format!("threads-{threads}.exr"));
        common::render_with_phong(&scene, &out, &["--threads", threads]);
        std::fs::read(&out).unwrap_or_else(|e| panic!("cannot read {}: {e}", out.display()))
    };
    assert!(
        render("1") == render("3"),
        "EXR bytes differ between 1 and 3 threads"
    );
}

#[test]
fn golden_antialias() {
    check_golden("antialias");
}

#[test]
fn golden_blinn() {
    check_golden("blinn");
}

#[test]
fn golden_lights() {
    check_golden("lights");
}

#[test]
fn golden_mesh() {
    check_golden("mesh");
}

#[test]
fn golden_mirrors_glass() {
    check_golden("mirrors_glass");
}
