//! Scene-building helpers shared by the integration tests.

#![allow(dead_code)]

use phong_model::{
    AmbientLight, Camera, Light, Material, Object, Plane, RenderSettings, Scene, Sphere, Vec3,
};
use std::sync::Arc;

/// A scene with `width × height` pixels, the camera at `eye` looking at `target` (`up` +y
/// unless the view is vertical), a vertical field of view of 40°, 1 sample, the given depth.
pub fn scene(width: u32, height: u32, eye: Vec3, target: Vec3, up: Vec3) -> Scene {
    Scene {
        camera: Camera {
            eye,
            target,
            up,
            fov: 40f32.to_radians(),
        },
        settings: RenderSettings {
            width,
            height,
            max_depth: 5,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

/// Adds a material, returns its index.
pub fn material(scene: &mut Scene, m: Material) -> u32 {
    scene.materials.push(m);
    scene.materials.len() as u32 - 1
}

/// A material with every coefficient black except those the caller sets afterwards.
pub fn black() -> Material {
    Material {
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
        ..Material::default()
    }
}

/// A purely emissive material: `I = ke` whatever the lights.
pub fn emissive(ke: Vec3) -> Material {
    Material {
        emission: ke,
        ..black()
    }
}

/// Adds a sphere.
pub fn sphere(scene: &mut Scene, center: Vec3, radius: f32, material: u32) {
    scene.objects.push(Object::Sphere(Sphere {
        center,
        radius,
        material,
        two_sided: true,
    }));
}

/// Adds a plane.
pub fn plane(scene: &mut Scene, point: Vec3, normal: Vec3, material: u32) {
    scene.objects.push(Object::Plane(Plane {
        point,
        normal: normal.normalize(),
        material,
        two_sided: true,
    }));
}

/// Adds a white point light of intensity 1 without attenuation.
pub fn point_light(scene: &mut Scene, position: Vec3) {
    scene
        .lights
        .push(Light::Point(phong_model::PointLight::new(position)));
}

/// Adds an ambient light.
pub fn ambient(scene: &mut Scene, color: Vec3) {
    scene.lights.push(Light::Ambient(AmbientLight { color }));
}

/// The tracer of `scene`.
pub fn tracer(scene: Scene) -> phong_trace::Tracer {
    phong_trace::Tracer::new(Arc::new(scene)).expect("a valid scene")
}

/// Asserts two colours agree to `tol` in every channel, printing both.
#[track_caller]
pub fn assert_close(got: Vec3, want: Vec3, tol: f32) {
    assert!(
        (got - want).abs().max_element() <= tol,
        "got {got}, want {want} (difference {})",
        (got - want).abs()
    );
}

/// The bit patterns of a colour, for exact comparisons.
pub fn bits(c: Vec3) -> [u32; 3] {
    c.to_array().map(f32::to_bits)
}
