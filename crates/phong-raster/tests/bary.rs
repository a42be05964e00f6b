//! The visibility pass leaves at each sample the perspective-correct barycentric weights of
//! the triangle that won it (times the depth key), in the triangle's own vertex order, so the
//! shading pass needs no ray intersection.

mod common;

use phong_raster::raster::{ScreenVertex, NO_BARY};

/// The tile side used here, in samples.
const N: u32 = 16;

/// Draws `v` (exact or not) into a fresh `N × N` target and returns the weights at `(i, j)`
/// (what the target holds divided by the depth key there).
fn bary_at(v: [ScreenVertex; 3], exact: bool, i: u32, j: u32) -> [f32; 2] {
    let d = common::target::draw_one(&v, exact, N);
    let k = (j * N + i) as usize;
    assert_eq!(d.ids[k], 1, "sample ({i}, {j}) must be covered");
    // The target holds the weights times the depth key.
    d.bary[k].map(|b| b / d.depth[k])
}

/// Triangle (0,0), (8,0), (0,8) with keys (1/z) 1, 2, 4. At the centre (1.5, 1.5) of sample
/// (1, 1) the screen weights are λ1 = λ2 = 1.5/8 = 0.1875, λ0 = 0.625; perspective-correct
/// weights are λk·keyk / Σ λ·key with Σ = 0.625 + 0.375 + 0.75 = 1.75: u = 0.375/1.75 = 3/14,
/// v = 0.75/1.75 = 3/7.
#[test]
fn weights_are_perspective_correct() {
    let v = [
        ScreenVertex::new(0.0, 0.0, 1.0),
        ScreenVertex::new(8.0, 0.0, 2.0),
        ScreenVertex::new(0.0, 8.0, 4.0),
    ];
    let [u, w] = bary_at(v, true, 1, 1);
    assert!((u - 3.0 / 14.0).abs() < 1e-6, "u = {u}");
    assert!((w - 3.0 / 7.0).abs() < 1e-6, "v = {w}");
}

/// The same triangle with vertices 1 and 2 given the other way round (opposite winding, which
/// the set-up swaps back): the weights follow the vertices, u = 3/7 and v = 3/14.
#[test]
fn weights_follow_the_vertex_order() {
    let v = [
        ScreenVertex::new(0.0, 0.0, 1.0),
        ScreenVertex::new(0.0, 8.0, 4.0),
        ScreenVertex::new(8.0, 0.0, 2.0),
    ];
    let [u, w] = bary_at(v, true, 1, 1);
    assert!((u - 3.0 / 7.0).abs() < 1e-6, "u = {u}");
    assert!((w - 3.0 / 14.0).abs() < 1e-6, "v = {w}");
}

/// A large triangle (the plane-stepping path, not the small-box one) gets the same weights:
/// (0,0), (16,0), (0,16), keys 1, 2, 4, at sample (3, 3) (centre 3.5): λ1 = λ2 = 3.5/16,
/// λ0 = 9/16, Σ = (9 + 7 + 14)/16 = 30/16, u = 7/30, v = 14/30.
#[test]
fn large_triangles_get_weights_too() {
    let v = [
        ScreenVertex::new(0.0, 0.0, 1.0),
        ScreenVertex::new(16.0, 0.0, 2.0),
        ScreenVertex::new(0.0, 16.0, 4.0),
    ];
    let [u, w] = bary_at(v, true, 3, 3);
    assert!((u - 7.0 / 30.0).abs() < 1e-6, "u = {u}");
    assert!((w - 14.0 / 30.0).abs() < 1e-6, "v = {w}");
}

/// A clipped piece (not the triangle's own vertices) leaves the NaN marker.
#[test]
fn clipped_pieces_leave_no_weights() {
    let v = [
        ScreenVertex::new(0.0, 0.0, 1.0),
        ScreenVertex::new(8.0, 0.0, 1.0),
        ScreenVertex::new(0.0, 8.0, 1.0),
    ];
    let b = bary_at(v, false, 1, 1);
    assert!(b[0].is_nan() && b[1].is_nan() && NO_BARY[0].is_nan());
}
