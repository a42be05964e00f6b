//! Rays, hits, and the self-intersection offset every secondary and shadow ray starts with.

use glam::Vec3;

/// The id a [`Hit`] carries when nothing was hit. Below 2³¹ so that ids compare as signed
/// 32-bit lanes, and above every real primitive id.
pub const NO_HIT: u32 = i32::MAX as u32;

/// The scale of the ray-origin offset: `eps = 1e-4 · max(1, max_abs_component(p))`.
pub const OFFSET_SCALE: f32 = 1e-4;

/// The smallest direction component whose reciprocal is taken as is; smaller ones are replaced
/// by this magnitude (keeping the sign) so that box slabs never compute `0 · ∞`.
pub(crate) const MIN_DIR_COMPONENT: f32 = 1e-30;

/// A ray `origin + t·dir` for `t` in the open interval `(tmin, tmax)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: Vec3,
    /// Its direction (unit length for every ray the tracer casts; the queries do not require it).
    pub dir: Vec3,
    /// Hits at `t ≤ tmin` are ignored.
    pub tmin: f32,
    /// Hits at `t ≥ tmax` are ignored (`f32::INFINITY` for an unbounded ray).
    pub tmax: f32,
}

impl Ray {
    /// An unbounded ray from `origin` along `dir` (`tmin = 0`, `tmax = ∞`).
    pub fn new(origin: Vec3, dir: Vec3) -> Self {
        Ray {
            origin,
            dir,
            tmin: 0.0,
            tmax: f32::INFINITY,
        }
    }

    /// A segment from `origin` along `dir`, ending at `t = tmax`.
    pub fn segment(origin: Vec3, dir: Vec3, tmax: f32) -> Self {
        Ray {
            origin,
            dir,
            tmin: 0.0,
            tmax,
        }
    }

    /// The point at parameter `t`, computed as `origin + t·dir` per component (unfused).
    #[inline]
    pub fn at(&self, t: f32) -> Vec3 {
        Vec3::new(
            self.origin.x + t * self.dir.x,
            self.origin.y + t * self.dir.y,
            self.origin.z + t * self.dir.z,
        )
    }
}

/// The closest hit of a ray: its parameter, the primitive and the barycentric coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// The ray parameter of the hit.
    pub t: f32,
    /// The primitive: triangles first (meshes in scene order), then spheres, then planes.
    pub prim: u32,
    /// Barycentric weight of a triangle's second vertex (0 for spheres and planes).
    pub u: f32,
    /// Barycentric weight of a triangle's third vertex (0 for spheres and planes).
    pub v: f32,
}

impl Hit {
    /// Whether `(t, prim)` comes before `(best_t, best_prim)`: the closer hit wins, and of two at
    /// exactly the same distance the lower id, so the answer never depends on traversal order.
    #[inline(always)]
    pub fn closer(t: f32, prim: u32, best_t: f32, best_prim: u32) -> bool {
        t < best_t || (t == best_t && prim < best_prim)
    }
}

/// The ray-origin offset at point `p`: `1e-4 · max(1, max_abs_component(p))`, so it grows with
/// the coordinates where `f32` spacing grows.
#[inline]
pub fn offset_epsilon(p: Vec3) -> f32 {
    OFFSET_SCALE * p.abs().max_element().max(1.0)
}

/// `1 / x`, with `|x|` raised to [`MIN_DIR_COMPONENT`] first (keeping the sign, `+` for zero).
#[inline(always)]
pub(crate) fn safe_recip(x: f32) -> f32 {
    if x.abs() < MIN_DIR_COMPONENT {
        1.0 / MIN_DIR_COMPONENT.copysign(x)
    } else {
        1.0 / x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Below 1 the offset is the constant 1e-4; beyond, it scales with the largest coordinate:
    /// p = (−300, 2, 5) → 1e-4 · 300 = 0.03.
    #[test]
    fn offset_scales_with_coordinates() {
        assert_eq!(offset_epsilon(Vec3::new(0.5, -0.25, 0.0)), 1e-4);
        assert!((offset_epsilon(Vec3::new(-300.0, 2.0, 5.0)) - 0.03).abs() < 1e-9);
    }

    /// Equal distances are decided by the id, so either traversal order gives the same hit.
    #[test]
    fn ties_go_to_the_lower_id() {
        assert!(Hit::closer(1.0, 3, 1.0, 7));
        assert!(!Hit::closer(1.0, 7, 1.0, 3));
        assert!(Hit::closer(0.5, 9, 1.0, 3));
    }

    /// A zero direction component has a huge finite reciprocal instead of ±∞.
    #[test]
    fn reciprocal_is_finite() {
        let (pos, neg) = (safe_recip(0.0), safe_recip(-0.0));
        assert!(pos.is_finite() && pos > 1e29, "{pos}");
        assert!(neg.is_finite() && neg < -1e29, "{neg}");
        assert_eq!(safe_recip(4.0), 0.25);
    }
}
