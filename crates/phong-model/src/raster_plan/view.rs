//! The camera side of the plan: the world-to-view matrix of an orthonormal frame and the near
//! and far view depths picked from the scene bounds.
//!
//! View space has `x` along the right vector `s`, `y` along the up vector `u` and `z` along the
//! forward vector `f`, so visible points have `z > 0`.

use glam::{Mat4, Vec3, Vec4};

/// Distance in front of the eye, as a fraction of the scene's depth, where the near plane goes
/// when the scene surrounds the eye (`1/z` depth keeps precision for a near plane this close).
pub const NEAR_FRACTION_OF_DEPTH: f32 = 1e-5;
/// The near plane sits this fraction in front of the nearest bound, so nothing is clipped.
pub const NEAR_MARGIN: f32 = 1e-3;
/// The smallest near distance ever used (scenes of zero extent).
pub const MIN_NEAR: f32 = 1e-6;

/// The eight corners of the box `(lo, hi)`: corner `k` takes `hi` on axis `a` where bit `a` of
/// `k` is set.
pub fn box_corners((lo, hi): (Vec3, Vec3)) -> [Vec3; 8] {
    std::array::from_fn(|k| {
        Vec3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        )
    })
}

/// World to view space for the frame `(s, u, f)` at `eye`: row `k` is axis `k` and minus its
/// dot product with the eye.
pub fn view_from_world(eye: Vec3, s: Vec3, u: Vec3, f: Vec3) -> Mat4 {
    Mat4::from_cols(
        Vec4::new(s.x, s.y, s.z, -s.dot(eye)),
        Vec4::new(u.x, u.y, u.z, -u.dot(eye)),
        Vec4::new(f.x, f.y, f.z, -f.dot(eye)),
        Vec4::W,
    )
    .transpose()
}

/// `(znear, zfar)` of a camera at `eye` looking along unit `forward`, for the bounds of the
/// bounded objects (`None`: there are none). View depth is linear, so over a box its extremes
/// are at corners. With the whole box in front of the eye the near plane goes just in front of
/// it and clips nothing; otherwise it goes a small fraction of the depth in front of the eye.
pub fn near_far(eye: Vec3, forward: Vec3, bounds: Option<(Vec3, Vec3)>) -> (f32, f32) {
    let Some(bounds) = bounds else {
        return (MIN_NEAR, 1.0);
    };
    let mut zmin = f32::INFINITY;
    let mut zmax = f32::NEG_INFINITY;
    for c in box_corners(bounds) {
        let z = (c - eye).dot(forward);
        zmin = zmin.min(z);
        zmax = zmax.max(z);
    }
    let zfar = zmax.max(MIN_NEAR);
    let znear = if zmin > 0.0 {
        zmin * (1.0 - NEAR_MARGIN)
    } else {
        zfar * NEAR_FRACTION_OF_DEPTH
    };
    (znear.max(MIN_NEAR), zfar)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit box from z = 2 to z = 3 straight ahead of an eye at the origin looking down +z:
    /// the far plane is the far face (3) and the near plane sits `NEAR_MARGIN` in front of the
    /// near face, 2·(1 − 1e-3).
    #[test]
    fn box_in_front_is_not_clipped() {
        let b = (Vec3::new(-0.5, -0.5, 2.0), Vec3::new(0.5, 0.5, 3.0));
        let (n, f) = near_far(Vec3::ZERO, Vec3::Z, Some(b));
        assert_eq!(f, 3.0);
        assert!((n - 2.0 * (1.0 - NEAR_MARGIN)).abs() < 1e-6, "{n}");
    }

    /// An eye inside the box (it reaches from z = −1 to z = 4): the near plane is a fraction
    /// `NEAR_FRACTION_OF_DEPTH` of the far depth 4.
    #[test]
    fn eye_inside_the_box_gets_a_close_near_plane() {
        let b = (Vec3::splat(-1.0), Vec3::splat(4.0));
        let (n, f) = near_far(Vec3::ZERO, Vec3::Z, Some(b));
        assert_eq!(f, 4.0);
        assert!((n - 4.0 * NEAR_FRACTION_OF_DEPTH).abs() < 1e-9, "{n}");
    }

    /// No bounded objects: the fixed `(MIN_NEAR, 1)`.
    #[test]
    fn no_bounds() {
        assert_eq!(near_far(Vec3::ZERO, Vec3::Z, None), (MIN_NEAR, 1.0));
    }

    /// The view matrix takes the eye to the origin and `eye + 2f` to (0, 0, 2).
    #[test]
    fn view_matrix_moves_the_eye_to_the_origin() {
        let (s, u, f) = (Vec3::X, Vec3::Y, Vec3::NEG_Z);
        let eye = Vec3::new(1.0, 2.0, 3.0);
        let m = view_from_world(eye, s, u, f);
        assert!(m.transform_point3(eye).length() < 1e-6);
        let p = m.transform_point3(eye + 2.0 * f);
        assert!((p - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-6, "{p}");
    }
}
