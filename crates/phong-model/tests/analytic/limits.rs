//! `Limits`: work refused up front with a clear message. The defaults, each bound at its edge
//! (the last value accepted and the first refused), and the memory estimate of a whole scene.

use phong_model::limits::{BYTES_PER_PIXEL, BYTES_PER_TRIANGLE};
use phong_model::{LimitError, Limits, Mesh, Object, RenderError, Scene, Vec3};
use std::sync::Arc;

/// The default limits: 32768 a side, 2²⁸ pixels, 65536 samples, 10⁸ triangles, 16 GiB.
#[test]
fn default_limits() {
    let l = Limits::default();
    assert_eq!(
        (
            l.max_side,
            l.max_pixels,
            l.max_samples,
            l.max_triangles,
            l.max_memory_bytes
        ),
        (32_768, 268_435_456, 65_536, 100_000_000, 17_179_869_184)
    );
}

/// The pixel count: 16384 × 16384 = 2²⁸ is exactly the limit and passes; one more row is over.
#[test]
fn pixel_count_edge() {
    let l = Limits::default();
    assert_eq!(
        (
            l.check_image(16_384, 16_384, 1).is_ok(),
            l.check_image(16_384, 16_385, 1).is_ok()
        ),
        (true, false)
    );
}

/// A side over 32768 is refused even when the pixel count is small (32769 × 1).
#[test]
fn long_side_is_refused() {
    let e = Limits::default().check_image(32_769, 1, 1).unwrap_err();
    assert_eq!(e.what, "the resolution");
}

/// An empty image is refused: 0 × 10 and 10 × 0.
#[test]
fn empty_image_is_refused() {
    let l = Limits::default();
    assert!(l.check_image(0, 10, 1).is_err() && l.check_image(10, 0, 1).is_err());
}

/// Samples per pixel run from 1 to the limit: 0 and 65537 are refused, 1 and 65536 pass.
#[test]
fn samples_edge() {
    let l = Limits::default();
    let ok: Vec<bool> = [0, 1, 65_536, 65_537]
        .iter()
        .map(|&s| l.check_image(8, 8, s).is_ok())
        .collect();
    assert_eq!(ok, [false, true, true, false]);
}

/// The image's memory: 10 × 10 pixels need 100 · 20 B = 2000 B; with a 2000 B limit that
/// passes and 10 × 11 (2200 B) is refused.
#[test]
fn image_memory_edge() {
    let l = Limits {
        max_memory_bytes: 100 * BYTES_PER_PIXEL,
        ..Limits::default()
    };
    assert_eq!(
        (
            l.check_image(10, 10, 1).is_ok(),
            l.check_image(10, 11, 1).is_ok()
        ),
        (true, false)
    );
}

/// The triangle count: 10⁸ passes, 10⁸ + 1 is refused.
#[test]
fn triangle_count_edge() {
    let l = Limits::default();
    assert_eq!(
        (
            l.check_triangles(100_000_000).is_ok(),
            l.check_triangles(100_000_001).is_ok()
        ),
        (true, false)
    );
}

/// The meshes' memory: 10 triangles need 10 · 160 B = 1600 B, so an 1600 B limit takes 10 and
/// refuses 11.
#[test]
fn triangle_memory_edge() {
    let l = Limits {
        max_memory_bytes: 10 * BYTES_PER_TRIANGLE,
        ..Limits::default()
    };
    assert_eq!(
        (l.check_triangles(10).is_ok(), l.check_triangles(11).is_ok()),
        (true, false)
    );
}

/// A 10 × 10 scene with one 10-triangle mesh.
fn small_scene() -> Scene {
    let mut scene = Scene::default();
    scene.settings.width = 10;
    scene.settings.height = 10;
    scene.objects.push(Object::Mesh(Arc::new(Mesh {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
        triangles: vec![[0, 1, 2]; 10],
        triangle_materials: vec![0; 10],
        ..Mesh::default()
    })));
    scene
}

/// A scene's memory is the image plus the meshes: 100 · 20 + 10 · 160 = 3600 B, which each
/// passes alone under a 3599 B limit; together they are refused, and 3600 B passes.
#[test]
fn scene_memory_adds_image_and_meshes() {
    let with = |max_memory_bytes| Limits {
        max_memory_bytes,
        ..Limits::default()
    };
    let scene = small_scene();
    assert_eq!(
        (
            with(3_599).check_scene(&scene).is_ok(),
            with(3_600).check_scene(&scene).is_ok()
        ),
        (false, true)
    );
}

/// The message names what, the value, the limit and the way out.
#[test]
fn error_message_names_value_limit_and_hint() {
    let e = Limits::default().check_image(8, 8, 70_000).unwrap_err();
    assert_eq!(
        e.to_string(),
        "samples per pixel is 70000, but the limit is 1 to 65536: \
         use fewer samples, or raise PHONG_MAX_SAMPLES"
    );
}

/// A render refused by a limit reports the limit's own message.
#[test]
fn render_error_wraps_the_limit_error() {
    let e: LimitError = Limits::default().check_triangles(100_000_001).unwrap_err();
    let message = e.to_string();
    assert_eq!(RenderError::from(e).to_string(), message);
}
