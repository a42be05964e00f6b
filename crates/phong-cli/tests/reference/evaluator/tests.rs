//! Unit tests of the evaluator itself on hand-derived values, so the reference is checked too.
//!
//! Each scene is one pixel: with width = height = 1 the pixel centre maps to image point 0 and
//! the primary ray runs exactly along `f`, from the eye to the target.

use super::scene::{LocalLight, Source, Spot};
use super::shade::{attenuation, spot_factor};
use super::trace::refract;
use super::{parse_scene, render, V3};

/// What a comparison of two f64 values may differ by here: rounding only.
const TOL: f64 = 1e-12;

fn one_pixel(scene_toml: &str) -> V3 {
    let scene = parse_scene(scene_toml).expect("test scene parses");
    render(&scene)[0]
}

fn assert_close(got: V3, want: V3) {
    let diff = (got - want).max_abs_component();
    assert!(diff <= TOL, "got {got:?}, want {want:?}, diff {diff:e}");
}

#[test]
fn point_light_above_plane_is_kd_ld_over_attenuation() {
    // The eye at (0,5,0) looks straight down at the origin of the plane y = 0; the light is at
    // (0,2,0): d = 2, l = n, so n·l = 1 and att = 1/(1 + 0.5·2 + 0.25·2²) = 1/3. ka = 0 and
    // ks = 0 (the default), so I = kd ⊙ Ld / 3 with Ld = color·intensity = 1.5:
    // (0.5, 0.25, 1.0)·1.5/3 = (0.25, 0.125, 0.5).
    let got = one_pixel(
        r#"
        [camera]
        eye = [0.0, 5.0, 0.0]
        target = [0.0, 0.0, 0.0]
        up = [0.0, 0.0, -1.0]
        fov = 30.0
        [render]
        width = 1
        height = 1
        shadows = false
        [[light]]
        type = "point"
        position = [0.0, 2.0, 0.0]
        intensity = 1.5
        attenuation = [1.0, 0.5, 0.25]
        [material.m]
        diffuse = [0.5, 0.25, 1.0]
        ambient = [0.0, 0.0, 0.0]
        [[object]]
        type = "plane"
        point = [0.0, 0.0, 0.0]
        normal = [0.0, 1.0, 0.0]
        material = "m"
        "#,
    );
    assert_close(got, V3::new(0.25, 0.125, 0.5));
}

#[test]
fn phong_highlight_at_the_mirror_angle_is_full_ks() {
    // Eye at (0,3,−3) looking at the origin: v = (0,1,−1)/√2. The directional light travels
    // along (0,−1,−1), so l = (0,1,1)/√2 and r = 2n(n·l) − l = (0,1,−1)/√2 = v: r·v = 1 and
    // S = 1 for any α. n·l = 1/√2, so I = 0.2/√2 + 0.5·1 (ka = 0).
    let got = one_pixel(
        r#"
        [camera]
        eye = [0.0, 3.0, -3.0]
        target = [0.0, 0.0, 0.0]
        up = [0.0, 1.0, 0.0]
        fov = 40.0
        [render]
        width = 1
        height = 1
        [[light]]
        type = "directional"
        direction = [0.0, -1.0, -1.0]
        [material.m]
        diffuse = [0.2, 0.2, 0.2]
        ambient = [0.0, 0.0, 0.0]
        specular = [0.5, 0.5, 0.5]
        shininess = 77.0
        [[object]]
        type = "plane"
        point = [0.0, 0.0, 0.0]
        normal = [0.0, 1.0, 0.0]
        material = "m"
        "#,
    );
    let want = 0.2 / 2f64.sqrt() + 0.5;
    assert_close(got, V3::new(want, want, want));
}

/// A plane point under a sphere that hides the point light: shadows on or off.
fn shadow_scene(shadows: bool) -> String {
    format!(
        r#"
        [camera]
        eye = [0.0, 1.0, 3.0]
        target = [0.0, 0.0, 0.0]
        up = [0.0, 1.0, 0.0]
        fov = 40.0
        [render]
        width = 1
        height = 1
        shadows = {shadows}
        [[light]]
        type = "ambient"
        color = [0.1, 0.2, 0.3]
        [[light]]
        type = "point"
        position = [0.0, 4.0, 0.0]
        [material.grey]
        diffuse = [0.5, 0.5, 0.5]
        [[object]]
        type = "plane"
        point = [0.0, 0.0, 0.0]
        normal = [0.0, 1.0, 0.0]
        material = "grey"
        [[object]]
        type = "sphere"
        center = [0.0, 2.0, 0.0]
        radius = 0.5
        "#
    )
}

#[test]
fn shadowed_point_gets_ambient_alone() {
    // The sphere at (0,2,0), r = 0.5, lies on the segment from the origin to the light at
    // (0,4,0), and the primary ray (0,s,3s) passes it at distance ≥ 1.9. So V = 0 and
    // I = ka ⊙ La with ka defaulting to kd = 0.5: (0.05, 0.1, 0.15).
    assert_close(one_pixel(&shadow_scene(true)), V3::new(0.05, 0.1, 0.15));
}

#[test]
fn unshadowed_point_adds_kd_ld() {
    // The same point with shadows off: n·l = 1, att = 1, Ld = 1, so I = 0.5⊙La + 0.5.
    assert_close(one_pixel(&shadow_scene(false)), V3::new(0.55, 0.6, 0.65));
}

/// A mirror plane facing the eye, with no lights, seen at `max_depth`.
fn mirror_scene(max_depth: u32) -> String {
    format!(
        r#"
        [camera]
        eye = [0.0, 0.0, 5.0]
        target = [0.0, 0.0, 0.0]
        up = [0.0, 1.0, 0.0]
        fov = 40.0
        [render]
        width = 1
        height = 1
        background = [0.2, 0.4, 0.6]
        max_depth = {max_depth}
        [material.mirror]
        diffuse = [0.0, 0.0, 0.0]
        emission = [0.01, 0.0, 0.0]
        reflect = [0.5, 0.5, 0.5]
        [[object]]
        type = "plane"
        point = [0.0, 0.0, 0.0]
        normal = [0.0, 0.0, 1.0]
        material = "mirror"
        "#
    )
}

#[test]
fn mirror_adds_kr_times_background_at_depth_two() {
    // The reflected ray goes straight back to +z and leaves the scene: I = ke + kr⊙background
    // = (0.01, 0, 0) + 0.5·(0.2, 0.4, 0.6).
    assert_close(one_pixel(&mirror_scene(2)), V3::new(0.11, 0.2, 0.3));
}

#[test]
fn depth_one_shades_the_first_hit_alone() {
    // max_depth = 1: no secondary ray, so only the emission remains.
    assert_close(one_pixel(&mirror_scene(1)), V3::new(0.01, 0.0, 0.0));
}

#[test]
fn refraction_into_glass_obeys_snell() {
    // 45° incidence into ior 1.5: sin θt = sin 45° / 1.5 = 0.4714045, and the refracted ray
    // keeps going down (−y), its tangential part along +x.
    let d = V3::new(1.0, -1.0, 0.0).normalize();
    let t = refract(d, V3::new(0.0, 1.0, 0.0), 1.5).expect("no TIR entering glass");
    let sin_t = (0.5f64).sqrt() / 1.5;
    assert_close(t, V3::new(sin_t, -(1.0 - sin_t * sin_t).sqrt(), 0.0));
}

#[test]
fn leaving_glass_at_45_degrees_is_total_internal_reflection() {
    // Exiting (d·n_out > 0) with eta = 1.5: k = 1 − 2.25·(1 − 0.5) = −0.125 < 0.
    let d = V3::new(1.0, 1.0, 0.0).normalize();
    assert!(refract(d, V3::new(0.0, 1.0, 0.0), 1.5).is_none());
}

#[test]
fn spot_factor_is_cos_gamma_to_the_exponent() {
    // γ = 45° inside a 60° cone, exponent 2, no inner cone: cos²45° = 0.5.
    let spot = Spot {
        axis: V3::new(0.0, -1.0, 0.0),
        cos_cutoff: 60f64.to_radians().cos(),
        cos_inner: None,
        exponent: 2.0,
    };
    let l = V3::new(1.0, 1.0, 0.0).normalize();
    assert!((spot_factor(&spot, l) - 0.5).abs() <= TOL);
}

#[test]
fn range_window_at_half_the_range() {
    // d = 1, R = 2, no distance attenuation: (1 − (1/2)⁴)² = (15/16)² = 0.87890625.
    let light = LocalLight {
        source: Source::Position(V3::ZERO),
        ambient: V3::ZERO,
        diffuse: V3::ONE,
        specular: V3::ONE,
        attenuation: [1.0, 0.0, 0.0],
        range: Some(2.0),
        spot: None,
    };
    assert!((attenuation(&light, Some(1.0)) - 0.878_906_25).abs() <= TOL);
}
