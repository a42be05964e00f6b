//! Clipping of the rare triangles that cross the near plane or leave the guard band, in clip
//! space (Sutherland–Hodgman against one plane at a time), so that every vertex the rasterizer
//! sees is in front of the eye and its fixed-point coordinates fit in the edge arithmetic.
//!
//! Every other triangle skips this file: the guard band is ±2¹⁹ samples around the screen, so
//! in practice only triangles passing close beside or behind the eye are clipped. Clip space
//! has `z = 1` everywhere (see [`crate::view`]), which gives the near plane its constant term.

use crate::raster::{ScreenVertex, OUT_GUARD, OUT_NEAR};
use glam::Vec4;

/// How far outside the sample grid (in samples) vertices may go unclipped. With 8 sub-sample
/// bits, coordinates stay below 2²⁸ and edge products below 2⁵⁷, well inside `i64`.
pub const GUARD_BAND: f32 = (1u32 << 19) as f32;

/// At most the triangle's 3 vertices plus one per clipping plane.
const MAX_POLYGON: usize = 3 + PLANES;
/// Near plane and four guard-band planes.
const PLANES: usize = 5;

/// The clipping planes: `dot(plane, clip) ≥ 0` is inside.
#[derive(Clone, Copy, Debug)]
pub struct ClipPlanes {
    planes: [Vec4; PLANES],
}

impl ClipPlanes {
    /// The planes: the near plane first, then the guard band's four.
    pub fn planes(&self) -> &[Vec4; PLANES] {
        &self.planes
    }

    /// The near plane `w ≥ znear` and the guard band around a `grid_w × grid_h` sample grid.
    pub fn new(znear: f32, grid_w: u32, grid_h: u32) -> ClipPlanes {
        let g = GUARD_BAND;
        ClipPlanes {
            planes: [
                Vec4::new(0.0, 0.0, -znear, 1.0),
                Vec4::new(1.0, 0.0, 0.0, g),
                Vec4::new(-1.0, 0.0, 0.0, grid_w as f32 + g),
                Vec4::new(0.0, 1.0, 0.0, g),
                Vec4::new(0.0, -1.0, 0.0, grid_h as f32 + g),
            ],
        }
    }

    /// Outcodes of a clip-space point (what [`ScreenVertex::outside`] holds). NaN counts as out.
    #[inline]
    pub fn outcode(&self, c: Vec4) -> u32 {
        let mut code = 0;
        if outside(self.planes[0].dot(c)) {
            code |= OUT_NEAR;
        }
        if self.planes[1..].iter().any(|p| outside(p.dot(c))) {
            code |= OUT_GUARD;
        }
        code
    }

    /// Clips triangle `tri` (clip space) and calls `emit` with each triangle of the fan of what
    /// is left, as screen vertices.
    pub fn clip(&self, tri: [Vec4; 3], emit: &mut impl FnMut([ScreenVertex; 3])) {
        let mut poly = [Vec4::ZERO; MAX_POLYGON];
        let mut next = [Vec4::ZERO; MAX_POLYGON];
        poly[..3].copy_from_slice(&tri);
        let mut n = 3;
        for plane in &self.planes {
            let mut m = 0;
            for k in 0..n {
                let a = poly[k];
                let b = poly[(k + 1) % n];
                let da = plane.dot(a);
                let db = plane.dot(b);
                if da >= 0.0 {
                    next[m] = a;
                    m += 1;
                }
                // The edge crosses the plane: keep the crossing point.
                if (da >= 0.0) != (db >= 0.0) {
                    let t = da / (da - db);
                    next[m] = a + (b - a) * t;
                    m += 1;
                }
            }
            n = m;
            if n < 3 {
                return;
            }
            poly[..n].copy_from_slice(&next[..n]);
        }
        let s: [ScreenVertex; MAX_POLYGON] = poly.map(to_screen);
        for k in 1..n - 1 {
            emit([s[0], s[k], s[k + 1]]);
        }
    }
}

/// Whether a plane distance puts a point outside (negative, or NaN).
#[inline]
fn outside(d: f32) -> bool {
    d.is_nan() || d < 0.0
}

/// A clipped clip-space point as a screen vertex (in front of the near plane by construction).
#[inline]
fn to_screen(c: Vec4) -> ScreenVertex {
    let inv_w = 1.0 / c.w;
    ScreenVertex::new(c.x * inv_w, c.y * inv_w, inv_w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A triangle with one vertex behind the eye keeps the quadrilateral in front of the near
    /// plane: two fan triangles, every vertex at `w ≥ znear`.
    #[test]
    fn near_clip_gives_quad() {
        let planes = ClipPlanes::new(0.5, 100, 100);
        // Clip space with z = 1; w is the view depth.
        let tri = [
            Vec4::new(50.0, 50.0, 1.0, 1.0),
            Vec4::new(60.0, 50.0, 1.0, 2.0),
            Vec4::new(50.0, 60.0, 1.0, -1.0),
        ];
        let mut out = Vec::new();
        planes.clip(tri, &mut |t| out.push(t));
        assert_eq!(out.len(), 2);
        for t in &out {
            for v in t {
                assert!(v.key <= 1.0 / 0.5 + 1e-5, "{v:?}");
                assert!(v.key > 0.0);
            }
        }
    }

    /// A triangle wholly behind the near plane leaves nothing.
    #[test]
    fn behind_is_dropped() {
        let planes = ClipPlanes::new(0.5, 100, 100);
        let tri = [
            Vec4::new(0.0, 0.0, 1.0, -1.0),
            Vec4::new(1.0, 0.0, 1.0, 0.2),
            Vec4::new(0.0, 1.0, 1.0, -3.0),
        ];
        let mut count = 0;
        planes.clip(tri, &mut |_| count += 1);
        assert_eq!(count, 0);
    }
}
