//! Embree's ray set (`bench/embree/README.md`) on a scene whose checksums are known: a camera
//! at height 1 looking along the horizon over the plane y = 0.

mod common;

use common::*;
use phong_model::{Attenuation, DirectionalLight, Light, Material, SpotCone, SpotLight, Vec3};

const W: u32 = 32;
const H: u32 = 24;

/// Rows y ≥ 12 have `1 − 2(y + 0.5)/24 < 0`, so their rays go down and hit the floor; the
/// upper 12 rows see the sky: hit fraction 12·32 / (24·32) = 0.5. Of the three lights, the
/// point light above the floor and the directional light shining down are visible from every
/// hit; the point light under the floor is behind it: 2 unoccluded lights per hit pixel.
#[test]
fn checksums_of_a_floor_under_three_lights() {
    let mut s = scene(W, H, Vec3::Y, Vec3::new(0.0, 1.0, -1.0), Vec3::Y);
    let m = material(&mut s, Material::default());
    plane(&mut s, Vec3::ZERO, Vec3::Y, m);
    ambient(&mut s, Vec3::splat(0.1));
    point_light(&mut s, Vec3::new(0.0, 5.0, -3.0));
    point_light(&mut s, Vec3::new(0.0, -2.0, -3.0));
    s.lights
        .push(Light::Directional(DirectionalLight::new(Vec3::NEG_Y)));
    let r = tracer(s).cast_embree_workload();
    assert_eq!(r.primary_rays, u64::from(W * H));
    assert_eq!(r.hit_fraction, 0.5);
    // Every hit casts one ray per non-ambient light (no n·l test): 384 · 3.
    assert_eq!(r.shadow_rays, 384 * 3);
    assert_eq!(r.unoccluded_per_hit, 2.0);
}

/// A sphere (centre (0, 1, −6), r = 0.5) between the floor and a light straight above it
/// shadows a disc: some hits lose the light, so the mean drops below 1 but stays above 0.
#[test]
fn an_occluder_removes_some_lights() {
    let mut s = scene(
        W,
        H,
        Vec3::new(0.0, 3.0, 0.0),
        Vec3::new(0.0, 0.0, -6.0),
        Vec3::Y,
    );
    let m = material(&mut s, Material::default());
    plane(&mut s, Vec3::ZERO, Vec3::Y, m);
    sphere(&mut s, Vec3::new(0.0, 1.0, -6.0), 0.5, m);
    point_light(&mut s, Vec3::new(0.0, 4.0, -6.0));
    let r = tracer(s).cast_embree_workload();
    assert_eq!(
        r.hit_fraction, 1.0,
        "looking down, every ray hits the floor or the sphere"
    );
    assert!(
        r.unoccluded_per_hit > 0.5 && r.unoccluded_per_hit < 1.0,
        "{r:?}"
    );
}

/// A directional light's shadow ray is unbounded (`tfar = ∞`): a ceiling 100 units up blocks
/// the sun for every hit, while a point light under the ceiling stays visible (its ray stops
/// 1e-4 short of the light). Ambient lights cast no rays at all: 1 unoccluded of 2 rays.
#[test]
fn directional_rays_reach_infinity() {
    let mut s = scene(W, H, Vec3::Y, Vec3::new(0.0, 1.0, -1.0), Vec3::Y);
    let m = material(&mut s, Material::default());
    plane(&mut s, Vec3::ZERO, Vec3::Y, m);
    plane(&mut s, Vec3::new(0.0, 100.0, 0.0), Vec3::NEG_Y, m);
    ambient(&mut s, Vec3::splat(0.1));
    s.lights
        .push(Light::Directional(DirectionalLight::new(Vec3::NEG_Y)));
    point_light(&mut s, Vec3::new(0.0, 5.0, -3.0));
    let r = tracer(s).cast_embree_workload();
    // Looking along the horizon between two planes: every ray hits one of them.
    assert_eq!(r.hit_fraction, 1.0);
    assert_eq!(r.shadow_rays, u64::from(W * H) * 2);
    // Floor hits see the point light but not the sun (the ceiling is in the way); ceiling
    // hits start 1e-4 below it (the normal facing the eye points down), see the point light
    // below, and their sun ray goes straight back up into the ceiling: one light each.
    assert_eq!(r.unoccluded_per_hit, 1.0);
}

/// Embree's rays ignore the spot cone and `n·l`: a spot light above the floor pointing up
/// (away from every hit) still gets one ray per hit, and nothing blocks it — 1 unoccluded
/// light per hit, although the spot lights nothing.
#[test]
fn cones_are_not_tested() {
    let mut s = scene(W, H, Vec3::Y, Vec3::new(0.0, 1.0, -1.0), Vec3::Y);
    let m = material(&mut s, Material::default());
    plane(&mut s, Vec3::ZERO, Vec3::Y, m);
    s.lights.push(Light::Spot(SpotLight {
        position: Vec3::new(0.0, 3.0, -4.0),
        direction: Vec3::Y,
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
        ambient: Vec3::ZERO,
        attenuation: Attenuation::default(),
        cone: SpotCone::new(10f32.to_radians()),
    }));
    let r = tracer(s).cast_embree_workload();
    assert_eq!(r.shadow_rays, 384);
    assert_eq!(r.unoccluded_per_hit, 1.0);
}
