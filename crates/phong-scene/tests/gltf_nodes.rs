//! glTF geometry and views (`docs/gltf.md`, "What is read" and "Cameras"): the node hierarchy,
//! sparse accessors, index checks, cameras and `LoadOptions::camera`, and a `.gltf` used as a
//! TOML scene's mesh. Every file is written by the test into a temporary folder.

mod gltf_build;

use glam::Vec3;
use gltf_build::{first_mesh, write, Buffer, TRIANGLE};
use phong_model::Scene;
use phong_scene::{load, LoadOptions, SceneError};
use std::path::Path;

/// Float slack for rotations (the quaternions are not exact in f32).
const EPS: f32 = 1e-5;

/// Loads `json` as `name` in a fresh temporary folder with `options`.
fn load_json(name: &str, json: &str, options: &LoadOptions) -> Result<Scene, SceneError> {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = write(dir.path(), name, json);
    load(&path, options).map(|l| l.scene)
}

fn assert_close(got: Vec3, want: Vec3) {
    assert!(
        (got - want).abs().max_element() <= EPS,
        "got {got}, want {want}"
    );
}

/// A file of `nodes` (the JSON array text) over one triangle mesh, with `members` more.
fn nodes_file(nodes: &str, roots: &str, members: &str) -> String {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    format!(
        r#"{{"asset":{{"version":"2.0"}},{members}"scene":0,"scenes":[{{"nodes":{roots}}}],
           "nodes":{nodes},
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}],{}}}"#,
        b.members()
    )
}

/// A child node (translation (1, 0, 0), holding the triangle) under a parent with
/// T = (1, 2, 3), R = 90° about z, S = 2: world = T·R·S·T_child·p. For p = (1, 0, 0):
/// (2, 0, 0) → ·2 (4, 0, 0) → R_z(90°)(x, y) = (−y, x): (0, 4, 0) → + T (1, 6, 3); likewise
/// (0, 0, 0) → (1, 4, 3) and (0, 1, 0) → (1, 1, 0)·2 = (2, 2, 0) → (−2, 2, 0) → (−1, 4, 3).
#[test]
fn a_child_lands_where_the_matrix_product_puts_it() {
    let nodes = r#"[{"children":[1],"translation":[1,2,3],
                     "rotation":[0,0,0.70710678,0.70710678],"scale":[2,2,2]},
                    {"mesh":0,"translation":[1,0,0]}]"#;
    let scene = load_json(
        "tree.gltf",
        &nodes_file(nodes, "[0]", ""),
        &LoadOptions::default(),
    )
    .expect("it loads");
    let mesh = first_mesh(&scene);
    let corners = mesh.triangles[0].map(|i| mesh.positions[i as usize]);
    assert_close(corners[0], Vec3::new(1.0, 4.0, 3.0));
    assert_close(corners[1], Vec3::new(1.0, 6.0, 3.0));
    assert_close(corners[2], Vec3::new(-1.0, 4.0, 3.0));
}

/// A camera on a node at (0, 1, 5): `eye` is the node's origin, `target` one unit along its
/// −z, `fov = yfov` = 0.6, and `aspectRatio` 1.6 sets the height to round(800 / 1.6) = 500.
#[test]
fn camera_takes_yfov_and_aspect_ratio() {
    let nodes = r#"[{"mesh":0},{"camera":0,"translation":[0,1,5]}]"#;
    let cameras = r#""cameras":[{"type":"perspective",
                     "perspective":{"yfov":0.6,"aspectRatio":1.6,"znear":0.1}}],"#;
    let scene = load_json(
        "camera.gltf",
        &nodes_file(nodes, "[0,1]", cameras),
        &LoadOptions::default(),
    )
    .expect("it loads");
    assert_eq!(scene.camera.eye, Vec3::new(0.0, 1.0, 5.0));
    assert_eq!(scene.camera.target, Vec3::new(0.0, 1.0, 4.0));
    assert_eq!(scene.camera.fov, 0.6);
    assert_eq!((scene.settings.width, scene.settings.height), (800, 500));
}

/// Two cameras (yfov 0.5 on a node at z = 5, yfov 0.9 on one at z = 9).
fn two_cameras() -> String {
    let nodes = r#"[{"mesh":0},{"camera":0,"translation":[0,0,5]},
                    {"camera":1,"translation":[0,0,9]}]"#;
    let cameras = r#""cameras":[{"type":"perspective","perspective":{"yfov":0.5,"znear":0.1}},
                               {"type":"perspective","perspective":{"yfov":0.9,"znear":0.1}}],"#;
    nodes_file(nodes, "[0,1,2]", cameras)
}

/// `LoadOptions::camera = Some(1)` views from `cameras[1]`: the node at z = 9, yfov 0.9 (by
/// default the first camera, at z = 5, would be used).
#[test]
fn load_options_camera_picks_the_second_camera() {
    let options = LoadOptions {
        camera: Some(1),
        ..LoadOptions::default()
    };
    let scene = load_json("two.gltf", &two_cameras(), &options).expect("it loads");
    assert_eq!(scene.camera.eye, Vec3::new(0.0, 0.0, 9.0));
    assert_eq!(scene.camera.fov, 0.9);
    let first = load_json("two.gltf", &two_cameras(), &LoadOptions::default()).expect("loads");
    assert_eq!(first.camera.eye, Vec3::new(0.0, 0.0, 5.0));
}

/// A camera index past the file's cameras is an error naming the file and the count.
#[test]
fn a_missing_camera_is_an_error_naming_the_file_and_count() {
    let options = LoadOptions {
        camera: Some(2),
        ..LoadOptions::default()
    };
    let e = load_json("two.gltf", &two_cameras(), &options)
        .unwrap_err()
        .to_string();
    assert!(e.contains("two.gltf: has 2 cameras"), "{e}");
    assert!(e.contains("camera 2 does not exist"), "{e}");
}

/// A sparse POSITION accessor replaces vertex 1 of the triangle by (5, 0, 0); the other two
/// keep the base values.
#[test]
fn sparse_accessor_substitutes_its_values() {
    let mut b = Buffer::default();
    let pos = b.sparse_vec3(&TRIANGLE, &[(1, [5.0, 0.0, 0.0])]);
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],
           "nodes":[{{"mesh":0}}],
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}],{}}}"#,
        b.members()
    );
    let scene = load_json("sparse.gltf", &json, &LoadOptions::default()).expect("it loads");
    let mesh = first_mesh(&scene);
    let corners = mesh.triangles[0].map(|i| mesh.positions[i as usize]);
    assert_eq!(
        corners,
        [
            Vec3::ZERO,
            Vec3::new(5.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0)
        ]
    );
}

/// Index 7 of a three-vertex primitive is an error naming the file, mesh, node, primitive
/// and index: `bad.gltf: mesh 0 (node 0) primitive 0: index 7 out of range (3 vertices)`.
#[test]
fn an_index_out_of_range_is_an_error_naming_where() {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    let idx = b.indices(&[0, 1, 7]);
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],
           "nodes":[{{"mesh":0}}],
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"indices":{idx}}}]}}],
           {}}}"#,
        b.members()
    );
    let e = load_json("bad.gltf", &json, &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.gltf: mesh 0 (node 0) primitive 0: index 7 out of range (3 vertices)"),
        "{e}"
    );
}

/// A TOML scene's `type = "mesh"` object naming a `.gltf`: its triangle, moved by the
/// object's `translate` (0, 0, −2), with the glTF's material (kd = base for a dielectric).
#[test]
fn a_toml_scene_uses_a_gltf_as_a_mesh() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let material = r#"[{"name":"clay","pbrMetallicRoughness":{
        "baseColorFactor":[0.8,0.4,0.2,1.0],"metallicFactor":0.0}}]"#;
    write(
        dir.path(),
        "tri.gltf",
        &gltf_build::triangle_file(material, ""),
    );
    let toml = "[[object]]\ntype = \"mesh\"\nfile = \"tri.gltf\"\ntranslate = [0.0, 0.0, -2.0]\n";
    let scene_path = write(dir.path(), "scene.toml", toml);
    let scene = load(Path::new(&scene_path), &LoadOptions::default())
        .expect("the scene loads")
        .scene;
    let mesh = first_mesh(&scene);
    let corners = mesh.triangles[0].map(|i| mesh.positions[i as usize]);
    assert_eq!(
        corners,
        [
            Vec3::new(0.0, 0.0, -2.0),
            Vec3::new(1.0, 0.0, -2.0),
            Vec3::new(0.0, 1.0, -2.0)
        ]
    );
    let m = &scene.materials[mesh.triangle_materials[0] as usize];
    assert_eq!(
        (m.name.as_str(), m.diffuse),
        ("clay", Vec3::new(0.8, 0.4, 0.2))
    );
}
