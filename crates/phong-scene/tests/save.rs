//! `phong_scene::save`: a loaded scene written back to TOML loads to the same lights,
//! materials, camera, settings and meshes.

mod common;

use phong_model::{Light, Material, Object, Scene};
use phong_scene::save::to_toml;
use phong_scene::{demo_scene, load, save, LoadOptions, Origin};
use std::path::Path;

/// Values written as the shortest decimal of an `f32` read back exactly; angles go through
/// `acos`/`cos` and directions are normalized again, which may move them by a few ulps.
const TOLERANCE: f32 = 1e-5;

/// A scene with every light type and every optional light parameter, every material field, a
/// non-default camera and `[render]`, a textured material and a transformed OBJ mesh. `MESH` and
/// `MAP` are replaced by the test data's paths.
const SCENE: &str = r#"
[camera]
eye = [1.5, 2.0, 6.0]
target = [0.0, 0.5, 0.0]
up = [0.0, 1.0, 0.1]
fov = 38.5

[render]
width = 64
height = 48
background = [0.1, 0.2, 0.3]
output = "linear"
specular = "blinn"
samples = 4
shadows = false
max_depth = 3

[[light]]
type = "ambient"
color = [0.1, 0.2, 0.05]
intensity = 2.0

[[light]]
type = "point"
position = [2.0, 4.0, 3.0]
color = [1.0, 0.9, 0.8]
intensity = 1.5
ambient = [0.05, 0.0, 0.0]
attenuation = [1.0, 0.09, 0.032]
range = 12.0

[[light]]
type = "directional"
direction = [-1.0, -1.0, -0.5]
diffuse = [0.3, 0.3, 0.4]
specular = [0.1, 0.1, 0.1]

[[light]]
type = "spot"
position = [0.0, 4.0, 0.0]
direction = [0.0, -1.0, 0.2]
cutoff = 30.0
inner = 25.0
exponent = 2.0
attenuation = [0.5, 0.0, 0.02]

[material.red]
diffuse = [0.7, 0.1, 0.1]
ambient = [0.2, 0.05, 0.05]
specular = [0.3, 0.3, 0.3]
shininess = 64.0
emission = [0.01, 0.0, 0.0]
reflect = [0.1, 0.1, 0.1]
transmit = [0.2, 0.2, 0.2]
ior = 1.33

[material.checked]
diffuse_map = "MAP"

[material.unused]
diffuse = [0.0, 1.0, 0.0]

[[object]]
type = "sphere"
center = [0.0, 0.5, 0.0]
radius = 0.5
material = "red"

[[object]]
type = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "checked"
two_sided = false

[[object]]
type = "mesh"
file = "MESH"
translate = [1.0, 0.0, 0.0]
rotate = [0.0, 30.0, 0.0]
scale = 0.5
shading = "flat"
"#;

/// Loads [`SCENE`] from a temporary folder, saves it to another, and loads the saved file.
fn round_trip() -> (Scene, Scene, String) {
    let data = common::data();
    let text = SCENE
        .replace("MESH", &data.join("mapped.obj").display().to_string())
        .replace("MAP", &data.join("checker.png").display().to_string());
    let dir = tempfile::tempdir().expect("temp dir");
    let original_path = dir.path().join("original.toml");
    std::fs::write(&original_path, &text).expect("write scene");
    let original = load(&original_path, &LoadOptions::default()).expect("load original");
    let out = dir.path().join("copy").join("saved.toml");
    std::fs::create_dir_all(out.parent().expect("parent")).expect("mkdir");
    let origin = Origin::Toml {
        path: &original_path,
        text: &text,
    };
    save(&out, &original.scene, origin).expect("save");
    let saved_text = std::fs::read_to_string(&out).expect("read saved");
    let saved = load(&out, &LoadOptions::default()).expect("load saved");
    (original.scene, saved.scene, saved_text)
}

/// Every number a light has, in a fixed order, with its type first.
fn light_numbers(light: &Light) -> (&'static str, Vec<f32>) {
    let (d, s, a) = light.colors();
    let mut v: Vec<f32> = [d, s, a].iter().flat_map(|c| c.to_array()).collect();
    match light {
        Light::Ambient(_) => {}
        Light::Point(p) => {
            v.extend(p.position.to_array());
            v.extend(p.attenuation.coefficients);
            v.push(p.attenuation.range.unwrap_or(-1.0));
        }
        Light::Directional(l) => v.extend(l.direction.to_array()),
        Light::Spot(l) => {
            v.extend(l.position.to_array());
            v.extend(l.direction.to_array());
            v.extend(l.attenuation.coefficients);
            v.push(l.attenuation.range.unwrap_or(-1.0));
            v.push(l.cone.cos_cutoff);
            v.push(l.cone.cos_inner.unwrap_or(-2.0));
            v.push(l.cone.exponent);
        }
    }
    (light.type_name(), v)
}

/// Every coefficient of a material.
fn material_numbers(m: &Material) -> Vec<f32> {
    let mut v: Vec<f32> = [
        m.ambient, m.diffuse, m.specular, m.emission, m.reflect, m.transmit,
    ]
    .iter()
    .flat_map(|c| c.to_array())
    .collect();
    v.extend([m.shininess, m.ior]);
    v
}

/// Asserts `a` and `b` agree within [`TOLERANCE`], naming the first value that does not.
fn assert_close(a: &[f32], b: &[f32], what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths differ");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= TOLERANCE, "{what}: value {i}: {x} vs {y}");
    }
}

#[test]
fn lights_round_trip() {
    let (original, saved, _) = round_trip();
    assert_eq!(original.lights.len(), 4);
    assert_eq!(saved.lights.len(), original.lights.len());
    for (i, (a, b)) in original.lights.iter().zip(&saved.lights).enumerate() {
        let (ta, na) = light_numbers(a);
        let (tb, nb) = light_numbers(b);
        assert_eq!(ta, tb, "light {i}");
        assert_close(&na, &nb, &format!("light {i} ({ta})"));
    }
}

#[test]
fn materials_round_trip_by_name() {
    let (original, saved, _) = round_trip();
    for name in ["red", "checked", "unused"] {
        let find = |s: &Scene| {
            s.materials
                .iter()
                .find(|m| m.name == name)
                .cloned()
                .unwrap_or_else(|| panic!("material {name} missing"))
        };
        let (a, b) = (find(&original), find(&saved));
        assert_close(&material_numbers(&a), &material_numbers(&b), name);
        assert_eq!(
            a.diffuse_map.is_some(),
            b.diffuse_map.is_some(),
            "{name} map"
        );
    }
}

#[test]
fn camera_and_settings_round_trip() {
    let (original, saved, _) = round_trip();
    let c = |s: &Scene| {
        let c = s.camera;
        let mut v: Vec<f32> = [c.eye, c.target, c.up]
            .iter()
            .flat_map(|x| x.to_array())
            .collect();
        v.push(c.fov);
        v
    };
    assert_close(&c(&original), &c(&saved), "camera");
    assert_eq!(saved.settings, original.settings);
}

#[test]
fn file_meshes_are_written_as_references_and_load_to_the_same_triangles() {
    let (original, saved, text) = round_trip();
    assert!(text.contains("mapped.obj"), "{text}");
    assert!(text.contains("rotate = [0.0, 30.0, 0.0]"), "{text}");
    let mesh = |s: &Scene| {
        s.objects
            .iter()
            .find_map(|o| match o {
                Object::Mesh(m) => Some(m.clone()),
                _ => None,
            })
            .expect("a mesh")
    };
    let (a, b) = (mesh(&original), mesh(&saved));
    assert_eq!(a.triangles, b.triangles);
    assert_eq!(a.positions, b.positions);
    assert_eq!(a.shading, b.shading);
}

#[test]
fn objects_keep_their_kinds_and_two_sidedness() {
    let (original, saved, _) = round_trip();
    let kinds = |s: &Scene| -> Vec<(&'static str, bool)> {
        s.objects
            .iter()
            .map(|o| match o {
                Object::Sphere(x) => ("sphere", x.two_sided),
                Object::Plane(x) => ("plane", x.two_sided),
                Object::Mesh(x) => ("mesh", x.two_sided),
            })
            .collect()
    };
    assert_eq!(kinds(&saved), kinds(&original));
    assert_eq!(kinds(&saved)[1], ("plane", false));
}

/// The demo's torus is generated: it is written as an OBJ beside the scene and comes back with
/// the same vertices and triangles.
#[test]
fn generated_meshes_are_written_as_obj_files() {
    let demo = demo_scene().scene;
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("demo.toml");
    save(&out, &demo, Origin::Memory).expect("save");
    assert!(dir.path().join("demo.mesh1.obj").is_file());
    let back = load(&out, &LoadOptions::default())
        .expect("load saved demo")
        .scene;
    assert_eq!(back.triangle_count(), demo.triangle_count());
    // The corners of every triangle in order (the OBJ reader may number vertices anew).
    let positions = |s: &Scene| -> Vec<f32> {
        let mut v = Vec::new();
        for o in &s.objects {
            if let Object::Mesh(m) = o {
                for t in &m.triangles {
                    for &i in t {
                        v.extend(m.positions[i as usize].to_array());
                    }
                }
            }
        }
        v
    };
    assert_close(&positions(&demo), &positions(&back), "torus vertices");
}

/// Saved beside the original, a relative mesh name stays relative.
#[test]
fn relative_names_stay_relative_in_the_same_folder() {
    let text = "[[object]]\ntype = \"mesh\"\nfile = \"model.obj\"\n";
    let scene = phong_scene::demo_scene().scene;
    let origin = Origin::Toml {
        path: Path::new("scenes/a.toml"),
        text,
    };
    let torus_only = Scene {
        objects: scene
            .objects
            .into_iter()
            .filter(|o| matches!(o, Object::Mesh(_)))
            .collect(),
        ..scene
    };
    let (saved, side) = to_toml(Path::new("scenes/b.toml"), &torus_only, origin).expect("save");
    assert!(saved.contains("file = \"model.obj\""), "{saved}");
    assert!(side.is_empty());
}
