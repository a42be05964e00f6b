//! The GPU back end (`--backend gpu`) agrees with the CPU rasterizer: at least 99 % of pixels
//! within 2/255 in every channel on the golden scenes, the shading-mode examples, the Cornell box
//! (where the shared assets exist) and any scenes listed in `PHONG_AGREE_SCENES` (the generated
//! bench scenes), all with shadows off and at 160×120 (lavapipe is slow, CI has two cores); and
//! with shadows on (shadow maps in both back ends) on the golden scenes and a sphere over a
//! plane under a spot, a directional and a point light.
//!
//! Where no GPU adapter exists these tests print that they were skipped and why; with
//! `PHONG_REQUIRE_GPU=1` (set by `.ci/run`) they fail instead.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The test image size.
const SIZE: [&str; 4] = ["--width", "160", "--height", "120"];
/// What the CLI says where there is no adapter.
const NO_ADAPTER: &str = "no GPU adapter found";

fn phong(scene: &Path, backend: &str, shadows: &str, out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_phong"))
        .arg("render")
        .arg(scene)
        .arg("-o")
        .arg(out)
        .args(["--backend", backend, "--shadows", shadows, "--quiet"])
        .args(SIZE)
        .output()
        .expect("run phong")
}

fn require_gpu() -> bool {
    std::env::var("PHONG_REQUIRE_GPU").as_deref() == Ok("1")
}

/// The fraction of agreeing pixels, or `None` (after saying so) where no adapter exists.
fn agreement(scene: &Path, shadows: &str) -> Option<f64> {
    let dir = tempfile::tempdir().unwrap();
    let g = phong(scene, "gpu", shadows, &dir.path().join("gpu.png"));
    let stderr = String::from_utf8_lossy(&g.stderr);
    if !g.status.success() && stderr.contains(NO_ADAPTER) && !require_gpu() {
        println!("skipped {}: {}", scene.display(), stderr.trim());
        return None;
    }
    assert!(g.status.success(), "gpu on {}: {stderr}", scene.display());
    let r = phong(scene, "raster", shadows, &dir.path().join("raster.png"));
    assert!(
        r.status.success(),
        "raster on {}: {}",
        scene.display(),
        String::from_utf8_lossy(&r.stderr)
    );
    let gi = image::open(dir.path().join("gpu.png")).unwrap().to_rgb8();
    let ri = image::open(dir.path().join("raster.png"))
        .unwrap()
        .to_rgb8();
    Some(common::agreement(&gi, &ri))
}

fn agree(scene: &Path) {
    agree_with(scene, "off");
}

fn agree_with(scene: &Path, shadows: &str) {
    let Some(fraction) = agreement(scene, shadows) else {
        return;
    };
    let what = format!("{} (shadows {shadows})", scene.display());
    common::assert_agreement(&what, fraction);
}

fn workspace() -> PathBuf {
    common::crate_dir().join("../..")
}

/// Every golden scene (mirrors and glass are local-only in both back ends).
#[test]
fn golden_scenes() {
    for scene in common::scene_files(&common::tests_dir("golden")) {
        agree(&scene);
    }
}

/// Every golden scene with shadow maps on in both back ends.
#[test]
fn golden_scenes_with_shadows() {
    for scene in common::scene_files(&common::tests_dir("golden")) {
        agree_with(&scene, "on");
    }
}

/// A sphere over a plane under a spot, a directional and a point light: each casts its own
/// shadow of the sphere onto the plane (meshes casting shadows are in the golden `mesh.toml`).
#[test]
fn shadow_rig() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("shadows.toml");
    std::fs::write(&scene, SHADOW_RIG).unwrap();
    agree_with(&scene, "on");
}

/// The scene of [`shadow_rig`].
const SHADOW_RIG: &str = r#"
[camera]
eye = [0.0, 3.0, 6.0]
target = [0.0, 0.5, 0.0]
fov = 50.0

[render]
shadows = true

[material.floor]
diffuse = [0.8, 0.8, 0.8]
specular = [0.2, 0.2, 0.2]
shininess = 20.0

[material.ball]
diffuse = [0.9, 0.3, 0.2]
specular = [0.5, 0.5, 0.5]
shininess = 40.0

[[light]]
type = "ambient"
color = [0.1, 0.1, 0.1]

[[light]]
type = "spot"
position = [2.0, 4.0, 2.0]
direction = [-0.4, -1.0, -0.4]
cutoff = 35.0
color = [0.6, 0.6, 0.5]

[[light]]
type = "directional"
direction = [0.5, -1.0, -0.3]
color = [0.4, 0.4, 0.5]

[[light]]
type = "point"
position = [-2.5, 2.5, 1.0]
color = [0.5, 0.4, 0.4]

[[object]]
type = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "floor"

[[object]]
type = "sphere"
center = [0.0, 1.0, 0.0]
radius = 0.8
material = "ball"
"#;

/// Flat, Gouraud and Phong shading of the same mesh.
#[test]
fn shading_modes() {
    for mode in ["flat", "gouraud", "phong"] {
        agree(&workspace().join(format!("examples/scenes/shading-{mode}.toml")));
    }
}

/// Flat, Gouraud (whose vertices take a light as visible or not) and Phong with shadows on.
#[test]
fn shading_modes_with_shadows() {
    for mode in ["flat", "gouraud", "phong"] {
        agree_with(
            &workspace().join(format!("examples/scenes/shading-{mode}.toml")),
            "on",
        );
    }
}

/// The Cornell box OBJ with the default rig.
#[test]
fn cornell_box() {
    let p = workspace().join("../shared/assets/mcguire-cornell-box/CornellBox-Original.obj");
    if !p.exists() {
        println!("skipped: {} is absent", p.display());
        return;
    }
    agree(&p);
}

/// The share of pixels the normal map must change on [`normal_mapped_gltf`]'s box by more than
/// the tolerance: its map, the Cesium logo read as normals, is far from the flat texel
/// (0.5, 0.5, 1) almost everywhere (a white texel tilts the normal by 54°), and the box fills
/// much of the image (about 0.65 of the pixels change on lavapipe).
const GLTF_MIN_CHANGED: f64 = 0.2;

/// A real glTF with a normal map: the Khronos BoxTextured sample with its texture used as its
/// `normalTexture` too (the shared assets hold no sample with a normal map of its own). Its
/// tangents are the loader's MikkTSpace ones; the GPU agrees with the rasterizer on it, and
/// the map visibly changes the GPU image.
#[test]
fn normal_mapped_gltf() {
    let src = workspace()
        .join("../shared/assets/khronos-gltf-samples/BoxTextured/glTF-Embedded/BoxTextured.gltf");
    if !src.exists() {
        println!("skipped: {} is absent", src.display());
        return;
    }
    let text = std::fs::read_to_string(&src).unwrap();
    let mut gltf: serde_json::Value = serde_json::from_str(&text).unwrap();
    gltf["materials"][0]["normalTexture"] = serde_json::json!({ "index": 0 });
    let dir = tempfile::tempdir().unwrap();
    let mapped = dir.path().join("BoxTextured-normal-mapped.gltf");
    std::fs::write(&mapped, gltf.to_string()).unwrap();
    agree(&mapped);
    let with = dir.path().join("with.png");
    let without = dir.path().join("without.png");
    let g = phong(&mapped, "gpu", "off", &with);
    if !g.status.success() && String::from_utf8_lossy(&g.stderr).contains(NO_ADAPTER) {
        return;
    }
    assert!(g.status.success(), "{}", String::from_utf8_lossy(&g.stderr));
    let g = phong(&src, "gpu", "off", &without);
    assert!(g.status.success(), "{}", String::from_utf8_lossy(&g.stderr));
    let with = image::open(&with).unwrap().to_rgb8();
    let without = image::open(&without).unwrap().to_rgb8();
    let changed = 1.0 - common::agreement(&with, &without);
    println!("{changed:.4} of pixels changed by the normal map");
    assert!(
        changed > GLTF_MIN_CHANGED,
        "only {changed:.4} of pixels changed"
    );
}

/// Extra scenes from `PHONG_AGREE_SCENES` (`:`-separated), e.g. the generated bench scenes.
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

/// With no usable adapter (here: asking wgpu for a backend this platform lacks) the CLI fails
/// in one line that says so and suggests the raster back end.
#[test]
fn no_adapter_is_one_clear_line() {
    let dir = tempfile::tempdir().unwrap();
    let scene = common::tests_dir("golden").join("lights.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_phong"))
        .arg("render")
        .arg(&scene)
        .arg("-o")
        .arg(dir.path().join("x.png"))
        .args(["--backend", "gpu", "--shadows", "off", "--quiet"])
        .env("WGPU_BACKEND", "metal")
        .output()
        .expect("run phong");
    assert_eq!(o.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&o.stderr);
    let ours: Vec<&str> = stderr.lines().filter(|l| l.starts_with("error:")).collect();
    assert_eq!(ours.len(), 1, "{stderr}");
    assert!(
        ours[0].contains(NO_ADAPTER) && ours[0].contains("--backend raster"),
        "{stderr}"
    );
}

/// `phong explain --backend gpu` reports the value the GPU back end wrote at that pixel (its own
/// PNG of the same scene and size), and the traced explanation is within the agreement
/// tolerance of it.
#[test]
fn explain_reports_the_gpu_pixel() {
    let scene = workspace().join("crates/phong-cli/tests/golden/lights.toml");
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("gpu.png");
    let g = phong(&scene, "gpu", "off", &png);
    let stderr = String::from_utf8_lossy(&g.stderr);
    if !g.status.success() && stderr.contains(NO_ADAPTER) && !require_gpu() {
        println!("skipped: {}", stderr.trim());
        return;
    }
    assert!(g.status.success(), "gpu render: {stderr}");
    let image = image::open(&png).unwrap().to_rgb8();
    for (x, y) in [(80, 60), (40, 90), (120, 30), (10, 110)] {
        let o = Command::new(env!("CARGO_BIN_EXE_phong"))
            .arg("explain")
            .arg(&scene)
            .args(["--pixel", &format!("{x},{y}"), "--json"])
            .args(["--backend", "gpu", "--shadows", "off"])
            .args(SIZE)
            .output()
            .expect("run phong explain");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let e: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
        assert_eq!(e["backend_value"]["backend"], "gpu");
        let rgb = |v: &serde_json::Value| -> [u8; 3] {
            let a = v.as_array().expect("an [r, g, b] array");
            [0, 1, 2].map(|i| a[i].as_u64().expect("a byte") as u8)
        };
        let wrote = rgb(&e["backend_value"]["rgb8"]);
        assert_eq!(wrote, image.get_pixel(x, y).0, "gpu PNG at ({x}, {y})");
        let traced = rgb(&e["final_rgb8"]);
        let close = wrote
            .iter()
            .zip(traced)
            .all(|(a, b)| a.abs_diff(b) <= common::TOLERANCE);
        assert!(close, "traced {traced:?} vs gpu {wrote:?} at ({x}, {y})");
    }
}
