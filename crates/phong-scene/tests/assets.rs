//! The shared assets: every OBJ loads or fails with an error naming the file, never a panic;
//! the Cornell box loads with the numbers its files hold.

mod common;

use common::{assets, close};
use glam::Vec3;
use phong_model::{Light, Object};
use phong_scene::{load, summary, LoadOptions};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// Every `.obj` under `dir`, sorted.
fn objs(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut todo = vec![dir.to_path_buf()];
    while let Some(d) = todo.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                todo.push(p);
            } else if p.extension().is_some_and(|e| e.eq_ignore_ascii_case("obj")) {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Every OBJ of the assets loads or fails cleanly: no panic, and each error names its file.
#[test]
fn every_asset_obj_loads_or_fails_cleanly() {
    let Some(dir) = assets() else { return };
    let files = objs(&dir);
    // The README lists the OBJ sets; there are dozens of files (56 when this was written).
    assert!(files.len() > 40, "only {} OBJ files found", files.len());
    let mut loaded = 0;
    for f in &files {
        let result = catch_unwind(AssertUnwindSafe(|| load(f, &LoadOptions::default())));
        match result {
            Err(_) => panic!("loading {} panicked", f.display()),
            Ok(Ok(l)) => {
                loaded += 1;
                assert!(l.scene.triangle_count() > 0, "{}", f.display());
            }
            Ok(Err(e)) => {
                let name = f.file_name().unwrap().to_string_lossy();
                assert!(e.to_string().contains(&*name), "{} gave: {e}", f.display());
            }
        }
    }
    // Most of them are meant to load; the deliberately broken ones fail, and so do the seven
    // whose MTL names a texture the set does not ship (a missing texture is an error).
    assert!(loaded * 2 > files.len(), "{loaded} of {}", files.len());
}

/// The files the README calls broken are refused with their line where there is one.
#[test]
fn broken_assets_name_their_line() {
    let Some(dir) = assets() else { return };
    for (file, line, words) in [
        ("tobj-test-obj/invalid_index.obj", Some(12), "vertex 7"),
        ("tinyobjloader-models/test-nan.obj", Some(12), "not finite"),
        (
            "tinyobjloader-models/issue-140-zero-face-idx.obj",
            Some(16),
            "index 0",
        ),
        ("tobj-test-obj/lines.obj", None, "has no faces"),
        ("tinyobjloader-models/points-prim.obj", None, "has no faces"),
    ] {
        let e = load(&dir.join(file), &LoadOptions::default()).unwrap_err();
        assert_eq!(e.location().unwrap().line, line, "{e}");
        assert!(e.to_string().contains(words), "{e}");
    }
}

fn cornell() -> Option<phong_scene::Loaded> {
    let dir = assets()?;
    let path = dir.join("mcguire-cornell-box/CornellBox-Original.obj");
    Some(load(&path, &LoadOptions::default()).unwrap())
}

/// 18 quads are 36 triangles; 8 `newmtl`; one mesh without normals (the file has no `vn`);
/// no warnings (every material it uses is defined).
#[test]
fn cornell_box_counts() {
    let Some(l) = cornell() else { return };
    let s = summary(&l.scene);
    assert_eq!(s.triangles, 36);
    assert_eq!(s.materials, 8);
    assert_eq!(s.meshes, 1);
    let names: Vec<&str> = l.scene.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "leftWall",
            "rightWall",
            "floor",
            "ceiling",
            "backWall",
            "shortBox",
            "tallBox",
            "light"
        ]
    );
    let Object::Mesh(mesh) = &l.scene.objects[0] else {
        panic!("not a mesh")
    };
    assert!(mesh.normals.is_empty());
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
}

/// The MTL values, through CRLF, tabs and `# White` comments: shortBox is specular only
/// (Kd 0, Ks 0.725 0.71 0.68, Ns 200, Ni 1.44, illum 2 so no mirror); the lamp emits 17 12 4.
#[test]
fn cornell_box_materials() {
    let Some(l) = cornell() else { return };
    let m = &l.scene.materials;
    let short = &m[5];
    assert_eq!(short.diffuse, Vec3::ZERO);
    assert!(close(short.specular, Vec3::new(0.725, 0.71, 0.68), 1e-6));
    assert!(close(short.ambient, Vec3::new(0.725, 0.71, 0.68), 1e-6));
    assert_eq!(short.shininess, 200.0);
    assert!((short.ior - 1.44).abs() < 1e-6);
    assert_eq!(short.reflect, Vec3::ZERO);
    assert_eq!(m[7].emission, Vec3::new(17.0, 12.0, 4.0));
    assert!(close(m[0].diffuse, Vec3::new(0.63, 0.065, 0.05), 1e-6));
}

/// The bounds are x −1.02…1.00, y 0…1.99, z −1.04…0.99, so c = (−0.01, 0.995, −0.025) and
/// half-extents (1.01, 0.995, 1.015). The height binds: 0.995 / tan 22.5° = 2.402149 against
/// 1.01 / (tan 22.5° · 4/3) = 1.828770, so the eye is 1.05 · 2.402149 + 1.015 = 3.537256 in front.
#[test]
fn cornell_box_framing() {
    let Some(l) = cornell() else { return };
    let (lo, hi) = l.scene.bounds().unwrap();
    assert!(close(lo, Vec3::new(-1.02, 0.0, -1.04), 1e-6), "{lo}");
    assert!(close(hi, Vec3::new(1.0, 1.99, 0.99), 1e-6), "{hi}");
    let cam = l.scene.camera;
    let c = Vec3::new(-0.01, 0.995, -0.025);
    assert!(close(cam.target, c, 1e-6));
    assert!(
        close(cam.eye, c + Vec3::new(0.0, 0.0, 3.537256), 1e-4),
        "{}",
        cam.eye
    );
    assert!((cam.fov - 45f32.to_radians()).abs() < 1e-6);
}

/// Lit by its ceiling lamp: the quad (−0.24…0.23, 1.98, −0.22…0.16) has its centroid at
/// (−0.005, 1.98, −0.03); the light sits 0.001·r = 0.00174 below it (towards the centre),
/// coloured 17 12 4 scaled to a maximum of 1: (1, 12/17, 4/17). Plus the 0.2 ambient (OpenGL's default global ambient).
#[test]
fn cornell_box_is_lit_by_its_lamp() {
    let Some(l) = cornell() else { return };
    assert_eq!(l.scene.lights.len(), 2);
    assert!(matches!(&l.scene.lights[0], Light::Ambient(a) if a.color == Vec3::splat(0.2)));
    let Light::Point(p) = &l.scene.lights[1] else {
        panic!("expected the lamp, got {:?}", l.scene.lights[1])
    };
    let want = Vec3::new(-0.005, 1.98 - 0.001743658, -0.03);
    assert!(close(p.position, want, 1e-5), "{}", p.position);
    assert!(close(
        p.diffuse,
        Vec3::new(1.0, 12.0 / 17.0, 4.0 / 17.0),
        1e-6
    ));
    assert_eq!(p.diffuse, p.specular);
}
