//! What glTF 2.0 allows and the `gltf` crate 1.4 refuses, read as the specification says
//! (`docs/gltf.md`, "What is read"): accessors without `bufferView` (zeros, then `sparse`),
//! textures without `source`, unknown light types, buffers that are declared but never read,
//! integers written as decimals, scenes without `nodes`, bytes after a GLB's declared length.
//! Every file but the shared sample is written by the test into a temporary folder.

mod common;
mod gltf_build;

use common::assets;
use glam::Vec3;
use gltf_build::{first_mesh, write, Buffer, TRIANGLE};
use phong_scene::{load, LoadOptions, Loaded};

/// GLB chunks are padded to 4 bytes (JSON with spaces).
const GLB_ALIGN: usize = 4;

/// Loads `json` as `name` in a fresh temporary folder.
fn load_json(name: &str, json: &str) -> Result<Loaded, String> {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = write(dir.path(), name, json);
    load(&path, &LoadOptions::default()).map_err(|e| e.to_string())
}

/// Whether some warning of `loaded` contains `text`.
fn warns(loaded: &Loaded, text: &str) -> bool {
    loaded.warnings.iter().any(|w| w.to_string().contains(text))
}

/// A file of one node over one primitive with `POSITION` accessor `pos` of `b`, with further
/// top-level `members` (each ending in a comma) and the node's extra `node` members.
fn file(b: &Buffer, pos: usize, members: &str, node: &str) -> String {
    format!(
        r#"{{"asset":{{"version":"2.0"}},{members}"scene":0,"scenes":[{{"nodes":[0]}}],
           "nodes":[{{"mesh":0{node}}}],
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}}}}]}}],{}}}"#,
        b.members()
    )
}

/// A POSITION accessor of 3 elements without bufferView starts as zeros; its sparse part
/// sets vertices 1 and 2 to (1, 0, 0) and (0, 1, 0), so vertex 0 stays at the origin.
#[test]
fn an_accessor_without_buffer_view_is_zeros_then_sparse() {
    let mut b = Buffer::default();
    let pos = b.sparse_zeros_vec3(3, &[(1, TRIANGLE[1]), (2, TRIANGLE[2])]);
    let loaded = load_json("zeros.gltf", &file(&b, pos, "", "")).expect("it loads");
    let mesh = first_mesh(&loaded.scene);
    let corners = mesh.triangles[0].map(|i| mesh.positions[i as usize]);
    assert_eq!(corners, TRIANGLE.map(Vec3::from_array));
}

/// `non_sparse_accessor_without_buffer_view.gltf` (gltf-rs tests): its index accessor has no
/// bufferView and no sparse part, so its 3 indices are 0, 0, 0, one degenerate triangle over
/// the three positions it does store, (0,0,0), (1,0,0), (0,1,0). Nothing is drawn.
#[test]
fn the_sample_without_buffer_view_reads_zero_indices() {
    let Some(root) = assets() else { return };
    let path =
        root.join("gltf-rs-tests/gltf-json/tests/non_sparse_accessor_without_buffer_view.gltf");
    let loaded = load(&path, &LoadOptions::default()).expect("it loads");
    let mesh = first_mesh(&loaded.scene);
    assert_eq!(mesh.triangles.len(), 1);
    let corners = mesh.triangles[0].map(|i| mesh.positions[i as usize]);
    assert_eq!(corners, [Vec3::ZERO; 3]);
}

/// A texture without `source` (an extension would name the image): the base colour map is
/// left out with a warning; a dielectric's diffuse colour is its base colour factor.
#[test]
fn a_texture_without_source_is_left_out_with_a_warning() {
    let json = gltf_build::triangle_file(
        r#"[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1],
             "metallicFactor":0,"baseColorTexture":{"index":0}}}]"#,
        r#""textures":[{}],"#,
    );
    let loaded = load_json("nosource.gltf", &json).expect("it loads");
    assert!(warns(&loaded, "names no image"), "{:?}", loaded.warnings);
    let m = &loaded.scene.materials[0];
    assert!(m.diffuse_map.is_none());
    assert_eq!(m.diffuse, Vec3::new(0.5, 0.25, 1.0));
}

/// A light of a type `KHR_lights_punctual` does not define, placed by a node, is skipped
/// with a warning; the file loads.
#[test]
fn an_unknown_light_type_is_skipped_with_a_warning() {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    let lights = r#""extensions":{"KHR_lights_punctual":{"lights":[{"type":"area"}]}},"#;
    let node = r#","extensions":{"KHR_lights_punctual":{"light":0}}"#;
    let loaded = load_json("area.gltf", &file(&b, pos, lights, node)).expect("it loads");
    assert!(
        warns(&loaded, "light 0 (node 0) is of a type"),
        "{:?}",
        loaded.warnings
    );
}

/// A second buffer whose file does not exist, read by nothing, is no error.
#[test]
fn an_unread_buffer_that_cannot_be_had_is_no_error() {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    let json = file(&b, pos, "", "");
    let json = add_buffer(&json, r#"{"byteLength":4,"uri":"missing.bin"}"#);
    let loaded = load_json("spare.gltf", &json).expect("it loads");
    assert_eq!(first_mesh(&loaded.scene).triangles.len(), 1);
}

/// `json` with `buffer` appended to its `"buffers"` array (the builder writes one buffer,
/// whose object ends at the first `}]` after `"buffers":[`).
fn add_buffer(json: &str, buffer: &str) -> String {
    let start = json.find(r#""buffers":["#).expect("a buffers member");
    let end = start + json[start..].find("}]").expect("the buffers array ends");
    format!("{}}},{buffer}{}", &json[..end], &json[end + 1..])
}

/// A buffer whose file does not exist, read by the POSITION accessor, is an error naming
/// the buffer and its URI.
#[test]
fn a_read_buffer_that_cannot_be_had_is_an_error() {
    let json = r#"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
        "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
        "buffers":[{"byteLength":36,"uri":"missing.bin"}],
        "bufferViews":[{"buffer":0,"byteLength":36}],
        "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
                      "min":[0,0,0],"max":[1,1,0]}]}"#;
    let e = load_json("gone.gltf", json).unwrap_err();
    assert!(e.contains("buffer 0 `missing.bin`: cannot be read"), "{e}");
}

/// `"mesh": 0.0` and `"nodes": [0e0]` (integers written as decimals, which JSON allows) read
/// as 0, with a warning: the triangle is drawn.
#[test]
fn integers_written_as_decimals_are_read_as_integers() {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    let json = file(&b, pos, "", "")
        .replacen(r#""mesh":0"#, r#""mesh":0.0"#, 1)
        .replacen(r#""nodes":[0]"#, r#""nodes":[0e0]"#, 1);
    let loaded = load_json("decimal.gltf", &json).expect("it loads");
    assert!(
        warns(
            &loaded,
            "numbers with an integral value written as decimals"
        ),
        "{:?}",
        loaded.warnings
    );
    assert_eq!(first_mesh(&loaded.scene).triangles.len(), 1);
}

/// A scene without `nodes` (optional in glTF 2.0) is an empty scene: the file loads and its
/// mesh, placed by no node of that scene, is not drawn.
#[test]
fn a_scene_without_nodes_is_empty() {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    let json = file(&b, pos, "", "").replacen(r#""scenes":[{"nodes":[0]}]"#, r#""scenes":[{}]"#, 1);
    let loaded = load_json("empty.gltf", &json).expect("it loads");
    assert_eq!(loaded.scene.triangle_count(), 0);
}

/// A GLB of one JSON chunk followed by 3 bytes its header does not count: they are ignored
/// with a warning.
#[test]
fn bytes_after_a_glb_are_ignored_with_a_warning() {
    let mut b = Buffer::default();
    let pos = b.vec3(&TRIANGLE);
    let mut json = file(&b, pos, "", "").into_bytes();
    while !json.len().is_multiple_of(GLB_ALIGN) {
        json.push(b' ');
    }
    // Header (magic, version 2, length), then the chunk (length, "JSON", data).
    let length = (12 + 8 + json.len()) as u32;
    let mut glb = b"glTF".to_vec();
    glb.extend(2u32.to_le_bytes());
    glb.extend(length.to_le_bytes());
    glb.extend((json.len() as u32).to_le_bytes());
    glb.extend(b"JSON");
    glb.extend(&json);
    glb.extend([0, 0, 0]);
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("extra.glb");
    std::fs::write(&path, &glb).expect("the temporary folder is writable");
    let loaded = load(&path, &LoadOptions::default()).expect("it loads");
    assert!(
        warns(&loaded, "3 bytes after the GLB's declared length"),
        "{:?}",
        loaded.warnings
    );
    assert_eq!(first_mesh(&loaded.scene).triangles.len(), 1);
}
