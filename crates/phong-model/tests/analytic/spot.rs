//! The spot factor: 0 outside the cutoff, `(cos γ)^exponent` inside, times
//! `smoothstep(cos cutoff, cos inner, cos γ)` with a soft edge; `0^0 = 1`.

use crate::common::{assert_close, white_spot, TOL};
use phong_model::{Attenuation, Light, SpotCone, Vec3};

/// The cutoff half-angle of the cones below, degrees.
const CUTOFF_DEG: f32 = 30.0;
/// The inner half-angle of the soft cone, degrees.
const INNER_DEG: f32 = 20.0;

/// The factor of `cone` at angle `gamma_deg` (degrees) from its axis.
fn at(cone: &SpotCone, gamma_deg: f32) -> f32 {
    cone.factor(gamma_deg.to_radians().cos())
}

/// A 30° cone with a soft edge from 20°, exponent 0.
fn soft() -> SpotCone {
    SpotCone {
        cos_cutoff: CUTOFF_DEG.to_radians().cos(),
        cos_inner: Some(INNER_DEG.to_radians().cos()),
        exponent: 0.0,
    }
}

/// A hard cone with exponent 0 is all or nothing: 1 for γ < cutoff.
#[test]
fn hard_cone_is_one_inside() {
    let cone = SpotCone::new(CUTOFF_DEG.to_radians());
    for gamma in [0.0, 10.0, 29.0] {
        assert_close(at(&cone, gamma), 1.0, 0.0);
    }
}

/// A hard cone is 0 for γ > cutoff, on either side of the light.
#[test]
fn hard_cone_is_zero_outside() {
    let cone = SpotCone::new(CUTOFF_DEG.to_radians());
    for gamma in [31.0, 60.0, 120.0] {
        assert_close(at(&cone, gamma), 0.0, 0.0);
    }
}

/// The exponent: with e = 4 at γ = 45° (inside a 60° cone), (cos 45°)⁴ = (1/√2)⁴ = 1/4.
/// Measured through the light: a spot at (0, 2, 0) aiming down sees (2, 0, 0) at
/// −l = (1, −1, 0)/√2, cos γ = 1/√2; no attenuation, so the sample's factor is the spot factor.
#[test]
fn exponent_raises_the_cosine() {
    let cone = SpotCone {
        exponent: 4.0,
        ..SpotCone::new(60f32.to_radians())
    };
    let spot = white_spot(
        Vec3::new(0.0, 2.0, 0.0),
        -Vec3::Y,
        cone,
        Attenuation::default(),
    );
    let sample = Light::Spot(spot).sample(Vec3::new(2.0, 0.0, 0.0));
    let factor = sample.map(|s| s.factor).unwrap_or(f32::NAN);
    assert_close(factor, 0.25, TOL);
}

/// `0^0 = 1`: a 90° cone with exponent 0 lights a point exactly sideways (cos γ = 0) fully.
#[test]
fn zero_to_the_zero_is_one_at_ninety_degrees() {
    let cone = SpotCone::new(std::f32::consts::FRAC_PI_2);
    assert_close(cone.factor(0.0), 1.0, 0.0);
}

/// The sample's factor is att · spot: the 45° configuration of `exponent_raises_the_cosine`
/// with the inverse-square law, d = √8, gives (1/8) · (1/4) = 1/32.
#[test]
fn sample_factor_is_attenuation_times_spot() {
    let cone = SpotCone {
        exponent: 4.0,
        ..SpotCone::new(60f32.to_radians())
    };
    let attenuation = Attenuation {
        coefficients: [0.0, 0.0, 1.0],
        range: None,
    };
    let spot = white_spot(Vec3::new(0.0, 2.0, 0.0), -Vec3::Y, cone, attenuation);
    let sample = Light::Spot(spot).sample(Vec3::new(2.0, 0.0, 0.0));
    let factor = sample.map(|s| s.factor).unwrap_or(f32::NAN);
    assert_close(factor, 1.0 / 32.0, TOL);
}

/// Soft edge: inside the inner cone, smoothstep is 1, so the factor is full.
#[test]
fn soft_edge_is_full_inside_inner() {
    for gamma in [0.0, 10.0, 19.0] {
        assert_close(at(&soft(), gamma), 1.0, 0.0);
    }
}

/// Soft edge: outside the cutoff the factor is 0.
#[test]
fn soft_edge_is_zero_outside_cutoff() {
    for gamma in [31.0, 60.0, 120.0] {
        assert_close(at(&soft(), gamma), 0.0, 0.0);
    }
}

/// Soft edge: strictly increasing in cos γ across the band, from cos cutoff to cos inner
/// (smoothstep's derivative 6t(1 − t) is positive for 0 < t < 1).
#[test]
fn soft_edge_strictly_monotonic_between_the_cones() {
    const STEPS: usize = 64;
    let cone = soft();
    let lo = cone.cos_cutoff;
    let hi = cone.cos_inner.unwrap_or(lo);
    let values: Vec<f32> = (1..STEPS)
        .map(|k| cone.factor(lo + (hi - lo) * k as f32 / STEPS as f32))
        .collect();
    for pair in values.windows(2) {
        assert!(
            pair[0] < pair[1],
            "not increasing: {} then {}",
            pair[0],
            pair[1]
        );
    }
}

/// Soft edge: halfway between the two cosines t = 1/2 and smoothstep = (1/4)(3 − 1) = 1/2 (its
/// graph is symmetric about that point).
#[test]
fn soft_edge_is_half_midway_between_the_cosines() {
    let cone = soft();
    let mid = 0.5 * (cone.cos_cutoff + cone.cos_inner.unwrap_or(f32::NAN));
    // t is off 1/2 by the rounding of the cosines over a band 0.074 wide; the slope is 3/2.
    assert_close(cone.factor(mid), 0.5, 1e-5);
}

/// Soft edge and exponent multiply: at the midpoint with e = 2 the factor is (cos γ)² · 1/2.
#[test]
fn soft_edge_multiplies_the_exponent() {
    let cone = SpotCone {
        exponent: 2.0,
        ..soft()
    };
    let mid = 0.5 * (cone.cos_cutoff + cone.cos_inner.unwrap_or(f32::NAN));
    assert_close(cone.factor(mid), 0.5 * mid * mid, 1e-5);
}

/// Soft edge: the ramp is smoothstep, not a straight line. A quarter of the way from
/// cos cutoff to cos inner, t = 1/4 and 3t² − 2t³ = 3/16 − 2/64 = 0.15625 (a linear ramp,
/// which the midpoint test cannot tell apart, would give 0.25).
#[test]
fn soft_edge_is_smoothstep_at_a_quarter() {
    let cone = soft();
    let lo = cone.cos_cutoff;
    let hi = cone.cos_inner.unwrap_or(f32::NAN);
    // t is off 1/4 by the rounding of the cosines over a band 0.074 wide; the slope is 9/8.
    assert_close(cone.factor(lo + 0.25 * (hi - lo)), 0.156_25, 1e-5);
}
