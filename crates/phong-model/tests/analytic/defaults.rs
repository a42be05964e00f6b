//! The defaults of `MODEL.md` as the model crate states them: attenuation, materials, the spot
//! cone, the light constructors, the camera and the render settings. (That a light's `diffuse`
//! and `specular` default to `color · intensity` is the scene loader's job, tested there.)
//!
//! Expected values are written out from `MODEL.md`, not taken from the crate's constants, so a
//! changed constant fails here.

use crate::common::{assert_close, assert_vec_close, TOL};
use phong_model::{
    Attenuation, Camera, DirectionalLight, Material, OutputTransform, PointLight, RenderSettings,
    ShadingMaterial, SpecularModel, SpotCone, Vec3,
};

/// `Attenuation::default()` is `[1, 0, 0]` without a range: no attenuation, factor 1 at any
/// distance.
#[test]
fn default_attenuation_is_none() {
    let att = Attenuation::default();
    for d in [0.0, 0.5, 7.0, 1.0e4] {
        assert_close(att.factor(d), 1.0, 0.0);
    }
}

/// `Material::default()`: ka = kd = (0.8, 0.8, 0.8), ks = 0, α = 32, ke = 0, kr = kt = 0,
/// ior = 1.5, no texture maps.
#[test]
fn default_material_matches_the_table() {
    let m = Material::default();
    let kd = Vec3::splat(0.8);
    let colours = [
        m.ambient, m.diffuse, m.specular, m.emission, m.reflect, m.transmit,
    ];
    let expected = [kd, kd, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO];
    assert_eq!(
        (colours, m.shininess, m.ior, m.has_maps()),
        (expected, 32.0, 1.5, false)
    );
}

/// `ShadingMaterial::default()` is the untextured default material: ka = kd = 0.8, ks = 0,
/// α = 32, ke = 0.
#[test]
fn default_shading_material_matches_the_table() {
    let expected = ShadingMaterial {
        ambient: Vec3::splat(0.8),
        diffuse: Vec3::splat(0.8),
        specular: Vec3::ZERO,
        shininess: 32.0,
        emission: Vec3::ZERO,
    };
    assert_eq!(ShadingMaterial::default(), expected);
}

/// `SpotCone::new(cutoff)` has exponent 0 and no soft edge, and stores cos(cutoff).
#[test]
fn spot_cone_new_has_exponent_zero_and_no_inner() {
    let cutoff = 25f32.to_radians();
    let cone = SpotCone::new(cutoff);
    assert_eq!(
        (cone.cos_cutoff, cone.cos_inner, cone.exponent),
        (cutoff.cos(), None, 0.0)
    );
}

/// `PointLight::new` is white (Ld = Ls = 1, intensity 1), has no per-light ambient and the
/// default attenuation.
#[test]
fn point_light_new_defaults() {
    let p = PointLight::new(Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(
        (p.diffuse, p.specular, p.ambient, p.attenuation),
        (Vec3::ONE, Vec3::ONE, Vec3::ZERO, Attenuation::default())
    );
}

/// `DirectionalLight::new` normalizes its direction: (0, −3, 4) becomes (0, −0.6, 0.8).
#[test]
fn directional_light_new_normalizes() {
    let d = DirectionalLight::new(Vec3::new(0.0, -3.0, 4.0));
    assert_vec_close(d.direction, Vec3::new(0.0, -0.6, 0.8), TOL);
}

/// The default camera is the example of `MODEL.md`: eye (0, 1, 5) looking at the origin, up +y,
/// a 45° vertical field of view (in radians in code).
#[test]
fn default_camera_is_the_example() {
    let c = Camera::default();
    assert_eq!(
        (c.eye, c.target, c.up),
        (Vec3::new(0.0, 1.0, 5.0), Vec3::ZERO, Vec3::Y)
    );
    assert_close(c.fov, std::f32::consts::FRAC_PI_4, TOL);
}

/// The `[render]` defaults: 800×600, black background, sRGB, Phong, 1 sample, shadows left to
/// the back end, max_depth 5.
#[test]
fn default_render_settings() {
    let s = RenderSettings::default();
    assert_eq!(
        (s.width, s.height, s.background, s.output, s.specular),
        (
            800,
            600,
            Vec3::ZERO,
            OutputTransform::Srgb,
            SpecularModel::Phong
        )
    );
    assert_eq!((s.samples, s.shadows, s.max_depth), (1, None, 5));
}

/// The specular model defaults to Phong and the output transform to sRGB.
#[test]
fn default_model_and_output() {
    assert_eq!(
        (SpecularModel::default(), OutputTransform::default()),
        (SpecularModel::Phong, OutputTransform::Srgb)
    );
}
