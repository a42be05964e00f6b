//! `phong render --passes`: the lighting passes add up to the main image (the tracer, a
//! scene with a mirror, glass, emission, two lights and ambient, anti-aliased; and the same
//! scene with the rasterizer and the GPU back end), the data
//! passes hold the first hit's normal and distance, and bad pass lists are refused.

mod common;

use common::{read_exr, FloatImage};
use std::path::Path;
use std::process::{Command, Output};

/// A mirror, a glass ball and an emitting ball on a floor; an ambient light and two point
/// lights; a coloured background (owned by the emission pass).
const SCENE: &str = r#"
[camera]
eye = [0.0, 1.6, 6.0]
target = [0.0, 0.6, 0.0]
fov = 40.0

[render]
width = 32
height = 24
background = [0.1, 0.2, 0.3]

[[light]]
type = "ambient"
color = [0.1, 0.1, 0.1]

[[light]]
type = "point"
position = [3.0, 5.0, 4.0]
attenuation = [1.0, 0.05, 0.01]

[[light]]
type = "point"
position = [-3.0, 4.0, 2.0]
color = [0.4, 0.4, 0.6]

[material.mirror]
diffuse = [0.1, 0.1, 0.1]
specular = [0.5, 0.5, 0.5]
reflect = [0.8, 0.8, 0.8]

[material.glass]
diffuse = [0.05, 0.05, 0.05]
specular = [0.5, 0.5, 0.5]
shininess = 64.0
transmit = [0.9, 0.9, 0.9]

[material.lamp]
emission = [1.0, 0.6, 0.2]

[[object]]
type = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]

[[object]]
type = "sphere"
center = [-1.1, 0.7, 0.0]
radius = 0.7
material = "mirror"

[[object]]
type = "sphere"
center = [1.1, 0.7, 0.5]
radius = 0.7
material = "glass"

[[object]]
type = "sphere"
center = [0.0, 0.3, 1.5]
radius = 0.3
material = "lamp"
"#;

/// Relative tolerance of the sums (float rounding of a different order of additions).
const RELATIVE: f32 = 1e-4;
/// Absolute floor of the tolerance, for values near 0.
const ABSOLUTE: f32 = 1e-6;

fn phong(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_phong"))
        .args(args)
        .output()
        .expect("run phong")
}

/// Renders `scene_text` to `dir/out.exr` with `--passes passes` and `extra`.
fn render(dir: &Path, scene_text: &str, passes: &str, extra: &[&str]) {
    let o = try_render(dir, scene_text, passes, extra);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// [`render`], returning what the command did.
fn try_render(dir: &Path, scene_text: &str, passes: &str, extra: &[&str]) -> Output {
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, scene_text).expect("write the scene");
    let out = dir.join("out.exr");
    let mut args = vec![
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--quiet",
        "--passes",
        passes,
    ];
    args.extend_from_slice(extra);
    phong(&args)
}

/// The passes both partitions need: every lighting pass and each light's.
const PARTITION: &str =
    "emission,ambient,diffuse,specular,reflection,transmission,light:1,light:2,light:3";

/// Asserts that both partitions in `dir` (the terms; the lights with emission, reflection and
/// transmission) sum to `dir/out.exr`.
fn assert_partitions(dir: &Path, what: &str) {
    let read = |n: &str| read_exr(&dir.join(format!("out.{n}.exr")));
    let whole = read_exr(&dir.join("out.exr"));
    for (group, names) in [
        (
            "terms",
            [
                "emission",
                "ambient",
                "diffuse",
                "specular",
                "reflection",
                "transmission",
            ],
        ),
        (
            "lights",
            [
                "light1",
                "light2",
                "light3",
                "emission",
                "reflection",
                "transmission",
            ],
        ),
    ] {
        let parts: Vec<FloatImage> = names.iter().map(|n| read(n)).collect();
        assert_sums(&whole, &parts, &format!("{what} {group}"));
    }
}

/// Asserts that the per-pixel sum of `parts` equals `whole` within the tolerance.
fn assert_sums(whole: &FloatImage, parts: &[FloatImage], what: &str) {
    let mut nonzero = 0;
    for (i, want) in whole.pixels.iter().enumerate() {
        for (c, &want) in want.iter().enumerate() {
            let sum: f32 = parts.iter().map(|p| p.pixels[i][c]).sum();
            let tol = RELATIVE * want.abs() + ABSOLUTE;
            assert!(
                (sum - want).abs() <= tol,
                "{what}: pixel {i} channel {c}: passes sum to {sum}, the image has {want}"
            );
            nonzero += usize::from(parts.iter().filter(|p| p.pixels[i][c] > 0.0).count() > 1);
        }
    }
    // The claim means something only where several passes contribute to a pixel.
    assert!(
        nonzero > whole.pixels.len(),
        "{what}: passes barely overlap"
    );
}

/// emission + ambient + diffuse + specular + reflection + transmission = the image, and
/// light:1 + light:2 + light:3 + emission + reflection + transmission = the image, with 4
/// samples per pixel (the mean is linear).
#[test]
fn lighting_passes_sum_to_the_image() {
    let dir = tempfile::tempdir().expect("a temp dir");
    render(dir.path(), SCENE, PARTITION, &["--samples", "4"]);
    assert_partitions(dir.path(), "trace");
}

/// The same two partitions with the rasterizer and the GPU back end (local illumination:
/// their reflection and transmission passes are black, and the rest still sums to the image).
/// The GPU part is skipped, saying why, where no adapter exists (unless PHONG_REQUIRE_GPU=1).
#[test]
fn lighting_passes_sum_with_every_back_end() {
    let require = std::env::var("PHONG_REQUIRE_GPU").as_deref() == Ok("1");
    for backend in ["raster", "gpu"] {
        let dir = tempfile::tempdir().expect("a temp dir");
        let extra = ["--backend", backend, "--samples", "4"];
        let o = try_render(dir.path(), SCENE, PARTITION, &extra);
        let stderr = String::from_utf8_lossy(&o.stderr);
        if backend == "gpu" && !o.status.success() && stderr.contains("no GPU adapter") && !require
        {
            println!("skipped the gpu back end: {}", stderr.trim());
            continue;
        }
        assert!(o.status.success(), "{backend}: {stderr}");
        assert_partitions(dir.path(), backend);
    }
}

/// A unit sphere at the origin seen from (0, 0, 5) (fov 45°): the ray through the centre of
/// pixel (16, 12) of 32 × 24 is `normalize(sx, sy, −1)` with `sx = (2·16.5/32 − 1)·tan 22.5°·4/3`
/// and `sy = (1 − 2·12.5/24)·tan 22.5°`, at angle θ to the axis; it passes the centre at
/// `b = 5 sin θ` and hits at `t = 5 cos θ − √(1 − b²)` (≈ 4.006), where the normal is the hit point. The corner
/// misses: depth +∞, normal 0.
#[test]
fn normal_and_depth_hold_the_first_hit() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = "[camera]\neye = [0.0, 0.0, 5.0]\ntarget = [0.0, 0.0, 0.0]\n\n\
                 [render]\nwidth = 32\nheight = 24\n\n[[light]]\ntype = \"ambient\"\n\n\
                 [[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1.0\n";
    render(dir.path(), scene, "normal,depth", &[]);
    let depth = read_exr(&dir.path().join("out.depth.exr"));
    let normal = read_exr(&dir.path().join("out.normal.exr"));
    let centre = 12 * 32 + 16;
    let t = 22.5f64.to_radians().tan();
    let (sx, sy) = ((33.0 / 32.0 - 1.0) * t * 4.0 / 3.0, (1.0 - 25.0 / 24.0) * t);
    let off = (sx * sx + sy * sy).sqrt();
    let (sin, cos) = (
        off / (off * off + 1.0).sqrt(),
        1.0 / (off * off + 1.0).sqrt(),
    );
    let b = 5.0 * sin;
    let want = 5.0 * cos - (1.0 - b * b).sqrt();
    let got = f64::from(depth.pixels[centre][0]);
    assert!((got - want).abs() < 1e-4, "depth {got}, expected {want}");
    // The normal of the unit sphere is the hit point (0, 0, 5) + t·d itself.
    let len = (off * off + 1.0).sqrt();
    let point = [want * sx / len, want * sy / len, 5.0 - want / len];
    for (c, p) in point.iter().enumerate() {
        let got = f64::from(normal.pixels[centre][c]);
        assert!(
            (got - p).abs() < 1e-4,
            "normal {:?}, expected {point:?}",
            normal.pixels[centre]
        );
    }
    assert!(depth.pixels[0][0].is_infinite());
    assert_eq!(normal.pixels[0], [0.0; 3]);
}

/// light:4 in a scene of three lights is refused before rendering, naming the count.
#[test]
fn light_beyond_the_scene_is_refused() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = dir.path().join("scene.toml");
    std::fs::write(&scene, SCENE).expect("write the scene");
    let out = dir.path().join("out.png");
    let o = phong(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--passes",
        "light:4",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("the scene has 3 lights"), "{err}");
    assert!(!out.exists(), "nothing is rendered");
}

/// An unknown pass name is a usage error (exit 2) listing the passes.
#[test]
fn unknown_pass_is_a_usage_error() {
    let o = phong(&["render", "--passes", "ambient,glow"]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown pass \"glow\""), "{err}");
}

/// Beside a PNG main image, lighting passes get an 8-bit preview; data passes stay EXR only.
#[test]
fn png_main_gets_previews_of_lighting_passes_only() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = dir.path().join("scene.toml");
    std::fs::write(&scene, SCENE).expect("write the scene");
    let out = dir.path().join("out.png");
    let o = phong(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--width",
        "16",
        "--height",
        "12",
        "--passes",
        "diffuse,depth",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(dir.path().join("out.diffuse.exr").exists());
    assert!(dir.path().join("out.diffuse.png").exists());
    assert!(dir.path().join("out.depth.exr").exists());
    assert!(!dir.path().join("out.depth.png").exists());
}
