//! One triangle drawn into a fresh square tile at the grid's origin, for the tests of the
//! visibility pass.

use phong_raster::raster::{draw_triangle, ScreenVertex, TileTarget};
use phong_raster::tiles::TileRect;

/// What the visibility pass left in the tile, row-major.
pub struct Drawn {
    /// Depth keys (0 where nothing was drawn).
    pub depth: Vec<f32>,
    /// Ids: 1 where the triangle won the sample, 0 elsewhere.
    pub ids: Vec<u32>,
    /// Barycentric pairs times the key ([`TileTarget::bary`]).
    pub bary: Vec<[f32; 2]>,
}

/// Draws `v` with id 1 (`exact`: its own vertices, so with weights) into an empty `n × n` tile.
pub fn draw_one(v: &[ScreenVertex; 3], exact: bool, n: u32) -> Drawn {
    let rect = TileRect {
        x0: 0,
        y0: 0,
        x1: n,
        y1: n,
    };
    let len = (n * n) as usize;
    let mut d = Drawn {
        depth: vec![0.0; len],
        ids: vec![0; len],
        bary: vec![[0.0; 2]; len],
    };
    let mut target = TileTarget {
        rect,
        depth: &mut d.depth,
        ids: &mut d.ids,
        bary: &mut d.bary,
    };
    draw_triangle(v, 1, false, exact, &mut target);
    d
}
