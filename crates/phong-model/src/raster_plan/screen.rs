//! The screen side of the plan: the ordered supersampling grid of a pixel and the sample
//! rectangle that bounds a sphere's projection (where both back ends draw a sphere impostor).
//!
//! A sample grid of `samples = n` per pixel is `a × b`: `a` the largest divisor of `n` that is
//! at most `√n` (columns), `b = n / a` (rows).

use glam::{DVec3, Vec3};

/// Samples added around a sphere's projected rectangle, so that rounding in the bound never
/// cuts off a silhouette sample (coverage itself is decided per sample, exactly).
const RECT_MARGIN: f64 = 1.0;

/// The grid `(a, b)` — columns, rows — of `samples` per pixel (0 is treated as 1).
pub fn sample_grid(samples: u32) -> (u32, u32) {
    let n = samples.max(1);
    let mut a = 1;
    let mut d = 1u32;
    while d.saturating_mul(d) <= n {
        if n.is_multiple_of(d) {
            a = d;
        }
        d += 1;
    }
    (a, n / a)
}

/// The camera as the sample grid sees it: a view-space point `(x, y, z)` lands at sample
/// column `cx + kx·x/z` and row `cy − ky·y/z`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenCamera {
    /// The eye.
    pub eye: Vec3,
    /// Unit right, up and forward vectors (view `x`, `y`, `z`).
    pub right: Vec3,
    /// See `right`.
    pub up: Vec3,
    /// See `right`.
    pub forward: Vec3,
    /// Sample column of the optical axis.
    pub cx: f32,
    /// Samples per unit of `x/z`.
    pub kx: f32,
    /// Sample row of the optical axis.
    pub cy: f32,
    /// Samples per unit of `y/z`.
    pub ky: f32,
    /// Samples across the grid.
    pub grid_w: u32,
    /// Samples down the grid.
    pub grid_h: u32,
}

impl ScreenCamera {
    /// The sample rectangle `[i0, i1, j0, j1]` (inclusive, clamped to the grid) that bounds
    /// the projection of a sphere, or `None` when it is wholly behind the eye or off screen.
    ///
    /// `x/z` over the sphere ranges over the same values as over its cross-section disk in the
    /// view `xz` plane, whose extremes are the two tangents from the eye: `tan(φ ± δ)` with
    /// `φ = atan2(x, z)` and `sin δ = r / |(x, z)|` (likewise for `y`). A sphere that reaches
    /// the eye's plane (`z − r ≤ 0`) may cover any part of the screen and gets the whole of it.
    pub fn sphere_rect(&self, center: Vec3, radius: f32) -> Option<[i32; 4]> {
        let rel: DVec3 = (center - self.eye).as_dvec3();
        let xv = rel.dot(self.right.as_dvec3());
        let yv = rel.dot(self.up.as_dvec3());
        let zv = rel.dot(self.forward.as_dvec3());
        let r = radius as f64;
        if zv + r <= 0.0 {
            return None;
        }
        let (gw, gh) = (self.grid_w as f64, self.grid_h as f64);
        let (mut x0, mut x1, mut y0, mut y1) = (0.0, gw, 0.0, gh);
        if zv - r > 0.0 {
            let (lo, hi) = tangent_ratios(xv, zv, r);
            x0 = self.cx as f64 + self.kx as f64 * lo;
            x1 = self.cx as f64 + self.kx as f64 * hi;
            let (lo, hi) = tangent_ratios(yv, zv, r);
            y0 = self.cy as f64 - self.ky as f64 * hi;
            y1 = self.cy as f64 - self.ky as f64 * lo;
        }
        // Samples whose centres (i + ½) lie in [x0, x1], widened by the margin.
        let i0 = ((x0 - 0.5 - RECT_MARGIN).ceil()).max(0.0);
        let i1 = ((x1 - 0.5 + RECT_MARGIN).floor()).min(gw - 1.0);
        let j0 = ((y0 - 0.5 - RECT_MARGIN).ceil()).max(0.0);
        let j1 = ((y1 - 0.5 + RECT_MARGIN).floor()).min(gh - 1.0);
        if !(i0 <= i1 && j0 <= j1) {
            return None;
        }
        Some([i0 as i32, i1 as i32, j0 as i32, j1 as i32])
    }
}

/// The range of `a/z` over the disk of radius `r` at `(a, z)`, for a disk wholly at `z > 0`.
fn tangent_ratios(a: f64, z: f64, r: f64) -> (f64, f64) {
    let phi = a.atan2(z);
    let delta = (r / (a * a + z * z).sqrt()).min(1.0).asin();
    ((phi - delta).tan(), (phi + delta).tan())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 1 → 1×1, 4 → 2×2, 8 → 2×4, 12 → 3×4, 7 (prime) → 1×7, 16 → 4×4, 0 → 1×1.
    #[test]
    fn grids() {
        let cases = [
            (1, 1, 1),
            (4, 2, 2),
            (8, 2, 4),
            (12, 3, 4),
            (7, 1, 7),
            (16, 4, 4),
            (0, 1, 1),
        ];
        for (n, a, b) in cases {
            assert_eq!(sample_grid(n), (a, b), "n = {n}");
        }
    }
}
