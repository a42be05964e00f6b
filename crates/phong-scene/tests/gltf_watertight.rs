//! Rays through the edge two triangles share hit one of them. The isolated dark pixels of the
//! Khronos `Box` and OpenMaterial's `plane_pointlight` renders were camera rays that slipped
//! between the two triangles of a quad, through their shared diagonal: Möller–Trumbore tests
//! each triangle's edges with its own rounding, so a ray on the edge could fail both tests. The
//! plane here is `plane_pointlight.gltf`'s (same vertices, indices and node transform).

mod gltf_build;

use glam::Vec3;
use phong_model::{NoProgress, Object, Renderer};
use phong_scene::{load, LoadOptions};
use phong_trace::{Accel, Ray};
use std::sync::Arc;

/// The render size of `plane_pointlight`'s speckled render.
const SIZE: (u32, u32) = (400, 300);
/// Rays cast through points of the shared diagonal, per eye.
const RAYS_PER_EYE: usize = 4000;
/// How many misses a failure lists.
const SHOWN: usize = 8;
/// Half the side of the part of the quad the hole test looks at (the quad's half side is 3).
const INNER: f32 = 2.9;

/// `plane_pointlight.gltf`: a 2×2 quad in the xz plane (indices 0 1 3, 0 3 2: the diagonal
/// runs from vertex 0 to 3), turned to face −z by a −90° rotation about x (whose quaternion is
/// not exact in f32, so neither are the world vertices) and scaled by 3, with a point light
/// behind it, as Blender exports it.
fn plane_file() -> String {
    let mut b = gltf_build::Buffer::default();
    let pos = b.vec3(&[
        [-1.0, 0.0, 1.0],
        [1.0, 0.0, 1.0],
        [-1.0, 0.0, -1.0],
        [1.0, 0.0, -1.0],
    ]);
    let idx = b.indices(&[0, 1, 3, 0, 3, 2]);
    format!(
        r#"{{"asset":{{"version":"2.0"}},"extensionsUsed":["KHR_lights_punctual"],
           "extensions":{{"KHR_lights_punctual":{{"lights":[
               {{"type":"point","color":[1,1,1],"intensity":3000}}]}}}},
           "scene":0,"scenes":[{{"nodes":[0,1]}}],
           "nodes":[{{"mesh":0,"rotation":[-0.7071068286895752,0,0,0.7071068286895752],
                      "scale":[3,1,3]}},
                    {{"translation":[1,1,-2],"extensions":{{"KHR_lights_punctual":{{"light":0}}}}}}],
           "meshes":[{{"primitives":[{{"attributes":{{"POSITION":{pos}}},"indices":{idx},
                                        "material":0}}]}}],
           "materials":[{{"doubleSided":true,"pbrMetallicRoughness":{{
               "baseColorFactor":[0,0.2,0.8,1],"metallicFactor":0,"roughnessFactor":0.5}}}}],
           {}}}"#,
        b.members()
    )
}

/// The plane loaded as phong's scene, with the world positions of its diagonal's ends.
fn plane() -> (phong_model::Scene, Vec3, Vec3) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = gltf_build::write(dir.path(), "plane.gltf", &plane_file());
    let scene = load(&path, &LoadOptions::default())
        .expect("the plane loads")
        .scene;
    let Some(Object::Mesh(mesh)) = scene.objects.first() else {
        panic!("the plane is a mesh");
    };
    // One triangle's corners are 0, 1, 3 of the file (each triangle has its own vertices once
    // the loader flattens the normal-less primitive): its first and third are the diagonal.
    let [a, _, c] = mesh.triangles[0].map(|i| mesh.positions[i as usize]);
    (scene, a, c)
}

/// Rays from three eyes (the framing camera's and two off-axis ones) through evenly spaced
/// points strictly inside the shared diagonal all hit the plane.
#[test]
fn rays_through_the_shared_diagonal_hit_the_plane() {
    let (scene, a, c) = plane();
    let accel = Accel::new(&scene).expect("the plane is accepted");
    let eyes = [
        scene.camera.eye,
        Vec3::new(0.37, -0.61, -5.3),
        Vec3::new(-2.9, 1.3, -11.7),
    ];
    let mut misses = Vec::new();
    for eye in eyes {
        for k in 1..RAYS_PER_EYE {
            let p = a.lerp(c, k as f32 / RAYS_PER_EYE as f32);
            if accel.intersect(&Ray::new(eye, p - eye)).is_none() {
                misses.push(p);
            }
        }
    }
    let first: Vec<_> = misses.iter().take(SHOWN).collect();
    assert!(
        misses.is_empty(),
        "{} of {} rays missed; through {first:?}",
        misses.len(),
        eyes.len() * (RAYS_PER_EYE - 1)
    );
}

/// The render of the whole plane (which fills the middle of the image, framed by the rig)
/// shows no background inside the quad: every pixel there is at least the ambient blue.
#[test]
fn the_rendered_quad_has_no_holes() {
    let (mut scene, ..) = plane();
    (scene.settings.width, scene.settings.height) = SIZE;
    let camera = scene.camera;
    let mut tracer = phong_trace::Tracer::new(Arc::new(scene)).expect("the tracer accepts it");
    let image = tracer.render(&NoProgress).expect("it renders");
    // The pixels whose centre ray meets the quad's plane well inside its ±3 square: the ray
    // from the eye to the plane z = 0 at t = −eye.z / dir.z.
    let rays = camera.rays(SIZE.0, SIZE.1);
    let mut holes = Vec::new();
    for y in 0..SIZE.1 {
        for x in 0..SIZE.0 {
            let d = rays.direction(x as f32 + 0.5, y as f32 + 0.5);
            let p = camera.eye + d * (-camera.eye.z / d.z);
            let inside = p.x.abs() < INNER && p.y.abs() < INNER;
            if inside && image.pixels[(y * SIZE.0 + x) as usize].max_element() == 0.0 {
                holes.push((x, y));
            }
        }
    }
    let first: Vec<_> = holes.iter().take(SHOWN).collect();
    assert!(
        holes.is_empty(),
        "{} holes, the first at {first:?}",
        holes.len()
    );
}
