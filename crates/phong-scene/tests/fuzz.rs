//! Robustness: truncated and mutated scene, OBJ and MTL files give errors (or load), never
//! panics, and every error names the file.

mod common;

use common::{assets, data};
use phong_scene::{load, load_str, LoadOptions};
use std::fs;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;

/// A scene using every table, a mesh with an MTL and a texture map.
const SCENE: &str = r#"# every table
[camera]
eye = [0.0, 1.0, 5.0]
target = [0, 0, 0]
fov = 45.0

[render]
width = 64
height = 48
background = 0.1
output = "linear"
samples = 2

[[light]]
type = "spot"
position = [0.0, 4.0, 0.0]
direction = [0.0, -1.0, 0.0]
cutoff = 30.0
inner = 25.0
attenuation = [1.0, 0.09, 0.032]

[[light]]
type = "ambient"
color = 0.1

[material.red]
diffuse = [0.7, 0.1, 0.1]
specular = 0.3
diffuse_map = "checker.png"

[[object]]
type = "sphere"
center = [0.0, 0.0, 0.0]
radius = 1.0
material = "red"

[[object]]
type = "mesh"
file = "mapped.obj"
rotate = [0.0, 90.0, 0.0]
scale = [1.0, 2.0, 1.0]
"#;

/// Loads `text` as `tests/data/scene.toml`; panics only if the loader panicked, and checks that
/// an error names the file.
fn must_not_panic(text: &str) {
    let path = data().join("scene.toml");
    let result = catch_unwind(AssertUnwindSafe(|| {
        load_str(text, &path, &LoadOptions::default())
    }));
    match result {
        Err(_) => panic!("the loader panicked on:\n{text}"),
        Ok(Err(e)) => assert!(e.to_string().contains("scene.toml"), "{e}"),
        Ok(Ok(_)) => {}
    }
}

/// The full scene loads (so the truncations below start from a valid file).
#[test]
fn the_full_scene_loads() {
    let l = load_str(SCENE, &data().join("scene.toml"), &LoadOptions::default()).unwrap();
    assert_eq!(l.scene.objects.len(), 2);
}

/// Every prefix of the scene, cut at each character.
#[test]
fn truncated_scenes() {
    for (i, _) in SCENE.char_indices() {
        must_not_panic(&SCENE[..i]);
    }
}

/// A small xorshift generator: deterministic, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Characters that matter to TOML and to numbers.
const NOISE: &[u8] = b"[]{}=\"'\n#.,-+0123456789eE _abc\x00\xff";

/// 2000 copies of the scene with 1 to 4 bytes replaced.
#[test]
fn mutated_scenes() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..2000 {
        let mut bytes = SCENE.as_bytes().to_vec();
        for _ in 0..1 + rng.below(4) {
            let at = rng.below(bytes.len());
            bytes[at] = NOISE[rng.below(NOISE.len())];
        }
        must_not_panic(&String::from_utf8_lossy(&bytes));
    }
}

/// Loads the file at `path`; an error must name `name`.
fn load_must_not_panic(path: &Path, name: &str) {
    let result = catch_unwind(AssertUnwindSafe(|| load(path, &LoadOptions::default())));
    match result {
        Err(_) => panic!("the loader panicked on {}", path.display()),
        Ok(Err(e)) => assert!(e.to_string().contains(name), "{e}"),
        Ok(Ok(_)) => {}
    }
}

/// Every prefix of mapped.obj (cut at each byte), with its MTL and texture beside it; then the
/// whole OBJ with every prefix of its MTL.
#[test]
fn truncated_obj_and_mtl() {
    let obj = fs::read(data().join("mapped.obj")).unwrap();
    let mtl = fs::read(data().join("mapped.mtl")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    fs::copy(data().join("checker.png"), dir.path().join("checker.png")).unwrap();
    let path = dir.path().join("mapped.obj");
    fs::write(dir.path().join("mapped.mtl"), &mtl).unwrap();
    for i in 0..=obj.len() {
        fs::write(&path, &obj[..i]).unwrap();
        load_must_not_panic(&path, "mapped.obj");
    }
    fs::write(&path, &obj).unwrap();
    for i in 0..=mtl.len() {
        fs::write(dir.path().join("mapped.mtl"), &mtl[..i]).unwrap();
        // A broken MTL value is a warning and the model still loads; a texture name cut short
        // names a missing file, which is an error that names the OBJ.
        match load(&path, &LoadOptions::default()) {
            Ok(_) => {}
            Err(e) => {
                let m = e.to_string();
                assert!(
                    m.contains("mapped.obj") && m.contains("map_"),
                    "MTL cut at {i}: {m}"
                );
            }
        }
    }
}

/// Prefixes of the Cornell box (every 7th byte), and random bytes as an OBJ and a texture.
#[test]
fn truncated_cornell_box_and_random_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let path = dir.path().join("noise.obj");
    for _ in 0..50 {
        let bytes: Vec<u8> = (0..rng.below(400)).map(|_| rng.next() as u8).collect();
        fs::write(&path, &bytes).unwrap();
        load_must_not_panic(&path, "noise.obj");
    }
    let scene = dir.path().join("s.toml");
    fs::write(
        dir.path().join("noise.png"),
        [0x89, b'P', b'N', b'G', 0, 1, 2],
    )
    .unwrap();
    fs::write(&scene, "[material.m]\ndiffuse_map = \"noise.png\"\n").unwrap();
    load_must_not_panic(&scene, "s.toml");
    let Some(assets) = assets() else { return };
    let src = assets.join("mcguire-cornell-box");
    let obj = fs::read(src.join("CornellBox-Original.obj")).unwrap();
    fs::copy(
        src.join("CornellBox-Original.mtl"),
        dir.path().join("CornellBox-Original.mtl"),
    )
    .unwrap();
    let path = dir.path().join("CornellBox-Original.obj");
    for i in (0..=obj.len()).step_by(7) {
        fs::write(&path, &obj[..i]).unwrap();
        load_must_not_panic(&path, "CornellBox-Original.obj");
    }
}
