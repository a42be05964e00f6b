//! Normal maps on the GPU back end: a normal-mapped quad under a spot, a point and a directional
//! light renders as the CPU rasterizer renders it (both perturb the interpolated — or, for flat
//! meshes, the face — normal with the model's `perturb_normal`, the tangent interpolated like
//! the normal), the map visibly changes the GPU image, and the rasterizer's rules hold:
//! Gouraud meshes ignore the map, and a degenerate tangent keeps the normal.
//!
//! Where no GPU adapter exists these tests print that they were skipped; with
//! `PHONG_REQUIRE_GPU=1` (set by CI) they fail instead.

use glam::{Vec2, Vec3, Vec4};
use phong_gpu::{GpuError, GpuRenderer};
use phong_model::{
    AmbientLight, Camera, DirectionalLight, Light, Material, Mesh, NoProgress, NormalMap, Object,
    OutputTransform, PointLight, Renderer, Scene, ShadingMode, SpotCone, SpotLight, Texture,
};
use std::sync::Arc;

/// The share of pixels that must agree within [`TOLERANCE`].
const MIN_AGREEING: f64 = 0.99;
/// The tolerance of a pixel, in 8-bit units.
const TOLERANCE: u8 = 2;
/// The share of pixels the map must change by more than [`TOLERANCE`]: the ground quad covers
/// over half of the image and every texel of the map tilts the normal by about 20°, which
/// moves the diffuse term by tens of levels (the rasterizer's own test measures the same).
const MIN_CHANGED: f64 = 0.2;
/// The side of the normal map, in texels.
const MAP_SIDE: u32 = 4;
/// How far the map's texels tilt away from the flat (0.5, 0.5, 1), in tangent-space units.
const TILT: f32 = 0.35;
/// The golden angle in radians: successive texels tilt in well-spread directions.
const GOLDEN_ANGLE: f32 = 2.4;
/// Half the ground quad's side; the map repeats once per unit.
const QUAD_HALF: f32 = 6.0;
/// The test image size.
const SIZE: (u32, u32) = (160, 120);

/// A `MAP_SIDE²` map whose texels tilt the normal in a different direction each, encoded as
/// `s = ½(t + 1)` with `t` the tilted tangent-space normal.
fn tilting_map() -> Texture {
    let texels = (0..MAP_SIDE * MAP_SIDE)
        .map(|k| {
            let a = k as f32 * GOLDEN_ANGLE;
            let t = Vec3::new(TILT * a.cos(), TILT * a.sin(), 1.0).normalize();
            (t + Vec3::ONE) * 0.5
        })
        .collect();
    Texture::new(MAP_SIDE, MAP_SIDE, texels)
}

fn material(diffuse: Vec3, specular: Vec3, shininess: f32) -> Material {
    Material {
        ambient: diffuse,
        diffuse,
        specular,
        shininess,
        ..Material::default()
    }
}

/// A two-sided quad on `corners` (triangles 0-2-1 and 0-3-2) with `normal` at every corner and
/// texture coordinates from 0 to `repeat`.
fn quad(corners: [Vec3; 4], normal: Vec3, repeat: f32, material: u32) -> Mesh {
    Mesh {
        name: "quad".into(),
        positions: corners.to_vec(),
        normals: vec![normal; 4],
        uvs: vec![
            Vec2::new(0.0, 0.0),
            Vec2::new(repeat, 0.0),
            Vec2::new(repeat, repeat),
            Vec2::new(0.0, repeat),
        ],
        triangles: vec![[0, 2, 1], [0, 3, 2]],
        triangle_materials: vec![material; 2],
        shading: ShadingMode::Phong,
        two_sided: true,
        ..Default::default()
    }
}

/// A spot, a point and a directional light, and a little ambient.
fn lights() -> Vec<Light> {
    let mut spot = SpotLight {
        position: Vec3::new(-1.5, 4.0, 1.0),
        direction: Vec3::new(0.3, -1.0, -0.2).normalize(),
        diffuse: Vec3::new(1.0, 0.9, 0.6),
        specular: Vec3::new(1.0, 0.9, 0.6),
        ambient: Vec3::ZERO,
        attenuation: Default::default(),
        cone: SpotCone::new(35f32.to_radians()),
    };
    spot.cone.cos_inner = Some(25f32.to_radians().cos());
    let mut point = PointLight::new(Vec3::new(3.0, 3.0, 3.0));
    point.diffuse = Vec3::new(0.3, 0.5, 1.0);
    point.specular = Vec3::new(0.3, 0.5, 1.0);
    let mut dir = DirectionalLight::new(Vec3::new(-0.4, -1.0, -0.6));
    dir.diffuse = Vec3::splat(0.3);
    dir.specular = Vec3::splat(0.3);
    vec![
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.05),
        }),
        Light::Spot(spot),
        Light::Point(point),
        Light::Directional(dir),
    ]
}

/// How the ground quad's normal map is set up.
#[derive(Clone, Copy, PartialEq)]
enum Ground {
    /// No normal map.
    Plain,
    /// The tilting map, tangent +x (the direction of increasing u), handedness +1.
    Mapped,
    /// The map, but every tangent along the normal (+y): no tangent frame.
    DegenerateTangents,
}

/// A wall without a normal map (drawn first, so the mapped ground's vertices are moved ahead of
/// it in the GPU's vertex array) on a normal-mapped ground quad, shaded `shading`; the ground
/// has no vertex normals when `normals` is false (then it is flat-shaded).
fn scene(ground: Ground, shading: ShadingMode, normals: bool) -> Scene {
    let mut s = Scene {
        camera: Camera {
            eye: Vec3::new(0.0, 2.2, 6.5),
            target: Vec3::new(0.0, 0.6, 0.0),
            up: Vec3::Y,
            fov: 45f32.to_radians(),
        },
        ..Scene::default()
    };
    (s.settings.width, s.settings.height) = SIZE;
    s.settings.shadows = Some(false);
    s.settings.output = OutputTransform::Linear;
    s.settings.background = Vec3::new(0.05, 0.05, 0.1);
    s.materials = vec![
        material(Vec3::new(0.6, 0.6, 0.55), Vec3::splat(0.4), 24.0),
        material(Vec3::new(0.2, 0.5, 0.7), Vec3::splat(0.3), 16.0),
    ];
    s.lights = lights();
    let h = QUAD_HALF;
    let wall = quad(
        [
            Vec3::new(-3.0, 0.0, -4.0),
            Vec3::new(-3.0, 3.0, -4.0),
            Vec3::new(3.0, 3.0, -4.0),
            Vec3::new(3.0, 0.0, -4.0),
        ],
        Vec3::Z,
        1.0,
        1,
    );
    let mut ground_quad = quad(
        [
            Vec3::new(-h, 0.0, -h),
            Vec3::new(h, 0.0, -h),
            Vec3::new(h, 0.0, h),
            Vec3::new(-h, 0.0, h),
        ],
        Vec3::Y,
        h,
        0,
    );
    ground_quad.shading = shading;
    if !normals {
        ground_quad.normals.clear();
    }
    let tangent = match ground {
        Ground::DegenerateTangents => Vec4::new(0.0, 1.0, 0.0, 1.0),
        _ => Vec4::new(1.0, 0.0, 0.0, 1.0),
    };
    ground_quad.tangents = vec![tangent; 4];
    if ground != Ground::Plain {
        s.materials[0].normal_map = Some(NormalMap {
            texture: Arc::new(tilting_map()),
            scale: 1.0,
        });
    }
    s.objects = vec![
        Object::Mesh(Arc::new(wall)),
        Object::Mesh(Arc::new(ground_quad)),
    ];
    s
}

fn require_gpu() -> bool {
    std::env::var("PHONG_REQUIRE_GPU").as_deref() == Ok("1")
}

/// The GPU image of `scene` (8-bit, linear), or `None` (after saying so) where no adapter
/// exists and CI does not require one.
fn gpu(scene: &Scene) -> Option<Vec<u8>> {
    let t = scene.settings.output;
    match GpuRenderer::new(Arc::new(scene.clone())) {
        Ok(mut g) => Some(g.render(&NoProgress).expect("gpu render").to_rgb8(t)),
        Err(e @ GpuError::NoAdapter(_)) if !require_gpu() => {
            println!("skipped: {e}");
            None
        }
        Err(e) => panic!("gpu: {e}"),
    }
}

fn raster(scene: &Scene) -> Vec<u8> {
    let t = scene.settings.output;
    let mut r = phong_raster::Rasterizer::new(Arc::new(scene.clone())).expect("rasterizer");
    r.render(&NoProgress).expect("raster render").to_rgb8(t)
}

/// The share of pixels whose channels all lie within `tolerance` of the other image's.
fn within(a: &[u8], b: &[u8], tolerance: u8) -> f64 {
    assert_eq!(a.len(), b.len());
    let close = a
        .chunks(3)
        .zip(b.chunks(3))
        .filter(|(p, q)| (0..3).all(|c| p[c].abs_diff(q[c]) <= tolerance))
        .count();
    close as f64 / (a.len() / 3) as f64
}

fn assert_agrees(s: Scene) {
    let Some(g) = gpu(&s) else { return };
    let share = within(&g, &raster(&s), TOLERANCE);
    println!("{share:.5} of pixels within {TOLERANCE}/255 of the rasterizer");
    assert!(
        share >= MIN_AGREEING,
        "only {share:.4} of pixels within {TOLERANCE}/255"
    );
}

/// Phong-shaded (interpolated normals, perturbed): the GPU agrees with the rasterizer.
#[test]
fn normal_mapped_quad_agrees_with_the_rasterizer() {
    assert_agrees(scene(Ground::Mapped, ShadingMode::Phong, true));
}

/// Without vertex normals (flat, the face normal perturbed): the GPU agrees too.
#[test]
fn normal_mapped_flat_quad_agrees_with_the_rasterizer() {
    assert_agrees(scene(Ground::Mapped, ShadingMode::Flat, false));
}

/// The map matters on the GPU: with it, more than [`MIN_CHANGED`] of the pixels change by more
/// than the agreement tolerance (a back end that ignored the map would change none).
#[test]
fn normal_map_changes_the_gpu_image() {
    let Some(with) = gpu(&scene(Ground::Mapped, ShadingMode::Phong, true)) else {
        return;
    };
    let Some(without) = gpu(&scene(Ground::Plain, ShadingMode::Phong, true)) else {
        return;
    };
    let changed = 1.0 - within(&with, &without, TOLERANCE);
    println!("{changed:.4} of pixels changed by the map");
    assert!(changed > MIN_CHANGED, "only {changed:.4} of pixels changed");
}

/// Gouraud meshes are lit at their vertices and ignore the map, as in the rasterizer: the
/// image is the unmapped one, byte for byte.
#[test]
fn gouraud_ignores_the_map() {
    let Some(with) = gpu(&scene(Ground::Mapped, ShadingMode::Gouraud, true)) else {
        return;
    };
    let Some(without) = gpu(&scene(Ground::Plain, ShadingMode::Gouraud, true)) else {
        return;
    };
    assert!(with == without, "the map changed a Gouraud mesh");
}

/// A tangent along the normal leaves no tangent frame: `perturb_normal` keeps the normal, so
/// the image is the unmapped one, byte for byte (and has no NaN pixels).
#[test]
fn degenerate_tangents_keep_the_normal() {
    let Some(with) = gpu(&scene(Ground::DegenerateTangents, ShadingMode::Phong, true)) else {
        return;
    };
    let Some(without) = gpu(&scene(Ground::Plain, ShadingMode::Phong, true)) else {
        return;
    };
    assert!(with == without, "a degenerate tangent changed the normal");
}
