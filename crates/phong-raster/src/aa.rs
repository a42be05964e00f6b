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

    /// The grid is the shared plan's layout (`phong_model::raster_plan::sample_grid`, whose own
    /// test holds the expected grids), and `count` is its number of samples.
    #[test]
    fn grids() {
        for n in 0..=64 {
            let (a, b) = phong_model::raster_plan::sample_grid(n);
            let g = SampleGrid::new(n);
            assert_eq!(g, SampleGrid { a, b }, "n = {n}");
            assert_eq!(g.count(), n.max(1), "n = {n}");
        }
    }
}
