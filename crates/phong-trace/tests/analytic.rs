//! Renders whose centre pixel has a closed-form value: the formula by hand, a shadow, a mirror,
//! and glass (straight through, and total internal reflection).
//!
//! Every image is 33 × 33, so the centre pixel (16, 16) sits at x = y = 16.5 and its ray is
//! exactly the camera's forward vector `f` (2·16.5/33 − 1 = 0).

mod common;

use common::*;
use phong_model::{DirectionalLight, Light, Material, Vec3};

const SIZE: u32 = 33;
const CENTRE: u32 = 16;

/// A unit sphere at the origin seen from (0, 0, 5), lit head-on by a directional light, no
/// shadows. The centre ray hits (0, 0, 1) at t = 4 with n = v = l = +z, so n·l = 1 and
/// r = 2n(n·l) − l = n, r·v = 1, S = 1^α = 1:
///
/// I = ke + ka⊙La + ka⊙La_j + kd⊙Ld + ks⊙Ls
///   = (0.01, 0.02, 0.03) + (0.3, 0.2, 0.1)⊙0.2 + (0.3, 0.2, 0.1)⊙0.1
///     + (0.6, 0.4, 0.2)⊙(1, 0.5, 0.25) + 0.5⊙0.5
///   = (0.95, 0.53, 0.36).
#[test]
fn sphere_centre_is_the_formula_by_hand() {
    let mut s = scene(SIZE, SIZE, Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y);
    s.settings.shadows = Some(false);
    let m = material(
        &mut s,
        Material {
            ambient: Vec3::new(0.3, 0.2, 0.1),
            diffuse: Vec3::new(0.6, 0.4, 0.2),
            specular: Vec3::splat(0.5),
            shininess: 7.0,
            emission: Vec3::new(0.01, 0.02, 0.03),
            ..Material::default()
        },
    );
    sphere(&mut s, Vec3::ZERO, 1.0, m);
    ambient(&mut s, Vec3::splat(0.2));
    s.lights.push(Light::Directional(DirectionalLight {
        direction: Vec3::NEG_Z,
        diffuse: Vec3::new(1.0, 0.5, 0.25),
        specular: Vec3::splat(0.5),
        ambient: Vec3::splat(0.1),
    }));
    let got = tracer(s).trace_pixel(CENTRE, CENTRE);
    assert_close(got, Vec3::new(0.95, 0.53, 0.36), 1e-5);
}

/// A sphere (centre (0, 1, 0), r = 0.5) over the plane y = 0, light travelling along
/// (−1, −1, 0)/√2: the shadow ray from (−1, 0, 0) towards l = (1, 1, 0)/√2 passes through the
/// sphere's centre. Seen from straight above, that point gets only the ambient terms, which
/// shadows do not remove: I = ka⊙La + ka⊙La_j = (0.2, 0.3, 0.4)⊙(0.5 + 0.05).
fn umbra_scene(shadows: bool) -> phong_model::Scene {
    let eye = Vec3::new(-1.0, 6.0, 0.0);
    let mut s = scene(SIZE, SIZE, eye, Vec3::new(-1.0, 0.0, 0.0), Vec3::NEG_Z);
    s.settings.shadows = Some(shadows);
    let ground = material(
        &mut s,
        Material {
            ambient: Vec3::new(0.2, 0.3, 0.4),
            diffuse: Vec3::splat(0.8),
            ..Material::default()
        },
    );
    plane(&mut s, Vec3::ZERO, Vec3::Y, ground);
    sphere(&mut s, Vec3::new(0.0, 1.0, 0.0), 0.5, ground);
    ambient(&mut s, Vec3::splat(0.5));
    s.lights.push(Light::Directional(DirectionalLight {
        ambient: Vec3::splat(0.05),
        ..DirectionalLight::new(Vec3::new(-1.0, -1.0, 0.0))
    }));
    s
}

#[test]
fn umbra_has_only_ambient() {
    let got = tracer(umbra_scene(true)).trace_pixel(CENTRE, CENTRE);
    assert_close(got, Vec3::new(0.2, 0.3, 0.4) * 0.55, 1e-6);
}

/// The same point without shadows adds kd⊙Ld·(n·l) = 0.8·(1/√2) to the ambient terms.
#[test]
fn without_shadows_the_umbra_is_lit() {
    let got = tracer(umbra_scene(false)).trace_pixel(CENTRE, CENTRE);
    let lit = Vec3::new(0.2, 0.3, 0.4) * 0.55 + Vec3::splat(0.8 * std::f32::consts::FRAC_1_SQRT_2);
    assert_close(got, lit, 1e-5);
}

/// Looking down −z at a black mirror (kr = (0.5, 1, 0.25)) in the plane z = −5: the reflected
/// ray goes back along +z, past the eye, to the emissive plane z = 5 (ke = (0.3, 0.6, 0.9)).
/// No lights, so the mirror's own I = 0 and the pixel is kr⊙ke = (0.15, 0.6, 0.225).
fn mirror_scene(max_depth: u32) -> phong_model::Scene {
    let mut s = scene(SIZE, SIZE, Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
    s.settings.max_depth = max_depth;
    let mirror = material(
        &mut s,
        Material {
            reflect: Vec3::new(0.5, 1.0, 0.25),
            ..black()
        },
    );
    let light = material(&mut s, emissive(Vec3::new(0.3, 0.6, 0.9)));
    plane(&mut s, Vec3::new(0.0, 0.0, -5.0), Vec3::Z, mirror);
    plane(&mut s, Vec3::new(0.0, 0.0, 5.0), Vec3::NEG_Z, light);
    s
}

#[test]
fn mirror_shows_the_emissive_plane() {
    let got = tracer(mirror_scene(2)).trace_pixel(CENTRE, CENTRE);
    assert_close(got, Vec3::new(0.15, 0.6, 0.225), 1e-6);
}

/// With `max_depth = 1` the first surface is shaded alone: the black mirror stays black.
#[test]
fn depth_one_casts_no_reflection() {
    let got = tracer(mirror_scene(1)).trace_pixel(CENTRE, CENTRE);
    assert_close(got, Vec3::ZERO, 0.0);
}

/// A glass slab (kt = (0.5, 1, 0.8), ior 1.5) between the planes z = −2 (outward normal +z)
/// and z = −3 (outward normal −z), seen head-on: at normal incidence cos_i = 1, k = 1, and
/// the refracted direction is η·d + (η − 1)·n = d, so the ray goes straight through both
/// faces to the emissive plane z = −10 (ke = (0.2, 0.4, 0.6)): I = kt⊙kt⊙ke
/// = (0.25·0.2, 0.4, 0.64·0.6) = (0.05, 0.4, 0.384).
#[test]
fn glass_slab_at_normal_incidence_is_transparent() {
    let mut s = scene(SIZE, SIZE, Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
    s.settings.max_depth = 3;
    let glass = material(
        &mut s,
        Material {
            transmit: Vec3::new(0.5, 1.0, 0.8),
            ior: 1.5,
            ..black()
        },
    );
    let light = material(&mut s, emissive(Vec3::new(0.2, 0.4, 0.6)));
    plane(&mut s, Vec3::new(0.0, 0.0, -2.0), Vec3::Z, glass);
    plane(&mut s, Vec3::new(0.0, 0.0, -3.0), Vec3::NEG_Z, glass);
    plane(&mut s, Vec3::new(0.0, 0.0, -10.0), Vec3::Z, light);
    let got = tracer(s).trace_pixel(CENTRE, CENTRE);
    assert_close(got, Vec3::new(0.05, 0.4, 0.384), 1e-6);
}

/// From inside glass (below the surface y = 1, outward normal +y, ior 1.5) a ray 60° from the
/// normal: leaving, η = 1.5, cos_i = 0.5, k = 1 − 2.25·(1 − 0.25) = −0.6875 < 0, total internal
/// reflection. kt joins the reflected ray, which goes down to the emissive floor y = −5
/// (ke = (0.2, 0.4, 0.6)); the red ceiling y = 3 above the surface is not seen: I = kt⊙ke.
#[test]
fn total_internal_reflection_sends_kt_into_the_reflection() {
    let forward = Vec3::new(60f32.to_radians().sin(), 0.5, 0.0);
    let mut s = scene(SIZE, SIZE, Vec3::ZERO, forward, Vec3::Z);
    s.settings.max_depth = 2;
    let glass = material(
        &mut s,
        Material {
            transmit: Vec3::ONE,
            ior: 1.5,
            ..black()
        },
    );
    let floor = material(&mut s, emissive(Vec3::new(0.2, 0.4, 0.6)));
    let ceiling = material(&mut s, emissive(Vec3::new(1.0, 0.0, 0.0)));
    plane(&mut s, Vec3::new(0.0, 1.0, 0.0), Vec3::Y, glass);
    plane(&mut s, Vec3::new(0.0, -5.0, 0.0), Vec3::Y, floor);
    plane(&mut s, Vec3::new(0.0, 3.0, 0.0), Vec3::NEG_Y, ceiling);
    let got = tracer(s).trace_pixel(CENTRE, CENTRE);
    assert_close(got, Vec3::new(0.2, 0.4, 0.6), 1e-6);
}

/// A scene without objects shows its background everywhere.
#[test]
fn empty_scene_is_background() {
    let mut s = scene(SIZE, SIZE, Vec3::ZERO, Vec3::NEG_Z, Vec3::Y);
    s.settings.background = Vec3::new(0.1, 0.2, 0.3);
    ambient(&mut s, Vec3::ONE);
    let t = tracer(s);
    assert_close(t.trace_pixel(0, 0), Vec3::new(0.1, 0.2, 0.3), 0.0);
    assert_close(t.trace_pixel(CENTRE, CENTRE), Vec3::new(0.1, 0.2, 0.3), 0.0);
}
