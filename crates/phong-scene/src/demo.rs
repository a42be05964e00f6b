//! The built-in demo scene: every light type and every kind of material, on a floor, with no
//! files needed.
//!
//! - Lights: a dim ambient; a warm key point light (up left, in front) with gentle quadratic
//!   falloff; a cool directional fill; a spot from above whose soft edge (`inner` 14°,
//!   `cutoff` 20°) shows as a graded rim on the floor around the torus.
//! - Materials: a matte floor, shiny red plastic (a Phong highlight), a mirror (`reflect`),
//!   glass (`transmit`, ior 1.5), gold on a generated torus with smooth normals, and an
//!   emissive orange lamp.
//! - 800×600, sRGB, shadows on, the default recursion depth.
//!
//! Every material keeps `diffuse + specular ≤ 1`, so `phong check` has nothing to say.
//!
//! The torus is generated here, lying in the xz plane around the y axis: a point at angle `u`
//! around the ring and `v` around the tube is `((R + r·cos v)·cos u, r·sin v, (R + r·cos v)·sin u)`
//! with normal `(cos v·cos u, sin v, cos v·sin u)`, exactly (no averaging of face normals).

use crate::transform::ObjectTransform;
use crate::Loaded;
use glam::Vec3;
use phong_model::{
    AmbientLight, Attenuation, Camera, DirectionalLight, Light, Material, Mesh, Object,
    OutputTransform, Plane, PointLight, RenderSettings, Scene, ShadingMode, Sphere, SpotCone,
    SpotLight,
};
use std::f32::consts::TAU;
use std::sync::Arc;

/// Material indices of the demo, in the order [`materials`] builds them.
mod id {
    pub const FLOOR: u32 = 0;
    pub const PLASTIC: u32 = 1;
    pub const MIRROR: u32 = 2;
    pub const GLASS: u32 = 3;
    pub const GOLD: u32 = 4;
    pub const LAMP: u32 = 5;
}

/// Where the torus sits and how far it is tilted towards the camera (degrees about x).
const TORUS_CENTER: Vec3 = Vec3::new(-0.35, 0.64, 1.25);
const TORUS_TILT_DEGREES: f32 = 60.0;
/// The spot light's position; it aims at the floor under the torus.
const SPOT_POSITION: Vec3 = Vec3::new(-0.35, 4.5, 2.6);
/// What rays that leave the scene see.
const SKY: Vec3 = Vec3::new(0.3, 0.38, 0.5);
/// The spot's cone, degrees.
const SPOT_CUTOFF_DEGREES: f32 = 20.0;
const SPOT_INNER_DEGREES: f32 = 14.0;

/// The demo scene (see the module documentation).
pub fn demo_scene() -> Loaded {
    let scene = Scene {
        camera: Camera {
            eye: Vec3::new(0.0, 1.6, 6.5),
            target: Vec3::new(0.0, 0.7, 0.0),
            up: Vec3::Y,
            fov: 45f32.to_radians(),
        },
        settings: RenderSettings {
            width: 800,
            height: 600,
            // A dusk-blue sky, so the mirror and the glass have something to show.
            background: SKY,
            output: OutputTransform::Srgb,
            shadows: Some(true),
            ..RenderSettings::default()
        },
        lights: lights(),
        materials: materials(),
        objects: objects(),
    };
    Loaded {
        scene,
        warnings: Vec::new(),
        path: None,
    }
}

fn lights() -> Vec<Light> {
    let key_color = Vec3::new(1.0, 0.9, 0.75) * 0.8;
    let fill_color = Vec3::new(0.25, 0.3, 0.4);
    let spot_color = Vec3::new(1.0, 0.95, 0.85) * 0.7;
    let spot_target = Vec3::new(TORUS_CENTER.x, 0.0, TORUS_CENTER.z);
    vec![
        Light::Ambient(AmbientLight {
            color: Vec3::new(0.06, 0.06, 0.07),
        }),
        Light::Point(PointLight {
            position: Vec3::new(-3.5, 5.0, 4.0),
            diffuse: key_color,
            specular: key_color,
            ambient: Vec3::ZERO,
            attenuation: Attenuation {
                coefficients: [1.0, 0.0, 0.005],
                range: None,
            },
        }),
        Light::Directional(DirectionalLight {
            direction: Vec3::new(0.5, -1.0, -0.3).normalize(),
            diffuse: fill_color,
            specular: fill_color,
            ambient: Vec3::ZERO,
        }),
        Light::Spot(SpotLight {
            position: SPOT_POSITION,
            direction: (spot_target - SPOT_POSITION).normalize(),
            diffuse: spot_color,
            specular: spot_color,
            ambient: Vec3::ZERO,
            attenuation: Attenuation::default(),
            cone: SpotCone {
                cos_inner: Some(SPOT_INNER_DEGREES.to_radians().cos()),
                ..SpotCone::new(SPOT_CUTOFF_DEGREES.to_radians())
            },
        }),
    ]
}

/// A material from its name and the coefficients that differ from the defaults.
fn material(name: &str, diffuse: Vec3, specular: Vec3, shininess: f32) -> Material {
    Material {
        name: name.into(),
        ambient: diffuse,
        diffuse,
        specular,
        shininess,
        ..Material::default()
    }
}

fn materials() -> Vec<Material> {
    let floor = material("floor", Vec3::new(0.5, 0.49, 0.46), Vec3::ZERO, 1.0);
    let plastic = material(
        "red plastic",
        Vec3::new(0.65, 0.07, 0.05),
        Vec3::splat(0.3),
        96.0,
    );
    let mirror = Material {
        reflect: Vec3::splat(0.9),
        ..material("mirror", Vec3::splat(0.02), Vec3::splat(0.6), 400.0)
    };
    let glass = Material {
        ambient: Vec3::ZERO,
        reflect: Vec3::splat(0.06),
        transmit: Vec3::splat(0.92),
        ior: 1.5,
        ..material("glass", Vec3::ZERO, Vec3::splat(0.8), 500.0)
    };
    let gold = material(
        "gold",
        Vec3::new(0.45, 0.32, 0.08),
        Vec3::new(0.5, 0.42, 0.2),
        48.0,
    );
    let lamp = Material {
        ambient: Vec3::ZERO,
        emission: Vec3::new(1.0, 0.55, 0.2),
        ..material("lamp", Vec3::ZERO, Vec3::ZERO, 1.0)
    };
    vec![floor, plastic, mirror, glass, gold, lamp]
}

fn sphere(center: Vec3, radius: f32, material: u32) -> Object {
    Object::Sphere(Sphere {
        center,
        radius,
        material,
        two_sided: true,
    })
}

fn objects() -> Vec<Object> {
    let mut ring = torus(0.5, 0.2, 48, 24, id::GOLD);
    ObjectTransform {
        rotate_degrees: Vec3::new(TORUS_TILT_DEGREES, 0.0, 0.0),
        translate: TORUS_CENTER,
        ..ObjectTransform::default()
    }
    .apply(&mut ring);
    vec![
        Object::Plane(Plane {
            point: Vec3::ZERO,
            normal: Vec3::Y,
            material: id::FLOOR,
            two_sided: true,
        }),
        sphere(Vec3::new(-1.7, 0.7, 0.1), 0.7, id::PLASTIC),
        sphere(Vec3::new(0.1, 0.9, -1.1), 0.9, id::MIRROR),
        sphere(Vec3::new(1.55, 0.6, 0.7), 0.6, id::GLASS),
        sphere(Vec3::new(0.9, 0.25, 2.0), 0.25, id::LAMP),
        Object::Mesh(Arc::new(ring)),
    ]
}

/// A torus of ring radius `major` and tube radius `minor`, `segments` steps around the ring and
/// `sides` around the tube (each at least 3), counter-clockwise seen from outside, one material
/// (index `material`) on every triangle.
fn torus(major: f32, minor: f32, segments: u32, sides: u32, material: u32) -> Mesh {
    let (segments, sides) = (segments.max(3), sides.max(3));
    let mut positions = Vec::with_capacity((segments * sides) as usize);
    let mut normals = Vec::with_capacity(positions.capacity());
    for i in 0..segments {
        let u = TAU * i as f32 / segments as f32;
        for j in 0..sides {
            let v = TAU * j as f32 / sides as f32;
            let n = Vec3::new(v.cos() * u.cos(), v.sin(), v.cos() * u.sin());
            positions.push(Vec3::new(major * u.cos(), 0.0, major * u.sin()) + minor * n);
            normals.push(n.normalize());
        }
    }
    let index = |i: u32, j: u32| (i % segments) * sides + (j % sides);
    let mut triangles = Vec::with_capacity((2 * segments * sides) as usize);
    for i in 0..segments {
        for j in 0..sides {
            let (a, b) = (index(i, j), index(i + 1, j));
            let (c, d) = (index(i + 1, j + 1), index(i, j + 1));
            // Around the tube (+v) then along the ring (+u) is counter-clockwise from outside.
            triangles.push([a, d, c]);
            triangles.push([a, c, b]);
        }
    }
    let triangle_materials = vec![material; triangles.len()];
    Mesh {
        name: "torus (generated)".into(),
        positions,
        normals,
        uvs: Vec::new(),
        tangents: Vec::new(),
        triangles,
        triangle_materials,
        shading: ShadingMode::Phong,
        two_sided: true,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 24 × 12 steps: 288 vertices and 576 triangles.
    #[test]
    fn counts() {
        let t = torus(1.0, 0.25, 24, 12, 0);
        assert_eq!(t.positions.len(), 288);
        assert_eq!(t.triangles.len(), 576);
        assert_eq!(t.normals.len(), t.positions.len());
    }

    /// Every vertex is at distance `minor` from the ring circle, and its normal points away
    /// from the ring: p − ring(p) = minor · n.
    #[test]
    fn vertices_on_the_surface() {
        let (big, small) = (1.0, 0.25);
        let t = torus(big, small, 16, 8, 0);
        for (p, n) in t.positions.iter().zip(&t.normals) {
            let ring = Vec3::new(p.x, 0.0, p.z).normalize() * big;
            assert!((*p - ring - small * *n).length() < 1e-5);
            assert!((n.length() - 1.0).abs() < 1e-5);
        }
    }

    /// Counter-clockwise from outside: each face normal agrees with its vertex normals.
    #[test]
    fn winding_faces_out() {
        let t = torus(1.0, 0.25, 16, 8, 0);
        for (k, tri) in t.triangles.iter().enumerate() {
            let avg: Vec3 = tri.iter().map(|&i| t.normals[i as usize]).sum();
            assert!(t.face_normal(k).dot(avg) > 0.0, "triangle {k}");
        }
    }
}
