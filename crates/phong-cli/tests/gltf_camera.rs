//! `phong render FILE.gltf --camera N`: the file's `cameras[N]`, numbered from 0 as glTF
//! numbers them; an `N` the file does not have, or a scene that is not glTF, is an `error:`
//! naming the file (and how many cameras it has) with exit status 1.

use std::path::Path;
use std::process::{Command, Output};

/// The render size: small, the test only asks whether the triangle shows.
const SIZE: &str = "32";

fn phong(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_phong"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run phong")
}

/// A big white triangle at z = 0 (its buffer in `tri.bin` beside it), lit by the rig, and two
/// cameras: `cameras[0]` at z = 3 looking down −z at it, `cameras[1]` at the same place
/// turned 180° about y, looking away (it sees only the black background).
fn write_scene(dir: &Path) {
    let positions: [f32; 9] = [-4.0, -4.0, 0.0, 4.0, -4.0, 0.0, 0.0, 4.0, 0.0];
    let bytes: Vec<u8> = positions.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(dir.join("tri.bin"), &bytes).expect("write tri.bin");
    let json = r#"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,2]}],
        "nodes":[{"mesh":0},
                 {"camera":0,"translation":[0,0,3]},
                 {"camera":1,"translation":[0,0,3],"rotation":[0,1,0,0]}],
        "cameras":[{"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}},
                   {"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
        "materials":[{"pbrMetallicRoughness":{"metallicFactor":0}}],
        "buffers":[{"uri":"tri.bin","byteLength":36}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
                      "min":[-4,-4,0],"max":[4,4,0]}]}"#;
    std::fs::write(dir.join("two.gltf"), json).expect("write two.gltf");
}

/// Renders `two.gltf` with `--camera n`; the brightest 8-bit channel of the image.
fn brightest(dir: &Path, n: &str) -> u8 {
    let o = phong(
        dir,
        &[
            "render", "two.gltf", "--camera", n, "--width", SIZE, "--height", SIZE, "-o",
            "out.png", "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let image = image::open(dir.join("out.png")).expect("a PNG").to_rgb8();
    image.pixels().flat_map(|p| p.0).max().unwrap_or(0)
}

/// `--camera 0` sees the white triangle (its centre pixel is lit); `--camera 1`, the second
/// camera of the file, looks away and sees only the black background.
#[test]
fn camera_picks_the_files_camera_counting_from_zero() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    write_scene(dir.path());
    assert!(brightest(dir.path(), "0") > 0);
    assert_eq!(brightest(dir.path(), "1"), 0);
}

/// `--camera 2` of a file with two cameras: exit 1, an error naming the flag, the file and
/// its two cameras, and no output file.
#[test]
fn camera_out_of_range_names_the_file_and_its_camera_count() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    write_scene(dir.path());
    let o = phong(
        dir.path(),
        &["render", "two.gltf", "--camera", "2", "-o", "out.png"],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains(
            "error: --camera 2: two.gltf: has 2 cameras, numbered 0 to 1; camera 2 does not exist"
        ),
        "{err}"
    );
    assert!(!dir.path().join("out.png").exists());
}

/// `--camera` on a TOML scene (whose view is its `[camera]`): exit 1, naming the file.
#[test]
fn camera_on_a_toml_scene_is_an_error() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::write(dir.path().join("s.toml"), "").expect("write s.toml");
    let o = phong(
        dir.path(),
        &["render", "s.toml", "--camera", "0", "-o", "out.png"],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("--camera 0: s.toml is not a .gltf/.glb file"),
        "{err}"
    );
}
