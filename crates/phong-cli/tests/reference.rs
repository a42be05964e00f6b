//! The independent reference check: `phong render --backend trace` against an `f64` evaluator.
//!
//! The evaluator (`reference/evaluator/`) is written from `MODEL.md` alone and shares no code
//! with the phong crates. For every scene in `tests/reference/` the binary writes a linear,
//! unclamped EXR; each pixel must match the evaluator's value within
//! `|a − b| ≤ REL_TOL·max(1, |b|)` in every channel, on at least `MIN_FRACTION` of the pixels.
//! The remaining pixels are where `f32` and `f64` may legitimately disagree: a silhouette or
//! shadow edge that a ray grazes, or the rim of a spot cone.

#[path = "reference/evaluator/mod.rs"]
mod evaluator;

mod common;

use evaluator::scene::Scene;
use evaluator::{parse_scene, render, V3};

/// The per-channel tolerance, relative above 1 and absolute below.
const REL_TOL: f64 = 2e-3;
/// The fraction of pixels that must be within tolerance.
const MIN_FRACTION: f64 = 0.995;
/// How many of the worst pixels a failure prints.
const WORST_SHOWN: usize = 10;

/// The scenes this file checks, one test each; `every_scene_file_is_checked` keeps it complete.
const SCENES: [&str; 4] = [
    "local_phong.toml",
    "local_blinn.toml",
    "shadows.toml",
    "mirrors_glass.toml",
];

/// One pixel that is out of tolerance: where, what phong gave, what the evaluator gave.
struct Miss {
    x: usize,
    y: usize,
    got: [f32; 3],
    want: V3,
    /// The largest `|a − b| / max(1, |b|)` over the channels.
    rel_err: f64,
}

/// Renders `name` with the binary and compares every pixel with the evaluator.
fn check_scene(name: &str) {
    check_scene_with(name, &[], |_| {});
}

/// As `check_scene`, passing `extra` command-line options to phong and applying the same
/// change to the evaluator's scene with `adjust`.
fn check_scene_with(name: &str, extra: &[&str], adjust: impl FnOnce(&mut Scene)) {
    let path = common::tests_dir("reference").join(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let mut scene = parse_scene(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
    adjust(&mut scene);
    let expected = render(&scene);

    let dir = tempfile::tempdir().expect("temporary directory");
    let out = dir.path().join("out.exr");
    common::render_with_phong(&path, &out, extra);
    let image = common::read_exr(&out);
    let (w, h) = (scene.render.width as usize, scene.render.height as usize);
    assert_eq!(
        (image.width, image.height),
        (w, h),
        "{name}: EXR size differs from the scene's"
    );

    let mut misses: Vec<Miss> = Vec::new();
    let mut max_err: f64 = 0.0;
    for (i, (got, want)) in image.pixels.iter().zip(&expected).enumerate() {
        let rel_err = pixel_error(got, *want);
        max_err = max_err.max(rel_err);
        // A NaN error (phong wrote a non-finite value) is a miss too.
        if rel_err.is_nan() || rel_err > REL_TOL {
            misses.push(Miss {
                x: i % w,
                y: i / w,
                got: *got,
                want: *want,
                rel_err,
            });
        }
    }
    let total = w * h;
    let fraction = (total - misses.len()) as f64 / total as f64;
    println!(
        "{name}: {:.4} % of {total} pixels within tolerance, largest error {max_err:.3e}",
        100.0 * fraction
    );
    if fraction < MIN_FRACTION {
        misses.sort_by(|a, b| b.rel_err.total_cmp(&a.rel_err));
        let worst: Vec<String> = misses
            .iter()
            .take(WORST_SHOWN)
            .map(|m| {
                format!(
                    "  ({:>3},{:>3}) phong {:?} evaluator [{:.6}, {:.6}, {:.6}] rel err {:.3e}",
                    m.x, m.y, m.got, m.want.x, m.want.y, m.want.z, m.rel_err
                )
            })
            .collect();
        panic!(
            "{name}: only {:.3} % of pixels within {REL_TOL}·max(1,|b|) (need {:.1} %); \
             {} misses, worst:\n{}",
            100.0 * fraction,
            100.0 * MIN_FRACTION,
            misses.len(),
            worst.join("\n")
        );
    }
}

/// The largest per-channel `|a − b| / max(1, |b|)`, NaN if phong's value is not finite.
fn pixel_error(got: &[f32; 3], want: V3) -> f64 {
    let mut worst: f64 = 0.0;
    for (&a, b) in got.iter().zip(want.to_array()) {
        let a = f64::from(a);
        if !a.is_finite() {
            return f64::NAN;
        }
        worst = worst.max((a - b).abs() / b.abs().max(1.0));
    }
    worst
}

#[test]
fn every_scene_file_is_checked() {
    // A scene added to tests/reference/ without a test here would silently check nothing.
    let on_disk: Vec<String> = common::scene_files(&common::tests_dir("reference"))
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    let mut listed: Vec<String> = SCENES.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(on_disk, listed);
}

#[test]
fn local_illumination_phong_matches_the_evaluator() {
    check_scene("local_phong.toml");
}

#[test]
fn local_illumination_blinn_matches_the_evaluator() {
    check_scene("local_blinn.toml");
}

#[test]
fn shadows_match_the_evaluator() {
    check_scene("shadows.toml");
}

#[test]
fn mirrors_and_glass_match_the_evaluator() {
    check_scene("mirrors_glass.toml");
}

#[test]
fn command_line_overrides_match_the_evaluator() {
    // `--shadows off --width 80 --height 60` must act exactly like editing `[render]`: the
    // shadowed scene, re-rendered at a different size and aspect without shadows.
    check_scene_with(
        "shadows.toml",
        &["--shadows", "off", "--width", "80", "--height", "60"],
        |scene| {
            scene.render.shadows = false;
            scene.render.width = 80;
            scene.render.height = 60;
        },
    );
}
