//! The specular factor S: Phong `max(0, r·v)^α` and Blinn-Phong `max(0, n·h)^α`, the lecture's
//! traps (the clamp comes before the power; no highlight when n·l ≤ 0) and `0^0 = 1`.
//!
//! Every test shades the origin with n = +y under one white directional light, with a purely
//! specular material (kd = ka = ke = 0), so the result is `ks ⊙ Ls · S` and nothing else.

use crate::common::{assert_vec_close, glossy, shade_local, terms_local, TOL};
use phong_model::{DirectionalLight, Light, SpecularModel, SurfacePoint, Vec3};

/// l above the surface, 36.87° from n: n·l = 0.8, and r = 2n(n·l) − l = (−0.6, 0.8, 0).
const L_ABOVE: Vec3 = Vec3::new(0.6, 0.8, 0.0);
/// l below the surface: n·l = −0.8, and r = 2n(n·l) − l = (−0.6, −0.8, 0).
const L_BELOW: Vec3 = Vec3::new(0.6, -0.8, 0.0);
/// A grazing view on the +x side: n·v = 0.28 > 0 (a front face, no flip).
const V_GRAZING_PLUS_X: Vec3 = Vec3::new(0.96, 0.28, 0.0);
/// A grazing view on the −x side: n·v = 0.28 > 0.
const V_GRAZING_MINUS_X: Vec3 = Vec3::new(-0.96, 0.28, 0.0);

/// The light arriving from `l` (travelling along −l).
fn light_from(l: Vec3) -> [Light; 1] {
    [Light::Directional(DirectionalLight::new(-l))]
}

/// The origin with n = +y seen along `v`.
fn seen_along(v: Vec3) -> SurfacePoint {
    SurfacePoint::new(Vec3::ZERO, Vec3::Y, v)
}

/// The lecture's trap: a light behind the surface (l = (0.6, −0.8, 0)) seen from straight
/// above has r·v = −0.8; `max(0, (r·v)²)` would give 0.64, `max(0, r·v)²` gives 0, and the n·l
/// gate gives 0 too. Nothing is lit.
#[test]
fn back_light_with_even_exponent_gives_no_highlight() {
    let i = shade_local(
        &seen_along(Vec3::Y),
        &glossy(Vec3::ONE, 2.0),
        &light_from(L_BELOW),
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::ZERO, 0.0);
}

/// The clamp alone: the light is above (n·l = 0.8 > 0) but the view is on the light's side,
/// r·v = (−0.6)(0.96) + (0.8)(0.28) = −0.352. With α = 2, `max(0, r·v)²` = 0, whereas the
/// wrong order would give 0.352² = 0.1239.
#[test]
fn clamp_comes_before_the_power() {
    let t = terms_local(
        &seen_along(V_GRAZING_PLUS_X),
        &glossy(Vec3::ONE, 2.0),
        &light_from(L_ABOVE),
    );
    assert_vec_close(t.specular, Vec3::ZERO, 0.0);
}

/// The gate alone: the light is behind (n·l = −0.8) yet r·v = (−0.6)(−0.96) + (−0.8)(0.28) =
/// 0.352 > 0, so without the gate α = 1 would give S = 0.352. With it, S = 0.
#[test]
fn no_highlight_when_n_dot_l_is_not_positive() {
    let t = terms_local(
        &seen_along(V_GRAZING_MINUS_X),
        &glossy(Vec3::ONE, 1.0),
        &light_from(L_BELOW),
    );
    assert_vec_close(t.specular, Vec3::ZERO, 0.0);
}

/// Shininess 0: S = max(0, r·v)⁰ = 1 wherever n·l > 0, even at r·v = −0.352 < 0 (0⁰ = 1 and
/// x⁰ = 1), so the specular term is ks = 0.5.
#[test]
fn shininess_zero_gives_full_highlight_wherever_lit() {
    let t = terms_local(
        &seen_along(V_GRAZING_PLUS_X),
        &glossy(Vec3::splat(0.5), 0.0),
        &light_from(L_ABOVE),
    );
    assert_vec_close(t.specular, Vec3::splat(0.5), TOL);
}

/// Shininess 0 still obeys the gate: with the light behind, S = 0 although x⁰ = 1.
#[test]
fn shininess_zero_is_still_gated_by_n_dot_l() {
    let t = terms_local(
        &seen_along(V_GRAZING_MINUS_X),
        &glossy(Vec3::splat(0.5), 0.0),
        &light_from(L_BELOW),
    );
    assert_vec_close(t.specular, Vec3::ZERO, 0.0);
}

/// The peak: seen along the mirror direction v = r = (−0.6, 0.8, 0), r·v = 1 and S = 1 for any
/// α, so I = ks = 0.7.
#[test]
fn phong_peak_along_the_mirror_direction_is_ks() {
    let i = shade_local(
        &seen_along(Vec3::new(-0.6, 0.8, 0.0)),
        &glossy(Vec3::splat(0.7), 50.0),
        &light_from(L_ABOVE),
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::splat(0.7), TOL);
}

/// Phong where it differs from Blinn: l = (0.6, 0.8, 0), v = n = +y, r = (−0.6, 0.8, 0), so
/// r·v = 0.8 and with α = 4, S = 0.8⁴ = 0.4096.
#[test]
fn phong_value_off_the_peak() {
    let i = shade_local(
        &seen_along(Vec3::Y),
        &glossy(Vec3::ONE, 4.0),
        &light_from(L_ABOVE),
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::splat(0.4096), TOL);
}

/// Blinn-Phong, same configuration: l + v = (0.6, 1.8, 0), |l + v| = √3.6, so
/// n·h = 1.8/√3.6 = 3/√10 and with α = 4, S = (9/10)² = 0.81 (not Phong's 0.4096).
#[test]
fn blinn_value_off_the_peak() {
    let i = shade_local(
        &seen_along(Vec3::Y),
        &glossy(Vec3::ONE, 4.0),
        &light_from(L_ABOVE),
        SpecularModel::Blinn,
    );
    assert_vec_close(i, Vec3::splat(0.81), TOL);
}
