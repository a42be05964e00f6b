//! Each bad input gives an error that names the file, the right line and key, and says what
//! would be valid.

mod common;

use common::{error_of, line_col};
use phong_scene::{load, LoadOptions, SceneError};
use std::fs;

/// A misspelt key: `colr` on line 7 of the second light, at column 1, with the valid keys.
#[test]
fn misspelt_key() {
    let e = error_of(
        "[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\n\n[[light]]\ntype = \"ambient\"\ncolr = [0.1, 0.1, 0.1]\n",
    );
    assert_eq!(line_col(&e), (Some(7), Some(1)), "{e}");
    assert_eq!(e.key(), Some("colr"));
    let s = e.to_string();
    assert!(
        s.starts_with("scene.toml:7:1: [[light]] #2 key `colr`: unknown key; expected one of type, color, intensity"),
        "{s}"
    );
}

/// A misspelt top-level table lists the valid tables.
#[test]
fn misspelt_table() {
    let e = error_of("[camra]\nfov = 40.0\n");
    assert_eq!(line_col(&e).0, Some(1), "{e}");
    assert_eq!(e.key(), Some("camra"));
    assert!(
        e.to_string()
            .contains("camera, render, light, material, object"),
        "{e}"
    );
}

/// An unknown light type names the value and the four valid ones, on the `type` line.
#[test]
fn unknown_light_type() {
    let e = error_of("[[light]]\ntype = \"pont\"\nposition = [0.0, 1.0, 0.0]\n");
    assert_eq!(line_col(&e), (Some(2), Some(8)), "{e}");
    assert_eq!(e.key(), Some("type"));
    let s = e.to_string();
    assert!(s.contains("unknown light type `pont`"), "{s}");
    assert!(s.contains("ambient, point, directional, spot"), "{s}");
}

/// NaN is refused at its value: `radius = nan` on line 4, value at column 10.
#[test]
fn nan_radius() {
    let e = error_of("[[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = nan\n");
    assert_eq!(line_col(&e), (Some(4), Some(10)), "{e}");
    assert!(
        e.to_string()
            .contains("must be a positive finite number, got NaN"),
        "{e}"
    );
}

/// NaN inside a colour array is refused too, at that key.
#[test]
fn nan_in_a_colour() {
    let e = error_of("[material.m]\ndiffuse = [0.5, nan, 0.5]\n");
    assert_eq!(line_col(&e).0, Some(2), "{e}");
    assert_eq!(e.key(), Some("diffuse"));
    assert!(e.to_string().contains("[material.m] key `diffuse`"), "{e}");
}

/// Attenuation [0, 0, 0] would divide by zero.
#[test]
fn zero_attenuation() {
    let e = error_of(
        "[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\nattenuation = [0.0, 0.0, 0.0]\n",
    );
    assert_eq!(line_col(&e), (Some(4), Some(15)), "{e}");
    assert_eq!(e.key(), Some("attenuation"));
    assert!(e.to_string().contains("must not be all zero"), "{e}");
}

/// A negative attenuation coefficient is refused.
#[test]
fn negative_attenuation() {
    let e = error_of(
        "[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\nattenuation = [1.0, -0.1, 0.0]\n",
    );
    assert!(e.to_string().contains("≥ 0"), "{e}");
}

/// A cutoff of 120° is outside (0, 90].
#[test]
fn cutoff_over_90() {
    let e = error_of(
        "[[light]]\ntype = \"spot\"\nposition = [0.0, 4.0, 0.0]\ndirection = [0.0, -1.0, 0.0]\ncutoff = 120.0\n",
    );
    assert_eq!(line_col(&e), (Some(5), Some(10)), "{e}");
    assert_eq!(e.key(), Some("cutoff"));
    assert!(e.to_string().contains("must be in (0, 90] degrees"), "{e}");
}

/// The brief's example, exactly: a negative radius on line 4 (value at column 10).
#[test]
fn negative_radius() {
    let e = error_of("[[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = -1\n");
    assert_eq!(
        e.to_string(),
        "scene.toml:4:10: [[object]] #1 key `radius`: must be a positive finite number, got -1"
    );
}

/// An undefined material names itself and lists the defined ones, on the object's line.
#[test]
fn missing_material() {
    let e = error_of(
        "[material.red]\ndiffuse = [1.0, 0.0, 0.0]\n\n[material.green]\ndiffuse = [0.0, 1.0, 0.0]\n\n\
         [[object]]\ntype = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nmaterial = \"blue\"\n",
    );
    assert_eq!(line_col(&e).0, Some(11), "{e}");
    assert_eq!(e.key(), Some("material"));
    let s = e.to_string();
    assert!(s.contains("material `blue` is not defined"), "{s}");
    assert!(s.contains("green, red"), "{s}");
}

/// A missing mesh file: the error names the scene file, the `file` line and the missing path.
#[test]
fn missing_mesh_file() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.toml");
    fs::write(
        &scene,
        "[[object]]\ntype = \"mesh\"\nfile = \"meshes/nothere.obj\"\n",
    )
    .unwrap();
    let e = load(&scene, &LoadOptions::default()).unwrap_err();
    let loc = e.location().unwrap();
    assert!(loc.file.ends_with("scene.toml"), "{e}");
    assert_eq!(loc.line, Some(3), "{e}");
    assert_eq!(e.key(), Some("file"));
    assert!(e.to_string().contains("meshes/nothere.obj"), "{e}");
}

/// A missing texture: the error names the scene file, the map's line and the missing path.
#[test]
fn missing_texture() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.toml");
    fs::write(
        &scene,
        "[material.wood]\ndiffuse = 0.5\ndiffuse_map = \"textures/wood.png\"\n",
    )
    .unwrap();
    let e = load(&scene, &LoadOptions::default()).unwrap_err();
    assert_eq!(e.location().unwrap().line, Some(3), "{e}");
    assert_eq!(e.key(), Some("diffuse_map"));
    let s = e.to_string();
    assert!(s.contains("textures/wood.png"), "{s}");
    assert!(s.contains("[material.wood]"), "{s}");
}

/// Bytes that are not UTF-8 are an error at the first bad byte, not a panic.
#[test]
fn garbage_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("garbage.toml");
    fs::write(
        &scene,
        [b'a', b' ', b'=', b'\n', 0xff, 0xfe, 0x00, 0x13, 0x80],
    )
    .unwrap();
    let e = load(&scene, &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, SceneError::Syntax { .. }), "{e}");
    assert_eq!(line_col(&e), (Some(2), Some(1)), "{e}");
    assert!(e.to_string().contains("not UTF-8"), "{e}");
}

/// Text that is not TOML is a syntax error with a line.
#[test]
fn not_toml() {
    let e = error_of("[[light]]\ntype = \"point\"\nposition = [0.0, 1.0\n");
    assert!(matches!(e, SceneError::Syntax { .. }), "{e}");
    assert!(line_col(&e).0.is_some_and(|l| l >= 3), "{e}");
    assert!(e.to_string().contains("invalid TOML"), "{e}");
}

/// width = 1000000 is over the 32768-a-side limit: a limit error at the `width` line.
#[test]
fn absurd_resolution() {
    let e = error_of("[render]\nheight = 600\nwidth = 1000000\n");
    assert!(matches!(e, SceneError::Limit { .. }), "{e}");
    assert_eq!(line_col(&e), (Some(3), Some(9)), "{e}");
    assert_eq!(e.key(), Some("width"));
    assert!(
        e.to_string()
            .contains("[render] key `width`: the resolution"),
        "{e}"
    );
}

/// A zero width is an error at its key, with what is valid.
#[test]
fn zero_width() {
    let e = error_of("[render]\nwidth = 0\n");
    assert_eq!(e.key(), Some("width"));
    assert!(e.to_string().contains("must be at least 1"), "{e}");
}

/// A wrong type says what was expected.
#[test]
fn wrong_type() {
    let e = error_of("[[object]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = \"big\"\n");
    assert_eq!(line_col(&e), (Some(4), Some(10)), "{e}");
    assert!(
        e.to_string()
            .contains("wrong type: got string \"big\"; expected a number"),
        "{e}"
    );
}

/// A key that belongs to another light type is refused with the keys this type takes.
#[test]
fn key_of_another_type() {
    let e = error_of("[[light]]\ntype = \"point\"\nposition = [0.0, 1.0, 0.0]\ncutoff = 30.0\n");
    assert_eq!(line_col(&e), (Some(4), Some(1)), "{e}");
    assert!(
        e.to_string().contains("does not apply to a point light"),
        "{e}"
    );
}

/// A required key that is missing is reported at its table's header.
#[test]
fn missing_position() {
    let e = error_of("[render]\nwidth = 10\n\n[[light]]\ntype = \"point\"\n");
    assert_eq!(line_col(&e).0, Some(4), "{e}");
    assert_eq!(e.key(), Some("position"));
}

/// A zero-length direction is refused.
#[test]
fn zero_direction() {
    let e = error_of("[[light]]\ntype = \"directional\"\ndirection = [0, 0, 0]\n");
    assert_eq!(e.key(), Some("direction"));
    assert!(e.to_string().contains("non-zero"), "{e}");
}

/// A negative shininess is refused at its key.
#[test]
fn negative_shininess() {
    let e = error_of("[material.m]\nshininess = -4.0\n");
    assert_eq!(e.key(), Some("shininess"));
    assert!(e.to_string().contains("≥ 0, got -4"), "{e}");
}

/// An ior of 0 is refused: it must be positive.
#[test]
fn zero_ior() {
    let e = error_of("[material.m]\nior = 0.0\n");
    assert_eq!(e.key(), Some("ior"));
    assert!(e.to_string().contains("positive"), "{e}");
}

/// A missing `type` names the key and the valid types.
#[test]
fn missing_type() {
    let e = error_of("[[object]]\nradius = 1.0\n");
    assert_eq!(e.key(), Some("type"));
    assert!(e.to_string().contains("sphere, plane, mesh"), "{e}");
}

/// A file that is neither .toml nor .obj is refused by its extension.
#[test]
fn unsupported_extension() {
    let e = load(std::path::Path::new("model.fbx"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, SceneError::Unsupported { .. }), "{e}");
    assert!(e.to_string().contains("unsupported file type .fbx"), "{e}");
}
