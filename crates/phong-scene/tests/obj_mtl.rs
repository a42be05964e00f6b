//! OBJ+MTL loading on the small files in `tests/data` (CRLF, tabs, inline comments, texture
//! options, relative indices, an undefined material), directly and from a scene.

mod common;

use common::{close, data};
use glam::Vec3;
use phong_model::{Limits, Object};
use phong_scene::{load, load_str, LoadOptions, Loaded, SceneError};
use std::fs;

fn mapped() -> Loaded {
    load(&data().join("mapped.obj"), &LoadOptions::default()).unwrap()
}

fn mesh(l: &Loaded, i: usize) -> &phong_model::Mesh {
    match &l.scene.objects[i] {
        Object::Mesh(m) => m,
        other => panic!("object {i} is a {}", other.type_name()),
    }
}

/// Four faces, one per `usemtl`; the MTL's three materials plus the default for the name no
/// MTL defines, in that order.
#[test]
fn faces_and_materials() {
    let l = mapped();
    let m = mesh(&l, 0);
    assert_eq!(m.triangles.len(), 4);
    let names: Vec<&str> = l.scene.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["shiny", "plain", "both", "default"]);
    assert_eq!(m.triangle_materials, [0, 1, 2, 3]);
}

/// `usemtl undefined_one` (line 18) gets the defaults and a warning naming it and the line.
#[test]
fn undefined_material_warns() {
    let l = mapped();
    let w: Vec<String> = l.warnings.iter().map(|w| w.to_string()).collect();
    assert!(
        w.iter()
            .any(|w| w.contains("mapped.obj:18") && w.contains("`undefined_one`")),
        "{w:?}"
    );
}

/// Ka, Kd, Ks, Ns, Ni as written; d 0.25 → transmit 0.75; illum 3 → reflect = Ks.
#[test]
fn mtl_values_map() {
    let l = mapped();
    let shiny = &l.scene.materials[0];
    assert!(close(shiny.ambient, Vec3::new(0.1, 0.2, 0.3), 1e-6));
    assert!(close(shiny.diffuse, Vec3::new(0.4, 0.5, 0.6), 1e-6));
    assert!(close(shiny.specular, Vec3::splat(0.7), 1e-6));
    assert_eq!(shiny.shininess, 50.0);
    assert!((shiny.ior - 1.33).abs() < 1e-6);
    assert!(close(shiny.transmit, Vec3::splat(0.75), 1e-6));
    assert!(close(shiny.reflect, Vec3::splat(0.7), 1e-6));
}

/// Without Ka the ambient is the diffuse; `Tr 0.3` alone is transmit 0.3; Ns and Ni default.
#[test]
fn mtl_defaults() {
    let l = mapped();
    let plain = &l.scene.materials[1];
    assert_eq!(plain.ambient, plain.diffuse);
    assert!(close(plain.diffuse, Vec3::new(0.2, 0.4, 0.6), 1e-6));
    assert!(close(plain.transmit, Vec3::splat(0.3), 1e-6));
    assert_eq!(plain.shininess, 32.0);
    assert_eq!(plain.ior, 1.5);
    assert_eq!(plain.specular, Vec3::ZERO);
    assert_eq!(plain.reflect, Vec3::ZERO);
}

/// With both `d 0.9` and `Tr 0.5`, d wins: transmit = 1 − 0.9 = 0.1. Ke 1 2 3 is the emission;
/// without Kd the diffuse is 0.8.
#[test]
fn d_wins_over_tr_and_ke_is_emission() {
    let l = mapped();
    let both = &l.scene.materials[2];
    assert!(close(both.transmit, Vec3::splat(0.1), 1e-6));
    assert_eq!(both.emission, Vec3::new(1.0, 2.0, 3.0));
    assert!(close(both.diffuse, Vec3::splat(0.8), 1e-6));
}

/// `map_Kd -bm 1 -o 0 0 checker.png`: the options are skipped and the 2×2 checker is loaded
/// sRGB-decoded (188 → 0.5029, 0 → 0), row 0 at the top; `map_Ns` reads it linear (188/255).
#[test]
fn texture_maps_load() {
    let l = mapped();
    let kd = l.scene.materials[0].diffuse_map.as_ref().expect("map_Kd");
    assert_eq!((kd.width, kd.height), (2, 2));
    assert!((kd.texels[0].x - 0.5029).abs() < 1e-3, "{}", kd.texels[0]);
    assert_eq!(kd.texels[1], Vec3::ZERO);
    let ns = l.scene.materials[2].shininess_map.as_ref().expect("map_Ns");
    assert!((ns.texels[0].x - 188.0 / 255.0).abs() < 1e-6);
}

/// `vn 0 0 2` is normalized to (0, 0, 1); one normal and one uv per vertex.
#[test]
fn normals_are_normalized() {
    let l = mapped();
    let m = mesh(&l, 0);
    assert_eq!(m.normals.len(), m.positions.len());
    assert_eq!(m.uvs.len(), m.positions.len());
    assert!(m.normals.iter().all(|n| close(*n, Vec3::Z, 1e-6)));
}

/// From a scene: scale 2, then 90° about z, then translate (1, 2, 3) takes (1, 0, 0) to
/// (0, 2, 0) + (1, 2, 3) = (1, 4, 3); `material` overrides the MTL on every face.
#[test]
fn scene_mesh_transform_and_override() {
    let text = "[material.red]\ndiffuse = [0.8, 0.1, 0.1]\n\n[[object]]\ntype = \"mesh\"\n\
                file = \"mapped.obj\"\nscale = 2.0\nrotate = [0.0, 0.0, 90.0]\n\
                translate = [1.0, 2.0, 3.0]\nmaterial = \"red\"\nshading = \"flat\"\n";
    let l = load_str(text, &data().join("scene.toml"), &LoadOptions::default()).unwrap();
    assert_eq!(l.scene.materials.len(), 1);
    let m = mesh(&l, 0);
    assert!(m.triangle_materials.iter().all(|&i| i == 0));
    assert!(m
        .positions
        .iter()
        .any(|p| close(*p, Vec3::new(1.0, 4.0, 3.0), 1e-5)));
    assert_eq!(m.shading, phong_model::ShadingMode::Flat);
}

/// Without `material`, the scene's own materials come first and the mesh's are appended.
#[test]
fn scene_mesh_keeps_its_materials() {
    let text =
        "[material.red]\ndiffuse = 0.5\n\n[[object]]\ntype = \"mesh\"\nfile = \"mapped.obj\"\n";
    let l = load_str(text, &data().join("scene.toml"), &LoadOptions::default()).unwrap();
    let names: Vec<&str> = l.scene.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(names, ["red", "shiny", "plain", "both", "default"]);
    assert_eq!(mesh(&l, 0).triangle_materials, [1, 2, 3, 4]);
}

/// A mirroring scale swaps two indices so counter-clockwise stays the front: the face normal
/// of the first triangle is still +z (its vertex normals after the inverse transpose).
#[test]
fn mirror_scale_keeps_the_front() {
    let text = "[[object]]\ntype = \"mesh\"\nfile = \"mapped.obj\"\nscale = [-1.0, 1.0, 1.0]\n";
    let l = load_str(text, &data().join("scene.toml"), &LoadOptions::default()).unwrap();
    let m = mesh(&l, 0);
    assert!(close(m.face_normal(0), Vec3::Z, 1e-6));
    assert!(close(m.normals[0], Vec3::Z, 1e-6));
}

/// 4 triangles against a limit of 3: refused before tobj builds anything, naming the key.
#[test]
fn triangle_limit() {
    let options = LoadOptions {
        limits: Limits {
            max_triangles: 3,
            ..Limits::default()
        },
        ..LoadOptions::default()
    };
    let text = "[[object]]\ntype = \"mesh\"\nfile = \"mapped.obj\"\n";
    let e = load_str(text, &data().join("scene.toml"), &options).unwrap_err();
    assert!(matches!(e, SceneError::Limit { .. }), "{e}");
    assert_eq!(e.key(), Some("file"));
    assert_eq!(e.location().unwrap().line, Some(3));
}

/// Writes `text` as `name` in a fresh folder and loads it.
fn load_temp(name: &str, text: &str) -> Result<Loaded, SceneError> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    fs::write(&path, text).unwrap();
    load(&path, &LoadOptions::default())
}

/// A missing MTL is a warning naming it; the model still loads with the default material.
#[test]
fn missing_mtl_is_a_warning() {
    let l = load_temp(
        "m.obj",
        "mtllib nothere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n",
    )
    .unwrap();
    assert!(
        l.warnings.iter().any(|w| w.message.contains("nothere.mtl")),
        "{:?}",
        l.warnings
    );
    assert_eq!(l.scene.materials.len(), 1);
    assert_eq!(l.scene.materials[0].name, "default");
}

/// A library named after the `usemtl` that needs it still supplies that material.
#[test]
fn late_mtllib_still_counts() {
    let dir = tempfile::tempdir().unwrap();
    fs::write(dir.path().join("late.mtl"), "newmtl red\nKd 1 0 0\n").unwrap();
    let path = dir.path().join("late.obj");
    fs::write(
        &path,
        "usemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nmtllib late.mtl\n",
    )
    .unwrap();
    let l = load(&path, &LoadOptions::default()).unwrap();
    assert_eq!(l.scene.materials[0].name, "red");
    assert_eq!(mesh(&l, 0).triangle_materials, [0]);
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
}

/// NaN in a position is an error naming the file and the line.
#[test]
fn nan_position_names_file_and_line() {
    let e = load_temp("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n").unwrap_err();
    let loc = e.location().unwrap();
    assert!(loc.file.ends_with("bad.obj"), "{e}");
    assert_eq!(loc.line, Some(3));
}

/// Lines only: "has no faces".
#[test]
fn lines_only_has_no_faces() {
    let e = load_temp("l.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n").unwrap_err();
    assert!(e.to_string().contains("has no faces"), "{e}");
}

/// A pentagon is fanned into 3 triangles.
#[test]
fn polygons_are_triangulated() {
    let l = load_temp(
        "p.obj",
        "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nf 1 2 3 4 5\n",
    )
    .unwrap();
    assert_eq!(l.scene.triangle_count(), 3);
}

/// The extension is matched without regard to case, for models and scenes.
#[test]
fn extension_case_does_not_matter() {
    let l = load_temp("T.OBJ", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert_eq!(l.scene.triangle_count(), 1);
    let l = load_temp("S.ToMl", "[render]\nwidth = 64\n").unwrap();
    assert_eq!(l.scene.settings.width, 64);
}
