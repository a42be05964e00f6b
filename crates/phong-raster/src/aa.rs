//! Anti-aliasing by ordered-grid supersampling: `samples = n` per pixel are laid on an `a × b`
//! grid, `a` = the largest divisor of `n` that is at most `√n` (columns), `b = n / a` (rows),
//! each sample at the centre of its cell, and the pixel is their plain mean.
//!
//! So `n = 1` is the pixel centre (exactly the tracer's single sample), `n = 4` is 2×2, `n = 8`
//! is 2×4, and a prime `n` is a 1×n column. The ray tracer jitters its samples within strata,
//! so with `n > 1` the two back ends sample different points of each pixel: their means agree
//! to within the pixel's variation, not exactly. The rasterizer renders a virtual image of
//! `a·W × b·H` samples whose centres are these positions (the camera keeps the aspect
//! `W / H` of the output) and averages each pixel's block when a tile is done.

/// The sample grid of one pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SampleGrid {
    /// Samples across a pixel.
    pub a: u32,
    /// Samples down a pixel.
    pub b: u32,
}

impl SampleGrid {
    /// The grid for `samples` per pixel (0 is treated as 1).
    pub fn new(samples: u32) -> SampleGrid {
        // The layout the GPU back end uses too (`phong_model::raster_plan::sample_grid`).
        let (a, b) = phong_model::raster_plan::sample_grid(samples);
        SampleGrid { a, b }
    }

    /// Samples per pixel, `a · b`.
    pub fn count(self) -> u32 {
        self.a * self.b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 1 → 1×1, 4 → 2×2, 8 → 2×4, 12 → 3×4, 7 (prime) → 1×7, 16 → 4×4.
    #[test]
    fn grids() {
        let cases = [
            (1, 1, 1),
            (4, 2, 2),
            (8, 2, 4),
            (12, 3, 4),
            (7, 1, 7),
            (16, 4, 4),
        ];
        for (n, a, b) in cases {
            assert_eq!(SampleGrid::new(n), SampleGrid { a, b }, "n = {n}");
        }
    }
}
