//! `phong explain` reports what the render wrote: the same 8-bit value as the PNG and the same
//! linear value as the EXR, bit for bit, at a mirror, glass, a shadowed point, a miss and with
//! several samples (the tracer); the rasterizer's value at interior pixels (its own PNG, and the
//! traced explanation); a clear error outside the image; the traps it names.

mod common;

use common::read_exr;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// A mirror, a glass ball, an emitting ball and a floor under an ambient, a point and a spot
/// light, with a coloured background: every kind of step explain records.
const SCENE: &str = r#"
[camera]
eye = [0.0, 1.6, 6.0]
target = [0.0, 0.6, 0.0]
fov = 40.0

[render]
width = 40
height = 30
background = [0.1, 0.2, 0.3]

[[light]]
type = "ambient"
color = [0.1, 0.1, 0.1]

[[light]]
type = "point"
position = [3.0, 5.0, 4.0]
attenuation = [1.0, 0.05, 0.01]

[[light]]
type = "spot"
position = [-2.0, 5.0, 2.0]
direction = [0.4, -1.0, -0.4]
cutoff = 40.0
inner = 30.0
color = [0.6, 0.6, 0.8]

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
diffuse = [0.2, 0.2, 0.2]
emission = [1.0, 0.6, 0.2]

[material.floor]
diffuse = [0.6, 0.6, 0.5]

[[object]]
type = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "floor"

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

/// Pixels of `SCENE` (found by looking): the sky, the mirror, the glass, the lamp, the
/// floor in the mirror's and glass's shadows, open floor, and the image's corners.
const PIXELS: [(u32, u32); 9] = [
    (20, 1),
    (12, 12),
    (27, 13),
    (20, 20),
    (8, 19),
    (30, 19),
    (2, 27),
    (0, 0),
    (39, 29),
];

fn phong(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_phong"))
        .args(args)
        .output()
        .expect("run phong")
}

fn ok(args: &[&str]) -> String {
    let o = phong(args);
    assert!(
        o.status.success(),
        "phong {args:?} failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).expect("utf-8 output")
}

fn explain_json(scene: &Path, (x, y): (u32, u32), extra: &[&str]) -> Value {
    let pixel = format!("{x},{y}");
    let s = scene.to_str().expect("a UTF-8 temp path");
    let mut args = vec!["explain", s, "--pixel", &pixel, "--json"];
    args.extend_from_slice(extra);
    serde_json::from_str(&ok(&args)).expect("explain --json prints JSON")
}

fn rgb8(v: &Value) -> [u8; 3] {
    let a = v.as_array().expect("an [r, g, b] array");
    [0, 1, 2].map(|i| a[i].as_u64().expect("a byte") as u8)
}

fn linear(v: &Value) -> [f32; 3] {
    let a = v.as_array().expect("an [r, g, b] array");
    [0, 1, 2].map(|i| a[i].as_f64().expect("a number") as f32)
}

/// Does the path (or any bounce below it) have `key` set?
fn has(v: &Value, key: &str) -> bool {
    let here = !v[key].is_null();
    let deeper = ["reflection", "refraction"]
        .iter()
        .any(|b| v[*b].get("path").is_some_and(|p| has(p, key)));
    here || deeper
}

fn write_scene(dir: &Path) -> std::path::PathBuf {
    let path = dir.join("scene.toml");
    std::fs::write(&path, SCENE).expect("write the scene");
    path
}

/// Renders `SCENE` with `extra` to PNG and EXR, explains every pixel of `PIXELS`, and checks
/// the 8-bit value against the PNG and the linear value against the EXR exactly; returns the
/// explanations.
fn explained_equal_rendered(extra: &[&str]) -> Vec<Value> {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = write_scene(dir.path());
    let (png, exr) = (dir.path().join("out.png"), dir.path().join("out.exr"));
    for out in [&png, &exr] {
        let mut args = vec![
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(&["--quiet", "--backend", "trace"]);
        args.extend_from_slice(extra);
        ok(&args);
    }
    let png = image::open(&png).expect("read the PNG").to_rgb8();
    let exr = read_exr(&exr);
    PIXELS
        .iter()
        .map(|&(x, y)| {
            let e = explain_json(&scene, (x, y), extra);
            let want8 = png.get_pixel(x, y).0;
            assert_eq!(rgb8(&e["final_rgb8"]), want8, "8-bit value at ({x}, {y})");
            let want = exr.pixels[y as usize * exr.width + x as usize];
            assert_eq!(
                linear(&e["final_linear"]),
                want,
                "linear value at ({x}, {y})"
            );
            assert_eq!(e["backend_value"]["agrees"], true, "at ({x}, {y})");
            e
        })
        .collect()
}

/// One sample per pixel: every explained pixel is the rendered one, and the pixels cover a
/// mirror, glass (refraction), emission, a shadowed light and a miss.
#[test]
fn trace_one_sample_matches_the_render() {
    let all = explained_equal_rendered(&[]);
    assert!(all.iter().any(|e| has(e, "reflection")), "no mirror hit");
    assert!(all.iter().any(|e| has(e, "refraction")), "no glass hit");
    assert!(all.iter().any(|e| e["hit"].is_null()), "no miss");
    let shadowed = |e: &Value| {
        e["lights"]
            .as_array()
            .is_some_and(|ls| ls.iter().any(|l| l["visible"] == false))
    };
    assert!(all.iter().any(shadowed), "no shadowed point");
    let emits = |e: &Value| linear(&e["emission"]).iter().any(|&c| c > 0.0);
    assert!(
        all.iter().any(|e| !e["hit"].is_null() && emits(e)),
        "no lamp"
    );
}

/// Four jittered samples: the explained mean is the rendered pixel.
#[test]
fn trace_four_samples_matches_the_render() {
    let all = explained_equal_rendered(&["--samples", "4"]);
    assert_eq!(all[0]["samples"], 4);
    assert_eq!(all[0]["other_samples"].as_array().map(Vec::len), Some(3));
}

/// The per-light terms add up to the hit's ambient, diffuse and specular (in scene order, as
/// `shade` adds them), and emission + those + the bounces is the sum.
#[test]
fn terms_add_up() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = write_scene(dir.path());
    let e = explain_json(&scene, (12, 12), &[]);
    for key in ["ambient", "diffuse", "specular"] {
        let mut sum = [0.0f32; 3];
        for l in e["lights"].as_array().expect("lights") {
            let t = linear(&l[key]);
            (0..3).for_each(|i| sum[i] += t[i]);
        }
        assert_eq!(sum, linear(&e[key]), "{key}");
    }
    let reflection = linear(&e["reflection"]["contribution"]);
    let local = linear(&e["local"]);
    let total = [0, 1, 2].map(|i| local[i] + reflection[i]);
    assert_eq!(total, linear(&e["sum"]));
}

/// The rasterizer (shadows off, no mirrors: what it renders like the tracer): at interior
/// pixels of the floor and of a ball, explain reports the value the rasterizer's own PNG has,
/// and the traced explanation gives the same 8-bit value.
#[test]
fn raster_value_is_the_rasterizers_pixel() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = dir.path().join("matte.toml");
    let matte = SCENE
        .replace("reflect = [0.8, 0.8, 0.8]", "")
        .replace("transmit = [0.9, 0.9, 0.9]", "");
    std::fs::write(&scene, matte).expect("write the scene");
    let png = dir.path().join("raster.png");
    let s = scene.to_str().unwrap();
    let flags = ["--backend", "raster", "--shadows", "off"];
    let mut args = vec!["render", s, "-o", png.to_str().unwrap(), "--quiet"];
    args.extend_from_slice(&flags);
    ok(&args);
    let png = image::open(&png).expect("read the PNG").to_rgb8();
    for (x, y) in [(12, 12), (27, 13), (30, 22), (20, 8)] {
        let e = explain_json(&scene, (x, y), &flags);
        assert_eq!(e["backend_value"]["backend"], "raster");
        let raster = rgb8(&e["backend_value"]["rgb8"]);
        assert_eq!(raster, png.get_pixel(x, y).0, "raster PNG at ({x}, {y})");
        assert_eq!(
            raster,
            rgb8(&e["final_rgb8"]),
            "trace vs raster at ({x}, {y})"
        );
    }
}

/// A pixel outside the image is an error naming the image size, exit status 1.
#[test]
fn pixel_outside_the_image_is_an_error() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = write_scene(dir.path());
    let o = phong(&["explain", scene.to_str().unwrap(), "--pixel", "40,3"]);
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("outside the 40×30 image"), "{err}");
}

/// A camera above the floor y = 0 looking at the origin, a light below it on the line from
/// the eye through the origin: at the centre pixel l ≈ −v, so n·l ≈ −0.316 and
/// r = 2n(n·l) − l gives r·v ≈ 0.8 > 0. The text names the n·l gate.
#[test]
fn text_names_the_n_dot_l_gate() {
    let dir = tempfile::tempdir().expect("a temp dir");
    let scene = dir.path().join("behind.toml");
    std::fs::write(
        &scene,
        "[camera]\neye = [0.0, 1.0, 3.0]\ntarget = [0.0, 0.0, 0.0]\n\n\
         [render]\nwidth = 16\nheight = 12\n\n\
         [[light]]\ntype = \"point\"\nposition = [0.0, -1.0, -3.0]\n\n\
         [material.shiny]\nspecular = [0.5, 0.5, 0.5]\nshininess = 8.0\n\n\
         [[object]]\ntype = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"shiny\"\n",
    )
    .expect("write the scene");
    let text = ok(&["explain", scene.to_str().unwrap(), "--pixel", "8,6"]);
    assert!(text.contains("hit plane [[object]] #1"), "{text}");
    assert!(text.contains("light 1 (point): l "), "{text}");
    assert!(
        text.contains("the n·l gate stops a false Phong highlight (r·v = 0.7"),
        "{text}"
    );
    assert!(text.contains("back end wrote"), "{text}");
}
