//! The `phong` command as a user meets it: exit codes, `error:` lines that name the place, no
//! output file after a failure, the demo scene by default, `check` and `bench --json`.

use std::path::Path;
use std::process::{Command, Output};

fn phong(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_phong"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("run phong")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Each bad scene: exit 1, an `error:` line naming the file and (where the file has one) the
/// line and key, no panic, and no output file.
#[test]
fn bad_scenes_fail_cleanly() {
    let cases: [(&str, &[u8], &[&str]); 11] = [
        ("misspelt.toml", b"[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\ncolr = [1.0, 1.0, 1.0]\n", &[":4:", "colr"]),
        ("unknown_light.toml", b"[[light]]\ntype = \"laser\"\n", &[":2:", "laser"]),
        ("nan.toml", b"[[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = nan\n", &[":4:", "radius"]),
        ("zero_att.toml", b"[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\nattenuation = [0.0, 0.0, 0.0]\n", &[":4:", "attenuation"]),
        ("cutoff.toml", b"[[light]]\ntype = \"spot\"\nposition = [0.0, 1.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 95.0\n", &[":5:", "cutoff"]),
        ("radius.toml", b"[[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = -1.0\n", &[":4:", "radius"]),
        ("material.toml", b"[[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nmaterial = \"gold\"\n", &[":5:", "gold"]),
        ("mesh.toml", b"[[object]]\ntype = \"mesh\"\nfile = \"nothere.obj\"\n", &[":3:", "nothere.obj"]),
        ("texture.toml", b"[material.m]\ndiffuse_map = \"nothere.png\"\n", &[":2:", "nothere.png"]),
        ("garbage.toml", b"\x90\xff\x00garbage [[[ = =\n", &["garbage.toml"]),
        ("absurd.toml", b"[render]\nwidth = 1000000\n", &[":2:", "width"]),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (name, text, wanted) in cases {
        std::fs::write(dir.path().join(name), text).unwrap();
        let o = phong(dir.path(), &["render", name, "-o", "out.png", "--quiet"]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {err}");
        assert!(err.starts_with("error: "), "{name}: {err}");
        assert!(err.contains(name), "{name} is not named: {err}");
        for w in wanted {
            assert!(err.contains(w), "{name}: `{w}` missing from {err}");
        }
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert!(
            !dir.path().join("out.png").exists(),
            "{name} left an output file"
        );
    }
}

/// An absurd resolution on the command line is refused before any work, naming the flag.
#[test]
fn absurd_flag_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let o = phong(
        dir.path(),
        &["render", "--width", "100000", "-o", "out.png"],
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("--width"), "{}", stderr(&o));
    assert!(!dir.path().join("out.png").exists());
}

/// Bad usage exits 2; an unknown output format exits 1 before rendering.
#[test]
fn usage_errors() {
    let dir = tempfile::tempdir().unwrap();
    assert_eq!(
        phong(dir.path(), &["render", "--bogus"]).status.code(),
        Some(2)
    );
    assert_eq!(
        phong(dir.path(), &["render", "--shadows", "maybe"])
            .status
            .code(),
        Some(2)
    );
    let o = phong(dir.path(), &["render", "-o", "out.jpg"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains(".png or .exr"), "{}", stderr(&o));
}

/// With no arguments, `phong` renders the demo scene to render.png (800×600).
#[test]
fn no_arguments_render_the_demo() {
    let dir = tempfile::tempdir().unwrap();
    let o = phong(dir.path(), &[]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(dir.path().join("render.png")).unwrap();
    assert_eq!((img.width(), img.height()), (800, 600));
}

/// `check` prints the summary of a valid scene and exits 0.
#[test]
fn check_summarizes() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("s.toml"),
        "[[light]]\ntype = \"point\"\nposition = [0.0, 3.0, 0.0]\n\n[[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\n",
    )
    .unwrap();
    let o = phong(dir.path(), &["check", "s.toml"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("lights: 1"), "{out}");
    assert!(out.contains("1 sphere"), "{out}");
}

/// `bench --json` prints one JSON object with the documented fields.
#[test]
fn bench_json_fields() {
    let dir = tempfile::tempdir().unwrap();
    let o = phong(
        dir.path(),
        &[
            "bench", "--frames", "2", "--warmup", "0", "--width", "64", "--height", "48", "--json",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("one JSON object");
    for key in [
        "backend",
        "width",
        "height",
        "frames",
        "median_ms",
        "min_ms",
        "max_ms",
        "rays_per_s",
        "bvh_build_ms",
    ] {
        assert!(v.get(key).is_some(), "{key} missing from {v}");
    }
    assert_eq!(v["width"], 64);
    assert_eq!(v["frames"], 2);
    assert!(v["min_ms"].as_f64().unwrap() <= v["median_ms"].as_f64().unwrap());
    assert!(v["median_ms"].as_f64().unwrap() <= v["max_ms"].as_f64().unwrap());
}
