//! Scenes built in code for the rasterizer's tests and examples: spheres on a plane lit by
//! every light type, and a small smooth triangle mesh, so nothing depends on the loaders.
#![allow(dead_code)]

pub mod compare;

use phong_model::light::SpotCone;
use phong_model::{
    AmbientLight, Attenuation, Camera, DirectionalLight, Light, Material, Mesh, Object,
    OutputTransform, Plane, PointLight, Scene, ShadingMode, Sphere, SpotLight, Vec2, Vec3,
};
use std::sync::Arc;

/// A UV sphere mesh of `slices × stacks` quads (poles as fans) with exact unit normals and
/// texture coordinates, counter-clockwise seen from outside.
pub fn uv_sphere(center: Vec3, radius: f32, slices: u32, stacks: u32, material: u32) -> Mesh {
    let mut m = Mesh {
        name: "uv_sphere".into(),
        two_sided: true,
        ..Mesh::default()
    };
    for j in 0..=stacks {
        let theta = std::f32::consts::PI * j as f32 / stacks as f32;
        for i in 0..=slices {
            let phi = 2.0 * std::f32::consts::PI * i as f32 / slices as f32;
            let n = Vec3::new(theta.sin() * phi.cos(), theta.cos(), -theta.sin() * phi.sin());
            m.positions.push(center + radius * n);
            m.normals.push(n);
            m.uvs.push(Vec2::new(i as f32 / slices as f32, 1.0 - j as f32 / stacks as f32));
        }
    }
    let row = slices + 1;
    for j in 0..stacks {
        for i in 0..slices {
            let a = j * row + i;
            let b = a + row;
            if j != 0 {
                m.triangles.push([a, b, a + 1]);
            }
            if j != stacks - 1 {
                m.triangles.push([a + 1, b, b + 1]);
            }
        }
    }
    m.triangle_materials = vec![material; m.triangles.len()];
    m
}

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

/// Every light type of `MODEL.md`, with attenuation, a range, a soft spot edge, a spot
/// exponent and a per-light ambient term.
pub fn all_lights() -> Vec<Light> {
    let mut spot = SpotLight {
        position: Vec3::new(-1.5, 4.0, 1.0),
        direction: Vec3::new(0.3, -1.0, -0.2).normalize(),
        diffuse: Vec3::new(1.0, 0.9, 0.6),
        specular: Vec3::new(1.0, 0.9, 0.6),
        ambient: Vec3::ZERO,
        attenuation: Attenuation {
            coefficients: [1.0, 0.05, 0.02],
            range: None,
        },
        cone: SpotCone::new(35f32.to_radians()),
    };
    spot.cone.cos_inner = Some(25f32.to_radians().cos());
    spot.cone.exponent = 2.0;
    let mut point = PointLight::new(Vec3::new(3.0, 3.0, 3.0));
    point.attenuation = Attenuation {
        coefficients: [1.0, 0.0, 0.03],
        range: None,
    };
    point.ambient = Vec3::splat(0.02);
    let mut ranged = PointLight::new(Vec3::new(-2.5, 1.5, 2.5));
    ranged.diffuse = Vec3::new(0.3, 0.5, 1.0);
    ranged.specular = Vec3::new(0.3, 0.5, 1.0);
    ranged.attenuation = Attenuation {
        coefficients: [0.0, 0.0, 1.0],
        range: Some(6.0),
    };
    let mut dir = DirectionalLight::new(Vec3::new(-0.4, -1.0, -0.6));
    dir.diffuse = Vec3::splat(0.25);
    dir.specular = Vec3::splat(0.25);
    vec![
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.08),
        }),
        Light::Point(point),
        Light::Spot(SpotLight { ..spot }),
        Light::Point(ranged),
        Light::Directional(dir),
    ]
}

/// Three analytic spheres and a smooth mesh sphere on a ground plane, under [`all_lights`],
/// `width × height`, shadows off, `max_depth` 1, linear output (so 8-bit differences are
/// differences of the formula, not of the sRGB curve's steep foot).
pub fn spheres_scene(width: u32, height: u32) -> Scene {
    let mut s = Scene {
        camera: Camera {
            eye: Vec3::new(0.0, 2.2, 6.5),
            target: Vec3::new(0.0, 0.6, 0.0),
            up: Vec3::Y,
            fov: 45f32.to_radians(),
        },
        ..Scene::default()
    };
    s.settings.width = width;
    s.settings.height = height;
    s.settings.shadows = Some(false);
    s.settings.max_depth = 1;
    s.settings.output = OutputTransform::Linear;
    s.settings.background = Vec3::new(0.05, 0.05, 0.1);
    s.materials = vec![
        material("ground", Vec3::new(0.6, 0.6, 0.55), Vec3::splat(0.2), 16.0),
        material("red", Vec3::new(0.8, 0.15, 0.1), Vec3::splat(0.9), 64.0),
        material("green", Vec3::new(0.2, 0.7, 0.25), Vec3::splat(0.5), 8.0),
        material("blue", Vec3::new(0.15, 0.25, 0.8), Vec3::new(1.0, 0.8, 0.6), 200.0),
        material("gold", Vec3::new(0.75, 0.6, 0.2), Vec3::new(0.9, 0.8, 0.4), 32.0),
    ];
    s.materials[2].emission = Vec3::new(0.05, 0.0, 0.0);
    s.lights = all_lights();
    s.objects = vec![
        Object::Plane(Plane {
            point: Vec3::ZERO,
            normal: Vec3::Y,
            material: 0,
            two_sided: true,
        }),
        Object::Sphere(Sphere {
            center: Vec3::new(-1.3, 0.8, 0.0),
            radius: 0.8,
            material: 1,
            two_sided: true,
        }),
        Object::Sphere(Sphere {
            center: Vec3::new(0.6, 0.5, 1.2),
            radius: 0.5,
            material: 2,
            two_sided: true,
        }),
        Object::Sphere(Sphere {
            center: Vec3::new(1.5, 1.0, -0.8),
            radius: 1.0,
            material: 3,
            two_sided: true,
        }),
        Object::Mesh(Arc::new(uv_sphere(Vec3::new(-0.2, 0.45, 2.3), 0.45, 24, 12, 4))),
    ];
    s
}

/// [`spheres_scene`] with the mesh's shading mode changed.
pub fn with_mesh_shading(mut s: Scene, mode: ShadingMode) -> Scene {
    for o in &mut s.objects {
        if let Object::Mesh(m) = o {
            let mut mesh = (**m).clone();
            mesh.shading = mode;
            *m = Arc::new(mesh);
        }
    }
    s
}
