//! `KHR_lights_punctual` lights and glTF cameras, placed by their nodes (formulas and the
//! choices behind them in `docs/gltf.md`).
//!
//! Lights: glTF's photometric intensities become phong's radiometric colours by the luminous
//! efficacy [`LUMENS_PER_WATT`] (what Blender's exporter multiplies by):
//! `Ld = Ls = color · intensity / 683` (candela → W/sr for point and spot lights, lux → W/m²
//! for directional ones). glTF's inverse-square falloff is `attenuation = [0, 0, 1]` and its
//! `range` is `MODEL.md`'s range window. A spot light's `outerConeAngle` is the `cutoff`, its
//! `innerConeAngle` the `inner` of the smooth edge, exponent 0. Lights shine along the node's
//! −z axis.
//!
//! Cameras: `eye` is the node's origin, `target` one unit along its −z, `up` its +y, `fov` the
//! `yfov`. An `aspectRatio` sets the image height (`height = round(width / aspectRatio)`).
//! Orthographic cameras are not pinholes: they are skipped with a warning.

use glam::{Mat4, Vec3};
use gltf::khr_lights_punctual::Kind;
use phong_model::{Attenuation, Camera, DirectionalLight, Light, PointLight, SpotCone, SpotLight};

/// Lumens per watt at 555 nm: glTF's candela and lux to phong's W/sr and W/m².
pub const LUMENS_PER_WATT: f32 = 683.0;
/// glTF's physical falloff `1/d²` as `MODEL.md` coefficients `[a, b, c]`.
pub const INVERSE_SQUARE: [f32; 3] = [0.0, 0.0, 1.0];

/// One light at world transform `m`.
pub(crate) fn light(
    light: &gltf::khr_lights_punctual::Light<'_>,
    m: &Mat4,
) -> Result<Light, String> {
    let what = format!("light {}", light.index());
    let color = Vec3::from_array(light.color());
    let intensity = light.intensity();
    if !color.is_finite() || color.min_element() < 0.0 || !intensity.is_finite() || intensity < 0.0
    {
        return Err(format!(
            "{what}: color {color} and intensity {intensity} must be finite and ≥ 0"
        ));
    }
    let radiant = color * intensity / LUMENS_PER_WATT;
    let range = match light.range() {
        Some(r) if !(r.is_finite() && r > 0.0) => {
            return Err(format!("{what}: range must be a positive number, got {r}"))
        }
        r => r,
    };
    let position = m.transform_point3(Vec3::ZERO);
    let axis = m.transform_vector3(Vec3::NEG_Z).try_normalize();
    let attenuation = Attenuation {
        coefficients: INVERSE_SQUARE,
        range,
    };
    let need_axis = || axis.ok_or_else(|| format!("{what}: its node's transform has no −z axis"));
    Ok(match light.kind() {
        Kind::Point => Light::Point(PointLight {
            position,
            diffuse: radiant,
            specular: radiant,
            ambient: Vec3::ZERO,
            attenuation,
        }),
        Kind::Directional => Light::Directional(DirectionalLight {
            direction: need_axis()?,
            diffuse: radiant,
            specular: radiant,
            ambient: Vec3::ZERO,
        }),
        Kind::Spot {
            inner_cone_angle,
            outer_cone_angle,
        } => {
            let ok = inner_cone_angle >= 0.0
                && inner_cone_angle < outer_cone_angle
                && outer_cone_angle <= std::f32::consts::FRAC_PI_2;
            if !ok {
                return Err(format!(
                    "{what}: spot cone angles must be 0 ≤ inner < outer ≤ π/2, got inner \
                     {inner_cone_angle}, outer {outer_cone_angle}"
                ));
            }
            Light::Spot(SpotLight {
                position,
                direction: need_axis()?,
                diffuse: radiant,
                specular: radiant,
                ambient: Vec3::ZERO,
                attenuation,
                cone: SpotCone {
                    cos_cutoff: outer_cone_angle.cos(),
                    cos_inner: Some(inner_cone_angle.cos()),
                    exponent: 0.0,
                },
            })
        }
    })
}

/// A perspective camera at world transform `m`, with its aspect ratio if it has one;
/// `Err` says why it cannot be used.
pub(crate) fn camera(camera: &gltf::Camera<'_>, m: &Mat4) -> Result<(Camera, Option<f32>), String> {
    let what = format!("camera {}", camera.index());
    let gltf::camera::Projection::Perspective(p) = camera.projection() else {
        return Err(format!(
            "{what} is orthographic; phong has pinhole cameras only"
        ));
    };
    let fov = p.yfov();
    if !(fov > 0.0 && fov < std::f32::consts::PI) {
        return Err(format!("{what}: yfov must be in (0, π), got {fov}"));
    }
    let aspect = match p.aspect_ratio() {
        Some(a) if !(a.is_finite() && a > 0.0) => {
            return Err(format!("{what}: aspectRatio must be positive, got {a}"))
        }
        a => a,
    };
    let eye = m.transform_point3(Vec3::ZERO);
    let forward = m.transform_vector3(Vec3::NEG_Z).try_normalize();
    let up = m.transform_vector3(Vec3::Y).try_normalize();
    match (forward, up) {
        (Some(f), Some(u)) if f.cross(u).length_squared() > 1e-12 => Ok((
            Camera {
                eye,
                target: eye + f,
                up: u,
                fov,
            },
            aspect,
        )),
        _ => Err(format!(
            "{what}: its node's transform gives no view direction"
        )),
    }
}
