//! The camera and default light rig used when a model file (`.obj`) is given instead of a scene.
//!
//! **Framing.** The camera looks straight on from +z at the centre `c` of the model's bounding
//! box, which is how the Cornell box is usually shown: `eye = c + (0, 0, dist)`, `target = c`,
//! `up = +y`, `fov = 45°`, with `dist` the distance at which the box's front face (half-extents
//! `hx`, `hy`, half-depth `hz`) fills the default 4:3 image with a 5 % margin:
//! `dist = 1.05·max(hy / t, hx / (t·A)) + hz`, `t = tan(fov/2)`, `A = 800/600`.
//! Lights are placed by the bounding sphere (radius `r`, half the box's diagonal).
//!
//! **Lights.** Always an ambient light of 0.2, OpenGL's default `GL_LIGHT_MODEL_AMBIENT`. Then:
//!
//! - if the model has emissive materials (`Ke ≠ 0`), one point light at the area-weighted
//!   centroid of the emissive material with the largest total area, moved `0.001·r` off the
//!   surface along its normal on the side facing the bounds' centre (so it is not inside or
//!   behind the lamp), coloured by that emission scaled so its largest channel is 1, with no
//!   attenuation. The Cornell box is lit by its ceiling lamp this way.
//! - otherwise a key point light at `c + r·(1.5, 2, 2.5)` (above, right, in front; white,
//!   intensity 1, no attenuation) and a dim directional fill of 0.25 travelling along
//!   `(1, −0.5, −1)` (from the upper left front).
//!
//! Render settings are the defaults (800×600, sRGB, shadows left to the back end).

use crate::obj::NO_MATERIAL;
use glam::Vec3;
use phong_model::{
    AmbientLight, Camera, DirectionalLight, Light, Material, Mesh, Object, PointLight,
    RenderSettings, Scene,
};
use std::sync::Arc;

/// The vertical field of view of the framing camera, degrees.
pub const FOV_DEGREES: f32 = 45.0;
/// How much larger than the model's front face the view is (1.05: a 5 % margin).
pub const FRAME_MARGIN: f32 = 1.05;
/// The ambient light of the rig: OpenGL's default global ambient (0.2, 0.2, 0.2).
pub const AMBIENT: f32 = 0.2;
/// How far off the lamp surface the point light sits, in bounding radii.
pub const LAMP_OFFSET: f32 = 1e-3;
/// Where the key light sits relative to the centre, in bounding radii.
pub const KEY_OFFSET: Vec3 = Vec3::new(1.5, 2.0, 2.5);
/// The intensity of the directional fill light.
pub const FILL_INTENSITY: f32 = 0.25;
/// The way the fill light travels (normalized when used).
pub const FILL_DIRECTION: Vec3 = Vec3::new(1.0, -0.5, -1.0);
/// The radius used for a model whose bounds are a single point.
const DEGENERATE_RADIUS: f32 = 1.0;

/// The bounding sphere of a box: its centre and half its diagonal (never 0).
pub fn bounding_sphere(lo: Vec3, hi: Vec3) -> (Vec3, f32) {
    let r = 0.5 * (hi - lo).length();
    let r = if r > 0.0 && r.is_finite() {
        r
    } else {
        DEGENERATE_RADIUS
    };
    ((lo + hi) * 0.5, r)
}

/// The camera that frames the box `lo..hi` (see the module documentation).
pub fn frame(lo: Vec3, hi: Vec3) -> Camera {
    let (c, _) = bounding_sphere(lo, hi);
    let fov = FOV_DEGREES.to_radians();
    let defaults = RenderSettings::default();
    let aspect = defaults.width as f32 / defaults.height as f32;
    let t = (0.5 * fov).tan();
    let half = (hi - lo) * 0.5;
    let fit = (half.y / t).max(half.x / (t * aspect));
    let dist = if fit > 0.0 && fit.is_finite() {
        FRAME_MARGIN * fit + half.z
    } else {
        DEGENERATE_RADIUS / t + half.z.max(0.0)
    };
    Camera {
        eye: c + Vec3::new(0.0, 0.0, dist),
        target: c,
        up: Vec3::Y,
        fov,
    }
}

/// The emissive material covering the most area: its index, area-weighted centroid and summed
/// (area-weighted) normal.
fn largest_emitter(mesh: &Mesh, materials: &[Material]) -> Option<(usize, Vec3, Vec3)> {
    let mut sums: Vec<(f32, Vec3, Vec3)> = vec![(0.0, Vec3::ZERO, Vec3::ZERO); materials.len()];
    for (t, &m) in mesh.triangles.iter().zip(&mesh.triangle_materials) {
        let emissive = materials
            .get(m as usize)
            .is_some_and(|mat| mat.emission != Vec3::ZERO);
        if !emissive {
            continue;
        }
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let cross = (b - a).cross(c - a);
        let area = 0.5 * cross.length();
        let s = &mut sums[m as usize];
        s.0 += area;
        s.1 += area * (a + b + c) / 3.0;
        s.2 += 0.5 * cross;
    }
    let (index, (area, weighted, normal)) = sums
        .into_iter()
        .enumerate()
        .filter(|(_, s)| s.0 > 0.0)
        .max_by(|a, b| a.1 .0.total_cmp(&b.1 .0))?;
    Some((index, weighted / area, normal))
}

/// The rig's lights for a mesh and its materials (see the module documentation).
pub fn lights(mesh: &Mesh, materials: &[Material]) -> Vec<Light> {
    let (lo, hi) = mesh_bounds(mesh);
    let (c, r) = bounding_sphere(lo, hi);
    let mut lights = vec![Light::Ambient(AmbientLight {
        color: Vec3::splat(AMBIENT),
    })];
    if let Some((m, centroid, normal)) = largest_emitter(mesh, materials) {
        let towards_centre = c - centroid;
        let mut n = normal
            .try_normalize()
            .unwrap_or(towards_centre.normalize_or_zero());
        if n.dot(towards_centre) < 0.0 {
            n = -n;
        }
        let e = materials[m].emission;
        let color = e / e.max_element();
        let mut lamp = PointLight::new(centroid + n * (LAMP_OFFSET * r));
        lamp.diffuse = color;
        lamp.specular = color;
        lights.push(Light::Point(lamp));
    } else {
        lights.push(Light::Point(PointLight::new(c + r * KEY_OFFSET)));
        let mut fill = DirectionalLight::new(FILL_DIRECTION);
        fill.diffuse = Vec3::splat(FILL_INTENSITY);
        fill.specular = Vec3::splat(FILL_INTENSITY);
        lights.push(Light::Directional(fill));
    }
    lights
}

/// The bounds of a mesh's vertices.
fn mesh_bounds(mesh: &Mesh) -> (Vec3, Vec3) {
    mesh.positions.iter().fold(
        (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY)),
        |(lo, hi), p| (lo.min(*p), hi.max(*p)),
    )
}

/// The whole scene for a model: the framing camera, the rig, default render settings, and the
/// mesh with its materials. Triangles without a material get `Material::default()`.
pub fn model_scene(mut mesh: Mesh, mut materials: Vec<Material>) -> Scene {
    if materials.is_empty() || mesh.triangle_materials.contains(&NO_MATERIAL) {
        let default = materials.len() as u32;
        materials.push(Material::default());
        for m in &mut mesh.triangle_materials {
            if *m == NO_MATERIAL {
                *m = default;
            }
        }
    }
    let (lo, hi) = mesh_bounds(&mesh);
    let lights = lights(&mesh, &materials);
    Scene {
        camera: frame(lo, hi),
        settings: RenderSettings::default(),
        lights,
        materials,
        objects: vec![Object::Mesh(Arc::new(mesh))],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cube from −1 to 1: the height binds (1/t > 1/(t·4/3)), so
    /// dist = 1.05 / tan 22.5° + 1 ≈ 3.5349.
    #[test]
    fn frames_a_cube() {
        let cam = frame(Vec3::splat(-1.0), Vec3::ONE);
        let want = 1.05 / (22.5f32.to_radians()).tan() + 1.0;
        assert!(
            (cam.eye - Vec3::new(0.0, 0.0, want)).length() < 1e-4,
            "{}",
            cam.eye
        );
        assert_eq!(cam.target, Vec3::ZERO);
    }

    /// Without emission: ambient, key at c + r·(1.5, 2, 2.5), fill along (1, −0.5, −1).
    #[test]
    fn key_and_fill_without_emission() {
        let mesh = Mesh {
            positions: vec![Vec3::ZERO, Vec3::X * 2.0, Vec3::Y * 2.0],
            triangles: vec![[0, 1, 2]],
            triangle_materials: vec![0],
            ..Mesh::default()
        };
        let l = lights(&mesh, &[Material::default()]);
        assert_eq!(l.len(), 3);
        // Bounds (0,0,0)..(2,2,0): c = (1,1,0), r = √8/2 = √2.
        let key = l[1].position().unwrap();
        let want = Vec3::new(1.0, 1.0, 0.0) + 2f32.sqrt() * KEY_OFFSET;
        assert!((key - want).length() < 1e-5);
        assert!(
            matches!(&l[2], Light::Directional(d) if (d.diffuse - Vec3::splat(0.25)).length() < 1e-6)
        );
    }
}
