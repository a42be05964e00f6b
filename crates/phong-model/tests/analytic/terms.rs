//! Each term of the formula alone (ambient, diffuse, specular, emission) and each light type
//! (ambient, point, directional, spot) in its simplest configuration.
//!
//! Unless a test says otherwise the shaded point is the origin, `n = +y` and `v = +y` (the eye
//! straight above), so `n·v = 1` and no normal is flipped.

use crate::common::{
    assert_vec_close, from_y_towards_x, glossy, material, matte, shade_local, white_spot, TOL,
};
use phong_model::{
    AmbientLight, Attenuation, DirectionalLight, Light, PointLight, ShadingMaterial, SpecularModel,
    SpotCone, SurfacePoint, Vec3,
};

/// The point every test of this file shades, seen from straight above.
fn top() -> SurfacePoint {
    SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y)
}

/// Ambient alone: with only an ambient light, `I = ka ⊙ La` whatever kd, ks and α are.
/// ka = (0.2, 0.4, 0.6), La = (0.5, 0.5, 1) → (0.1, 0.2, 0.6).
#[test]
fn ambient_term_alone_is_ka_times_la() {
    let m = material(
        Vec3::new(0.2, 0.4, 0.6),
        Vec3::splat(0.9),
        Vec3::ONE,
        8.0,
        Vec3::ZERO,
    );
    let lights = [Light::Ambient(AmbientLight {
        color: Vec3::new(0.5, 0.5, 1.0),
    })];
    let i = shade_local(&top(), &m, &lights, SpecularModel::Phong);
    assert_vec_close(i, Vec3::new(0.1, 0.2, 0.6), TOL);
}

/// Diffuse alone: a directional light travelling along (0, −1, −1)/√2 has l = (0, 1, 1)/√2, so
/// n·l = 1/√2 and `I = kd ⊙ Ld / √2`; kd = 0.5, Ld = (1, 0.5, 0.25) → (0.5, 0.25, 0.125)/√2.
#[test]
fn diffuse_term_alone_is_kd_ld_cosine() {
    let mut light = DirectionalLight::new(Vec3::new(0.0, -1.0, -1.0));
    light.diffuse = Vec3::new(1.0, 0.5, 0.25);
    let i = shade_local(
        &top(),
        &matte(Vec3::splat(0.5)),
        &[Light::Directional(light)],
        SpecularModel::Phong,
    );
    let expected = Vec3::new(0.5, 0.25, 0.125) * std::f32::consts::FRAC_1_SQRT_2;
    assert_vec_close(i, expected, TOL);
}

/// Specular alone: l at 30° from n in the xy-plane, l = (sin 30°, cos 30°, 0), mirrors to
/// r = 2n(n·l) − l = (−sin 30°, cos 30°, 0), so r·v = cos 30° = √3/2 and with α = 2,
/// S = 3/4. ks = (1, 0.5, 0.2), Ls = 1 → (0.75, 0.375, 0.15).
#[test]
fn specular_term_alone_is_ks_ls_s() {
    let l = from_y_towards_x(30.0);
    let lights = [Light::Directional(DirectionalLight::new(-l))];
    let m = glossy(Vec3::new(1.0, 0.5, 0.2), 2.0);
    let i = shade_local(&top(), &m, &lights, SpecularModel::Phong);
    assert_vec_close(i, Vec3::new(0.75, 0.375, 0.15), TOL);
}

/// Emission alone: with no light at all, `I = ke`.
#[test]
fn emission_alone_is_ke() {
    let ke = Vec3::new(0.3, 0.2, 0.1);
    let m = ShadingMaterial {
        emission: ke,
        ..ShadingMaterial::default()
    };
    let i = shade_local(&top(), &m, &[], SpecularModel::Phong);
    assert_vec_close(i, ke, TOL);
}

/// Diffuse reads `Ld` and specular reads `Ls`: with l = v = n, n·l = 1 and r·v = 1 (S = 1), so
/// Ld = red, Ls = blue, kd = 0.5, ks = 0.25 give I = (0.5, 0, 0.25).
#[test]
fn diffuse_and_specular_use_their_own_light_colours() {
    let mut light = DirectionalLight::new(-Vec3::Y);
    light.diffuse = Vec3::X;
    light.specular = Vec3::Z;
    let m = material(
        Vec3::ZERO,
        Vec3::splat(0.5),
        Vec3::splat(0.25),
        16.0,
        Vec3::ZERO,
    );
    let i = shade_local(
        &top(),
        &m,
        &[Light::Directional(light)],
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::new(0.5, 0.0, 0.25), TOL);
}

/// Ambient lights add up: La = (0.1, 0.2, 0.3) and (0.3, 0.2, 0.1) light like one La = 0.4,
/// so with ka = 0.5, I = 0.2 in every channel.
#[test]
fn ambient_lights_sum() {
    let lights = [
        Light::Ambient(AmbientLight {
            color: Vec3::new(0.1, 0.2, 0.3),
        }),
        Light::Ambient(AmbientLight {
            color: Vec3::new(0.3, 0.2, 0.1),
        }),
    ];
    let m = material(Vec3::splat(0.5), Vec3::ZERO, Vec3::ZERO, 0.0, Vec3::ZERO);
    let i = shade_local(&top(), &m, &lights, SpecularModel::Phong);
    assert_vec_close(i, Vec3::splat(0.2), TOL);
}

/// An ambient light has no position or direction: a point at (5, −3, 2) with normal −x seen
/// along +z gets the same `ka ⊙ La` = 0.8 · 0.25 = 0.2 as the top point.
#[test]
fn ambient_light_ignores_position_normal_and_view() {
    let lights = [Light::Ambient(AmbientLight {
        color: Vec3::splat(0.25),
    })];
    let elsewhere = SurfacePoint::new(Vec3::new(5.0, -3.0, 2.0), -Vec3::X, Vec3::Z);
    let m = ShadingMaterial::default();
    let i = shade_local(&elsewhere, &m, &lights, SpecularModel::Phong);
    assert_vec_close(i, Vec3::splat(0.2), TOL);
}

/// A point light at (3, 4, 0): d = 5, l = (0.6, 0.8, 0), n·l = 0.8, no attenuation by default,
/// so the default material (kd = 0.8, ks = 0) gives I = 0.8 · 0.8 = 0.64.
#[test]
fn point_light_lambert() {
    let lights = [Light::Point(PointLight::new(Vec3::new(3.0, 4.0, 0.0)))];
    let i = shade_local(
        &top(),
        &ShadingMaterial::default(),
        &lights,
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::splat(0.64), TOL);
}

/// A directional light travelling along (−1, −1, 0)/√2 has l = (1, 1, 0)/√2 and att = 1 at any
/// distance: at (1000, 0, −1000), I = 0.8 · n·l = 0.8/√2.
#[test]
fn directional_light_has_no_falloff() {
    let lights = [Light::Directional(DirectionalLight::new(Vec3::new(
        -1.0, -1.0, 0.0,
    )))];
    let far = SurfacePoint::new(Vec3::new(1000.0, 0.0, -1000.0), Vec3::Y, Vec3::Y);
    let i = shade_local(
        &far,
        &ShadingMaterial::default(),
        &lights,
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::splat(0.8 * std::f32::consts::FRAC_1_SQRT_2), TOL);
}

/// A spot at (0, 2, 0) aiming down with a 30° hard cone lights (0.5, 0, 0) like a point light:
/// l = (−0.5, 2, 0)/√4.25, cos γ = 2/√4.25 ≈ 0.970 (γ ≈ 14° < 30°, spot factor 1), so
/// I = 0.8 · n·l = 0.8 · 2/√4.25.
#[test]
fn spot_light_inside_cone_lights_like_a_point_light() {
    let spot = white_spot(
        Vec3::new(0.0, 2.0, 0.0),
        -Vec3::Y,
        SpotCone::new(30f32.to_radians()),
        Attenuation::default(),
    );
    let p = SurfacePoint::new(Vec3::new(0.5, 0.0, 0.0), Vec3::Y, Vec3::Y);
    let i = shade_local(
        &p,
        &ShadingMaterial::default(),
        &[Light::Spot(spot)],
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::splat(0.8 * 2.0 / 4.25f32.sqrt()), TOL);
}

/// The same spot does not reach (2, 0, 0): l = (−1, 1, 0)/√2, so γ = 45° > 30° and I = 0.
#[test]
fn spot_light_outside_cone_adds_nothing() {
    let spot = white_spot(
        Vec3::new(0.0, 2.0, 0.0),
        -Vec3::Y,
        SpotCone::new(30f32.to_radians()),
        Attenuation::default(),
    );
    let p = SurfacePoint::new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Y);
    let i = shade_local(
        &p,
        &ShadingMaterial::default(),
        &[Light::Spot(spot)],
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::ZERO, 0.0);
}
