//! Mesh-specific behaviour: the three shading modes, one-sided culling, and the culling of
//! closed meshes' back faces (which must never show).

mod common;

use phong_model::{
    shade, AmbientLight, DirectionalLight, Image, Light, Material, Mesh, NoProgress, Object,
    Renderer, Scene, ShadingMode, SurfacePoint, Vec3,
};
use phong_raster::surface::ray_triangle;
use phong_raster::Rasterizer;
use std::sync::Arc;

/// A camera at (0, 0, 3) looking at the origin, 64×64, one material, the given lights.
fn base_scene(lights: Vec<Light>) -> Scene {
    let mut s = Scene::default();
    s.camera.eye = Vec3::new(0.0, 0.0, 3.0);
    s.camera.target = Vec3::ZERO;
    s.settings.width = 64;
    s.settings.height = 64;
    s.materials.push(Material {
        specular: Vec3::splat(0.5),
        ..Material::default()
    });
    s.lights = lights;
    s
}

/// A triangle in the plane z = 0 facing +z (the camera), with tilted vertex normals.
fn tilted_triangle(mode: ShadingMode, two_sided: bool) -> Mesh {
    Mesh {
        name: "tri".into(),
        positions: vec![
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        normals: vec![
            Vec3::new(-0.5, -0.3, 1.0).normalize(),
            Vec3::new(0.5, -0.3, 1.0).normalize(),
            Vec3::new(0.0, 0.6, 1.0).normalize(),
        ],
        uvs: Vec::new(),
        triangles: vec![[0, 1, 2]],
        triangle_materials: vec![0],
        shading: mode,
        two_sided,
        ..Default::default()
    }
}

fn lights() -> Vec<Light> {
    vec![
        Light::Ambient(AmbientLight {
            color: Vec3::splat(0.1),
        }),
        Light::Directional(DirectionalLight::new(Vec3::new(0.3, -0.2, -1.0))),
    ]
}

fn render(scene: Scene) -> Image {
    Rasterizer::new(Arc::new(scene))
        .unwrap()
        .render(&NoProgress)
        .unwrap()
}

/// Gouraud: a pixel shows the barycentric mix (by its own ray's barycentrics) of the colours
/// `shade` gives at the three vertices, each lit with its own normal and view vector.
#[test]
fn gouraud_interpolates_vertex_colours() {
    let mesh = tilted_triangle(ShadingMode::Gouraud, true);
    let mut s = base_scene(lights());
    s.objects.push(Object::Mesh(Arc::new(mesh.clone())));
    let img = render(s.clone());
    let m = s.materials[0].untextured();
    let c: Vec<Vec3> = (0..3)
        .map(|k| {
            let p = mesh.positions[k];
            let point = SurfacePoint::new(p, mesh.normals[k], (s.camera.eye - p).normalize());
            shade(&point, &m, &s.lights, s.settings.specular, &mut |_, _| true)
        })
        .collect();
    let rays = s.camera.rays(64, 64);
    for (x, y) in [(32, 36), (25, 45), (40, 44)] {
        let d = rays.direction(x as f32 + 0.5, y as f32 + 0.5);
        let p = &mesh.positions;
        let (_, u, v) = ray_triangle(rays.eye, d, p[0], p[1], p[2]).unwrap();
        let want = c[0] * (1.0 - u - v) + c[1] * u + c[2] * v;
        let got = img.get(x, y);
        assert!(
            (got - want).abs().max_element() < 1e-5,
            "({x}, {y}): {got} vs {want}"
        );
    }
}

/// Flat: under a directional light without specular, every pixel of a face has the same
/// colour (one normal per face, and nothing else varies); Phong mode varies across it.
#[test]
fn flat_faces_are_uniform_and_phong_is_not() {
    let mut s = base_scene(lights());
    s.materials[0].specular = Vec3::ZERO;
    let mut flat = s.clone();
    flat.objects.push(Object::Mesh(Arc::new(tilted_triangle(
        ShadingMode::Flat,
        true,
    ))));
    let mut phong = s;
    phong.objects.push(Object::Mesh(Arc::new(tilted_triangle(
        ShadingMode::Phong,
        true,
    ))));
    let (a, b) = (render(flat), render(phong));
    let inside = [(32, 36), (25, 45), (40, 44), (32, 25)];
    for &(x, y) in &inside {
        assert_eq!(a.get(x, y), a.get(32, 36), "flat pixel ({x}, {y})");
    }
    assert_ne!(b.get(25, 45), b.get(40, 44));
}

/// A one-sided triangle seen from behind is drawn (not culled) with emission and ambient only
/// (MODEL.md), the same value the tracer gives; two-sided it is drawn too. (The lights are on
/// the far side, so the flipped two-sided normal faces away from them: ambient as well.)
#[test]
fn one_sided_back_faces_get_only_ambient() {
    let mut s = base_scene(lights());
    s.camera.eye = Vec3::new(0.0, 0.0, -3.0);
    let mut one = s.clone();
    one.objects.push(Object::Mesh(Arc::new(tilted_triangle(
        ShadingMode::Phong,
        false,
    ))));
    let mut two = s;
    two.objects.push(Object::Mesh(Arc::new(tilted_triangle(
        ShadingMode::Phong,
        true,
    ))));
    let mut one_trace = one.clone();
    one_trace.settings.shadows = Some(false);
    one_trace.settings.max_depth = 1;
    let traced = phong_trace::Tracer::new(Arc::new(one_trace))
        .unwrap()
        .render(&phong_model::NoProgress)
        .unwrap()
        .get(32, 36);
    let back = render(one).get(32, 36);
    assert!(back.x > 0.0, "the back face must be drawn: {back}");
    assert!(
        (back - traced).abs().max_element() < 1e-4,
        "raster {back} vs trace {traced}"
    );
    assert!(render(two).get(32, 36).x > 0.0);
}

/// A one-sided triangle seen from the front is drawn like a two-sided one.
#[test]
fn one_sided_front_faces_are_drawn() {
    let mut one = base_scene(lights());
    one.objects.push(Object::Mesh(Arc::new(tilted_triangle(
        ShadingMode::Phong,
        false,
    ))));
    let mut two = base_scene(lights());
    two.objects.push(Object::Mesh(Arc::new(tilted_triangle(
        ShadingMode::Phong,
        true,
    ))));
    assert_eq!(render(one), render(two));
}

/// From inside a closed box its back faces are what the eye sees, so they are not culled:
/// every pixel shows the (emissive) box, none the background.
#[test]
fn inside_a_closed_mesh_nothing_is_culled() {
    let mut s = base_scene(Vec::new());
    s.materials[0].emission = Vec3::ONE;
    s.camera.eye = Vec3::new(0.1, 0.2, 0.3);
    s.objects.push(Object::Mesh(Arc::new(common::closed_box(
        Vec3::ZERO,
        2.0,
        0,
    ))));
    let img = render(s);
    assert!(
        img.pixels.iter().all(|c| c.x >= 1.0),
        "a pixel sees through the box"
    );
}

/// Outside a closed box, culling its back faces changes nothing: it agrees with the tracer.
#[test]
fn outside_a_closed_mesh_matches_the_tracer() {
    outside_closed_box_matches_the_tracer(false);
}

/// A closed box wound clockwise seen from outside (inside out) shows its near faces, as the
/// tracer does: its back faces are the near ones, so they are not culled (they were, and the
/// box showed its inside).
#[test]
fn inside_out_closed_mesh_matches_the_tracer() {
    outside_closed_box_matches_the_tracer(true);
}

fn outside_closed_box_matches_the_tracer(inside_out: bool) {
    let mut s = common::spheres_scene(160, 120);
    let mut cube = common::closed_box(Vec3::new(0.0, 0.5, 1.0), 0.4, 4);
    if inside_out {
        cube.triangles.iter_mut().for_each(|t| t.swap(1, 2));
    }
    s.objects.push(Object::Mesh(Arc::new(cube)));
    let (a, b, tracer, scene) = common::compare::render_both(s);
    let r = common::compare::compare(
        &a,
        &b,
        &tracer,
        &scene,
        2,
        common::compare::Edges::Triangles,
    );
    assert!(
        r.off_silhouette.is_empty(),
        "{:?}",
        &r.off_silhouette[..r.off_silhouette.len().min(5)]
    );
}
