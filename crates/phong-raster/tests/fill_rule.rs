//! The triangle rasterizer's coverage rules, tested directly on a 16×16 target.

use phong_raster::raster::{draw_triangle, ScreenVertex, TileTarget};
use phong_raster::tiles::TileRect;

/// Side of the test target in samples.
const N: u32 = 16;

fn v(x: f32, y: f32) -> ScreenVertex {
    ScreenVertex::new(x, y, 1.0)
}

/// Draws the triangles with ids 1, 2, … (all at the same depth, so each sample keeps the first
/// triangle that covers it) and counts how many triangles cover each sample.
fn coverage(tris: &[[ScreenVertex; 3]]) -> Vec<u32> {
    let rect = TileRect {
        x0: 0,
        y0: 0,
        x1: N,
        y1: N,
    };
    let mut counts = vec![0u32; (N * N) as usize];
    for (k, t) in tris.iter().enumerate() {
        let mut depth = vec![0.0f32; (N * N) as usize];
        let mut ids = vec![0u32; (N * N) as usize];
        let mut target = TileTarget {
            rect,
            depth: &mut depth,
            ids: &mut ids,
            bary: &mut vec![[0.0; 2]; (N * N) as usize],
        };
        draw_triangle(t, k as u32 + 1, false, true, &mut target);
        for (c, id) in counts.iter_mut().zip(&ids) {
            *c += (*id != 0) as u32;
        }
    }
    counts
}

/// A square split along its diagonal, corners exactly on sample centres (x.5): every sample
/// centre on the shared diagonal, and on the square's own edges, is covered exactly once over
/// the two triangles, whichever winding they have; samples inside the square are covered once,
/// outside none. The top-left rule keeps the square's top and left edges and drops its bottom
/// and right ones, so the square [2.5, 10.5]² covers samples 2..=9 in each direction (8×8).
#[test]
fn shared_diagonal_is_covered_once() {
    let (a, b, c, d) = (v(2.5, 2.5), v(10.5, 2.5), v(10.5, 10.5), v(2.5, 10.5));
    for tris in [[[a, b, c], [a, c, d]], [[a, c, b], [a, d, c]]] {
        let counts = coverage(&tris);
        for j in 0..N {
            for i in 0..N {
                let want = u32::from((2..10).contains(&i) && (2..10).contains(&j));
                assert_eq!(
                    counts[(j * N + i) as usize],
                    want,
                    "sample ({i}, {j}), {tris:?}"
                );
            }
        }
    }
}

/// A fan of triangles around a centre on a sample centre covers every sample of the polygon
/// once: the rule is watertight at a shared vertex too.
#[test]
fn fan_around_a_sample_centre() {
    let centre = v(7.5, 7.5);
    let ring = [v(2.5, 2.5), v(12.5, 2.5), v(12.5, 12.5), v(2.5, 12.5)];
    let tris: Vec<_> = (0..4)
        .map(|k| [centre, ring[k], ring[(k + 1) % 4]])
        .collect();
    let counts = coverage(&tris);
    for j in 0..N {
        for i in 0..N {
            let want = u32::from((2..12).contains(&i) && (2..12).contains(&j));
            assert_eq!(counts[(j * N + i) as usize], want, "sample ({i}, {j})");
        }
    }
}

/// Culling: a triangle that is counter-clockwise on screen (y down, so clockwise as seen by a
/// viewer with y up) is a back face; with `cull_back` it draws nothing, without it draws.
#[test]
fn back_faces_are_culled_on_request() {
    // Screen y grows downwards: (2,2) → (10,2) → (2,10) has positive doubled area = back.
    let back = [v(2.0, 2.0), v(10.0, 2.0), v(2.0, 10.0)];
    let rect = TileRect {
        x0: 0,
        y0: 0,
        x1: N,
        y1: N,
    };
    let drawn = |cull: bool, t: &[ScreenVertex; 3]| {
        let mut depth = vec![0.0f32; (N * N) as usize];
        let mut ids = vec![0u32; (N * N) as usize];
        let mut target = TileTarget {
            rect,
            depth: &mut depth,
            ids: &mut ids,
            bary: &mut vec![[0.0; 2]; (N * N) as usize],
        };
        draw_triangle(t, 1, cull, true, &mut target);
        ids.iter().filter(|&&i| i == 1).count()
    };
    assert_eq!(drawn(true, &back), 0);
    assert!(drawn(false, &back) > 0);
    let front = [back[0], back[2], back[1]];
    assert_eq!(drawn(true, &front), drawn(false, &back));
}

/// The depth key is interpolated as a plane: a triangle with keys 1, 2, 3 at its corners has,
/// at a sample centre, the key of the plane through them. With corners (0.5,0.5), (8.5,0.5),
/// (0.5,8.5) the key is 1 + (x − 0.5)/8 + 2(y − 0.5)/8; at sample (2, 3), centre (2.5, 3.5):
/// 1 + 0.25 + 0.75 = 2.0.
#[test]
fn depth_is_the_plane_through_the_corners() {
    let mut t = [v(0.5, 0.5), v(8.5, 0.5), v(0.5, 8.5)];
    t[0].key = 1.0;
    t[1].key = 2.0;
    t[2].key = 3.0;
    let rect = TileRect {
        x0: 0,
        y0: 0,
        x1: N,
        y1: N,
    };
    let mut depth = vec![0.0f32; (N * N) as usize];
    let mut ids = vec![0u32; (N * N) as usize];
    let mut target = TileTarget {
        rect,
        depth: &mut depth,
        ids: &mut ids,
        bary: &mut vec![[0.0; 2]; (N * N) as usize],
    };
    draw_triangle(&t, 1, false, true, &mut target);
    assert!(
        (depth[(3 * N + 2) as usize] - 2.0).abs() < 1e-6,
        "{}",
        depth[(3 * N + 2) as usize]
    );
}

/// The nearer triangle wins whatever the drawing order (larger key = nearer).
#[test]
fn nearer_wins_in_either_order() {
    let rect = TileRect {
        x0: 0,
        y0: 0,
        x1: N,
        y1: N,
    };
    let mut near = [v(1.0, 1.0), v(1.0, 14.0), v(14.0, 1.0)];
    near.iter_mut().for_each(|p| p.key = 0.5);
    let mut far = near;
    far.iter_mut().for_each(|p| p.key = 0.25);
    for order in [[(near, 1), (far, 2)], [(far, 2), (near, 1)]] {
        let mut depth = vec![0.0f32; (N * N) as usize];
        let mut ids = vec![0u32; (N * N) as usize];
        let mut target = TileTarget {
            rect,
            depth: &mut depth,
            ids: &mut ids,
            bary: &mut vec![[0.0; 2]; (N * N) as usize],
        };
        for (t, id) in order {
            draw_triangle(&t, id, false, true, &mut target);
        }
        assert_eq!(ids[(3 * N + 3) as usize], 1);
    }
}

/// Tiny triangles (the small-triangle path: a few samples per bounding box) tile without
/// holes or double cover: unit squares with corners on sample centres, each split in two,
/// over [2.5, 10.5]², cover samples 2..=9 each exactly once, as one big square does.
#[test]
fn tiny_triangles_tile_exactly() {
    let mut tris = Vec::new();
    for j in 2..10 {
        for i in 2..10 {
            let (x, y) = (i as f32 + 0.5, j as f32 + 0.5);
            let (a, b, c, d) = (v(x, y), v(x + 1.0, y), v(x + 1.0, y + 1.0), v(x, y + 1.0));
            // Alternate the diagonal so both orientations of shared edges occur.
            if (i + j) % 2 == 0 {
                tris.push([a, b, c]);
                tris.push([a, c, d]);
            } else {
                tris.push([a, b, d]);
                tris.push([b, c, d]);
            }
        }
    }
    let counts = coverage(&tris);
    for j in 0..N {
        for i in 0..N {
            let want = u32::from((2..10).contains(&i) && (2..10).contains(&j));
            assert_eq!(counts[(j * N + i) as usize], want, "sample ({i}, {j})");
        }
    }
}

/// The small-triangle path (a 3×2-sample box) interpolates depth like the plane does: keys
/// 1, 2, 3 at (0.5,0.5), (2.5,0.5), (0.5,1.5) give at sample (1, 0), centre (1.5, 0.5) on the
/// top edge, the key 1 + (1.5 − 0.5)/2·(2 − 1) = 1.5.
#[test]
fn small_triangle_depth_is_barycentric() {
    let mut t = [v(0.5, 0.5), v(2.5, 0.5), v(0.5, 1.5)];
    t[0].key = 1.0;
    t[1].key = 2.0;
    t[2].key = 3.0;
    let rect = TileRect {
        x0: 0,
        y0: 0,
        x1: N,
        y1: N,
    };
    let mut depth = vec![0.0f32; (N * N) as usize];
    let mut ids = vec![0u32; (N * N) as usize];
    let mut target = TileTarget {
        rect,
        depth: &mut depth,
        ids: &mut ids,
        bary: &mut vec![[0.0; 2]; (N * N) as usize],
    };
    draw_triangle(&t, 1, false, true, &mut target);
    assert!((depth[1] - 1.5).abs() < 1e-6, "{}", depth[1]);
}
