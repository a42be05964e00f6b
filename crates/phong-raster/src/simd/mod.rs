//! Sixteen-lane `f32` vectors for the shading pass: one trait ([`Lanes`]) with two implementations,
//! AVX2+FMA (`avx2::Avx`, chosen at run time when the CPU has both) and a portable one
//! ([`portable::Portable`], plain arrays, for every other CPU), plus the transcendental
//! functions the formula needs ([`math`]).
//!
//! The shading code is written once, generic over [`Lanes`], and instantiated twice: inside an
//! `#[target_feature(enable = "avx2,fma")]` entry point (see [`crate::shading`]) and as plain
//! code. Every operation of the trait is IEEE-exact in both (`+ − × ÷ √`, fused multiply-add,
//! compare, select), so the two agree to the last bit except where the portable fused
//! multiply-add is not fused (see [`portable`]) and in [`Lanes::rsqrt`] and [`Lanes::recip`],
//! which AVX2 computes from the hardware's estimates (about 2⁻²² relative).
//!
//! Sixteen lanes rather than eight: on AVX2 every operation is issued on two registers, so the
//! light loop's long dependency chains of one half overlap the other's (measured: spheres with
//! 8 lights 74.9 → 70.6 ms a frame at 1920×1080). The types and functions named `…8`
//! (`shade8`, `Geom8`, `surfaces8`) keep the names they had when a group was eight lanes.

pub mod math;
pub mod portable;

#[cfg(target_arch = "x86_64")]
pub(crate) mod avx2;

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Which implementation of [`Lanes`] this CPU runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// AVX2 and FMA, 256-bit registers.
    Avx2,
    /// Plain arrays.
    Portable,
}

impl Level {
    /// The best level this CPU supports.
    pub fn detect() -> Level {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                return Level::Avx2;
            }
        }
        Level::Portable
    }

    /// `self` where this CPU has it, else [`Level::Portable`] (a caller's choice of level).
    pub fn supported(self) -> Level {
        if self == Level::detect() {
            self
        } else {
            Level::Portable
        }
    }
}

/// The number of lanes: 16 samples are shaded at a time (on AVX2, in two registers).
pub const LANES: usize = 16;

/// A per-lane boolean, the result of a comparison.
pub trait LaneMask:
    Copy + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self>
{
    /// Whether any lane is set.
    fn any(self) -> bool;
    /// The mask from sixteen booleans.
    fn from_bools(b: [bool; LANES]) -> Self;
    /// The mask as sixteen booleans.
    fn to_bools(self) -> [bool; LANES];
}

/// Sixteen `f32` lanes with the operations the shading formula needs.
///
/// `max`/`min` follow the x86 rule (`if a > b { a } else { b }`): a NaN in `self` gives `other`,
/// so `x.max(0)` turns NaN into 0 like `f32::max` does.
pub trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The comparison result type.
    type Mask: LaneMask;
    /// Every lane `x`.
    fn splat(x: f32) -> Self;
    /// The lanes from an array.
    fn load(a: &[f32; LANES]) -> Self;
    /// The lanes as an array.
    fn to_array(self) -> [f32; LANES];
    /// Lane `i` is `f(i)`: built in registers (no round trip through memory, whose narrow
    /// stores a wide load could not forward).
    fn from_fn(f: impl Fn(usize) -> f32) -> Self;
    /// `self · b + c` (fused, one rounding, where the hardware has it).
    fn mul_add(self, b: Self, c: Self) -> Self;
    /// Square root, correctly rounded.
    fn sqrt(self) -> Self;
    /// `1/√self`, to about 2⁻²² relative: on AVX2 the hardware estimate refined by one
    /// Newton–Raphson step (no division or square root, which share one slow unit; the estimate
    /// differs between CPU makers in its last bits), exactly `1/√x` on the portable lanes.
    fn rsqrt(self) -> Self;
    /// `1/self`, to about 2⁻²² relative, in the same way as [`Lanes::rsqrt`].
    fn recip(self) -> Self;
    /// `if self > other { self } else { other }`.
    fn max(self, other: Self) -> Self;
    /// `if self < other { self } else { other }`.
    fn min(self, other: Self) -> Self;
    /// `self < other` (false for NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `self > other` (false for NaN).
    fn gt(self, other: Self) -> Self::Mask;
    /// `self == other`.
    fn eq(self, other: Self) -> Self::Mask;
    /// `if mask { a } else { b }` per lane.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// Rounds to the nearest integer, ties to even.
    fn round(self) -> Self;
    /// Rounds down to an integer (`f32::floor`).
    fn floor(self) -> Self;
    /// For positive normal `self`: `(e, m)` with `self = m · 2^e`, `m` in `[1, 2)`, `e` an
    /// integer-valued float.
    fn split_exponent(self) -> (Self, Self);
    /// `self · 2^n` for integer-valued `n` in `[−126, 127]`.
    fn scale_pow2(self, n: Self) -> Self;
    /// The first and the second members of sixteen pairs, as two vectors (`a[l][0]`, `a[l][1]`).
    fn load_pairs(a: &[[f32; 2]; LANES]) -> (Self, Self);
    /// Writes lane `l` of `x`, `y`, `z` to `out[3l]`, `out[3l + 1]`, `out[3l + 2]`: sixteen
    /// interleaved triples (colours in the layout of `[Vec3; LANES]`).
    fn store_xyz(x: Self, y: Self, z: Self, out: &mut [f32; 3 * LANES]);
    /// Sixteen records of ten 32-bit words as lanes: `out[k]` holds word `k` of `rows[l]` in
    /// lane `l`, its bits unchanged (a transpose: on AVX2 one wide load per record and
    /// shuffles, not 160 loads and inserts).
    fn transpose10(rows: &[&[u32; 10]; LANES]) -> [Self; 10];
    /// Lanes whose bits (`self` read as `u32` patterns) ANDed with `mask` equal `value`.
    fn bits_eq(self, mask: u32, value: u32) -> Self::Mask;
    /// `table[i]` in each lane, `i` the lane truncated to an integer and clamped into the
    /// table ([`gather_index`]): a lane that is negative, NaN or at least 2³¹ reads element 0,
    /// one at or past the end the last element. An empty table gives zeros.
    /// (The texel reads of the shadow-map lookups in maps under two texels a side; larger
    /// maps read pairs, [`Lanes::gather_pairs`]. On AVX2 the indices are converted and
    /// clamped in lanes, then read by scalar loads: a lane-by-lane checked `usize` index cost
    /// more than the reads, and Zen 1's `vgatherdps` more than eight loads.)
    fn gather(self, table: &[f32]) -> Self;
    /// `(table[i], table[i + 1])` in each lane: two neighbouring elements, `i` the lane
    /// truncated and clamped as [`Lanes::gather`] does, into `0..=len − 2` ([`gather_index`]
    /// with that last index, capped as `gather`'s is so that it fits `i32`). A table of fewer
    /// than two elements gives zeros. (The shadow maps' filter reads a texel and its right
    /// neighbour: one 8-byte load a lane.)
    fn gather_pairs(self, table: &[f32]) -> (Self, Self);
}

/// The last index [`Lanes::gather`] may read in `table` (`None`: empty), capped at `i32::MAX`
/// so that the AVX2 gather's `i32` indices hold it (no `f32` lane below 2³¹ reaches it).
#[inline(always)]
pub(crate) fn gather_last(table: &[f32]) -> Option<usize> {
    Some(table.len().checked_sub(1)?.min(i32::MAX as usize))
}

/// The last index [`Lanes::gather_pairs`] may read a pair from (`None`: fewer than two
/// elements), capped like [`gather_last`].
#[inline(always)]
pub(crate) fn gather_pairs_last(table: &[f32]) -> Option<usize> {
    Some(table.len().checked_sub(2)?.min(i32::MAX as usize))
}

/// The element [`Lanes::gather`] reads for lane value `x` in a table whose last index is
/// `last`.
#[inline(always)]
pub fn gather_index(x: f32, last: usize) -> usize {
    // `x > -1` keeps the lanes that truncate to 0 or more; NaN fails both tests.
    let i = if x > -1.0 && x < 2_147_483_648.0 {
        x as usize
    } else {
        0
    };
    i.min(last)
}

/// Lanes holding finite values (`x · 0 = 0`: false for ±∞ and NaN).
#[inline(always)]
pub fn finite<V: Lanes>(x: V) -> V::Mask {
    let zero = V::splat(0.0);
    (x * zero).eq(zero)
}

/// A 3-vector of lanes (structure of arrays).
#[derive(Clone, Copy)]
pub struct V3<V> {
    /// x of the sixteen vectors.
    pub x: V,
    /// y.
    pub y: V,
    /// z.
    pub z: V,
}

impl<V: Lanes> V3<V> {
    /// The same vector in every lane.
    #[inline(always)]
    pub fn splat(v: glam::Vec3) -> Self {
        V3 {
            x: V::splat(v.x),
            y: V::splat(v.y),
            z: V::splat(v.z),
        }
    }

    /// From three arrays of components.
    #[inline(always)]
    pub fn load(a: &[[f32; LANES]; 3]) -> Self {
        V3 {
            x: V::load(&a[0]),
            y: V::load(&a[1]),
            z: V::load(&a[2]),
        }
    }

    /// The dot product in glam's order, `(x·x' + y·y') + z·z'`.
    #[inline(always)]
    pub fn dot(self, o: Self) -> V {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// The dot product as one multiply and two fused multiply-adds, `z·z' + (y·y' + x·x')`:
    /// three operations where [`V3::dot`] takes five, rounded differently in the last bits
    /// (the light loop's dot products, which have no scalar twin to match bit for bit).
    #[inline(always)]
    pub fn dot_fused(self, o: Self) -> V {
        self.z.mul_add(o.z, self.y.mul_add(o.y, self.x * o.x))
    }

    /// `self · s + acc` per component (fused where the lanes fuse).
    #[inline(always)]
    pub fn mul_add_scalar(self, s: V, acc: Self) -> Self {
        V3 {
            x: self.x.mul_add(s, acc.x),
            y: self.y.mul_add(s, acc.y),
            z: self.z.mul_add(s, acc.z),
        }
    }

    /// Every component times `s`.
    #[inline(always)]
    pub fn scale(self, s: V) -> Self {
        V3 {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    /// Per-lane `if mask { a } else { b }`.
    #[inline(always)]
    pub fn select(mask: V::Mask, a: Self, b: Self) -> Self {
        V3 {
            x: V::select(mask, a.x, b.x),
            y: V::select(mask, a.y, b.y),
            z: V::select(mask, a.z, b.z),
        }
    }
}

impl<V: Lanes> Add for V3<V> {
    type Output = Self;
    /// Component-wise sum.
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<V: Lanes> Sub for V3<V> {
    type Output = Self;
    /// Component-wise difference.
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

impl<V: Lanes> Mul for V3<V> {
    type Output = Self;
    /// Component-wise product (`⊙`).
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        V3 {
            x: self.x * o.x,
            y: self.y * o.y,
            z: self.z * o.z,
        }
    }
}

impl<V: Lanes> Neg for V3<V> {
    type Output = Self;
    /// Negated.
    #[inline(always)]
    fn neg(self) -> Self {
        V3 {
            x: -self.x,
            y: -self.y,
            z: -self.z,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::portable::Portable;
    use super::*;

    /// Thirty-two distinct floats as sixteen pairs.
    fn pairs() -> [[f32; 2]; LANES] {
        std::array::from_fn(|l| [l as f32 + 0.25, -(l as f32) - 0.5])
    }

    /// `load_pairs` splits the pairs and `store_xyz` interleaves triples, on the portable lanes.
    #[test]
    fn portable_pairs_and_triples() {
        let (a, b) = Portable::load_pairs(&pairs());
        for l in 0..LANES {
            assert_eq!([a.0[l], b.0[l]], pairs()[l]);
        }
        let mut out = [0.0; 3 * LANES];
        let x = Portable::from_fn(|l| l as f32);
        let y = Portable::from_fn(|l| 10.0 + l as f32);
        let z = Portable::from_fn(|l| 20.0 + l as f32);
        Portable::store_xyz(x, y, z, &mut out);
        for l in 0..LANES {
            assert_eq!(
                out[3 * l..3 * l + 3],
                [l as f32, 10.0 + l as f32, 20.0 + l as f32]
            );
        }
    }

    /// The AVX2 shuffles give the portable results, where the CPU has AVX2.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_pairs_and_triples_match_portable() {
        if Level::detect() != Level::Avx2 {
            return;
        }
        /// # Safety
        /// The CPU must support AVX2 and FMA.
        #[target_feature(enable = "avx2,fma")]
        unsafe fn run() -> ([f32; LANES], [f32; LANES], [f32; 3 * LANES]) {
            use super::avx2::Avx;
            let (a, b) = Avx::load_pairs(&pairs());
            let mut out = [0.0; 3 * LANES];
            let x = Avx::from_fn(|l| l as f32);
            let y = Avx::from_fn(|l| 10.0 + l as f32);
            let z = Avx::from_fn(|l| 20.0 + l as f32);
            Avx::store_xyz(x, y, z, &mut out);
            (a.to_array(), b.to_array(), out)
        }
        // SAFETY: AVX2 and FMA were just detected.
        let (a, b, out) = unsafe { run() };
        let (pa, pb) = Portable::load_pairs(&pairs());
        assert_eq!((a, b), (pa.0, pb.0));
        let mut want = [0.0; 3 * LANES];
        Portable::store_xyz(
            Portable::from_fn(|l| l as f32),
            Portable::from_fn(|l| 10.0 + l as f32),
            Portable::from_fn(|l| 20.0 + l as f32),
            &mut want,
        );
        assert_eq!(out, want);
    }

    /// Index lanes of every kind [`Lanes::gather`] sees: in the table, past its end,
    /// fractional, in (−1, 0), negative, NaN, infinite and beyond 2³¹.
    fn gather_indices() -> [f32; LANES] {
        [
            0.0,
            3.0,
            6.0,
            7.0,
            2.75,
            8.0,
            1e9,
            3e9,
            -0.5,
            -1.0,
            -7.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            5.0,
            1.0,
        ]
    }

    /// `gather` reads the elements `gather_index` names, on the portable lanes and (where the
    /// CPU has AVX2) on AVX2; an empty table gives zeros.
    #[test]
    fn gather_clamps_into_the_table() {
        let table: Vec<f32> = (0..8).map(|k| 10.0 + k as f32).collect();
        let idx = gather_indices();
        let want: [f32; LANES] = std::array::from_fn(|l| table[gather_index(idx[l], 7)]);
        assert_eq!(
            want,
            [
                10.0, 13.0, 16.0, 17.0, 12.0, 17.0, 17.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0,
                15.0, 11.0
            ]
        );
        let p = Portable::load(&idx);
        assert_eq!(p.gather(&table).0, want);
        assert_eq!(p.gather(&[]).0, [0.0; LANES]);
        #[cfg(target_arch = "x86_64")]
        if Level::detect() == Level::Avx2 {
            /// # Safety
            /// The CPU must support AVX2 and FMA.
            #[target_feature(enable = "avx2,fma")]
            unsafe fn run(idx: &[f32; LANES], table: &[f32]) -> [[f32; LANES]; 2] {
                use super::avx2::Avx;
                let a = Avx::load(idx);
                [a.gather(table).to_array(), a.gather(&[]).to_array()]
            }
            // SAFETY: AVX2 and FMA were just detected.
            let [got, empty] = unsafe { run(&idx, &table) };
            assert_eq!(got, want);
            assert_eq!(empty, [0.0; LANES]);
        }
    }

    /// `gather_pairs` reads the element `gather_index` names with the last index `len − 2`,
    /// and the one after it, on the portable lanes and on AVX2; a table of two elements gives
    /// its one pair in every lane, and tables of none or one give zeros.
    #[test]
    fn gather_pairs_clamp_into_the_table() {
        let table: Vec<f32> = (0..9).map(|k| 10.0 + k as f32).collect();
        let idx = gather_indices();
        let first: [f32; LANES] = std::array::from_fn(|l| table[gather_index(idx[l], 7)]);
        let second: [f32; LANES] = std::array::from_fn(|l| table[gather_index(idx[l], 7) + 1]);
        // Lane 1 (3.0) reads elements 3 and 4; lane 5 (8.0, the last element) the last
        // pair, 7 and 8.
        assert_eq!((first[1], second[1]), (13.0, 14.0));
        assert_eq!((first[5], second[5]), (17.0, 18.0));
        let p = Portable::load(&idx);
        let (a, b) = p.gather_pairs(&table);
        assert_eq!((a.0, b.0), (first, second));
        for short in [&[][..], &[1.0]] {
            let (a, b) = p.gather_pairs(short);
            assert_eq!((a.0, b.0), ([0.0; LANES], [0.0; LANES]));
        }
        // Two elements: every lane reads the one pair.
        let (a, b) = p.gather_pairs(&[4.0, 5.0]);
        assert_eq!((a.0, b.0), ([4.0; LANES], [5.0; LANES]));
        #[cfg(target_arch = "x86_64")]
        if Level::detect() == Level::Avx2 {
            /// # Safety
            /// The CPU must support AVX2 and FMA.
            #[target_feature(enable = "avx2,fma")]
            unsafe fn run(idx: &[f32; LANES], table: &[f32]) -> [[f32; LANES]; 2] {
                use super::avx2::Avx;
                let (x, y) = Avx::load(idx).gather_pairs(table);
                [x.to_array(), y.to_array()]
            }
            // SAFETY (each call): AVX2 and FMA were just detected.
            let [x, y] = unsafe { run(&idx, &table) };
            assert_eq!((x, y), (first, second));
            for short in [&[][..], &[1.0]] {
                assert_eq!(unsafe { run(&idx, short) }, [[0.0; LANES]; 2]);
            }
            assert_eq!(
                unsafe { run(&idx, &[4.0, 5.0]) },
                [[4.0; LANES], [5.0; LANES]]
            );
        }
    }

    /// Sixteen ten-word records, every word distinct (some of them NaN or subnormal bit
    /// patterns, which must pass through unchanged), from a buffer whose rows are not aligned
    /// to eight bytes.
    fn records(buf: &[u32]) -> [&[u32; 10]; LANES] {
        std::array::from_fn(|l| {
            let start = 1 + 13 * l;
            buf[start..start + 10].try_into().expect("ten words")
        })
    }

    /// The word pattern of lane `l`, word `k`.
    fn word(l: usize, k: usize) -> u32 {
        match (l + k) % 4 {
            0 => 0x7fc0_0000 | (l * 16 + k) as u32,
            1 => (l * 16 + k) as u32,
            _ => 0x3f80_0000 + (l * 16 + k) as u32,
        }
    }

    /// `transpose10` moves word `k` of record `l` to lane `l` of vector `k`, bits unchanged, and
    /// `bits_eq` tests masked bits, on the portable lanes and (where the CPU has AVX2) on AVX2.
    #[test]
    fn records_transpose_and_bits() {
        let mut buf = vec![0u32; 1 + 13 * LANES + 10];
        for l in 0..LANES {
            for k in 0..10 {
                buf[1 + 13 * l + k] = word(l, k);
            }
        }
        let rows = records(&buf);
        let check = |lanes: [[f32; LANES]; 10], eq: [bool; LANES]| {
            for (k, v) in lanes.iter().enumerate() {
                for (l, x) in v.iter().enumerate() {
                    assert_eq!(x.to_bits(), word(l, k), "word {k} of record {l}");
                }
            }
            // Word 9 masked to its low nibble equals 9 where l·16 + 9 ends in 9: every lane.
            assert_eq!(eq, [true; LANES]);
        };
        let p = Portable::transpose10(&rows);
        let p_eq = p[9].bits_eq(0xf, 9).to_bools();
        check(p.map(|v| v.0), p_eq);
        // No lane's word 0 has all of 0xffff_ffff equal to 5 (a mask that can fail).
        assert!(!p[0].bits_eq(u32::MAX, 5).any());
        #[cfg(target_arch = "x86_64")]
        if Level::detect() == Level::Avx2 {
            /// # Safety
            /// The CPU must support AVX2 and FMA.
            #[target_feature(enable = "avx2,fma")]
            unsafe fn run(rows: &[&[u32; 10]; LANES]) -> ([[f32; LANES]; 10], [bool; LANES], bool) {
                use super::avx2::Avx;
                let a = Avx::transpose10(rows);
                let eq = a[9].bits_eq(0xf, 9).to_bools();
                (a.map(|v| v.to_array()), eq, a[0].bits_eq(u32::MAX, 5).any())
            }
            // SAFETY: AVX2 and FMA were just detected.
            let (lanes, eq, none) = unsafe { run(&rows) };
            check(lanes, eq);
            assert!(!none);
        }
    }
}
