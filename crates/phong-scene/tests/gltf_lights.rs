//! `KHR_lights_punctual` → phong lights (`docs/gltf.md`, "Lights"): colour · intensity / 683,
//! inverse-square falloff with glTF's `range` window, spot cone angles, directions along the
//! node's −z. Each file holds one light on one node beside a triangle; the loaded scene's
//! lights are the rig's ambient, then the file's.

mod gltf_build;

use glam::Vec3;
use phong_model::Light;
use phong_scene::{load, LoadOptions, INVERSE_SQUARE, LUMENS_PER_WATT};

/// Float slack for trigonometry and 683-divisions.
const EPS: f32 = 1e-6;

/// The one light of a file whose light 0 is `light` (JSON) on a node with `node` (JSON
/// members such as a translation, or nothing).
fn light(light: &str, node: &str) -> Light {
    let members = format!(
        r#""extensionsUsed":["KHR_lights_punctual"],
           "extensions":{{"KHR_lights_punctual":{{"lights":[{light}]}}}},"#
    );
    let mut json = gltf_build::triangle_file(r#"[{}]"#, &members);
    // A second root node holding the light, after the triangle's node 0.
    json = json.replacen(r#""nodes":[0]"#, r#""nodes":[0,1]"#, 1);
    let light_node =
        format!(r#"{{"mesh":0}},{{{node}"extensions":{{"KHR_lights_punctual":{{"light":0}}}}}}"#);
    json = json.replacen(r#"{"mesh":0}"#, &light_node, 1);
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = gltf_build::write(dir.path(), "light.gltf", &json);
    let mut lights = load(&path, &LoadOptions::default())
        .expect("the file loads")
        .scene
        .lights;
    assert_eq!(lights.len(), 2, "the rig's ambient and the file's light");
    assert!(matches!(lights[0], Light::Ambient(_)));
    lights.remove(1)
}

fn assert_close(got: Vec3, want: Vec3) {
    assert!(
        (got - want).abs().max_element() <= EPS,
        "got {got}, want {want}"
    );
}

/// `Ld = Ls = color · intensity / 683`: (1, 0.5, 0.25) at 1366 cd is (2, 1, 0.5); the point is
/// the node's translation.
#[test]
fn point_light_colour_is_colour_times_intensity_over_683() {
    let Light::Point(p) = light(
        r#"{"type":"point","color":[1.0,0.5,0.25],"intensity":1366}"#,
        r#""translation":[1.0,2.0,3.0],"#,
    ) else {
        panic!("a point light");
    };
    assert_eq!(LUMENS_PER_WATT, 683.0);
    assert_close(p.diffuse, Vec3::new(2.0, 1.0, 0.5));
    assert_eq!(p.specular, p.diffuse);
    assert_eq!(p.ambient, Vec3::ZERO);
    assert_eq!(p.position, Vec3::new(1.0, 2.0, 3.0));
}

/// glTF's `1/d²` is `[a, b, c] = [0, 0, 1]`: the factor is 1/4 at distance 2 and 1/16 at 4
/// (no range: no window).
#[test]
fn point_light_falls_off_with_the_inverse_square() {
    let Light::Point(p) = light(r#"{"type":"point"}"#, "") else {
        panic!("a point light");
    };
    assert_eq!(p.attenuation.coefficients, INVERSE_SQUARE);
    assert_eq!(p.attenuation.range, None);
    assert_eq!(p.attenuation.factor(2.0), 0.25);
    assert_eq!(p.attenuation.factor(4.0), 1.0 / 16.0);
}

/// `range` is MODEL.md's window `clamp(1 − (d/R)⁴, 0, 1)²`: with R = 10, at d = 5 the factor is
/// 1/25 · (1 − 1/16)² = 0.04 · 0.87890625 = 0.03515625, and beyond R it is 0.
#[test]
fn range_windows_the_falloff() {
    let Light::Point(p) = light(r#"{"type":"point","range":10.0}"#, "") else {
        panic!("a point light");
    };
    assert_eq!(p.attenuation.range, Some(10.0));
    assert!((p.attenuation.factor(5.0) - 0.03515625).abs() < 1e-7);
    assert_eq!(p.attenuation.factor(11.0), 0.0);
}

/// A spot light's `outerConeAngle` is the cutoff and its `innerConeAngle` the inner edge
/// (cosines stored), exponent 0; on a node turned +90° about x, its −z axis points along +y
/// (`R_x(90°)·(0, 0, −1) = (0, 1, 0)`).
#[test]
fn spot_cone_angles_become_cutoff_and_inner() {
    let Light::Spot(s) = light(
        r#"{"type":"spot","intensity":683,
            "spot":{"innerConeAngle":0.2,"outerConeAngle":0.6}}"#,
        r#""rotation":[0.70710678,0.0,0.0,0.70710678],"#,
    ) else {
        panic!("a spot light");
    };
    assert_eq!(s.cone.cos_cutoff, 0.6f32.cos());
    assert_eq!(s.cone.cos_inner, Some(0.2f32.cos()));
    assert_eq!(s.cone.exponent, 0.0);
    assert_close(s.direction, Vec3::Y);
    assert_close(s.diffuse, Vec3::ONE);
    assert_eq!(s.attenuation.coefficients, INVERSE_SQUARE);
}

/// Without `innerConeAngle` (glTF's default 0) the soft edge spans the whole cone: inner 0,
/// whose cosine is 1; glTF's default outer angle is π/4.
#[test]
fn spot_inner_angle_defaults_to_zero() {
    let Light::Spot(s) = light(r#"{"type":"spot","spot":{}}"#, "") else {
        panic!("a spot light");
    };
    assert_eq!(s.cone.cos_inner, Some(1.0));
    assert_eq!(s.cone.cos_cutoff, std::f32::consts::FRAC_PI_4.cos());
}

/// A directional light of 2049 lux (3 · 683) white is (3, 3, 3) and shines along the node's
/// −z, here unrotated: (0, 0, −1).
#[test]
fn directional_light_is_lux_over_683_along_minus_z() {
    let Light::Directional(d) = light(r#"{"type":"directional","intensity":2049}"#, "") else {
        panic!("a directional light");
    };
    assert_close(d.diffuse, Vec3::splat(3.0));
    assert_eq!(d.specular, d.diffuse);
    assert_eq!(d.direction, Vec3::NEG_Z);
}

/// Cone angles outside `0 ≤ inner < outer ≤ π/2` are an error naming the light.
#[test]
fn spot_angles_out_of_order_are_an_error() {
    let members = r#""extensionsUsed":["KHR_lights_punctual"],
        "extensions":{"KHR_lights_punctual":{"lights":[
            {"type":"spot","spot":{"innerConeAngle":0.7,"outerConeAngle":0.5}}]}},"#;
    let json = gltf_build::triangle_file("[{}]", members).replacen(
        r#"{"mesh":0}"#,
        r#"{"mesh":0,"extensions":{"KHR_lights_punctual":{"light":0}}}"#,
        1,
    );
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = gltf_build::write(dir.path(), "spot.gltf", &json);
    let e = load(&path, &LoadOptions::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("spot.gltf"), "{e}");
    assert!(
        e.contains("light 0: spot cone angles must be 0 ≤ inner < outer ≤ π/2"),
        "{e}"
    );
}
