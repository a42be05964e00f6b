//! Which side is lit, and what gates what: two-sided normals, one-sided back faces, the
//! per-light ambient (attenuated by att · spot but not gated by n·l or visibility), the
//! visibility `V_j`, and when the `visible` callback is asked at all.

use crate::common::{assert_vec_close, material, shade_local, white_spot, TOL};
use phong_model::{
    shade, shade_terms, AmbientLight, Attenuation, DirectionalLight, Light, LightSample,
    PointLight, SpecularModel, SpotCone, SurfacePoint, Vec3,
};

/// Mirrors a vector through the plane y = 0.
fn mirror_y(v: Vec3) -> Vec3 {
    Vec3::new(v.x, -v.y, v.z)
}

/// A light set above the plane y = 0: a point light with some falloff and a directional one.
fn lights_above() -> Vec<Light> {
    let mut point = PointLight::new(Vec3::new(1.0, 2.0, 0.5));
    point.attenuation.coefficients = [1.0, 0.1, 0.05];
    vec![
        Light::Point(point),
        Light::Directional(DirectionalLight::new(Vec3::new(-0.3, -1.0, 0.2))),
    ]
}

/// The same lights mirrored below the plane.
fn lights_below() -> Vec<Light> {
    lights_above()
        .into_iter()
        .map(|light| match light {
            Light::Point(mut p) => {
                p.position = mirror_y(p.position);
                Light::Point(p)
            }
            Light::Directional(mut d) => {
                d.direction = mirror_y(d.direction);
                Light::Directional(d)
            }
            other => other,
        })
        .collect()
}

/// Two-sided: the plane's back (normal +y, eye below) lit from below is the mirror image of its
/// front lit from above; flipping n to −y makes every dot product of the formula equal, so the
/// colours are equal.
#[test]
fn two_sided_back_matches_front_by_symmetry() {
    let m = material(
        Vec3::splat(0.1),
        Vec3::splat(0.6),
        Vec3::splat(0.4),
        10.0,
        Vec3::ZERO,
    );
    let v = Vec3::new(0.3, 1.0, -0.4).normalize();
    let front = SurfacePoint::new(Vec3::ZERO, Vec3::Y, v);
    let back = SurfacePoint::new(Vec3::ZERO, Vec3::Y, mirror_y(v));
    let i_front = shade_local(&front, &m, &lights_above(), SpecularModel::Phong);
    let i_back = shade_local(&back, &m, &lights_below(), SpecularModel::Phong);
    assert!(
        i_front.min_element() > 0.1,
        "the set-up must be lit: {i_front}"
    );
    assert_vec_close(i_back, i_front, TOL);
}

/// One-sided back face: seen from below with a light below, only emission and ambient remain:
/// ke + ka·La + att·ka·La_j = 0.05 + 0.2·0.1 + (1/4)·0.2·0.3 = 0.085, with att = 1/d² = 1/4
/// (the diffuse 0.6/4 and the highlight a two-sided face would show are absent).
#[test]
fn one_sided_back_face_gets_only_emission_and_ambient() {
    let m = material(
        Vec3::splat(0.2),
        Vec3::splat(0.6),
        Vec3::splat(0.4),
        10.0,
        Vec3::splat(0.05),
    );
    let mut point = PointLight::new(Vec3::new(0.0, -2.0, 0.0));
    point.ambient = Vec3::splat(0.3);
    point.attenuation.coefficients = [0.0, 0.0, 1.0];
    let lights = [
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.1),
        }),
        Light::Point(point),
    ];
    let back = SurfacePoint {
        two_sided: false,
        ..SurfacePoint::new(Vec3::ZERO, Vec3::Y, -Vec3::Y)
    };
    let i = shade_local(&back, &m, &lights, SpecularModel::Phong);
    assert_vec_close(i, Vec3::splat(0.085), TOL);
}

/// Per-light ambient is attenuated by att · spot: a spot at (1.2, 1.6, 0) aiming down, 60° cone,
/// exponent 2, inverse square. d = 2 so att = 1/4; cos γ = (−l)·(−y) = 0.8 so spot = 0.64;
/// ka = 0.5, La_j = 1 give 0.5 · 0.25 · 0.64 = 0.08.
#[test]
fn per_light_ambient_is_attenuated_by_att_and_spot() {
    let cone = SpotCone {
        exponent: 2.0,
        ..SpotCone::new(60f32.to_radians())
    };
    let attenuation = Attenuation {
        coefficients: [0.0, 0.0, 1.0],
        range: None,
    };
    let mut spot = white_spot(Vec3::new(1.2, 1.6, 0.0), -Vec3::Y, cone, attenuation);
    spot.ambient = Vec3::ONE;
    let m = material(Vec3::splat(0.5), Vec3::ZERO, Vec3::ZERO, 0.0, Vec3::ZERO);
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    let i = shade_local(&p, &m, &[Light::Spot(spot)], SpecularModel::Phong);
    assert_vec_close(i, Vec3::splat(0.08), TOL);
}

/// Per-light ambient is not gated by n·l: a light straight below a surface seen from above
/// (n·l = −1) adds no diffuse, but still ka · La_j = 0.5 · 1.
#[test]
fn per_light_ambient_ignores_n_dot_l() {
    let mut point = PointLight::new(Vec3::new(0.0, -2.0, 0.0));
    point.ambient = Vec3::ONE;
    let m = material(
        Vec3::splat(0.5),
        Vec3::splat(0.8),
        Vec3::ZERO,
        0.0,
        Vec3::ZERO,
    );
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    let i = shade_local(&p, &m, &[Light::Point(point)], SpecularModel::Phong);
    assert_vec_close(i, Vec3::splat(0.5), TOL);
}

/// The material and light of the visibility tests: l = v = n, so lit it would show
/// diffuse kd = 0.6 and specular ks = 0.4 (S = 1); the per-light ambient is La_j = 0.3, plus an
/// ambient light La = 0.2, with ka = 0.5.
fn shadowed_terms() -> phong_model::Terms {
    let mut light = DirectionalLight::new(-Vec3::Y);
    light.ambient = Vec3::splat(0.3);
    let lights = [
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.2),
        }),
        Light::Directional(light),
    ];
    let m = material(
        Vec3::splat(0.5),
        Vec3::splat(0.6),
        Vec3::splat(0.4),
        8.0,
        Vec3::ZERO,
    );
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    shade_terms(&p, &m, &lights, SpecularModel::Phong, &mut |_, _| false)
}

/// V = 0 removes the diffuse (0.6) and specular (0.4) terms.
#[test]
fn shadow_removes_diffuse_and_specular() {
    let t = shadowed_terms();
    assert_vec_close(t.diffuse + t.specular, Vec3::ZERO, 0.0);
}

/// V = 0 keeps the ambient: ka · (La + att·La_j) = 0.5 · (0.2 + 0.3) = 0.25.
#[test]
fn shadow_keeps_ambient() {
    assert_vec_close(shadowed_terms().ambient, Vec3::splat(0.25), TOL);
}

/// Records the light indices `visible` is asked about while shading `point` under `lights`.
fn asked(point: &SurfacePoint, lights: &[Light]) -> Vec<usize> {
    let mut asked = Vec::new();
    let m = material(
        Vec3::splat(0.5),
        Vec3::splat(0.6),
        Vec3::splat(0.4),
        8.0,
        Vec3::ZERO,
    );
    shade(point, &m, lights, SpecularModel::Phong, &mut |j, _| {
        asked.push(j);
        true
    });
    asked
}

/// No shadow ray for a light behind the surface: of a light above (index 0) and one below
/// (index 1) a surface seen from above, only light 0 is asked about.
#[test]
fn visible_is_not_asked_for_a_light_behind() {
    let lights = [
        Light::Point(PointLight::new(Vec3::new(0.0, 2.0, 0.0))),
        Light::Point(PointLight::new(Vec3::new(0.0, -2.0, 0.0))),
    ];
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    assert_eq!(asked(&p, &lights), vec![0]);
}

/// No shadow ray where the spot factor is 0: a 30° spot aiming away from the point.
#[test]
fn visible_is_not_asked_outside_the_spot_cone() {
    let spot = white_spot(
        Vec3::new(0.0, 2.0, 0.0),
        Vec3::Y,
        SpotCone::new(30f32.to_radians()),
        Attenuation::default(),
    );
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    assert_eq!(asked(&p, &[Light::Spot(spot)]), Vec::<usize>::new());
}

/// `visible` gets the light's index in the slice (ambient lights count) and the sample the
/// shadow ray needs: for a point light at (0, 5, 0), l = +y and distance 5.
#[test]
fn visible_receives_index_and_sample() {
    let lights = [
        Light::Ambient(AmbientLight { color: Vec3::ONE }),
        Light::Point(PointLight::new(Vec3::new(0.0, 5.0, 0.0))),
    ];
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    let mut seen: Vec<(usize, LightSample)> = Vec::new();
    let m = material(Vec3::ZERO, Vec3::ONE, Vec3::ZERO, 0.0, Vec3::ZERO);
    shade(&p, &m, &lights, SpecularModel::Phong, &mut |j, s| {
        seen.push((j, *s));
        true
    });
    let expected = LightSample {
        l: Vec3::Y,
        distance: 5.0,
        factor: 1.0,
    };
    assert_eq!(seen, vec![(1, expected)]);
}

/// A point light exactly at the shaded point has no direction (l = 0/0): it must light nothing
/// through n·l rather than spread a NaN, leaving its per-light ambient att·ka·La_j =
/// 1 · 0.5 · 0.2 = 0.1.
#[test]
fn light_at_the_shaded_point_adds_only_its_ambient() {
    let mut point = PointLight::new(Vec3::ZERO);
    point.ambient = Vec3::splat(0.2);
    let m = material(
        Vec3::splat(0.5),
        Vec3::splat(0.6),
        Vec3::splat(0.4),
        8.0,
        Vec3::ZERO,
    );
    let p = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
    let i = shade_local(&p, &m, &[Light::Point(point)], SpecularModel::Phong);
    assert_vec_close(i, Vec3::splat(0.1), TOL);
}
