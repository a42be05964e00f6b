//! Helpers shared by the test crates of `phong-model`: approximate equality that prints both
//! values and their difference, local illumination, and small builders for lights and materials
//! so each test states only the parameters its derivation uses.

// Each test crate (`analytic`, `properties`) uses a different subset of these helpers.
#![allow(dead_code)]

use phong_model::{
    shade, shade_terms, Attenuation, Color, Light, LightSample, ShadingMaterial, SpecularModel,
    SpotCone, SpotLight, SurfacePoint, Terms, Vec3,
};

/// Tolerance for a value derived by hand and computed in a handful of `f32` operations: a few
/// units in the last place of numbers of order 1.
pub const TOL: f32 = 1e-6;

/// Asserts `|actual − expected| ≤ tol`, printing both values and the difference (a NaN fails).
#[track_caller]
pub fn assert_close(actual: f32, expected: f32, tol: f32) {
    let diff = (actual - expected).abs();
    assert!(
        diff <= tol,
        "expected {expected}, got {actual}: difference {diff} > tolerance {tol}"
    );
}

/// Asserts every channel of `actual` is within `tol` of `expected`, printing both and the
/// per-channel difference.
#[track_caller]
pub fn assert_vec_close(actual: Vec3, expected: Vec3, tol: f32) {
    let diff = (actual - expected).abs();
    // `max_element` would hide a NaN channel; `cmple` compares each channel and fails on NaN.
    assert!(
        diff.cmple(Vec3::splat(tol)).all(),
        "expected {expected}, got {actual}: difference {diff} > tolerance {tol}"
    );
}

/// `V_j = 1` for every light: local illumination.
pub fn all_visible(_light: usize, _sample: &LightSample) -> bool {
    true
}

/// `shade` in local illumination.
pub fn shade_local(
    point: &SurfacePoint,
    material: &ShadingMaterial,
    lights: &[Light],
    model: SpecularModel,
) -> Color {
    shade(point, material, lights, model, &mut all_visible)
}

/// `shade_terms` in local illumination, Phong specular.
pub fn terms_local(point: &SurfacePoint, material: &ShadingMaterial, lights: &[Light]) -> Terms {
    shade_terms(
        point,
        material,
        lights,
        SpecularModel::Phong,
        &mut all_visible,
    )
}

/// A material with every coefficient given (`ka`, `kd`, `ks`, `α`, `ke`).
pub fn material(ka: Vec3, kd: Vec3, ks: Vec3, shininess: f32, ke: Vec3) -> ShadingMaterial {
    ShadingMaterial {
        ambient: ka,
        diffuse: kd,
        specular: ks,
        shininess,
        emission: ke,
    }
}

/// A purely diffuse material: `kd` only, no ambient, specular or emission.
pub fn matte(kd: Vec3) -> ShadingMaterial {
    material(Vec3::ZERO, kd, Vec3::ZERO, 0.0, Vec3::ZERO)
}

/// A purely specular material: `ks` and `α` only.
pub fn glossy(ks: Vec3, shininess: f32) -> ShadingMaterial {
    material(Vec3::ZERO, Vec3::ZERO, ks, shininess, Vec3::ZERO)
}

/// A white spot light (`Ld = Ls = 1`, no per-light ambient) at `position`, its axis along
/// `direction` (normalized here).
pub fn white_spot(
    position: Vec3,
    direction: Vec3,
    cone: SpotCone,
    attenuation: Attenuation,
) -> SpotLight {
    SpotLight {
        position,
        direction: direction.normalize(),
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
        ambient: Vec3::ZERO,
        attenuation,
        cone,
    }
}

/// The unit vector at `degrees` from +y towards +x, in the xy-plane: `(sin θ, cos θ, 0)`.
pub fn from_y_towards_x(degrees: f32) -> Vec3 {
    let t = degrees.to_radians();
    Vec3::new(t.sin(), t.cos(), 0.0)
}
