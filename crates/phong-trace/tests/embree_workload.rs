//! Embree's ray set (`bench/embree/README.md`) on a scene whose checksums are known: a camera
//! at height 1 looking along the horizon over the plane y = 0.

mod common;

use common::*;
use phong_model::{DirectionalLight, Light, Material, PointLight, Vec3};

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
    s.lights
        .push(Light::Point(PointLight::new(Vec3::new(0.0, 5.0, -3.0))));
    s.lights
        .push(Light::Point(PointLight::new(Vec3::new(0.0, -2.0, -3.0))));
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
    s.lights
        .push(Light::Point(PointLight::new(Vec3::new(0.0, 4.0, -6.0))));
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
