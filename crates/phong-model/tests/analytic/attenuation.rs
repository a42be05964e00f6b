//! Distance falloff: `att = 1 / (a + b·d + c·d²)`, times `clamp(1 − (d/R)⁴, 0, 1)²` with a
//! range R. Each coefficient alone, their sum, and the range window at its landmarks.

use crate::common::{assert_close, assert_vec_close, shade_local, white_spot, TOL};
use phong_model::{
    Attenuation, Light, PointLight, ShadingMaterial, SpecularModel, SpotCone, SurfacePoint, Vec3,
};

/// The range used by the range tests.
const RANGE: f32 = 10.0;

/// What the default material (kd = 0.8, ks = 0) at the origin, facing and seen from +y, shows
/// under a white point light straight above at height `d` (so n·l = 1 and `I = 0.8 · att(d)`).
fn lit_from_above(d: f32, attenuation: Attenuation) -> Vec3 {
    let mut light = PointLight::new(Vec3::new(0.0, d, 0.0));
    light.attenuation = attenuation;
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    shade_local(
        &p,
        &ShadingMaterial::default(),
        &[Light::Point(light)],
        SpecularModel::Phong,
    )
}

/// Coefficients `[a, b, c]` without a range.
fn coefficients(a: f32, b: f32, c: f32) -> Attenuation {
    Attenuation {
        coefficients: [a, b, c],
        range: None,
    }
}

/// No attenuation (`[1, 0, 0]`) with the range R.
fn ranged() -> Attenuation {
    Attenuation {
        coefficients: [1.0, 0.0, 0.0],
        range: Some(RANGE),
    }
}

/// The inverse-square law: with [0, 0, 1], att(2) = 1/4 and att(4) = 1/16, so the light at
/// twice the distance gives a quarter: I(2) : I(4) = 4 : 1.
#[test]
fn inverse_square_law_gives_four_to_one_at_double_distance() {
    let near = lit_from_above(2.0, coefficients(0.0, 0.0, 1.0));
    let far = lit_from_above(4.0, coefficients(0.0, 0.0, 1.0));
    assert_vec_close(near / far, Vec3::splat(4.0), 1e-5);
}

/// The linear coefficient alone: [0, 0.5, 0] at d = 4 gives att = 1/(0.5 · 4) = 1/2, so
/// I = 0.8 / 2 = 0.4.
#[test]
fn linear_coefficient_divides_by_b_times_d() {
    let i = lit_from_above(4.0, coefficients(0.0, 0.5, 0.0));
    assert_vec_close(i, Vec3::splat(0.4), TOL);
}

/// The constant coefficient alone: [2, 0, 0] gives att = 1/2 at every distance.
#[test]
fn constant_coefficient_is_independent_of_distance() {
    let att = coefficients(2.0, 0.0, 0.0);
    for d in [0.0, 1.0, 3.0, 100.0] {
        assert_close(att.factor(d), 0.5, TOL);
    }
}

/// All three together, the scene-file example [1, 0.09, 0.032] at d = 5:
/// a + b·d + c·d² = 1 + 0.45 + 0.8 = 2.25, att = 1/2.25 = 4/9.
#[test]
fn coefficients_add_in_the_denominator() {
    let att = coefficients(1.0, 0.09, 0.032);
    assert_close(att.factor(5.0), 4.0 / 9.0, TOL);
}

/// The range window is 1 at the light: (1 − 0⁴)² = 1.
#[test]
fn range_window_is_one_at_the_light() {
    assert_close(ranged().factor(0.0), 1.0, 0.0);
}

/// Halfway to the range: (1 − (1/2)⁴)² = (15/16)² = 0.87890625, exact in binary.
#[test]
fn range_window_at_half_range_is_exact() {
    assert_close(ranged().factor(RANGE / 2.0), 0.878_906_25, 0.0);
}

/// At the range and beyond, the light adds nothing: 1 − (d/R)⁴ ≤ 0 clamps to 0.
#[test]
fn range_window_is_zero_at_and_beyond_range() {
    for d in [RANGE, 1.5 * RANGE, 100.0 * RANGE] {
        assert_close(ranged().factor(d), 0.0, 0.0);
    }
}

/// The window reaches 0 with zero slope (no visible ring at R): with x = h/R,
/// 1 − (1 − x)⁴ = 4x − 6x² + O(x³), so factor(R − h) = 16x²(1 − 3x + O(x²)). At x = 10⁻³ that
/// is 1.6·10⁻⁵ · 0.997; a kink at R would leave a term linear in x, ~10⁻³, instead.
#[test]
fn range_window_fades_with_zero_slope() {
    let x = 1e-3;
    let expected = 16.0 * x * x * (1.0 - 3.0 * x);
    let actual = ranged().factor(RANGE * (1.0 - x));
    // The O(x²) remainder and f32 cancellation in 1 − (d/R)⁴ stay far below 0.1% of it.
    assert_close(actual, expected, 1e-3 * expected);
}

/// The window multiplies the quadratic law: [0, 0, 1] with R = 4 at d = 2 gives
/// att = (1/4) · (15/16)² = 0.2197265625, so I = 0.8 · att = 0.17578125.
#[test]
fn range_window_multiplies_the_coefficients() {
    let att = Attenuation {
        coefficients: [0.0, 0.0, 1.0],
        range: Some(4.0),
    };
    let i = lit_from_above(2.0, att);
    assert_vec_close(i, Vec3::splat(0.175_781_25), TOL);
}

/// A spot light has a range too: straight below a downward spot at d = R, it adds nothing.
#[test]
fn range_applies_to_spot_lights() {
    let spot = white_spot(
        Vec3::new(0.0, RANGE, 0.0),
        -Vec3::Y,
        SpotCone::new(45f32.to_radians()),
        ranged(),
    );
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    let i = shade_local(
        &p,
        &ShadingMaterial::default(),
        &[Light::Spot(spot)],
        SpecularModel::Phong,
    );
    assert_vec_close(i, Vec3::ZERO, 0.0);
}
