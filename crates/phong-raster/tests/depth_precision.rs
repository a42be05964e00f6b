//! Depth keys stay exact to `f32` rounding on the pieces that clipping makes. A triangle that
//! passes beside or behind the eye is cut at the near plane, and the cut point, a tiny depth in
//! front of the eye, projects to the guard band, far off screen, with a huge key (`1/z`). The key
//! plane through such a vertex is evaluated at samples on screen, half a million samples away,
//! where the key is small: in `f32` the large terms cancel (a random scene with a cube corner just
//! behind the eye showed a sphere losing the depth test to the cube face in front of which it lay,
//! by 1 % of the key).

mod common;

use phong_raster::raster::{ScreenVertex, SUBPIXEL_BITS};

/// The tile side used here, in samples.
const N: u32 = 32;

/// The key plane `key = a·x + b·y + c` of a face seen steeply: 0.3 at the screen's corner,
/// falling by 0.004 a sample to the right, so that 500,000 samples to the left (inside the
/// guard band) it reaches 2,000 — the key of a point 1/2,000 of a unit in front of the eye.
fn plane(x: f64, y: f64) -> f64 {
    0.3 - 0.004 * x - 0.0005 * y
}

/// The exact key at sample `(i, j)`'s centre of the plane through the three vertices as given
/// (their `f32` keys), in `f64`.
fn exact(v: &[ScreenVertex; 3], i: u32, j: u32) -> f64 {
    // Positions are in fixed point, `SUBPIXEL_BITS` below the sample.
    let unit = (1u32 << SUBPIXEL_BITS) as f64;
    let p = v.map(|s| (s.x as f64 / unit, s.y as f64 / unit, s.key as f64));
    let (x, y) = (i as f64 + 0.5, j as f64 + 0.5);
    // Barycentric weights of (x, y), then the keys weighted by them.
    let det = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
    let w1 = ((x - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (y - p[0].1)) / det;
    let w2 = ((p[1].0 - p[0].0) * (y - p[0].1) - (x - p[0].0) * (p[1].1 - p[0].1)) / det;
    (1.0 - w1 - w2) * p[0].2 + w1 * p[1].2 + w2 * p[2].2
}

#[test]
fn keys_of_a_piece_reaching_the_guard_band_are_exact() {
    let vertex = |x: f64, y: f64| ScreenVertex::new(x as f32, y as f32, plane(x, y) as f32);
    // Vertex 0 far to the left in the guard band, the other two just past the tile; every
    // coordinate a whole sample, so snapping moves nothing.
    let v = [
        vertex(-500_000.0, 10.0),
        vertex(40.0, -8.0),
        vertex(36.0, 44.0),
    ];
    let d = common::target::draw_one(&v, false, N);
    let mut covered = 0;
    let mut worst = 0.0f64;
    for j in 0..N {
        for i in 0..N {
            let k = (j * N + i) as usize;
            if d.ids[k] != 1 {
                continue;
            }
            covered += 1;
            let want = exact(&v, i, j);
            worst = worst.max(((d.depth[k] as f64 - want) / want).abs());
        }
    }
    assert!(
        covered > 500,
        "the triangle covers most of the tile ({covered} samples)"
    );
    // A few `f32` roundings of a key of about 0.2, not the 2,000 of the far vertex.
    assert!(worst < 1e-6, "worst relative key error {worst:e}");
}
