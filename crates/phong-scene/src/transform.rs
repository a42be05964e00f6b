//! The object transform of a mesh: `scale`, then `rotate` (degrees about the world x, then y,
//! then z axis), then `translate`, applied once at load so back ends see world space.
//!
//! ```toml
//! [[object]]
//! type = "mesh"
//! file = "bunny.obj"
//! translate = [0.0, 1.0, 0.0]
//! rotate = [0.0, 90.0, 0.0]   # degrees
//! scale = 2.0                 # or [x, y, z]
//! ```
//!
//! Normals go through the inverse transpose of the linear part and are renormalized. A scale
//! with a negative determinant mirrors the mesh, which turns counter-clockwise triangles
//! clockwise; two indices of each triangle are swapped so counter-clockwise stays the front.

use glam::{Mat3, Vec3};
use phong_model::Mesh;

/// Scale, rotation and translation of one object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ObjectTransform {
    /// Per-axis scale, applied first; no component may be zero.
    pub scale: Vec3,
    /// Degrees about x, then y, then z (world axes).
    pub rotate_degrees: Vec3,
    /// Applied last.
    pub translate: Vec3,
}

impl Default for ObjectTransform {
    fn default() -> Self {
        ObjectTransform {
            scale: Vec3::ONE,
            rotate_degrees: Vec3::ZERO,
            translate: Vec3::ZERO,
        }
    }
}

impl ObjectTransform {
    /// The linear part `R_z · R_y · R_x · S` (rightmost first).
    pub fn linear(&self) -> Mat3 {
        let r = self.rotate_degrees;
        Mat3::from_rotation_z(r.z.to_radians())
            * Mat3::from_rotation_y(r.y.to_radians())
            * Mat3::from_rotation_x(r.x.to_radians())
            * Mat3::from_diagonal(self.scale)
    }

    /// Whether this is the identity (so a load can skip the work).
    pub fn is_identity(&self) -> bool {
        *self == ObjectTransform::default()
    }

    /// `world_from_object` applied to a point (what [`ObjectTransform::apply`] does to each
    /// position).
    #[cfg(test)]
    pub fn point(&self, p: Vec3) -> Vec3 {
        self.linear() * p + self.translate
    }

    /// Transforms a mesh in place: positions, normals (inverse transpose, renormalized) and,
    /// for a mirroring scale, the winding.
    pub fn apply(&self, mesh: &mut Mesh) {
        if self.is_identity() {
            return;
        }
        let linear = self.linear();
        for p in &mut mesh.positions {
            *p = linear * *p + self.translate;
        }
        let normal_matrix = linear.inverse().transpose();
        for n in &mut mesh.normals {
            // Unit in, non-zero out (the matrix is invertible), so the result is unit again.
            *n = (normal_matrix * *n).normalize_or(*n);
        }
        // Tangents follow the surface (the plain matrix); a mirror flips the handedness.
        let flip = if linear.determinant() < 0.0 {
            -1.0
        } else {
            1.0
        };
        for t in &mut mesh.tangents {
            let xyz = (linear * t.truncate()).normalize_or(t.truncate());
            *t = xyz.extend(t.w * flip);
        }
        if linear.determinant() < 0.0 {
            for t in &mut mesh.triangles {
                t.swap(1, 2);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one_triangle() -> Mesh {
        Mesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            normals: vec![Vec3::Z; 3],
            triangles: vec![[0, 1, 2]],
            triangle_materials: vec![0],
            ..Mesh::default()
        }
    }

    /// Scale first, then rotate, then translate: (1,0,0) scaled by 2 is (2,0,0), turned 90°
    /// about z is (0,2,0), moved by (1,0,0) is (1,2,0).
    #[test]
    fn order_is_scale_rotate_translate() {
        let t = ObjectTransform {
            scale: Vec3::splat(2.0),
            rotate_degrees: Vec3::new(0.0, 0.0, 90.0),
            translate: Vec3::X,
        };
        assert!((t.point(Vec3::X) - Vec3::new(1.0, 2.0, 0.0)).length() < 1e-5);
    }

    /// Rotations compose x first: (0,1,0) turned 90° about x is (0,0,1), then 90° about y is
    /// (1,0,0). Turning about y first would leave (0,1,0) alone and end at (0,0,1).
    #[test]
    fn x_then_y() {
        let t = ObjectTransform {
            rotate_degrees: Vec3::new(90.0, 90.0, 0.0),
            ..ObjectTransform::default()
        };
        assert!((t.point(Vec3::Y) - Vec3::X).length() < 1e-5);
    }

    /// A non-uniform scale: the normal of the plane x + y = 1 is (1,1,0)/√2; scaling x by 2
    /// makes the plane x/2 + y = 1 with normal (1/2, 1, 0) normalized, which the inverse
    /// transpose gives and the plain matrix would not.
    #[test]
    fn normals_use_the_inverse_transpose() {
        let mut m = one_triangle();
        m.normals = vec![Vec3::new(1.0, 1.0, 0.0).normalize(); 3];
        ObjectTransform {
            scale: Vec3::new(2.0, 1.0, 1.0),
            ..ObjectTransform::default()
        }
        .apply(&mut m);
        let want = Vec3::new(0.5, 1.0, 0.0).normalize();
        assert!((m.normals[0] - want).length() < 1e-5, "{}", m.normals[0]);
    }

    /// Mirroring in x flips the winding back: the face normal stays +z after the swap
    /// (without it, (b−a)×(c−a) would point along −z).
    #[test]
    fn mirror_keeps_the_front() {
        let mut m = one_triangle();
        ObjectTransform {
            scale: Vec3::new(-1.0, 1.0, 1.0),
            ..ObjectTransform::default()
        }
        .apply(&mut m);
        assert_eq!(m.triangles[0], [0, 2, 1]);
        assert!((m.face_normal(0) - Vec3::Z).length() < 1e-6);
    }
}
