//! The metallic-roughness → Phong mapping of `docs/gltf.md`, one formula per test, each on a
//! one-triangle glTF written into a temporary folder and loaded as the scene.

mod gltf_build;

use glam::Vec3;
use phong_model::{Material, Object};
use phong_scene::{load, LoadOptions, Loaded, MAX_SHININESS, MIN_SHININESS};

/// Float slack for products like `0.8 · 0.75` that are not exact in f32.
const EPS: f32 = 1e-6;

/// Loads `json` written as `name` in a temporary folder.
fn load_json(name: &str, json: &str) -> Loaded {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = gltf_build::write(dir.path(), name, json);
    load(&path, &LoadOptions::default()).expect("the file loads")
}

/// The phong material of a one-triangle file whose material 0 is `material` (JSON), with
/// `members` (top-level JSON members, each ending in a comma) such as `extensionsUsed`.
fn material_with(material: &str, members: &str) -> Material {
    let json = gltf_build::triangle_file(&format!("[{material}]"), members);
    load_json("material.gltf", &json).scene.materials[0].clone()
}

/// The material of a file with `baseColorFactor` `base`, `metallicFactor` `metallic` and
/// `roughnessFactor` `roughness`.
fn pbr(base: [f32; 3], metallic: f32, roughness: f32) -> Material {
    material_with(
        &format!(
            r#"{{"pbrMetallicRoughness":{{"baseColorFactor":[{}, {}, {}, 1.0],
                "metallicFactor":{metallic},"roughnessFactor":{roughness}}}}}"#,
            base[0], base[1], base[2]
        ),
        "",
    )
}

fn assert_close(got: Vec3, want: Vec3) {
    assert!(
        (got - want).abs().max_element() <= EPS,
        "got {got}, want {want}"
    );
}

/// The base colour of most tests, and a metallic factor between 0 and 1.
const BASE: [f32; 3] = [0.8, 0.4, 0.2];
const METALLIC: f32 = 0.25;

/// `kd = base·(1 − m)`: (0.8, 0.4, 0.2) · 0.75 = (0.6, 0.3, 0.15).
#[test]
fn diffuse_is_the_base_colour_times_one_minus_metallic() {
    let m = pbr(BASE, METALLIC, 0.5);
    assert_close(m.diffuse, Vec3::new(0.6, 0.3, 0.15));
}

/// `ka = kd` (MODEL.md's default; no occlusion texture here): the same (0.6, 0.3, 0.15).
#[test]
fn ambient_equals_diffuse() {
    let m = pbr(BASE, METALLIC, 0.5);
    assert_close(m.ambient, Vec3::new(0.6, 0.3, 0.15));
}

/// `ks = 0.04·(1 − m) + base·m`: 0.03 + (0.2, 0.1, 0.05) = (0.23, 0.13, 0.08).
#[test]
fn specular_blends_four_percent_to_the_base_colour_by_metallic() {
    let m = pbr(BASE, METALLIC, 0.5);
    assert_close(m.specular, Vec3::new(0.23, 0.13, 0.08));
}

/// A pure metal: no diffuse term, `ks` is the base colour itself.
#[test]
fn a_full_metal_has_no_diffuse_and_its_base_colour_as_specular() {
    let m = pbr(BASE, 1.0, 0.5);
    assert_eq!(m.diffuse, Vec3::ZERO);
    assert_close(m.specular, Vec3::from_array(BASE));
}

/// `α = 2/r⁴ − 2`: roughness 0.5 gives 2/0.0625 − 2 = 30 (exact in f32).
#[test]
fn shininess_is_two_over_roughness_to_the_fourth_minus_two() {
    assert_eq!(pbr(BASE, 0.0, 0.5).shininess, 30.0);
}

/// Roughness 0.1 would give 2/10⁻⁴ − 2 = 19998 and roughness 0 infinity: both clamp to 2048.
#[test]
fn shininess_clamps_at_the_smooth_end() {
    assert_eq!(pbr(BASE, 0.0, 0.1).shininess, MAX_SHININESS);
    assert_eq!(pbr(BASE, 0.0, 0.0).shininess, MAX_SHININESS);
    assert_eq!(MAX_SHININESS, 2048.0);
}

/// Roughness 1 would give 2/1 − 2 = 0 (a highlight over the whole lit side): it clamps to 1;
/// roughness 0.9 gives 2/0.6561 − 2 ≈ 1.0483, just above the clamp, and is kept.
#[test]
fn shininess_clamps_at_the_rough_end() {
    assert_eq!(pbr(BASE, 0.0, 1.0).shininess, MIN_SHININESS);
    assert_eq!(MIN_SHININESS, 1.0);
    let r4 = 0.9f32.powi(4);
    assert!((pbr(BASE, 0.0, 0.9).shininess - (2.0 / r4 - 2.0)).abs() < 1e-4);
}

/// `ke = emissiveFactor` without `KHR_materials_emissive_strength`.
#[test]
fn emission_is_the_emissive_factor() {
    let m = material_with(r#"{"emissiveFactor":[0.5,0.25,1.0]}"#, "");
    assert_eq!(m.emission, Vec3::new(0.5, 0.25, 1.0));
}

/// `ke = emissiveFactor · emissiveStrength`: (0.5, 0.25, 1) · 4 = (2, 1, 4).
#[test]
fn emissive_strength_multiplies_the_emissive_factor() {
    let m = material_with(
        r#"{"emissiveFactor":[0.5,0.25,1.0],
            "extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":4.0}}}"#,
        r#""extensionsUsed":["KHR_materials_emissive_strength"],"#,
    );
    assert_eq!(m.emission, Vec3::new(2.0, 1.0, 4.0));
}

/// Two primitives, the first with a one-sided material and the second with a `doubleSided`
/// one: the scene keeps them in two meshes, `two_sided` false and true, each with its own
/// triangle and material.
#[test]
fn double_sided_primitives_get_a_two_sided_mesh() {
    let mut b = gltf_build::Buffer::default();
    let pos = b.vec3(&gltf_build::TRIANGLE);
    let json = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0]}}],
           "nodes":[{{"mesh":0}}],
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"material":0}},
                                     {{"attributes":{{"POSITION":{pos}}},"material":1}}]}}],
           "materials":[{{"name":"one"}},{{"name":"two","doubleSided":true}}],{}}}"#,
        b.members()
    );
    let scene = load_json("sides.gltf", &json).scene;
    let meshes: Vec<_> = scene
        .objects
        .iter()
        .filter_map(|o| match o {
            Object::Mesh(m) => Some(m),
            _ => None,
        })
        .collect();
    let sides: Vec<(bool, Vec<&str>)> = meshes
        .iter()
        .map(|m| {
            let names = m.triangle_materials.iter();
            let names = names.map(|&i| scene.materials[i as usize].name.as_str());
            (m.two_sided, names.collect())
        })
        .collect();
    assert_eq!(sides, vec![(false, vec!["one"]), (true, vec!["two"])]);
}

/// A base colour texture whose image file is missing is an error naming the file, the material
/// and the image (as a missing texture of a TOML scene or an MTL is), not a silent fallback.
#[test]
fn a_missing_texture_image_is_an_error() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let members = r#""images":[{"uri":"no-such-image.png"}],"textures":[{"source":0}],"#;
    let material =
        r#"[{"name":"painted","pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}]"#;
    let json = gltf_build::triangle_file(material, members);
    let path = gltf_build::write(dir.path(), "missing.gltf", &json);
    let err = match load(&path, &LoadOptions::default()) {
        Ok(_) => panic!("a missing texture must not load"),
        Err(e) => e.to_string(),
    };
    assert!(err.contains("missing.gltf"), "{err}");
    assert!(err.contains("painted"), "{err}");
    assert!(err.contains("no-such-image.png"), "{err}");
}
