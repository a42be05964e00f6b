//! Whole frames: the same bytes for any thread count, `set_scene`, anti-aliasing, errors.

mod common;

use common::render_with_threads;

use phong_model::{
    Image, Light, NoProgress, Object, RenderError, Renderer, Scene, ShadingMode, Vec3,
};
use phong_raster::Rasterizer;
use std::sync::Arc;

/// A scene that exercises every path: spheres, plane, a Gouraud mesh, shadows, 4 samples.
fn busy_scene() -> Arc<Scene> {
    let mut s = common::with_mesh_shading(common::spheres_scene(200, 150), ShadingMode::Gouraud);
    s.settings.shadows = Some(true);
    s.settings.samples = 4;
    Arc::new(s)
}

/// One, two and three threads give the same image, bit for bit.
#[test]
fn same_bytes_for_any_thread_count() {
    let scene = busy_scene();
    let one = render_with_threads(&scene, 1);
    let two = render_with_threads(&scene, 2);
    let three = render_with_threads(&scene, 3);
    let bits = |img: &Image| {
        img.pixels
            .iter()
            .flat_map(|c| c.to_array().map(f32::to_bits))
            .collect::<Vec<_>>()
    };
    assert_eq!(bits(&one), bits(&two));
    assert_eq!(bits(&one), bits(&three));
}

/// Rendering twice into the same image gives the same image (no state leaks between frames).
#[test]
fn second_frame_equals_first() {
    let mut r = Rasterizer::new(busy_scene()).unwrap();
    let mut img = Image::default();
    r.render_into(&mut img, &NoProgress).unwrap();
    let first = img.clone();
    r.render_into(&mut img, &NoProgress).unwrap();
    assert_eq!(first, img);
}

/// `set_scene` with a moved light renders what a new rasterizer for that scene renders.
#[test]
fn set_scene_matches_fresh_rasterizer() {
    let mut scene = common::spheres_scene(120, 90);
    let mut r = Rasterizer::new(Arc::new(scene.clone())).unwrap();
    let before = r.render(&NoProgress).unwrap();
    if let Light::Point(p) = &mut scene.lights[1] {
        p.position = Vec3::new(-3.0, 2.0, 2.0);
    }
    let scene = Arc::new(scene);
    r.set_scene(scene.clone()).unwrap();
    let moved = r.render(&NoProgress).unwrap();
    let fresh = Rasterizer::new(scene).unwrap().render(&NoProgress).unwrap();
    assert_eq!(moved, fresh);
    assert_ne!(moved, before);
}

/// After a frame, `set_scene` with the camera moved and a material recoloured (the objects
/// unchanged, so the prepared geometry is kept but must not be reused for the new view)
/// renders what a new rasterizer renders.
#[test]
fn set_scene_with_moved_camera_matches_fresh_rasterizer() {
    let mut scene = common::spheres_scene(120, 90);
    let mut r = Rasterizer::new(Arc::new(scene.clone())).unwrap();
    let before = r.render(&NoProgress).unwrap();
    scene.camera.eye += Vec3::new(0.7, 0.3, -0.5);
    scene.materials[4].diffuse = Vec3::new(0.1, 0.2, 0.9);
    let scene = Arc::new(scene);
    r.set_scene(scene.clone()).unwrap();
    let moved = r.render(&NoProgress).unwrap();
    let fresh = Rasterizer::new(scene).unwrap().render(&NoProgress).unwrap();
    assert_eq!(moved, fresh);
    assert_ne!(moved, before);
}

/// `set_scene` with a mesh moved (the objects differ) rebuilds the geometry: the frame equals
/// a new rasterizer's.
#[test]
fn set_scene_with_moved_mesh_matches_fresh_rasterizer() {
    let mut scene = common::spheres_scene(120, 90);
    let mut r = Rasterizer::new(Arc::new(scene.clone())).unwrap();
    let before = r.render(&NoProgress).unwrap();
    for o in &mut scene.objects {
        if let phong_model::Object::Mesh(m) = o {
            let mut mesh = (**m).clone();
            mesh.positions.iter_mut().for_each(|p| p.x += 0.4);
            *m = Arc::new(mesh);
        }
    }
    let scene = Arc::new(scene);
    r.set_scene(scene.clone()).unwrap();
    let moved = r.render(&NoProgress).unwrap();
    let fresh = Rasterizer::new(scene).unwrap().render(&NoProgress).unwrap();
    assert_eq!(moved, fresh);
    assert_ne!(moved, before);
}

/// 2×2 supersampling of a W×H image is the 2×2 box filter of the 2W×2H image rendered with one
/// sample: the sample positions (i + ½)/2 of the grid are the big image's pixel centres. Ray
/// directions are computed through different roundings, so values agree to 1e-4, not bits.
#[test]
fn supersampling_is_the_box_filtered_big_image() {
    let (w, h) = (80, 60);
    let mut small = common::spheres_scene(w, h);
    small.settings.samples = 4;
    let big = common::spheres_scene(2 * w, 2 * h);
    let a = Rasterizer::new(Arc::new(small))
        .unwrap()
        .render(&NoProgress)
        .unwrap();
    let b = Rasterizer::new(Arc::new(big))
        .unwrap()
        .render(&NoProgress)
        .unwrap();
    let mut close = 0;
    for y in 0..h {
        for x in 0..w {
            let mean = (b.get(2 * x, 2 * y)
                + b.get(2 * x + 1, 2 * y)
                + b.get(2 * x, 2 * y + 1)
                + b.get(2 * x + 1, 2 * y + 1))
                / 4.0;
            close += ((a.get(x, y) - mean).abs().max_element() < 1e-4) as u32;
        }
    }
    // Rounding may move a silhouette sample across an edge in a handful of pixels.
    assert!(
        close as f64 >= 0.995 * (w * h) as f64,
        "{close} of {} pixels agree",
        w * h
    );
}

/// Supersampling averages coverage: an emissive sphere (`ke = 1`, no lights) on black gives,
/// with 16 samples (a 4×4 grid), pixels equal to the covered fraction k/16 of their samples —
/// 0 outside, 1 inside, and multiples of 1/16 strictly between along the outline.
#[test]
fn supersampling_averages_coverage() {
    let mut s = Scene::default();
    s.settings.width = 48;
    s.settings.height = 36;
    s.settings.samples = 16;
    s.materials.push(phong_model::Material {
        emission: Vec3::ONE,
        diffuse: Vec3::ZERO,
        ambient: Vec3::ZERO,
        ..Default::default()
    });
    s.objects.push(Object::Sphere(phong_model::Sphere {
        center: Vec3::ZERO,
        radius: 1.0,
        material: 0,
        two_sided: true,
    }));
    let img = Rasterizer::new(Arc::new(s))
        .unwrap()
        .render(&NoProgress)
        .unwrap();
    let mut partial = 0;
    for c in &img.pixels {
        let k = c.x * 16.0;
        assert!(
            (k - k.round()).abs() < 1e-4,
            "{} is not a multiple of 1/16",
            c.x
        );
        partial += (c.x > 0.0 && c.x < 1.0) as u32;
    }
    assert!(partial > 20, "only {partial} partly covered pixels");
    assert_eq!(img.get(24, 18), Vec3::ONE);
    assert_eq!(img.get(0, 0), Vec3::ZERO);
}

/// A material index past the end of the materials is refused with `InvalidScene`.
#[test]
fn bad_material_index_is_invalid_scene() {
    let mut s = common::spheres_scene(10, 10);
    if let Object::Sphere(sp) = &mut s.objects[1] {
        sp.material = 99;
    }
    assert!(matches!(
        Rasterizer::new(Arc::new(s)),
        Err(RenderError::InvalidScene(_))
    ));
}

/// A triangle indexing past its mesh's vertices is refused, not a panic.
#[test]
fn bad_vertex_index_is_invalid_scene() {
    let mut s = common::spheres_scene(10, 10);
    if let Object::Mesh(m) = &mut s.objects[4] {
        let mut mesh = (**m).clone();
        mesh.triangles[0][1] = 1_000_000;
        *m = Arc::new(mesh);
    }
    assert!(matches!(
        Rasterizer::new(Arc::new(s)),
        Err(RenderError::InvalidScene(_))
    ));
}

/// An empty image is a limit error at render time.
#[test]
fn zero_width_is_a_limit_error() {
    let mut s = common::spheres_scene(10, 10);
    s.settings.width = 0;
    let mut r = Rasterizer::new(Arc::new(s)).unwrap();
    assert!(matches!(r.render(&NoProgress), Err(RenderError::Limit(_))));
}

/// The back end's name is what `--backend` spells.
#[test]
fn name_is_raster() {
    let r = Rasterizer::new(Arc::new(common::spheres_scene(4, 4))).unwrap();
    assert_eq!(r.name(), "raster");
}
