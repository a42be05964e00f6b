//! Normal maps in the rasterizer: a normal-mapped quad is shaded like the ray tracer shades it
//! (both perturb the interpolated normal with `phong_model::perturb_normal`, with the tangent
//! interpolated like the normal), and the map visibly changes the image.

mod common;

use common::compare::{compare, render_both, Edges};
use phong_model::{Mesh, NoProgress, NormalMap, Object, Renderer, Scene, Texture, Vec4};
use std::sync::Arc;

/// The share of pixels that must agree within 2/255.
const MIN_AGREEING: f64 = 0.99;
/// The tolerance of a pixel, in 8-bit units.
const TOLERANCE: u8 = 2;
/// The side of the normal map, in texels.
const MAP_SIDE: u32 = 4;
/// How far the map's texels tilt away from the flat (0.5, 0.5, 1), in texel units.
const TILT: f32 = 0.35;
/// Half the quad's side (it fills most of the view); the map repeats once per unit.
const QUAD_HALF: f32 = 6.0;

/// A `MAP_SIDE²` map whose texels tilt the normal in a different direction each (angle
/// `k·golden angle`), encoded as `s = ½(t + 1)` with `t` the tilted tangent-space normal.
fn tilting_map() -> Texture {
    let texels = (0..MAP_SIDE * MAP_SIDE)
        .map(|k| {
            let a = k as f32 * 2.4;
            let t = glam::Vec3::new(TILT * a.cos(), TILT * a.sin(), 1.0).normalize();
            (t + glam::Vec3::ONE) * 0.5
        })
        .collect();
    Texture::new(MAP_SIDE, MAP_SIDE, texels)
}

/// The ground quad (tangent +x, the direction of increasing u; handedness +1) alone under
/// every light type, its material normal-mapped when `mapped`.
fn quad_scene(mapped: bool, normals: bool) -> Scene {
    let mut s = common::spheres_scene(160, 120);
    let mut quad: Mesh = common::ground_quad(QUAD_HALF, QUAD_HALF, 0);
    quad.tangents = vec![Vec4::new(1.0, 0.0, 0.0, 1.0); quad.positions.len()];
    if !normals {
        quad.normals.clear();
    }
    s.objects = vec![Object::Mesh(Arc::new(quad))];
    if mapped {
        s.materials[0].normal_map = Some(NormalMap {
            texture: Arc::new(tilting_map()),
            scale: 1.0,
        });
    }
    s
}

fn assert_agrees(scene: Scene, edges: Edges) {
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
}

/// Phong-shaded (interpolated normals): raster and tracer agree on the mapped quad.
#[test]
fn normal_mapped_quad_agrees_with_the_tracer() {
    assert_agrees(quad_scene(true, true), Edges::Objects);
}

/// Without vertex normals (flat): both perturb the face normal, and agree.
#[test]
fn normal_mapped_flat_quad_agrees_with_the_tracer() {
    assert_agrees(quad_scene(true, false), Edges::Triangles);
}

/// The map matters: with it, a good share of the quad's pixels change by more than the
/// agreement tolerance (a flat quad under these lights is a smooth gradient; the map tilts
/// every texel's normal by atan(0.35·2 / 1)-ish, tens of levels in the diffuse term).
#[test]
fn normal_map_changes_the_image() {
    let render = |s: Scene| {
        let t = s.settings.output;
        let mut r = phong_raster::Rasterizer::new(Arc::new(s)).expect("rasterizer");
        r.render(&NoProgress).expect("render").to_rgb8(t)
    };
    let with = render(quad_scene(true, true));
    let without = render(quad_scene(false, true));
    let changed = with
        .chunks(3)
        .zip(without.chunks(3))
        .filter(|(a, b)| (0..3).any(|c| a[c].abs_diff(b[c]) > TOLERANCE))
        .count();
    let share = changed as f64 / (with.len() / 3) as f64;
    eprintln!("{share:.4} of pixels changed by the map");
    // The quad covers over half of the 160×120 image; most of it must change.
    assert!(share > 0.2, "only {share:.4} of pixels changed");
}
