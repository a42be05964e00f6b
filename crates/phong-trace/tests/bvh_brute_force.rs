//! The BVH answers exactly as brute force does: for random triangles, spheres and planes and
//! random rays, `intersect` returns the same primitive, `t` and barycentrics as testing every
//! primitive with the same routine and keeping the least `(t, id)`, and `occluded` agrees with
//! "some primitive is hit inside the interval". Both SIMD levels are checked.

use phong_model::{Material, Mesh, Object, Plane, Scene, Sphere, Vec3};
use phong_trace::{Accel, Hit, Ray, SimdLevel};
use proptest::prelude::*;
use std::sync::Arc;

/// Coordinates of the random scenes: a box of ±10.
const EXTENT: f32 = 10.0;

fn vec3() -> impl Strategy<Value = Vec3> {
    (-EXTENT..EXTENT, -EXTENT..EXTENT, -EXTENT..EXTENT).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn unit() -> impl Strategy<Value = Vec3> {
    vec3().prop_filter_map("a direction", |v| v.try_normalize())
}

/// A triangle near a random point (small ones, so that the tree has structure).
fn triangle() -> impl Strategy<Value = [Vec3; 3]> {
    (vec3(), vec3(), vec3()).prop_map(|(a, b, c)| [a, a + b * 0.2, a + c * 0.2])
}

fn scene(tris: Vec<[Vec3; 3]>, spheres: Vec<(Vec3, f32)>, planes: Vec<(Vec3, Vec3)>) -> Scene {
    let mut objects = Vec::new();
    if !tris.is_empty() {
        let mesh = Mesh {
            positions: tris.iter().flatten().copied().collect(),
            triangles: (0..tris.len() as u32)
                .map(|i| [3 * i, 3 * i + 1, 3 * i + 2])
                .collect(),
            triangle_materials: vec![0; tris.len()],
            two_sided: true,
            ..Mesh::default()
        };
        objects.push(Object::Mesh(Arc::new(mesh)));
    }
    for (center, radius) in spheres {
        objects.push(Object::Sphere(Sphere {
            center,
            radius,
            material: 0,
            two_sided: true,
        }));
    }
    for (point, normal) in planes {
        objects.push(Object::Plane(Plane {
            point,
            normal,
            material: 0,
            two_sided: true,
        }));
    }
    Scene {
        materials: vec![Material::default()],
        objects,
        ..Scene::default()
    }
}

/// The least `(t, id)` over every primitive: what the BVH must return.
fn brute_closest(accel: &Accel, ray: &Ray) -> Option<Hit> {
    (0..accel.primitive_count())
        .filter_map(|p| accel.intersect_primitive(p, ray))
        .fold(None, |best: Option<Hit>, h| match best {
            Some(b) if !Hit::closer(h.t, h.prim, b.t, b.prim) => Some(b),
            _ => Some(h),
        })
}

fn brute_any(accel: &Accel, ray: &Ray) -> bool {
    (0..accel.primitive_count()).any(|p| accel.intersect_primitive(p, ray).is_some())
}

fn check(scene: &Scene, rays: &[Ray]) -> Result<(), TestCaseError> {
    for simd in [SimdLevel::Avx2, SimdLevel::Portable] {
        let accel = Accel::with_simd(scene, simd).expect("a valid scene");
        for ray in rays {
            prop_assert_eq!(
                accel.intersect(ray),
                brute_closest(&accel, ray),
                "{:?}",
                ray
            );
            prop_assert_eq!(accel.occluded(ray), brute_any(&accel, ray), "{:?}", ray);
        }
    }
    Ok(())
}

/// A ray from a random point towards another, sometimes as a finite segment.
fn ray() -> impl Strategy<Value = Ray> {
    (vec3(), unit(), prop::option::of(0.1f32..30.0)).prop_map(|(o, d, tmax)| Ray {
        origin: o * 1.5,
        dir: d,
        tmin: 0.0,
        tmax: tmax.unwrap_or(f32::INFINITY),
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Triangles only, enough of them for a tree several levels deep.
    #[test]
    fn triangles_match_brute_force(
        tris in prop::collection::vec(triangle(), 1..600),
        rays in prop::collection::vec(ray(), 64),
    ) {
        check(&scene(tris, vec![], vec![]), &rays)?;
    }

    /// Triangles, spheres and planes together (spheres in the tree, planes beside it).
    #[test]
    fn mixed_primitives_match_brute_force(
        tris in prop::collection::vec(triangle(), 0..200),
        spheres in prop::collection::vec((vec3(), 0.1f32..3.0), 1..40),
        planes in prop::collection::vec((vec3(), unit()), 0..3),
        rays in prop::collection::vec(ray(), 64),
    ) {
        check(&scene(tris, spheres, planes), &rays)?;
    }

    /// Rays aimed exactly at triangle vertices and edge midpoints: the ties between
    /// neighbouring triangles must still be decided by `(t, id)`, not by traversal order.
    #[test]
    fn shared_edges_match_brute_force(
        n in 2usize..24,
        eye in vec3(),
    ) {
        // A fan of n triangles around the origin in the plane z = 0: every edge is shared.
        let ring: Vec<Vec3> = (0..n)
            .map(|k| {
                let a = k as f32 / n as f32 * std::f32::consts::TAU;
                Vec3::new(a.cos(), a.sin(), 0.0) * 4.0
            })
            .collect();
        let tris: Vec<[Vec3; 3]> = (0..n).map(|k| [Vec3::ZERO, ring[k], ring[(k + 1) % n]]).collect();
        let eye = eye + Vec3::new(0.0, 0.0, 2.0 * EXTENT);
        let rays: Vec<Ray> = ring
            .iter()
            .flat_map(|&v| [v, v * 0.5, Vec3::ZERO])
            .map(|target| Ray::new(eye, (target - eye).normalize()))
            .collect();
        check(&scene(tris, vec![], vec![]), &rays)?;
    }
}
