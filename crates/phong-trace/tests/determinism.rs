//! The image is the same bytes for any thread count and equals `trace_pixel` pixel by pixel;
//! the renderer reports its progress and ray counts.

mod common;

use common::*;
use phong_model::{
    Attenuation, Image, Light, Material, Mesh, NoProgress, Object, PointLight, Progress, Renderer,
    Scene, SpotCone, SpotLight, Vec3,
};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// 67 × 45: not a multiple of the 8-pixel blocks or 16-pixel tiles, so edge blocks are partial.
const W: u32 = 67;
const H: u32 = 45;

/// A bumpy grid mesh with per-vertex normals (so shading normals differ from face normals).
fn grid_mesh(material: u32) -> Mesh {
    const N: u32 = 12;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for j in 0..=N {
        for i in 0..=N {
            let (x, z) = (
                i as f32 / N as f32 * 4.0 - 2.0,
                j as f32 / N as f32 * 4.0 - 3.0,
            );
            let y = 0.3 * (1.7 * x).sin() * (1.3 * z).cos() - 0.5;
            positions.push(Vec3::new(x, y, z));
            normals.push(Vec3::new(-0.5 * (1.7 * x).cos(), 1.0, 0.4 * (1.3 * z).sin()).normalize());
        }
    }
    let mut triangles = Vec::new();
    for j in 0..N {
        for i in 0..N {
            let a = j * (N + 1) + i;
            triangles.push([a, a + N + 1, a + N + 2]);
            triangles.push([a, a + N + 2, a + 1]);
        }
    }
    Mesh {
        name: "grid".into(),
        triangle_materials: vec![material; triangles.len()],
        positions,
        normals,
        triangles,
        two_sided: true,
        ..Mesh::default()
    }
}

/// Spheres (matte, mirror, glass), a bumpy mesh and a floor, under a point, a spot and an
/// ambient light, with shadows and `max_depth` 4: every code path of the tracer.
fn busy_scene(samples: u32) -> Scene {
    let mut s = scene(
        W,
        H,
        Vec3::new(0.5, 2.0, 4.5),
        Vec3::new(0.0, 0.0, -1.0),
        Vec3::Y,
    );
    s.settings.samples = samples;
    s.settings.max_depth = 4;
    s.settings.background = Vec3::new(0.05, 0.1, 0.2);
    let matte = material(
        &mut s,
        Material {
            diffuse: Vec3::new(0.7, 0.3, 0.2),
            specular: Vec3::splat(0.4),
            shininess: 20.0,
            ..Material::default()
        },
    );
    let mirror = material(
        &mut s,
        Material {
            reflect: Vec3::splat(0.8),
            diffuse: Vec3::splat(0.1),
            ..Material::default()
        },
    );
    let glass = material(
        &mut s,
        Material {
            transmit: Vec3::splat(0.9),
            reflect: Vec3::splat(0.1),
            diffuse: Vec3::ZERO,
            ambient: Vec3::ZERO,
            ior: 1.5,
            ..Material::default()
        },
    );
    sphere(&mut s, Vec3::new(-1.0, 0.2, -1.0), 0.6, matte);
    sphere(&mut s, Vec3::new(0.6, 0.3, -1.6), 0.7, mirror);
    sphere(&mut s, Vec3::new(0.3, 0.1, 0.2), 0.45, glass);
    s.objects.push(Object::Mesh(Arc::new(grid_mesh(matte))));
    plane(&mut s, Vec3::new(0.0, -0.9, 0.0), Vec3::Y, matte);
    ambient(&mut s, Vec3::splat(0.1));
    s.lights.push(Light::Point(PointLight {
        attenuation: Attenuation {
            coefficients: [1.0, 0.1, 0.02],
            range: None,
        },
        ..PointLight::new(Vec3::new(2.0, 4.0, 2.0))
    }));
    s.lights.push(Light::Spot(SpotLight {
        position: Vec3::new(-2.0, 3.0, 0.0),
        direction: Vec3::new(0.5, -1.0, -0.5).normalize(),
        diffuse: Vec3::new(0.6, 0.6, 1.0),
        specular: Vec3::ONE,
        ambient: Vec3::ZERO,
        attenuation: Attenuation::default(),
        cone: SpotCone::new(35f32.to_radians()),
    }));
    s
}

fn render_with_threads(scene: &Scene, threads: usize) -> Image {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a thread pool");
    let mut t = tracer(scene.clone());
    pool.install(|| t.render(&NoProgress)).expect("a render")
}

fn assert_same_bits(a: &Image, b: &Image) {
    assert_eq!((a.width, a.height), (b.width, b.height));
    for (i, (p, q)) in a.pixels.iter().zip(&b.pixels).enumerate() {
        assert_eq!(bits(*p), bits(*q), "pixel {} differs: {p} vs {q}", i);
    }
}

/// One sample per pixel: 1 and 2 threads give bit-identical images.
#[test]
fn one_and_two_threads_agree() {
    let scene = busy_scene(1);
    assert_same_bits(
        &render_with_threads(&scene, 1),
        &render_with_threads(&scene, 2),
    );
}

/// Four jittered samples per pixel: still bit-identical across thread counts.
#[test]
fn jittered_samples_agree_across_threads() {
    let scene = busy_scene(4);
    assert_same_bits(
        &render_with_threads(&scene, 1),
        &render_with_threads(&scene, 2),
    );
}

/// The AVX2 and the portable lanes compute the same arithmetic: bit-identical images (where
/// the CPU has no AVX2 both runs are portable and the test holds trivially).
#[test]
fn simd_levels_agree() {
    let scene = Arc::new(busy_scene(4));
    let render = |simd| {
        let mut t = phong_trace::Tracer::with_simd(Arc::clone(&scene), simd).expect("valid");
        t.render(&NoProgress).expect("a render")
    };
    assert_same_bits(
        &render(phong_trace::SimdLevel::Avx2),
        &render(phong_trace::SimdLevel::Portable),
    );
}

/// `trace_pixel` gives exactly the rendered colour of every pixel (4 samples per pixel).
#[test]
fn trace_pixel_equals_render() {
    let scene = busy_scene(4);
    let image = render_with_threads(&scene, 2);
    let t = tracer(scene);
    for y in 0..H {
        for x in 0..W {
            let (p, q) = (t.trace_pixel(x, y), image.get(x, y));
            assert_eq!(bits(p), bits(q), "({x}, {y})");
        }
    }
}

/// The busy scene is not trivially uniform: mirrors, glass, shadow and background all show,
/// so the comparisons above compare something (more than 500 distinct colours).
#[test]
fn busy_scene_has_structure() {
    let image = render_with_threads(&busy_scene(1), 2);
    let mut colours: Vec<[u32; 3]> = image.pixels.iter().map(|c| bits(*c)).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(colours.len() > 500, "{} distinct colours", colours.len());
}

/// Counts what the renderer reports.
#[derive(Default)]
struct Counting {
    total: AtomicU64,
    done: AtomicU64,
    finished: AtomicU64,
}

impl Progress for Counting {
    fn start(&self, total: u64) {
        self.total.store(total, Ordering::SeqCst);
    }
    fn advance(&self, n: u64) {
        self.done.fetch_add(n, Ordering::SeqCst);
    }
    fn finish(&self) {
        self.finished.fetch_add(1, Ordering::SeqCst);
    }
}

/// 67 × 45 in 16-pixel tiles is ⌈67/16⌉·⌈45/16⌉ = 5·3 = 15 tiles; each is reported once and
/// the render finishes once.
#[test]
fn progress_counts_tiles() {
    let p = Counting::default();
    tracer(busy_scene(1)).render(&p).expect("a render");
    assert_eq!(p.total.load(Ordering::SeqCst), 15);
    assert_eq!(p.done.load(Ordering::SeqCst), 15);
    assert_eq!(p.finished.load(Ordering::SeqCst), 1);
}

/// Stats: one primary ray per pixel and sample; shadow and secondary rays were cast (the
/// scene has lights, mirrors and glass); the BVH reports its size.
#[test]
fn stats_count_rays() {
    let mut t = tracer(busy_scene(4));
    t.render(&NoProgress).expect("a render");
    let st = t.stats();
    assert_eq!(st.primary_rays, u64::from(W * H * 4));
    assert!(st.shadow_rays > st.primary_rays / 2, "{st:?}");
    assert!(st.secondary_rays > 0, "{st:?}");
    assert!(st.accel_bytes > 0, "{st:?}");
    assert_eq!(t.name(), "trace");
}

/// The first 64 lights get their shadow rays in packets, the others one ray at a time: 70
/// copies of a light (each 1/70 as bright) cast the same shadows as the light itself, so the
/// two images agree to rounding.
#[test]
fn lights_beyond_the_packet_limit_cast_the_same_shadows() {
    let copies = 70;
    let one = busy_scene(1);
    let mut many = one.clone();
    many.lights.clear();
    for l in &one.lights {
        match l {
            Light::Point(p) => {
                for _ in 0..copies {
                    many.lights.push(Light::Point(PointLight {
                        diffuse: p.diffuse / copies as f32,
                        specular: p.specular / copies as f32,
                        ..p.clone()
                    }));
                }
            }
            other => many.lights.push(other.clone()),
        }
    }
    let (a, b) = (render_with_threads(&one, 2), render_with_threads(&many, 2));
    let worst = a
        .pixels
        .iter()
        .zip(&b.pixels)
        .map(|(p, q)| (*p - *q).abs().max_element())
        .fold(0.0, f32::max);
    assert!(worst < 1e-4, "largest difference {worst}");
}
