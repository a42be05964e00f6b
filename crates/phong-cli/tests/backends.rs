//! The rasterizer agrees with the ray tracer where the two should: shadow-free,
//! reflection-free scenes, 8-bit output. At least 99 % of pixels within 2/255 in every channel
//! (the rest are at silhouettes, where a pixel centre falls on one side of an edge in one back
//! end and on the other in the other).
//!
//! Scenes: golden scenes without mirrors or glass (shadows off), the Phong-shaded example mesh,
//! a cube clipped beside the eye (`tests/agree/`), the Cornell box and five other models from
//! the shared assets (skipped with a message where they are absent), sixteen random scenes of
//! spheres, planes, meshes and every kind of light, and any scene files listed in
//! `PHONG_AGREE_SCENES` (separated by `:`), e.g. the shared bench scenes.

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

/// A small deterministic generator (SplitMix64) for [`random_scenes`].
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in `[lo, hi)`, rounded to three decimals (as a person would write it).
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        ((lo + (hi - lo) * u) * 1000.0).round() / 1000.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn chance(&mut self, p: f64) -> bool {
        self.uniform(0.0, 1.0) < p
    }
    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len() as u64) as usize]
    }
    fn vec3(&mut self, lo: f64, hi: f64) -> String {
        let v = [(); 3].map(|_| self.uniform(lo, hi));
        format!("[{}, {}, {}]", v[0], v[1], v[2])
    }
}

/// Scene `seed` of [`random_scenes`]: a random camera, background, output transform and
/// specular model; an ambient light and one to four point, spot (hard or soft edge, with an
/// exponent or without) and directional lights with random colours, attenuation and range;
/// up to four materials (ambient, diffuse, specular, shininess up to 200 and fractional,
/// emission); and one to six spheres, planes and Phong-shaded meshes (the example mesh sphere
/// and cube, scaled, rotated and moved), one-sided or two-sided. Shadows off, one bounce.
fn random_scene(seed: u64, meshes: &Path) -> String {
    let mut r = SplitMix(seed);
    let mut s = String::new();
    let eye = format!(
        "[{}, {}, {}]",
        r.uniform(-6.0, 6.0),
        r.uniform(0.5, 6.0),
        r.uniform(4.0, 9.0)
    );
    s += &format!(
        "[camera]\neye = {eye}\ntarget = {}\nfov = {}\n",
        r.vec3(-1.0, 1.0),
        r.pick(&["30", "45", "60", "75"])
    );
    s += &format!(
        "[render]\nwidth = 320\nheight = 240\nbackground = {}\noutput = \"{}\"\n\
         specular = \"{}\"\nsamples = {}\nshadows = false\nmax_depth = 1\n",
        r.vec3(0.0, 1.0),
        r.pick(&["srgb", "linear"]),
        r.pick(&["phong", "blinn"]),
        r.pick(&["1", "1", "4"])
    );
    s += &format!(
        "[[light]]\ntype = \"ambient\"\ncolor = {}\n",
        r.uniform(0.0, 0.3)
    );
    for _ in 0..1 + r.below(4) {
        let kind = r.pick(&["point", "directional", "spot"]);
        s += &format!(
            "[[light]]\ntype = \"{kind}\"\ncolor = {}\nintensity = {}\n",
            r.vec3(0.0, 1.0),
            r.uniform(0.5, 2.0)
        );
        if r.chance(0.3) {
            s += &format!("ambient = {}\n", r.uniform(0.0, 0.1));
        }
        if kind != "directional" {
            s += &format!(
                "position = [{}, {}, {}]\nattenuation = [1.0, {}, {}]\n",
                r.uniform(-5.0, 5.0),
                r.uniform(1.0, 6.0),
                r.uniform(-5.0, 5.0),
                r.uniform(0.0, 0.2),
                r.uniform(0.0, 0.05)
            );
            if r.chance(0.3) {
                s += &format!("range = {}\n", r.uniform(5.0, 20.0));
            }
        }
        if kind != "point" {
            s += &format!(
                "direction = [{}, {}, {}]\n",
                r.uniform(-1.0, 1.0),
                -r.uniform(0.3, 1.3),
                r.uniform(-1.0, 1.0)
            );
        }
        if kind == "spot" {
            let cutoff = r.uniform(15.0, 70.0);
            s += &format!("cutoff = {cutoff}\n");
            if r.chance(0.5) {
                s += &format!("exponent = {}\n", r.uniform(0.0, 20.0));
            }
            if r.chance(0.4) {
                s += &format!("inner = {}\n", r.uniform(0.3, 0.9) * cutoff);
            }
        }
    }
    let materials = 1 + r.below(4);
    for m in 0..materials {
        s += &format!(
            "[material.m{m}]\ndiffuse = {}\nspecular = {}\nshininess = {}\n",
            r.vec3(0.0, 1.0),
            r.vec3(0.0, 1.0),
            r.pick(&["1", "5", "10", "30.5", "32", "64", "100", "128", "200"])
        );
        if r.chance(0.5) {
            s += &format!("ambient = {}\n", r.vec3(0.0, 1.0));
        }
        if r.chance(0.2) {
            s += &format!("emission = {}\n", r.uniform(0.0, 0.2));
        }
    }
    for _ in 0..1 + r.below(6) {
        let kind = r.pick(&["sphere", "sphere", "plane", "mesh", "mesh"]);
        s += &format!(
            "[[object]]\ntype = \"{kind}\"\nmaterial = \"m{}\"\ntwo_sided = {}\n",
            r.below(materials),
            r.chance(0.5)
        );
        match kind {
            "sphere" => {
                s += &format!(
                    "center = {}\nradius = {}\n",
                    r.vec3(-2.5, 2.5),
                    r.uniform(0.2, 1.5)
                )
            }
            "plane" => {
                s += &format!(
                    "point = [0.0, {}, 0.0]\nnormal = [{}, 1.0, {}]\n",
                    r.uniform(-2.0, -0.5),
                    r.uniform(-0.3, 0.3),
                    r.uniform(-0.3, 0.3)
                )
            }
            _ => {
                let file = meshes.join(r.pick(&["lowpoly_sphere.obj", "cube.obj"]));
                s += &format!(
                    "file = {}\ntranslate = {}\nrotate = {}\nscale = {}\nshading = \"phong\"\n",
                    toml::Value::String(file.display().to_string()),
                    r.vec3(-2.0, 2.0),
                    r.vec3(0.0, 90.0),
                    r.uniform(0.4, 1.5)
                );
            }
        }
    }
    s
}

/// Random shadow-free, reflection-free scenes ([`random_scene`]; 16 of them, or as many as
/// `PHONG_RANDOM_SCENES` says; `PHONG_RANDOM_PRINT=1` prints each): the two back ends agree on
/// each as on the fixed scenes. A sweep of 400 (`PHONG_RANDOM_SCENES=400`) passed with its
/// lowest at 99.08 % (scene 232); the pixels off by more than 2/255 lie at silhouettes, at the
/// cube's creases (it has no normals, so it is flat), at the hard edges of spot cones, and,
/// with four samples a pixel (which the tracer jitters and the rasterizer puts on a grid), on
/// steep highlights.
#[test]
fn random_scenes() {
    let count: u64 = std::env::var("PHONG_RANDOM_SCENES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(16);
    let meshes = workspace().join("examples/scenes");
    let dir = tempfile::tempdir().unwrap();
    let mut lowest = (1.0, 0);
    for seed in 0..count {
        let path = dir.path().join(format!("random{seed}.toml"));
        std::fs::write(&path, random_scene(seed, &meshes)).unwrap();
        let t = render(&path, "trace", &dir.path().join("trace.png"), &[]);
        let r = render(&path, "raster", &dir.path().join("raster.png"), &[]);
        let fraction = common::agreement(&t, &r);
        if fraction < lowest.0 {
            lowest = (fraction, seed);
        }
        let what = format!("random scene {seed}");
        if fraction < common::MIN_AGREEING || std::env::var_os("PHONG_RANDOM_PRINT").is_some() {
            // The scene, for a person to render (in the test's log).
            println!("{what}:\n{}", std::fs::read_to_string(&path).unwrap());
        }
        common::assert_agreement(&what, fraction);
    }
    println!(
        "lowest agreement {:.3} % (scene {})",
        100.0 * lowest.0,
        lowest.1
    );
}
