//! Shadow maps against the tracer's shadow rays. Set-up: the spheres-and-mesh scene of
//! `common` with shadows on (point lights → cube maps, the spot → a frustum, the directional
//! light → an orthographic map; the plane blocks exactly). Where both agree on visibility the
//! images agree to rounding; the maps place shadow edges to within about a texel (on screen,
//! a few pixels for these maps) and soften them over a texel, so pixels may differ only near a
//! shadow boundary of the tracer or a silhouette. Stated tolerance: ≥ 97 % of pixels within
//! 2/255, and every other pixel within 4 pixels of a tracer shadow boundary or silhouette.

mod common;

use common::compare::{compare, near_change, render_both, shadow_masks, Edges};
use phong_model::{NoProgress, Renderer};
use std::sync::Arc;

/// The share of pixels that must agree within [`TOLERANCE`].
const MIN_AGREEING: f64 = 0.97;
/// Per-channel tolerance in 8-bit units.
const TOLERANCE: u8 = 2;
/// How far (pixels) from a tracer shadow boundary a pixel may differ.
const EDGE_RADIUS: u32 = 4;

fn shadow_scene(w: u32, h: u32) -> phong_model::Scene {
    let mut s = common::spheres_scene(w, h);
    s.settings.shadows = Some(true);
    s
}

/// The shadowed scene agrees with the tracer within the stated tolerance.
#[test]
fn shadow_maps_match_shadow_rays() {
    let (a, b, tracer, scene) = render_both(shadow_scene(320, 240));
    let r = compare(&a, &b, &tracer, &scene, TOLERANCE, Edges::Objects);
    let masks = shadow_masks(&tracer, &scene);
    let (w, h) = (scene.settings.width, scene.settings.height);
    let unexplained: Vec<_> = r
        .off_silhouette
        .iter()
        .filter(|(x, y, _, _)| !near_change(&masks, w, h, *x, *y, EDGE_RADIUS))
        .collect();
    eprintln!(
        "{:.4} within {TOLERANCE}/255, {} differ off silhouettes, {} of those away from shadow edges",
        r.fraction(),
        r.off_silhouette.len(),
        unexplained.len()
    );
    assert!(
        r.fraction() >= MIN_AGREEING,
        "only {:.4} agree",
        r.fraction()
    );
    assert!(
        unexplained.is_empty(),
        "{:?}",
        &unexplained[..unexplained.len().min(5)]
    );
}

/// Shadows really darken: under the red sphere (lit by the spot and point lights from above)
/// the plane is darker with shadows on than off, and equal where nothing blocks (the corner).
#[test]
fn shadows_darken_under_spheres() {
    let lit = {
        let mut r =
            phong_raster::Rasterizer::new(Arc::new(common::spheres_scene(160, 120))).unwrap();
        r.render(&NoProgress).unwrap()
    };
    let shadowed = {
        let mut r = phong_raster::Rasterizer::new(Arc::new(shadow_scene(160, 120))).unwrap();
        r.render(&NoProgress).unwrap()
    };
    let total = |img: &phong_model::Image| img.pixels.iter().map(|c| c.x + c.y + c.z).sum::<f32>();
    assert!(
        total(&shadowed) < 0.95 * total(&lit),
        "shadows removed too little light"
    );
    // The bottom-left corner of the floor has a clear view of every light but the spot.
    assert_eq!(shadowed.get(2, 117), lit.get(2, 117));
}
