//! Shadow maps (stub, filled in below).

use crate::shade8::Geom8;
use crate::simd::{Lanes, V3};
use glam::Vec3;

/// The shadow maps of a scene.
#[derive(Clone, Debug, Default)]
pub struct ShadowMaps {}

impl ShadowMaps {
    /// Visibility of light `light` at `p`.
    pub fn visibility(&self, _light: usize, _p: Vec3, _n: Vec3, _l: Vec3) -> f32 {
        1.0
    }

    /// Visibility per lane.
    #[inline(always)]
    pub fn visibility_lanes<V: Lanes>(
        &self,
        _light: usize,
        _geom: &Geom8<V>,
        _n: &V3<V>,
        _l: &V3<V>,
        _mask: V::Mask,
    ) -> V {
        V::splat(1.0)
    }
}
