//! The rasterizer and the ray tracer agree on local illumination: with shadows off and
//! `max_depth = 1` both evaluate `phong_model`'s formula at the same point, normal and view
//! vector for every pixel centre (analytic spheres and planes are ray-cast, not tessellated;
//! the mesh is the same triangles in both), so their 8-bit images may differ only by `f32`
//! rounding (≤ 2/255) except at silhouettes, where a pixel centre may fall on either side of
//! an edge by rounding.

mod common;

use common::compare::{compare, render_both, Edges};
use phong_model::{ShadingMode, SpecularModel};

/// The share of pixels that must agree within 2/255.
const MIN_AGREEING: f64 = 0.99;
/// The tolerance of a pixel, in 8-bit units.
const TOLERANCE: u8 = 2;

fn check(scene: phong_model::Scene, edges: Edges) {
    let (a, b, tracer, scene) = render_both(scene);
    let r = compare(&a, &b, &tracer, &scene, TOLERANCE, edges);
    eprintln!(
        "{:.5} of {} pixels within {TOLERANCE}/255, max diff {}, {} off silhouettes",
        r.fraction(),
        r.pixels,
        r.max_diff,
        r.off_silhouette.len()
    );
    assert!(
        r.fraction() >= MIN_AGREEING,
        "only {:.4} of pixels within {TOLERANCE}/255 (max diff {})",
        r.fraction(),
        r.max_diff
    );
    assert!(
        r.off_silhouette.is_empty(),
        "{} pixels differ away from silhouettes, e.g. {:?}",
        r.off_silhouette.len(),
        &r.off_silhouette[..r.off_silhouette.len().min(5)]
    );
}

/// Spheres, a plane and a Phong-shaded mesh under every light type, Phong specular.
#[test]
fn spheres_plane_mesh_phong() {
    check(common::spheres_scene(320, 240), Edges::Objects);
}

/// The same scene with Blinn-Phong specular.
#[test]
fn spheres_plane_mesh_blinn() {
    let mut s = common::spheres_scene(320, 240);
    s.settings.specular = SpecularModel::Blinn;
    check(s, Edges::Objects);
}

/// sRGB output (its steep foot magnifies differences in dark regions) still agrees.
#[test]
fn srgb_output_agrees() {
    let mut s = common::spheres_scene(256, 192);
    s.settings.output = phong_model::OutputTransform::Srgb;
    check(s, Edges::Objects);
}

/// A mesh without normals is flat-shaded by both back ends (face normal per triangle), so
/// its inner edges are discontinuities too.
#[test]
fn mesh_without_normals_is_faceted_in_both() {
    let s = common::spheres_scene(256, 192);
    let s = common::with_mesh_shading(s, ShadingMode::Flat);
    let mut s = s;
    for o in &mut s.objects {
        if let phong_model::Object::Mesh(m) = o {
            let mut mesh = (**m).clone();
            mesh.normals.clear();
            *m = std::sync::Arc::new(mesh);
        }
    }
    check(s, Edges::Triangles);
}

/// A textured ground mesh that runs behind the camera: the near plane clips its triangles,
/// and the checkerboard's texture coordinates are interpolated perspective-correctly (the
/// tracer interpolates them with its ray's barycentrics, the rasterizer with its own rays').
#[test]
fn clipped_textured_ground_mesh() {
    check(common::textured_ground_scene(320, 240), Edges::Objects);
}
