//! The rasterizer against the ray tracer on random scenes: seeded, so the cases never change,
//! and drawn wide so that what a user may write is covered rather than what the other tests
//! chose — one to four point, spot and directional lights (attenuation with and without a
//! range, hard and soft cones, spot exponents, per-light ambient, coloured diffuse and specular),
//! materials with shininess 0, fractional, whole and 500, with emission and with checkerboard
//! diffuse maps (on surfaces with and without texture coordinates), analytic spheres
//! and tilted planes, one-sided and two-sided, and meshes (smooth spheres, closed boxes, a ground
//! quad) turned, scaled per axis and sometimes mirrored or wound inside out, seen from afar and
//! from close by (near-plane clipping), at image sizes that leave partial tiles and groups, in
//! both output transforms and both specular models. Local illumination (shadows off, one
//! bounce), one sample per pixel: the back ends evaluate the same formula at the same points,
//! so they may differ only by `f32` rounding, except at silhouettes.
//!
//! Random scenes found two faults that the fixed scenes missed, and each fails this test when
//! put back: depth keys of clipped pieces solved in `f32` (a box's corner just behind the eye
//! beat the sphere in front of it: scene 27 at 76 % within the tolerance, and again scaled by
//! 1000) and the culling of closed meshes wound clockwise from outside (an inside-out box
//! showed its inside: 69 of the 400 scenes under 99 %).

mod common;

use common::compare::{compare, render_both, Agreement, Edges};
use common::render_with_threads;
use common::rng::Rng;
use phong_model::light::SpotCone;
use phong_model::{
    AmbientLight, Attenuation, Camera, DirectionalLight, Light, Material, Mesh, NoProgress, Object,
    OutputTransform, Plane, PointLight, Renderer, Scene, SpecularModel, Sphere, SpotLight, Vec3,
};
use phong_raster::simd::Level;
use phong_raster::Rasterizer;
use std::sync::Arc;

/// Scenes drawn.
const SCENES: u64 = 400;
/// The share of each scene's pixels that must agree within [`TOLERANCE`].
const MIN_AGREEING: f64 = 0.99;
/// The tolerance of a pixel, in 8-bit units.
const TOLERANCE: u8 = 2;

/// A colour with channels in `[lo, hi)`.
fn colour(rng: &mut Rng, lo: f32, hi: f32) -> Vec3 {
    Vec3::new(rng.range(lo, hi), rng.range(lo, hi), rng.range(lo, hi))
}

/// One in `n`.
fn chance(rng: &mut Rng, n: u32) -> bool {
    rng.next() * (n as f32) < 1.0
}

fn attenuation(rng: &mut Rng) -> Attenuation {
    Attenuation {
        coefficients: [
            rng.range(0.5, 1.5),
            if chance(rng, 2) {
                0.0
            } else {
                rng.range(0.0, 0.3)
            },
            if chance(rng, 2) {
                0.0
            } else {
                rng.range(0.0, 0.1)
            },
        ],
        range: chance(rng, 5).then(|| rng.range(3.0, 12.0)),
    }
}

fn light(rng: &mut Rng) -> Light {
    let position = Vec3::new(
        rng.range(-5.0, 5.0),
        rng.range(1.0, 6.0),
        rng.range(-5.0, 5.0),
    );
    let diffuse = colour(rng, 0.3, 1.5);
    let specular = if chance(rng, 3) {
        colour(rng, 0.0, 1.5)
    } else {
        diffuse
    };
    let ambient = if chance(rng, 3) {
        Vec3::splat(rng.range(0.0, 0.2))
    } else {
        Vec3::ZERO
    };
    match (rng.next() * 3.0) as u32 {
        0 => {
            let mut p = PointLight::new(position);
            (p.diffuse, p.specular, p.ambient) = (diffuse, specular, ambient);
            p.attenuation = attenuation(rng);
            Light::Point(p)
        }
        1 => {
            let cutoff = rng.range(10.0, 70.0);
            let mut cone = SpotCone::new(cutoff.to_radians());
            if chance(rng, 2) {
                cone.cos_inner = Some((cutoff * rng.range(0.3, 0.9)).to_radians().cos());
            }
            if chance(rng, 2) {
                cone.exponent = [rng.range(0.0, 20.0), 2.0, 8.0][(rng.next() * 3.0) as usize];
            }
            let direction = Vec3::new(rng.range(-0.5, 0.5), -1.0, rng.range(-0.5, 0.5));
            Light::Spot(SpotLight {
                position,
                direction: direction.normalize(),
                diffuse,
                specular,
                ambient,
                attenuation: attenuation(rng),
                cone,
            })
        }
        _ => {
            let direction = Vec3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, -0.2),
                rng.range(-1.0, 1.0),
            );
            let mut d = DirectionalLight::new(direction);
            (d.diffuse, d.specular, d.ambient) = (diffuse, specular, ambient);
            Light::Directional(d)
        }
    }
}

fn material(rng: &mut Rng, k: usize) -> Material {
    let diffuse = colour(rng, 0.0, 1.0);
    let shininess = match (rng.next() * 7.0) as u32 {
        0 => rng.range(1.0, 200.0),
        1 => 16.0,
        2 => 64.0,
        3 => 0.0,
        4 => 1.0,
        5 => rng.range(0.0, 3.0),
        _ => 500.0,
    };
    Material {
        name: format!("m{k}"),
        ambient: if chance(rng, 3) {
            colour(rng, 0.0, 1.0)
        } else {
            diffuse
        },
        diffuse,
        specular: if chance(rng, 3) {
            colour(rng, 0.0, 1.0)
        } else {
            Vec3::splat(rng.range(0.0, 1.0))
        },
        shininess,
        emission: if chance(rng, 5) {
            colour(rng, 0.0, 0.3)
        } else {
            Vec3::ZERO
        },
        // A checkerboard on a quarter of them (on surfaces without texture coordinates too).
        diffuse_map: chance(rng, 4).then(|| {
            Arc::new(common::checker(
                colour(rng, 0.0, 1.0),
                colour(rng, 0.0, 1.0),
            ))
        }),
        ..Material::default()
    }
}

/// `mesh` scaled per axis (sometimes mirrored), turned about a random axis and moved; normals
/// by the inverse transpose. Mirrored meshes keep their indices, so they are wound clockwise
/// from outside (inside out), as some exporters write them.
fn place(rng: &mut Rng, mut mesh: Mesh) -> Mesh {
    let scale = Vec3::new(
        rng.range(0.4, 1.4),
        rng.range(0.4, 1.4),
        rng.range(0.4, 1.4),
    );
    let mirror = if chance(rng, 4) {
        Vec3::new(-1.0, 1.0, 1.0)
    } else {
        Vec3::ONE
    };
    let turn = glam::Mat3::from_axis_angle(rng.unit(), rng.range(0.0, std::f32::consts::TAU));
    let linear = turn * glam::Mat3::from_diagonal(scale * mirror);
    let offset = Vec3::new(
        rng.range(-2.0, 2.0),
        rng.range(0.0, 1.5),
        rng.range(-2.0, 2.0),
    );
    let normal_matrix = linear.inverse().transpose();
    for p in &mut mesh.positions {
        *p = linear * *p + offset;
    }
    for n in &mut mesh.normals {
        *n = (normal_matrix * *n).normalize();
    }
    mesh
}

/// Scene `seed`: the camera close by for odd seeds (near-plane clipping, large triangles).
fn random_scene(seed: u64) -> Scene {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ seed.wrapping_mul(0x2545_f491_4f6c_dd1d));
    let close = seed % 2 == 1;
    let angle = rng.range(0.0, std::f32::consts::TAU);
    let (dist, height) = if close {
        (rng.range(1.5, 4.0), rng.range(0.2, 3.0))
    } else {
        (rng.range(4.0, 10.0), rng.range(0.5, 5.0))
    };
    let mut s = Scene {
        camera: Camera {
            eye: Vec3::new(dist * angle.cos(), height, dist * angle.sin()),
            target: Vec3::new(
                rng.range(-0.5, 0.5),
                rng.range(0.0, 1.0),
                rng.range(-0.5, 0.5),
            ),
            up: Vec3::Y,
            fov: rng.range(25.0, 80.0).to_radians(),
        },
        ..Scene::default()
    };
    let sizes = [(96, 72), (73, 97), (130, 61), (64, 48)];
    (s.settings.width, s.settings.height) = sizes[(rng.next() * 4.0) as usize];
    s.settings.shadows = Some(false);
    s.settings.max_depth = 1;
    s.settings.samples = 1;
    s.settings.background = colour(&mut rng, 0.0, 0.3);
    s.settings.output = if chance(&mut rng, 2) {
        OutputTransform::Linear
    } else {
        OutputTransform::Srgb
    };
    s.settings.specular = if chance(&mut rng, 2) {
        SpecularModel::Phong
    } else {
        SpecularModel::Blinn
    };
    s.lights.push(Light::Ambient(AmbientLight {
        color: colour(&mut rng, 0.0, 0.3),
    }));
    for _ in 0..1 + (rng.next() * 4.0) as usize {
        s.lights.push(light(&mut rng));
    }
    s.materials = (0..4).map(|k| material(&mut rng, k)).collect();
    let mat = |rng: &mut Rng| (rng.next() * 4.0) as u32;
    let two_sided = |rng: &mut Rng| !chance(rng, 3);
    for _ in 0..(rng.next() * 4.0) as usize {
        s.objects.push(Object::Sphere(Sphere {
            center: Vec3::new(
                rng.range(-2.0, 2.0),
                rng.range(0.0, 2.0),
                rng.range(-2.0, 2.0),
            ),
            radius: rng.range(0.2, 1.2),
            material: mat(&mut rng),
            two_sided: two_sided(&mut rng),
        }));
    }
    if !chance(&mut rng, 4) {
        let normal = Vec3::new(rng.range(-0.3, 0.3), 1.0, rng.range(-0.3, 0.3));
        s.objects.push(Object::Plane(Plane {
            point: Vec3::new(0.0, rng.range(-1.0, 0.0), 0.0),
            normal: normal.normalize(),
            material: mat(&mut rng),
            two_sided: two_sided(&mut rng),
        }));
    }
    for _ in 0..1 + (rng.next() * 2.0) as usize {
        let m = mat(&mut rng);
        let mut mesh = match (rng.next() * 3.0) as u32 {
            0 => {
                let (slices, stacks) = (
                    8 + (rng.next() * 24.0) as u32,
                    4 + (rng.next() * 12.0) as u32,
                );
                common::uv_sphere(Vec3::ZERO, 1.0, slices, stacks, m)
            }
            1 => {
                let mut cube = common::closed_box(Vec3::ZERO, 0.8, m);
                if chance(&mut rng, 2) {
                    // Inside out: wound clockwise from outside.
                    cube.triangles.iter_mut().for_each(|t| t.swap(1, 2));
                }
                cube
            }
            _ => common::ground_quad(rng.range(0.5, 3.0), 1.0, m),
        };
        mesh.two_sided = two_sided(&mut rng);
        s.objects
            .push(Object::Mesh(Arc::new(place(&mut rng, mesh))));
    }
    s
}

/// Why `r`, the comparison of scene `label`, falls short of [`MIN_AGREEING`], if it does.
fn shortfall(label: &str, r: &Agreement) -> Option<String> {
    (r.fraction() < MIN_AGREEING).then(|| {
        format!(
            "{label}: {:.4} within {TOLERANCE}/255 (max diff {})",
            r.fraction(),
            r.max_diff
        )
    })
}

/// Every random scene, and a quarter of them on the portable lanes too: at least
/// [`MIN_AGREEING`] of the pixels within [`TOLERANCE`]. (Pixels
/// away from silhouettes may differ here, unlike in `agree_trace`: a hard spot cone's edge or
/// a highlight's floor falls on either side by rounding.)
#[test]
fn random_scenes_agree_with_the_tracer() {
    let mut worst = (1.0f64, 0u64);
    let mut failures = Vec::new();
    for seed in 0..SCENES {
        let (a, b, tracer, scene) = render_both(random_scene(seed));
        let mut images = vec![("best level", a)];
        if seed % 4 == 0 && Level::detect() != Level::Portable {
            // A quarter of them on the portable lanes too (what a CPU without AVX2 runs).
            let mut r = Rasterizer::new(scene.clone()).expect("rasterizer");
            r.set_level(Level::Portable);
            assert_eq!(r.level(), Level::Portable);
            images.push(("portable", r.render(&NoProgress).expect("render")));
        }
        for (level, image) in images {
            let r = compare(&image, &b, &tracer, &scene, TOLERANCE, Edges::Objects);
            if r.fraction() < worst.0 {
                worst = (r.fraction(), seed);
            }
            failures.extend(shortfall(&format!("scene {seed} ({level})"), &r));
        }
    }
    eprintln!("worst: scene {} at {:.5}", worst.1, worst.0);
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// `scene` with every length multiplied by `k` (positions, radii, the camera, the lights'
/// positions and ranges) and the attenuation's linear and quadratic terms divided by `k` and
/// `k²`: in exact arithmetic the same image.
fn scaled(mut s: Scene, k: f32) -> Scene {
    s.camera.eye *= k;
    s.camera.target *= k;
    let att = |a: &mut Attenuation| {
        a.coefficients[1] /= k;
        a.coefficients[2] /= k * k;
        a.range = a.range.map(|r| r * k);
    };
    for l in &mut s.lights {
        match l {
            Light::Point(PointLight {
                position,
                attenuation,
                ..
            })
            | Light::Spot(SpotLight {
                position,
                attenuation,
                ..
            }) => {
                *position *= k;
                att(attenuation);
            }
            Light::Ambient(_) | Light::Directional(_) => {}
        }
    }
    for o in &mut s.objects {
        match o {
            Object::Sphere(sp) => {
                sp.center *= k;
                sp.radius *= k;
            }
            Object::Plane(pl) => pl.point *= k,
            Object::Mesh(m) => {
                let mut mesh = (**m).clone();
                mesh.positions.iter_mut().for_each(|p| *p *= k);
                *m = Arc::new(mesh);
            }
        }
    }
    s
}

/// A quarter of the random scenes a thousand times smaller and a thousand times larger (the
/// near plane and the depth keys follow the scene's size): still at least [`MIN_AGREEING`].
#[test]
fn scaled_random_scenes_agree_with_the_tracer() {
    let mut failures = Vec::new();
    for seed in 0..SCENES / 4 {
        for k in [1e-3, 1e3] {
            let (a, b, tracer, scene) = render_both(scaled(random_scene(seed), k));
            let r = compare(&a, &b, &tracer, &scene, TOLERANCE, Edges::Objects);
            failures.extend(shortfall(&format!("scene {seed} scaled by {k}"), &r));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The same random scenes, some with 4 samples per pixel: one and three threads give the same
/// image, bit for bit.
#[test]
fn random_scenes_are_the_same_for_any_thread_count() {
    for seed in 0..SCENES / 4 {
        let mut scene = random_scene(seed);
        if seed % 2 == 0 {
            scene.settings.samples = 4;
        }
        let scene = Arc::new(scene);
        let one = render_with_threads(&scene, 1);
        let three = render_with_threads(&scene, 3);
        assert!(
            one.pixels == three.pixels,
            "scene {seed}: 1 and 3 threads differ"
        );
    }
}
