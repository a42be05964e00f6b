//! Tangent-space normal maps (glTF's `normalTexture`, OBJ's `bump`/`norm`): the map, and the one
//! normative [`perturb_normal`] every back end applies to the interpolated normal.
//!
//! A texel `s ∈ [0,1]³` encodes the tangent-space normal `t = 2s − 1`, scaled in x and y by the
//! map's `scale` (glTF `normalTexture.scale`, OBJ `-bm`); the shading normal is then
//! `normalize(t.x·T + t.y·B + t.z·N)` with `T` the tangent made orthogonal to `N`
//! (Gram–Schmidt) and `B = w·(N × T)`, `w = ±1` the handedness stored in the tangent's fourth
//! component. This is the glTF 2.0 specification's formula (and MikkTSpace's convention).

use crate::Texture;
use glam::{Vec3, Vec4};
use std::sync::Arc;

/// The default `scale` of a normal map: the texel as stored.
pub const DEFAULT_NORMAL_SCALE: f32 = 1.0;

/// A tangent-space normal map on a material.
#[derive(Clone, Debug, PartialEq)]
pub struct NormalMap {
    /// The map, linear (not sRGB-decoded): texel `s` encodes the normal `2s − 1`.
    pub texture: Arc<Texture>,
    /// Scales the tangent-space x and y (default 1).
    pub scale: f32,
}

impl NormalMap {
    /// The shading normal at texture coordinate `uv` for the interpolated unit normal `n` and
    /// tangent `tangent` (xyz, handedness in w): [`perturb_normal`] of the map's texel.
    #[inline]
    pub fn apply(&self, n: Vec3, tangent: Vec4, uv: glam::Vec2) -> Vec3 {
        perturb_normal(n, tangent, self.texture.sample(uv), self.scale)
    }
}

/// The normal-mapped shading normal (see the module documentation).
///
/// `n` is the unit interpolated normal, `tangent.xyz` the interpolated tangent (any length),
/// `tangent.w` its handedness (its sign is used; 0 counts as +1), `sample` the texel in [0,1]³.
/// Where the tangent is parallel to `n` or not finite, or the result would be zero or not
/// finite, `n` is returned unchanged: a broken tangent frame must not make a NaN.
#[inline]
pub fn perturb_normal(n: Vec3, tangent: Vec4, sample: Vec3, scale: f32) -> Vec3 {
    let t = tangent.truncate();
    // Gram–Schmidt: the part of the tangent orthogonal to n.
    let Some(t) = (t - n * n.dot(t)).try_normalize() else {
        return n;
    };
    let handedness = if tangent.w < 0.0 { -1.0 } else { 1.0 };
    let b = n.cross(t) * handedness;
    let m = sample * 2.0 - Vec3::ONE;
    let m = Vec3::new(m.x * scale, m.y * scale, m.z);
    (t * m.x + b * m.y + n * m.z).try_normalize().unwrap_or(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flat texel (0.5, 0.5, 1) encodes (0, 0, 1): the normal comes back unchanged.
    #[test]
    fn flat_texel_keeps_the_normal() {
        let got = perturb_normal(
            Vec3::Z,
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            Vec3::new(0.5, 0.5, 1.0),
            1.0,
        );
        assert!((got - Vec3::Z).length() < 1e-6, "{got}");
    }

    /// Texel (1, 0.5, 0.5) encodes (1, 0, 0): the normal becomes the tangent.
    #[test]
    fn full_x_texel_gives_the_tangent() {
        let got = perturb_normal(
            Vec3::Z,
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            Vec3::new(1.0, 0.5, 0.5),
            1.0,
        );
        assert!((got - Vec3::X).length() < 1e-6, "{got}");
    }

    /// Texel (0.5, 1, 0.5) encodes (0, 1, 0), the bitangent B = w·(N × T): with N = z, T = x
    /// that is +y for w = 1 and −y for w = −1.
    #[test]
    fn handedness_flips_the_bitangent() {
        let s = Vec3::new(0.5, 1.0, 0.5);
        let plus = perturb_normal(Vec3::Z, Vec4::new(1.0, 0.0, 0.0, 1.0), s, 1.0);
        let minus = perturb_normal(Vec3::Z, Vec4::new(1.0, 0.0, 0.0, -1.0), s, 1.0);
        assert!((plus - Vec3::Y).length() < 1e-6, "{plus}");
        assert!((minus + Vec3::Y).length() < 1e-6, "{minus}");
    }

    /// Scale 0.5 on texel (1, 0.5, 1) → (0.5·1, 0, 1) normalized = (1, 0, 2)/√5.
    #[test]
    fn scale_multiplies_x_and_y() {
        let got = perturb_normal(
            Vec3::Z,
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            Vec3::new(1.0, 0.5, 1.0),
            0.5,
        );
        let want = Vec3::new(1.0, 0.0, 2.0) / 5f32.sqrt();
        assert!((got - want).length() < 1e-6, "{got}");
    }

    /// A tangent with a component along n is made orthogonal first: T = (1, 0, 1) with
    /// N = z becomes x, so texel (1, 0.5, 0.5) still gives x.
    #[test]
    fn tangent_is_orthogonalized() {
        let got = perturb_normal(
            Vec3::Z,
            Vec4::new(1.0, 0.0, 1.0, 1.0),
            Vec3::new(1.0, 0.5, 0.5),
            1.0,
        );
        assert!((got - Vec3::X).length() < 1e-6, "{got}");
    }

    /// A tangent parallel to the normal has no frame: the normal is kept, never NaN.
    #[test]
    fn degenerate_tangent_keeps_the_normal() {
        let got = perturb_normal(
            Vec3::Z,
            Vec4::new(0.0, 0.0, 2.0, 1.0),
            Vec3::new(1.0, 0.5, 0.5),
            1.0,
        );
        assert_eq!(got, Vec3::Z);
    }
}
