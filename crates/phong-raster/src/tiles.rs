//! The screen split into tiles: the unit of binning, of parallel work and of the per-tile
//! depth, id and colour buffers (which stay in cache while a tile is drawn and shaded).
//!
//! Tiles are counted in samples and always hold whole pixels, so a tile resolves its own
//! pixels: with an `a × b` sample grid a tile is `a·⌊128/a⌋ × b·⌊64/b⌋` samples.
//!
//! 128 × 64 rather than 64 × 64: fewer of a mesh's triangles straddle two tiles (each is set up
//! in every tile it touches), and a tile's buffers (128 KB) still stay in a core's L2. On the
//! bench scenes at two threads that was 2–4 % faster on every row but dense_k32, which was
//! unchanged (`docs/benchmarks.md`, nineteenth session); 128 × 128 made dense_k32 slower
//! (coarser spot-light culling per tile).

use crate::aa::SampleGrid;

/// The nominal width of a tile in samples.
pub const TILE_W: u32 = 128;
/// The nominal height of a tile in samples.
pub const TILE_H: u32 = 64;

/// How the sample grid is cut into tiles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TileGrid {
    /// Tile width in samples.
    pub tile_w: u32,
    /// Tile height in samples.
    pub tile_h: u32,
    /// Tiles across.
    pub tiles_x: u32,
    /// Tiles down.
    pub tiles_y: u32,
    /// Samples across the whole grid.
    pub grid_w: u32,
    /// Samples down the whole grid.
    pub grid_h: u32,
    /// `log2(tile_w)` where the width is a power of two (binning divides a lot: a shift is
    /// far cheaper than an integer division).
    shift_w: Option<u32>,
    /// `log2(tile_h)` likewise.
    shift_h: Option<u32>,
}

/// The samples `[x0, x1) × [y0, y1)` of one tile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TileRect {
    /// First column.
    pub x0: u32,
    /// First row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

impl TileRect {
    /// Width in samples.
    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }
    /// Height in samples.
    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }
}

impl TileGrid {
    /// Tiles over a `grid_w × grid_h` sample grid made with `grid`.
    pub fn new(grid_w: u32, grid_h: u32, grid: SampleGrid) -> TileGrid {
        let tile_w = grid.a * (TILE_W / grid.a).max(1);
        let tile_h = grid.b * (TILE_H / grid.b).max(1);
        TileGrid {
            tile_w,
            tile_h,
            tiles_x: grid_w.div_ceil(tile_w),
            tiles_y: grid_h.div_ceil(tile_h),
            grid_w,
            grid_h,
            shift_w: tile_w.is_power_of_two().then(|| tile_w.trailing_zeros()),
            shift_h: tile_h.is_power_of_two().then(|| tile_h.trailing_zeros()),
        }
    }

    /// The number of tiles.
    pub fn count(&self) -> usize {
        self.tiles_x as usize * self.tiles_y as usize
    }

    /// The samples of tile `t` (row-major order of tiles).
    pub fn rect(&self, t: usize) -> TileRect {
        let tx = t as u32 % self.tiles_x;
        let ty = t as u32 / self.tiles_x;
        let x0 = tx * self.tile_w;
        let y0 = ty * self.tile_h;
        TileRect {
            x0,
            y0,
            x1: (x0 + self.tile_w).min(self.grid_w),
            y1: (y0 + self.tile_h).min(self.grid_h),
        }
    }

    /// `log2` of the tile width and height where both are powers of two.
    pub fn shifts(&self) -> Option<(u32, u32)> {
        self.shift_w.zip(self.shift_h)
    }

    /// The tile holding sample column `i` (clamped to the grid).
    #[inline]
    pub fn tile_x(&self, i: i32) -> u32 {
        let i = i.max(0) as u32;
        let t = match self.shift_w {
            Some(s) => i >> s,
            None => i / self.tile_w,
        };
        t.min(self.tiles_x - 1)
    }

    /// The tile holding sample row `j` (clamped to the grid).
    #[inline]
    pub fn tile_y(&self, j: i32) -> u32 {
        let j = j.max(0) as u32;
        let t = match self.shift_h {
            Some(s) => j >> s,
            None => j / self.tile_h,
        };
        t.min(self.tiles_y - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 1920×1080 at one sample: 15×17 tiles of 128×64, the last row 56 samples high.
    #[test]
    fn full_hd_tiles() {
        let g = TileGrid::new(1920, 1080, SampleGrid::new(1));
        assert_eq!((g.tiles_x, g.tiles_y), (15, 17));
        let last = g.rect(g.count() - 1);
        assert_eq!((last.width(), last.height()), (128, 1080 - 16 * 64));
        assert_eq!(g.shifts(), Some((7, 6)));
    }

    /// With a 3×3 grid a tile is 126×63 samples: 42×21 whole pixels.
    #[test]
    fn tiles_hold_whole_pixels() {
        let g = TileGrid::new(300, 300, SampleGrid::new(9));
        assert_eq!((g.tile_w, g.tile_h), (126, 63));
        assert_eq!(g.shifts(), None);
    }
}
