//! AVX2 lanes ([`Avx8`]) and the `#[target_feature]` entry points that compile the generic
//! traversal loops for them.
//!
//! The traversal code is generic over [`Lanes8`] and marked `#[inline(always)]`; instantiated
//! inside a function with `#[target_feature(enable = "avx2")]` it is compiled with those
//! instructions. The entry points are only called after `is_x86_feature_detected!` said yes
//! (see [`crate::accel::SimdLevel`]): that is the safety contract of every `unsafe` here.

use crate::accel::Accel;
use crate::lanes::{Lanes8, Real, F8, U8};
use crate::packet::RayPacket;
use crate::ray::{Hit, Ray};
use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Sub};

/// Eight `f32` lanes in a `ymm` register.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Avx8(__m256);

/// The mask of [`Avx8`]: all ones or all zeros per lane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AvxMask(__m256);

// SAFETY (for every `unsafe` block below): these types are only constructed inside functions
// compiled with `avx2` and entered after runtime detection, so the instructions exist.

impl BitAnd for AvxMask {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        AvxMask(unsafe { _mm256_and_ps(self.0, o.0) })
    }
}

impl BitOr for AvxMask {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        AvxMask(unsafe { _mm256_or_ps(self.0, o.0) })
    }
}

macro_rules! avx_binop {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl $tr for Avx8 {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                Avx8(unsafe { $intr(self.0, o.0) })
            }
        }
    };
}
avx_binop!(Add, add, _mm256_add_ps);
avx_binop!(Sub, sub, _mm256_sub_ps);
avx_binop!(Mul, mul, _mm256_mul_ps);
avx_binop!(Div, div, _mm256_div_ps);

impl Neg for Avx8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        // Flip the sign bit, exactly as scalar `-x` does (also for 0 and NaN).
        Avx8(unsafe { _mm256_xor_ps(self.0, _mm256_set1_ps(-0.0)) })
    }
}

impl Real for Avx8 {
    type Mask = AvxMask;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        Avx8(unsafe { _mm256_set1_ps(x) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Avx8(unsafe { _mm256_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        // `vminps a, b` is `a < b ? a : b`, the rule of `Real::min`.
        Avx8(unsafe { _mm256_min_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Avx8(unsafe { _mm256_max_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        unsafe {
            let m = _mm256_set1_ps(-0.0);
            Avx8(_mm256_or_ps(
                _mm256_andnot_ps(m, self.0),
                _mm256_and_ps(m, sign.0),
            ))
        }
    }
    #[inline(always)]
    fn lt(self, o: Self) -> AvxMask {
        AvxMask(unsafe { _mm256_cmp_ps::<_CMP_LT_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn le(self, o: Self) -> AvxMask {
        AvxMask(unsafe { _mm256_cmp_ps::<_CMP_LE_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn gt(self, o: Self) -> AvxMask {
        AvxMask(unsafe { _mm256_cmp_ps::<_CMP_GT_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn ge(self, o: Self) -> AvxMask {
        AvxMask(unsafe { _mm256_cmp_ps::<_CMP_GE_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn eq(self, o: Self) -> AvxMask {
        AvxMask(unsafe { _mm256_cmp_ps::<_CMP_EQ_OQ>(self.0, o.0) })
    }
    #[inline(always)]
    fn select(m: AvxMask, a: Self, b: Self) -> Self {
        Avx8(unsafe { _mm256_blendv_ps(b.0, a.0, m.0) })
    }
}

impl Lanes8 for Avx8 {
    #[inline(always)]
    fn load(a: &F8) -> Self {
        // `F8` is 32-byte aligned.
        Avx8(unsafe { _mm256_load_ps(a.0.as_ptr()) })
    }
    #[inline(always)]
    fn store(self, a: &mut F8) {
        unsafe { _mm256_store_ps(a.0.as_mut_ptr(), self.0) }
    }
    #[inline(always)]
    fn load_bits(a: &U8) -> Self {
        Avx8(unsafe { _mm256_load_ps(a.0.as_ptr().cast::<f32>()) })
    }
    #[inline(always)]
    fn store_bits(self, a: &mut U8) {
        unsafe { _mm256_store_ps(a.0.as_mut_ptr().cast::<f32>(), self.0) }
    }
    #[inline(always)]
    fn splat_bits(x: u32) -> Self {
        Avx8(unsafe { _mm256_castsi256_ps(_mm256_set1_epi32(x as i32)) })
    }
    #[inline(always)]
    fn lt_bits(self, o: Self) -> AvxMask {
        unsafe {
            let a = _mm256_castps_si256(self.0);
            let b = _mm256_castps_si256(o.0);
            AvxMask(_mm256_castsi256_ps(_mm256_cmpgt_epi32(b, a)))
        }
    }
    #[inline(always)]
    fn bits(m: AvxMask) -> u32 {
        unsafe { _mm256_movemask_ps(m.0) as u32 }
    }
    #[inline(always)]
    fn mask_from_bits(bits: u32) -> AvxMask {
        unsafe {
            let lane = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
            let b = _mm256_and_si256(_mm256_set1_epi32(bits as i32), lane);
            AvxMask(_mm256_castsi256_ps(_mm256_cmpeq_epi32(b, lane)))
        }
    }
}

/// Closest hit of one ray, AVX2 node tests.
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn intersect(accel: &Accel, ray: &Ray) -> Option<Hit> {
    crate::traverse::closest::<Avx8>(accel, ray)
}

/// Any hit of one ray, AVX2 node tests.
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn occluded(accel: &Accel, ray: &Ray) -> bool {
    crate::traverse::any::<Avx8>(accel, ray)
}

/// Closest hits of a packet, AVX2 lanes.
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn intersect_packet(accel: &Accel, packet: &mut RayPacket) {
    crate::packet_walk::closest::<Avx8>(accel, packet)
}

/// Occlusion of a packet, AVX2 lanes; returns the occluded rays as bits.
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn occluded_packet(accel: &Accel, packet: &RayPacket) -> crate::packet::Mask {
    crate::packet_walk::any::<Avx8>(accel, packet)
}

/// A block's shadow rays, built and cast with AVX2 lanes.
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn block_visibility(
    accel: &Accel,
    lights: &[phong_model::Light],
    hits: &crate::shadow::HitLanes,
    packet: &mut RayPacket,
) -> crate::shadow::Visibility {
    crate::shadow::block_visibility::<Avx8>(accel, lights, hits, packet)
}

/// A block's primary rays, computed with AVX2 lanes.
///
/// # Safety
/// The CPU must support AVX2.
#[target_feature(enable = "avx2")]
pub(crate) unsafe fn primary_packet(
    cam: &phong_model::camera::CameraRays,
    strata: &crate::sampling::Strata,
    block: &crate::block::Block,
    sample: u32,
    packet: &mut RayPacket,
) {
    crate::block::primary_packet::<Avx8>(cam, strata, block, sample, packet)
}
