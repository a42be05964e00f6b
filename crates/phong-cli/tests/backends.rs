//! The rasterizer agrees with the ray tracer where the two should: shadow-free,
//! reflection-free scenes, 8-bit output. At least 99 % of pixels within 2/255 in every channel
//! (the rest are at silhouettes, where a pixel centre falls on one side of an edge in one back
//! end and on the other in the other).
//!
//! Scenes: golden scenes without mirrors or glass (shadows off), the Phong-shaded example mesh,
//! a cube clipped beside the eye (`tests/agree/`), the Cornell box and five other models from
//! the shared assets (skipped with a message where they are absent), and any scene files listed
//! in `PHONG_AGREE_SCENES` (separated by `:`), e.g. the shared bench scenes.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn render(scene: &Path, backend: &str, out: &Path, extra: &[&str]) -> image::RgbImage {
    let o = Command::new(env!("CARGO_BIN_EXE_phong"))
        .arg("render")
        .arg(scene)
        .arg("-o")
        .arg(out)
        .args(["--backend", backend, "--shadows", "off", "--quiet"])
        .args(extra)
        .output()
        .expect("run phong");
    assert!(
        o.status.success(),
        "{backend} on {}: {}",
        scene.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    image::open(out).unwrap().to_rgb8()
}

fn agree(scene: &Path) {
    agree_with(scene, &[]);
}

/// [`agree`] with extra `phong render` options (a smaller image).
fn agree_with(scene: &Path, extra: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let t = render(scene, "trace", &dir.path().join("trace.png"), extra);
    let r = render(scene, "raster", &dir.path().join("raster.png"), extra);
    common::assert_agreement(&scene.display().to_string(), common::agreement(&t, &r));
}

fn workspace() -> PathBuf {
    common::crate_dir().join("../..")
}

/// Golden scenes without mirrors or glass, with shadows turned off.
#[test]
fn golden_scenes() {
    for name in ["lights", "blinn"] {
        agree(&common::tests_dir("golden").join(format!("{name}.toml")));
    }
}

/// The example mesh with smooth normals and Phong shading.
#[test]
fn example_mesh() {
    agree(&workspace().join("examples/scenes/shading-phong.toml"));
}

/// `name` under the shared assets, or `None` (with a message) where it is absent.
fn shared_asset(name: &str) -> Option<PathBuf> {
    let p = workspace().join("../shared/assets").join(name);
    if p.exists() {
        Some(p)
    } else {
        println!("skipped: {} is absent", p.display());
        None
    }
}

/// The Cornell box OBJ with the default rig.
#[test]
fn cornell_box() {
    if let Some(p) = shared_asset("mcguire-cornell-box/CornellBox-Original.obj") {
        agree(&p);
    }
}

/// A cube whose corner lies just behind the eye, in front of a mesh sphere (`tests/agree/`):
/// the faces clipped at the near plane reach the guard band with huge depth keys, and must still
/// lose the depth test where the sphere is nearer.
#[test]
fn clipped_faces_beside_the_eye() {
    agree(&common::tests_dir("agree").join("corner_behind_eye.toml"));
}

/// Models made by others, loaded with their default rig at 320×240: a glTF box with an
/// embedded texture, two glTF meshes, an OBJ subdivision torus and an OBJ with `w` components
/// (the lowest agreement of a sweep of every loadable shared asset, apart from the
/// single-triangle files, was vehicle_example's 99.82 %). Skipped where the assets are absent.
#[test]
fn shared_assets() {
    for name in [
        "khronos-gltf-samples/BoxTextured/glTF-Embedded/BoxTextured.gltf",
        "openmaterial-validation/objects/teapot_gold.gltf",
        "openmaterial-validation/objects/vehicle_example.gltf",
        "tinyobjloader-models/catmark_torus_creases0.obj",
        "tinyobjloader-models/cube-vertex-w-component.obj",
    ] {
        if let Some(p) = shared_asset(name) {
            agree_with(&p, &["--width", "320", "--height", "240"]);
        }
    }
}

/// Extra scenes from `PHONG_AGREE_SCENES`, for the big bench scenes that are not in the repo.
#[test]
fn listed_scenes() {
    let Ok(list) = std::env::var("PHONG_AGREE_SCENES") else {
        println!("no PHONG_AGREE_SCENES given");
        return;
    };
    for p in list.split(':').filter(|s| !s.is_empty()) {
        agree(Path::new(p));
    }
}
