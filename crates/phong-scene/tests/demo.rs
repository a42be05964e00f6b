//! The built-in demo (every light type and material kind, a generated mesh, all in view,
//! nothing for `phong check` to complain about) and the example scenes in
//! `<workspace>/examples/scenes` (they load without warnings and hold what their comments say).

mod common;

use common::workspace;
use glam::Vec3;
use phong_model::{Light, Object, OutputTransform};
use phong_scene::{demo_scene, load, summary, warnings, LoadOptions, Loaded};

/// One light of each type.
#[test]
fn every_light_type() {
    let s = summary(&demo_scene().scene);
    assert_eq!(
        (
            s.ambient_lights,
            s.point_lights,
            s.directional_lights,
            s.spot_lights
        ),
        (1, 1, 1, 1)
    );
}

/// Matte, shiny, mirror, glass (ior 1.5) and emissive materials are all there.
#[test]
fn every_material_kind() {
    let l = demo_scene();
    let m = &l.scene.materials;
    assert!(m
        .iter()
        .any(|m| m.specular == Vec3::ZERO && m.reflect == Vec3::ZERO && m.emission == Vec3::ZERO));
    assert!(m
        .iter()
        .any(|m| m.specular.max_element() > 0.0 && m.shininess > 1.0 && m.reflect == Vec3::ZERO));
    assert!(m.iter().any(|m| m.reflect.min_element() > 0.5));
    assert!(m
        .iter()
        .any(|m| m.transmit.min_element() > 0.5 && m.ior == 1.5));
    assert!(m.iter().any(|m| m.emission.max_element() > 0.0));
}

/// 800×600, sRGB, shadows on; a floor plane and a generated mesh with unit normals.
#[test]
fn settings_floor_and_mesh() {
    let l = demo_scene();
    let s = &l.scene.settings;
    assert_eq!((s.width, s.height), (800, 600));
    assert_eq!(s.output, OutputTransform::Srgb);
    assert_eq!(s.shadows, Some(true));
    assert!(l
        .scene
        .objects
        .iter()
        .any(|o| matches!(o, Object::Plane(p) if p.normal == Vec3::Y)));
    let mesh = l
        .scene
        .objects
        .iter()
        .find_map(|o| match o {
            Object::Mesh(m) => Some(m),
            _ => None,
        })
        .expect("a mesh");
    // 48 × 24 steps, two triangles each.
    assert_eq!(mesh.triangles.len(), 2 * 48 * 24);
    assert_eq!(mesh.normals.len(), mesh.positions.len());
    assert!(mesh.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-5));
    // It rests on the floor, not through it.
    assert!(mesh.positions.iter().all(|p| p.y >= 0.0));
}

/// The spot's soft edge lands on the floor: straight down its axis the factor is 1; along a
/// ray 17° off the axis (between inner 14° and cutoff 20°) it is strictly between 0 and 1; at
/// 25° it is 0.
#[test]
fn spot_soft_edge_is_on_the_floor() {
    let l = demo_scene();
    let Some(Light::Spot(spot)) = l.scene.lights.iter().find(|l| matches!(l, Light::Spot(_)))
    else {
        panic!("no spot light")
    };
    let light = Light::Spot(spot.clone());
    assert!(spot.cone.cos_inner.is_some());
    let floor_hit = |degrees: f32| {
        // Tilt the axis about a horizontal vector perpendicular to it.
        let side = spot.direction.cross(Vec3::Y).normalize();
        let d = glam::Quat::from_axis_angle(side, degrees.to_radians()) * spot.direction;
        assert!(d.y < 0.0, "the ray at {degrees}° must go down");
        spot.position + d * (-spot.position.y / d.y)
    };
    let factor = |deg: f32| light.sample(floor_hit(deg)).unwrap().factor;
    assert!((factor(0.0) - 1.0).abs() < 1e-5);
    let edge = factor(17.0);
    assert!(edge > 0.0 && edge < 1.0, "factor at 17° is {edge}");
    assert_eq!(factor(25.0), 0.0);
}

/// Every bounded object's centre is inside the camera's field of view.
#[test]
fn everything_is_in_view() {
    let l = demo_scene();
    let cam = l.scene.camera;
    let (f, s, u) = cam.basis();
    let t = (cam.fov / 2.0).tan();
    let aspect = 800.0 / 600.0;
    for o in &l.scene.objects {
        let c = match o {
            Object::Sphere(sp) => sp.center,
            Object::Mesh(m) => m.positions.iter().copied().sum::<Vec3>() / m.positions.len() as f32,
            Object::Plane(_) => continue,
        };
        let d = c - cam.eye;
        let (x, y) = (d.dot(s) / d.dot(f) / (t * aspect), d.dot(u) / d.dot(f) / t);
        assert!(
            x.abs() < 0.9 && y.abs() < 0.9,
            "{} at ({x}, {y})",
            o.type_name()
        );
    }
}

/// `phong check` has nothing to say about the demo.
#[test]
fn no_warnings() {
    let l = demo_scene();
    assert!(warnings(&l).is_empty(), "{:?}", warnings(&l));
    assert_eq!(l.path, None);
}

fn example(name: &str) -> Loaded {
    let path = workspace().join("examples").join("scenes").join(name);
    let l = load(&path, &LoadOptions::default()).unwrap_or_else(|e| panic!("{e}"));
    assert!(warnings(&l).is_empty(), "{name}: {:?}", warnings(&l));
    l
}

/// spheres.toml: three spheres and a floor, ambient + point + directional.
#[test]
fn spheres() {
    let s = summary(&example("spheres.toml").scene);
    assert_eq!((s.spheres, s.planes), (3, 1));
    assert_eq!(
        (s.ambient_lights, s.point_lights, s.directional_lights),
        (1, 1, 1)
    );
    assert_eq!(s.materials, 4);
}

/// spot.toml: three spots (hard, soft, with exponent and range) around the cube mesh, which
/// has 6 quads = 12 triangles and takes the scene's `cube` material on every face.
#[test]
fn spot() {
    let l = example("spot.toml");
    let spots: Vec<_> = l
        .scene
        .lights
        .iter()
        .filter_map(|l| match l {
            Light::Spot(s) => Some(s),
            _ => None,
        })
        .collect();
    assert_eq!(spots.len(), 3);
    assert_eq!(spots[0].cone.cos_inner, None);
    assert!(spots[1].cone.cos_inner.is_some());
    assert_eq!(spots[2].cone.exponent, 8.0);
    assert_eq!(spots[2].attenuation.range, Some(12.0));
    let Some(Object::Mesh(cube)) = l.scene.objects.get(1) else {
        panic!("the cube is object #2")
    };
    assert_eq!(cube.triangles.len(), 12);
    let index = l
        .scene
        .materials
        .iter()
        .position(|m| m.name == "cube")
        .unwrap() as u32;
    assert!(cube.triangle_materials.iter().all(|&m| m == index));
}

/// glass.toml: the glass, mirror and lamp materials, and the cube with its 3 MTL materials.
#[test]
fn glass() {
    let l = example("glass.toml");
    let names: Vec<&str> = l.scene.materials.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(
        names,
        ["glass", "mirror", "lamp", "floor", "sides", "caps", "ends"]
    );
    let glass = &l.scene.materials[0];
    assert_eq!((glass.ior, glass.transmit.x), (1.5, 0.9));
    assert_eq!(l.scene.settings.samples, 4);
    assert_eq!(l.scene.settings.max_depth, 8);
}
