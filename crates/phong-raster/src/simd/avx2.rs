//! The AVX2+FMA [`Lanes`]: two `__m256` registers, sixteen lanes. Every operation is issued
//! on both halves, so the two halves' dependency chains interleave: the light loop's long chains
//! (square roots, reciprocals, the power's polynomials) of one half run while the other's wait.
//!
//! # Safety
//! Every method executes AVX, AVX2 or FMA instructions. A value of [`Avx`] is only ever made
//! inside code reached through an `#[target_feature(enable = "avx2,fma")]` function that is
//! called after `is_x86_feature_detected!` confirmed both features: the type is private to the
//! crate, and it is instantiated only in `shading::shade_tile_avx2` and
//! `shade8::shade_points_avx2`, each called only right after a detection. The methods are
//! `#[inline(always)]` so that, inlined there, the intrinsics compile to single instructions.

use super::{LaneMask, Lanes, LANES};
use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Lanes per register.
const HALF: usize = LANES / 2;

/// Sixteen lanes in two `ymm` registers (lanes 0–7, 8–15).
#[derive(Clone, Copy, Debug)]
pub struct Avx(__m256, __m256);

/// A lane mask in two `ymm` registers (all bits set for true).
#[derive(Clone, Copy, Debug)]
pub struct AvxMask(__m256, __m256);

/// Mantissa bits of an `f32`.
const MANTISSA_MASK: i32 = 0x007f_ffff;
/// The exponent bits of 1.0.
const ONE_BITS: i32 = 0x3f80_0000;
/// The exponent bias of `f32`.
const EXPONENT_BIAS: i32 = 127;
/// Bits of the mantissa field.
const MANTISSA_BITS: i32 = 23;

/// The function `op` (a path, not a closure: see `shade8::Visibility` on closures compiled
/// without the caller's features) on both halves of `a` (and `b`).
macro_rules! both {
    ($ty:ident, $op:expr, $a:expr) => {{
        let (a0, a1) = ($a.0, $a.1);
        $ty(($op)(a0), ($op)(a1))
    }};
    ($ty:ident, $op:expr, $a:expr, $b:expr) => {{
        let (a0, a1, b0, b1) = ($a.0, $a.1, $b.0, $b.1);
        $ty(($op)(a0, b0), ($op)(a1, b1))
    }};
}

macro_rules! binary {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl $tr for Avx {
            type Output = Avx;
            #[inline(always)]
            fn $f(self, o: Avx) -> Avx {
                // SAFETY: see the module documentation.
                unsafe { Avx($intr(self.0, o.0), $intr(self.1, o.1)) }
            }
        }
    };
}
binary!(Add, add, _mm256_add_ps);
binary!(Sub, sub, _mm256_sub_ps);
binary!(Mul, mul, _mm256_mul_ps);
binary!(Div, div, _mm256_div_ps);

impl Neg for Avx {
    type Output = Avx;
    #[inline(always)]
    fn neg(self) -> Avx {
        // SAFETY: see the module documentation. Flipping the sign bit is exact negation.
        unsafe {
            let s = _mm256_set1_ps(-0.0);
            Avx(_mm256_xor_ps(self.0, s), _mm256_xor_ps(self.1, s))
        }
    }
}

impl BitAnd for AvxMask {
    type Output = AvxMask;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { AvxMask(_mm256_and_ps(self.0, o.0), _mm256_and_ps(self.1, o.1)) }
    }
}

impl BitOr for AvxMask {
    type Output = AvxMask;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { AvxMask(_mm256_or_ps(self.0, o.0), _mm256_or_ps(self.1, o.1)) }
    }
}

impl Not for AvxMask {
    type Output = AvxMask;
    #[inline(always)]
    fn not(self) -> Self {
        // SAFETY: see the module documentation.
        unsafe {
            let ones = _mm256_castsi256_ps(_mm256_set1_epi32(-1));
            AvxMask(_mm256_xor_ps(self.0, ones), _mm256_xor_ps(self.1, ones))
        }
    }
}

impl LaneMask for AvxMask {
    #[inline(always)]
    fn any(self) -> bool {
        // SAFETY: see the module documentation.
        unsafe { _mm256_movemask_ps(_mm256_or_ps(self.0, self.1)) != 0 }
    }
    #[inline(always)]
    fn from_bools(b: [bool; LANES]) -> Self {
        let m = b.map(|x| if x { -1i32 } else { 0 });
        // SAFETY: see the module documentation; the array is 64 bytes, read unaligned.
        unsafe {
            let p = m.as_ptr();
            AvxMask(
                _mm256_castsi256_ps(_mm256_loadu_si256(p.cast())),
                _mm256_castsi256_ps(_mm256_loadu_si256(p.add(HALF).cast())),
            )
        }
    }
    #[inline(always)]
    fn to_bools(self) -> [bool; LANES] {
        // SAFETY: see the module documentation.
        let bits = unsafe { _mm256_movemask_ps(self.0) | (_mm256_movemask_ps(self.1) << HALF) };
        std::array::from_fn(|i| bits & (1 << i) != 0)
    }
}

/// The lanes truncated to `i32` and clamped into `[zero, top]` (NaN and lanes beyond `i32`
/// truncate to `i32::MIN`, which the `max` turns into 0).
///
/// # Safety
/// AVX2 must be available.
#[inline(always)]
unsafe fn clamp_index(x: __m256, zero: __m256i, top: __m256i) -> __m256i {
    // SAFETY: the caller's contract.
    unsafe { _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(x), zero), top) }
}

/// Eight `i32` lanes (non-negative) as an array.
///
/// # Safety
/// AVX must be available.
#[inline(always)]
unsafe fn lanes_u32(v: __m256i) -> [u32; 8] {
    let mut k = [0u32; 8];
    // SAFETY: `k` holds eight u32; AVX is available (the caller's contract).
    unsafe { _mm256_storeu_si256(k.as_mut_ptr().cast(), v) };
    k
}

/// `t[i]` for the eight indices `i`: eight scalar loads.
///
/// # Safety
/// AVX2 must be available, and `t` readable at every `i`.
#[inline(always)]
unsafe fn read8(t: *const f32, i: __m256i) -> __m256 {
    // SAFETY: the caller's contract.
    unsafe {
        let k = lanes_u32(i);
        let at = |l: usize| *t.add(k[l] as usize);
        _mm256_setr_ps(at(0), at(1), at(2), at(3), at(4), at(5), at(6), at(7))
    }
}

/// `(t[i], t[i + 1])` for the eight indices `i`: one 8-byte load each.
///
/// # Safety
/// AVX2 must be available, and `t` readable at every `i` and `i + 1`.
#[inline(always)]
unsafe fn read_pairs8(t: *const f32, i: __m256i) -> (__m256, __m256) {
    // SAFETY: the caller's contract.
    unsafe {
        let k = lanes_u32(i);
        let pair = |l: usize| t.add(k[l] as usize).cast::<i64>().read_unaligned();
        // Lanes 0–3's pairs, then 4–7's: (a0 b0 a1 b1 a2 b2 a3 b3), (a4 b4 …).
        let q0 = _mm256_castsi256_ps(_mm256_setr_epi64x(pair(0), pair(1), pair(2), pair(3)));
        let q1 = _mm256_castsi256_ps(_mm256_setr_epi64x(pair(4), pair(5), pair(6), pair(7)));
        // The shuffles pick within 128-bit halves, (a0 a1 a4 a5 | a2 a3 a6 a7): the 64-bit
        // permutation (0 2 1 3) puts them in order.
        let a = _mm256_shuffle_ps::<0x88>(q0, q1);
        let b = _mm256_shuffle_ps::<0xDD>(q0, q1);
        (
            _mm256_castpd_ps(_mm256_permute4x64_pd::<0xD8>(_mm256_castps_pd(a))),
            _mm256_castpd_ps(_mm256_permute4x64_pd::<0xD8>(_mm256_castps_pd(b))),
        )
    }
}

impl Lanes for Avx {
    type Mask = AvxMask;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        // SAFETY: see the module documentation.
        unsafe {
            let v = _mm256_set1_ps(x);
            Avx(v, v)
        }
    }
    #[inline(always)]
    fn load(a: &[f32; LANES]) -> Self {
        // SAFETY: see the module documentation; `a` is 16 floats, read unaligned.
        unsafe {
            Avx(
                _mm256_loadu_ps(a.as_ptr()),
                _mm256_loadu_ps(a.as_ptr().add(HALF)),
            )
        }
    }
    #[inline(always)]
    fn to_array(self) -> [f32; LANES] {
        let mut a = [0.0; LANES];
        // SAFETY: see the module documentation; `a` has room for 16 floats.
        unsafe {
            _mm256_storeu_ps(a.as_mut_ptr(), self.0);
            _mm256_storeu_ps(a.as_mut_ptr().add(HALF), self.1);
        }
        a
    }
    #[inline(always)]
    fn from_fn(f: impl Fn(usize) -> f32) -> Self {
        // SAFETY: see the module documentation.
        unsafe {
            Avx(
                _mm256_setr_ps(f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7)),
                _mm256_setr_ps(f(8), f(9), f(10), f(11), f(12), f(13), f(14), f(15)),
            )
        }
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        // SAFETY: see the module documentation.
        unsafe {
            Avx(
                _mm256_fmadd_ps(self.0, b.0, c.0),
                _mm256_fmadd_ps(self.1, b.1, c.1),
            )
        }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { both!(Avx, _mm256_sqrt_ps, self) }
    }
    #[inline(always)]
    fn rsqrt(self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { both!(Avx, rsqrt8, self) }
    }
    #[inline(always)]
    fn recip(self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { both!(Avx, recip8, self) }
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // SAFETY: see the module documentation. `maxps` returns its second operand when
        // either is NaN: exactly `if a > b { a } else { b }`.
        unsafe { both!(Avx, _mm256_max_ps, self, o) }
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { both!(Avx, _mm256_min_ps, self, o) }
    }
    #[inline(always)]
    fn lt(self, o: Self) -> AvxMask {
        // SAFETY: see the module documentation.
        unsafe { both!(AvxMask, _mm256_cmp_ps::<_CMP_LT_OQ>, self, o) }
    }
    #[inline(always)]
    fn gt(self, o: Self) -> AvxMask {
        // SAFETY: see the module documentation.
        unsafe { both!(AvxMask, _mm256_cmp_ps::<_CMP_GT_OQ>, self, o) }
    }
    #[inline(always)]
    fn eq(self, o: Self) -> AvxMask {
        // SAFETY: see the module documentation.
        unsafe { both!(AvxMask, _mm256_cmp_ps::<_CMP_EQ_OQ>, self, o) }
    }
    #[inline(always)]
    fn select(m: AvxMask, a: Self, b: Self) -> Self {
        // SAFETY: see the module documentation. `blendv` takes the second source where the
        // mask's sign bit is set.
        unsafe {
            Avx(
                _mm256_blendv_ps(b.0, a.0, m.0),
                _mm256_blendv_ps(b.1, a.1, m.1),
            )
        }
    }
    #[inline(always)]
    fn round(self) -> Self {
        // SAFETY: see the module documentation.
        unsafe {
            both!(
                Avx,
                _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>,
                self
            )
        }
    }
    #[inline(always)]
    fn floor(self) -> Self {
        // SAFETY: see the module documentation.
        unsafe {
            both!(
                Avx,
                _mm256_round_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>,
                self
            )
        }
    }
    #[inline(always)]
    fn split_exponent(self) -> (Self, Self) {
        // SAFETY: see the module documentation.
        unsafe {
            let (e0, m0) = split_exponent8(self.0);
            let (e1, m1) = split_exponent8(self.1);
            (Avx(e0, e1), Avx(m0, m1))
        }
    }
    #[inline(always)]
    fn scale_pow2(self, n: Self) -> Self {
        // SAFETY: see the module documentation.
        unsafe { both!(Avx, scale_pow2_8, self, n) }
    }
    #[inline(always)]
    fn transpose10(rows: &[&[u32; 10]; LANES]) -> [Self; 10] {
        // SAFETY: see the module documentation; each row is ten readable words.
        unsafe {
            let lo = transpose10_8(rows[..HALF].try_into().expect("eight rows"));
            let hi = transpose10_8(rows[HALF..].try_into().expect("eight rows"));
            std::array::from_fn(|k| Avx(lo[k], hi[k]))
        }
    }
    #[inline(always)]
    fn bits_eq(self, mask: u32, value: u32) -> Self::Mask {
        // SAFETY: see the module documentation.
        unsafe {
            let (m, v) = (
                _mm256_set1_epi32(mask as i32),
                _mm256_set1_epi32(value as i32),
            );
            let eq = |x: __m256| {
                _mm256_castsi256_ps(_mm256_cmpeq_epi32(
                    _mm256_and_si256(_mm256_castps_si256(x), m),
                    v,
                ))
            };
            AvxMask(eq(self.0), eq(self.1))
        }
    }
    #[inline(always)]
    fn gather(self, table: &[f32]) -> Self {
        let Some(last) = super::gather_last(table) else {
            return Avx::splat(0.0);
        };
        // SAFETY: see the module documentation. Every index is clamped into `0..=last`
        // (truncation gives `i32::MIN` for NaN and lanes beyond `i32`, which the `max` turns
        // into 0), so every read is inside `table`.
        unsafe {
            let (zero, top) = (_mm256_setzero_si256(), _mm256_set1_epi32(last as i32));
            // Eight scalar loads, not `vgatherdps`: Zen 1 runs a gather as dozens of
            // micro-ops (a shadowed spheres_k8 shading pass took 14 % more perf samples with
            // it, against the unchanged camera `draw8`).
            let t = table.as_ptr();
            Avx(
                read8(t, clamp_index(self.0, zero, top)),
                read8(t, clamp_index(self.1, zero, top)),
            )
        }
    }
    #[inline(always)]
    fn gather_pairs(self, table: &[f32]) -> (Self, Self) {
        let Some(last) = super::gather_pairs_last(table) else {
            return (Avx::splat(0.0), Avx::splat(0.0));
        };
        // SAFETY: see the module documentation. Every index is clamped into `0..=last` as in
        // `gather`, and `last + 1` is in `table`: each 8-byte read is inside it.
        unsafe {
            let (zero, top) = (_mm256_setzero_si256(), _mm256_set1_epi32(last as i32));
            let (a0, b0) = read_pairs8(table.as_ptr(), clamp_index(self.0, zero, top));
            let (a1, b1) = read_pairs8(table.as_ptr(), clamp_index(self.1, zero, top));
            (Avx(a0, a1), Avx(b0, b1))
        }
    }
    #[inline(always)]
    fn load_pairs(a: &[[f32; 2]; LANES]) -> (Self, Self) {
        // SAFETY: see the module documentation; `a` is 32 contiguous floats, read unaligned.
        unsafe {
            let p = a.as_ptr().cast::<f32>();
            let (x0, y0) = load_pairs8(p);
            let (x1, y1) = load_pairs8(p.add(2 * HALF));
            (Avx(x0, x1), Avx(y0, y1))
        }
    }
    #[inline(always)]
    fn store_xyz(x: Self, y: Self, z: Self, out: &mut [f32; 3 * LANES]) {
        // SAFETY: see the module documentation; `out` has room for 48 floats.
        unsafe {
            let p = out.as_mut_ptr();
            store_xyz8(x.0, y.0, z.0, p);
            store_xyz8(x.1, y.1, z.1, p.add(3 * HALF));
        }
    }
}

/// `1/√x` from the 12-bit estimate and one Newton–Raphson step, `y·(3/2 − (x/2)·y²)`.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[inline(always)]
unsafe fn rsqrt8(x: __m256) -> __m256 {
    // SAFETY: the caller guarantees AVX2 and FMA.
    unsafe {
        let y = _mm256_rsqrt_ps(x);
        let half_xy = _mm256_mul_ps(_mm256_mul_ps(x, _mm256_set1_ps(0.5)), y);
        _mm256_mul_ps(y, _mm256_fnmadd_ps(half_xy, y, _mm256_set1_ps(1.5)))
    }
}

/// `1/x` from the 12-bit estimate and one Newton–Raphson step, `y·(2 − x·y)`.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[inline(always)]
unsafe fn recip8(x: __m256) -> __m256 {
    // SAFETY: the caller guarantees AVX2 and FMA.
    unsafe {
        let y = _mm256_rcp_ps(x);
        _mm256_mul_ps(y, _mm256_fnmadd_ps(x, y, _mm256_set1_ps(2.0)))
    }
}

/// [`Lanes::split_exponent`] of eight lanes.
///
/// # Safety
/// The CPU must support AVX2.
#[inline(always)]
unsafe fn split_exponent8(x: __m256) -> (__m256, __m256) {
    // SAFETY: the caller guarantees AVX2.
    unsafe {
        let bits = _mm256_castps_si256(x);
        let biased = _mm256_srli_epi32::<MANTISSA_BITS>(bits);
        let e = _mm256_cvtepi32_ps(_mm256_sub_epi32(biased, _mm256_set1_epi32(EXPONENT_BIAS)));
        let m = _mm256_or_si256(
            _mm256_and_si256(bits, _mm256_set1_epi32(MANTISSA_MASK)),
            _mm256_set1_epi32(ONE_BITS),
        );
        (e, _mm256_castsi256_ps(m))
    }
}

/// [`Lanes::scale_pow2`] of eight lanes.
///
/// # Safety
/// The CPU must support AVX2.
#[inline(always)]
unsafe fn scale_pow2_8(x: __m256, n: __m256) -> __m256 {
    // SAFETY: the caller guarantees AVX2.
    unsafe {
        let ni = _mm256_cvtps_epi32(n);
        let bits = _mm256_slli_epi32::<MANTISSA_BITS>(_mm256_add_epi32(
            ni,
            _mm256_set1_epi32(EXPONENT_BIAS),
        ));
        _mm256_mul_ps(x, _mm256_castsi256_ps(bits))
    }
}

/// Ten words of eight records as eight lanes each: words 0–7 of every record in one load, an
/// 8×8 transpose, and words 8 and 9 from one 8-byte load per record.
///
/// # Safety
/// The CPU must support AVX2.
#[inline(always)]
unsafe fn transpose10_8(rows: &[&[u32; 10]; HALF]) -> [__m256; 10] {
    // SAFETY: the caller guarantees AVX2; every load reads within one ten-word row.
    unsafe {
        let r: [__m256; HALF] = std::array::from_fn(|l| _mm256_loadu_ps(rows[l].as_ptr().cast()));
        // Pairs of rows interleaved, then quadruples, then the 128-bit halves exchanged.
        let t0 = _mm256_unpacklo_ps(r[0], r[1]);
        let t1 = _mm256_unpackhi_ps(r[0], r[1]);
        let t2 = _mm256_unpacklo_ps(r[2], r[3]);
        let t3 = _mm256_unpackhi_ps(r[2], r[3]);
        let t4 = _mm256_unpacklo_ps(r[4], r[5]);
        let t5 = _mm256_unpackhi_ps(r[4], r[5]);
        let t6 = _mm256_unpacklo_ps(r[6], r[7]);
        let t7 = _mm256_unpackhi_ps(r[6], r[7]);
        let u0 = _mm256_shuffle_ps::<0b01_00_01_00>(t0, t2);
        let u1 = _mm256_shuffle_ps::<0b11_10_11_10>(t0, t2);
        let u2 = _mm256_shuffle_ps::<0b01_00_01_00>(t1, t3);
        let u3 = _mm256_shuffle_ps::<0b11_10_11_10>(t1, t3);
        let u4 = _mm256_shuffle_ps::<0b01_00_01_00>(t4, t6);
        let u5 = _mm256_shuffle_ps::<0b11_10_11_10>(t4, t6);
        let u6 = _mm256_shuffle_ps::<0b01_00_01_00>(t5, t7);
        let u7 = _mm256_shuffle_ps::<0b11_10_11_10>(t5, t7);
        // Words 8 and 9: [w8 w9] of rows l and l + 4 in one register's two halves.
        let pair = |l: usize| {
            let p = |l: usize| _mm_castsi128_ps(_mm_loadl_epi64(rows[l].as_ptr().add(8).cast()));
            _mm256_set_m128(p(l + 4), p(l))
        };
        let (q0, q1, q2, q3) = (pair(0), pair(1), pair(2), pair(3));
        // [w8 of 0 1 | 4 5, w9 of 0 1 | 4 5] …, then words 8 and 9 of 0 1 2 3 | 4 5 6 7.
        let a = _mm256_unpacklo_ps(q0, q1);
        let b = _mm256_unpacklo_ps(q2, q3);
        [
            _mm256_permute2f128_ps::<0x20>(u0, u4),
            _mm256_permute2f128_ps::<0x20>(u1, u5),
            _mm256_permute2f128_ps::<0x20>(u2, u6),
            _mm256_permute2f128_ps::<0x20>(u3, u7),
            _mm256_permute2f128_ps::<0x31>(u0, u4),
            _mm256_permute2f128_ps::<0x31>(u1, u5),
            _mm256_permute2f128_ps::<0x31>(u2, u6),
            _mm256_permute2f128_ps::<0x31>(u3, u7),
            _mm256_shuffle_ps::<0b01_00_01_00>(a, b),
            _mm256_shuffle_ps::<0b11_10_11_10>(a, b),
        ]
    }
}

/// Eight `(x, y)` pairs at `p` (16 floats) as the vectors of their `x` and their `y`.
///
/// # Safety
/// The CPU must support AVX2 and `p` must be readable for 16 floats.
#[inline(always)]
unsafe fn load_pairs8(p: *const f32) -> (__m256, __m256) {
    // SAFETY: the caller guarantees AVX2 and the 16 floats.
    unsafe {
        // lo = x0 y0 x1 y1 | x2 y2 x3 y3, hi = x4 y4 x5 y5 | x6 y6 x7 y7.
        let lo = _mm256_loadu_ps(p);
        let hi = _mm256_loadu_ps(p.add(8));
        // Per 128-bit half: x0 x1 x4 x5 | x2 x3 x6 x7 (and the same for y) ...
        let xs = _mm256_shuffle_ps::<0b10_00_10_00>(lo, hi);
        let ys = _mm256_shuffle_ps::<0b11_01_11_01>(lo, hi);
        // ... then the middle 64-bit quarters swap places: x0 … x7.
        let xs = _mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_castps_pd(xs));
        let ys = _mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_castps_pd(ys));
        (_mm256_castpd_ps(xs), _mm256_castpd_ps(ys))
    }
}

/// Writes lane `l` of `x`, `y`, `z` to `p[3l]`, `p[3l + 1]`, `p[3l + 2]` for eight lanes.
///
/// # Safety
/// The CPU must support AVX2 and `p` must be writable for 24 floats.
#[inline(always)]
unsafe fn store_xyz8(x: __m256, y: __m256, z: __m256, p: *mut f32) {
    // Output float `k` (of 24) is component `k % 3` of triple `k / 3`. Each output vector
    // moves the triples' lanes into place with one permute per input, then blends the
    // components: positions holding x, y and z take them from the permuted x, y and z.
    // SAFETY: the caller guarantees AVX2 and the 24 floats.
    unsafe {
        // Floats 0–7: triples 0 0 0 1 1 1 2 2, components x y z x y z x y.
        let i0 = _mm256_setr_epi32(0, 0, 0, 1, 1, 1, 2, 2);
        let o0 = interleave_part::<0b1001_0010, 0b0010_0100>(x, y, z, i0);
        // Floats 8–15: triples 2 3 3 3 4 4 4 5, components z x y z x y z x.
        let i1 = _mm256_setr_epi32(2, 3, 3, 3, 4, 4, 4, 5);
        let o1 = interleave_part::<0b0010_0100, 0b0100_1001>(x, y, z, i1);
        // Floats 16–23: triples 5 5 6 6 6 7 7 7, components y z x y z x y z.
        let i2 = _mm256_setr_epi32(5, 5, 6, 6, 6, 7, 7, 7);
        let o2 = interleave_part::<0b0100_1001, 0b1001_0010>(x, y, z, i2);
        _mm256_storeu_ps(p, o0);
        _mm256_storeu_ps(p.add(8), o1);
        _mm256_storeu_ps(p.add(16), o2);
    }
}

/// One output vector of [`store_xyz8`]: lanes `idx` of `x`, `y` and `z`, taking `y` where
/// `BY` has a bit set and `z` where `BZ` has (`x` elsewhere).
///
/// # Safety
/// The CPU must support AVX2.
#[inline(always)]
unsafe fn interleave_part<const BY: i32, const BZ: i32>(
    x: __m256,
    y: __m256,
    z: __m256,
    idx: __m256i,
) -> __m256 {
    // SAFETY: the caller guarantees AVX2.
    unsafe {
        let px = _mm256_permutevar8x32_ps(x, idx);
        let py = _mm256_permutevar8x32_ps(y, idx);
        let pz = _mm256_permutevar8x32_ps(z, idx);
        _mm256_blend_ps::<BZ>(_mm256_blend_ps::<BY>(px, py), pz)
    }
}
