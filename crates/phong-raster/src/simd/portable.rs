//! The portable [`Lanes`]: sixteen `f32` in an array, every operation a loop the compiler may
//! vectorize for whatever the target offers. Used where AVX2+FMA is missing, and by the tests
//! that check the AVX2 path against it.
//!
//! `mul_add` here is *not* fused: without FMA hardware a fused multiply-add is a slow software
//! routine, and the formula does not need the extra precision. So the two implementations
//! differ by `f32` rounding where `mul_add` is used (the polynomials of [`super::math`] and a
//! few sums), which the tests bound.

use super::{LaneMask, Lanes, LANES};
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// Sixteen lanes as an array.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Portable(pub [f32; LANES]);

/// Sixteen booleans.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PortableMask(pub [bool; LANES]);

#[inline(always)]
fn map(a: [f32; LANES], f: impl Fn(f32) -> f32) -> [f32; LANES] {
    a.map(f)
}

#[inline(always)]
fn zip(a: [f32; LANES], b: [f32; LANES], f: impl Fn(f32, f32) -> f32) -> [f32; LANES] {
    std::array::from_fn(|i| f(a[i], b[i]))
}

#[inline(always)]
fn cmp(a: [f32; LANES], b: [f32; LANES], f: impl Fn(f32, f32) -> bool) -> PortableMask {
    PortableMask(std::array::from_fn(|i| f(a[i], b[i])))
}

macro_rules! binary {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Portable {
            type Output = Portable;
            #[inline(always)]
            fn $f(self, o: Portable) -> Portable {
                Portable(zip(self.0, o.0, |a, b| a $op b))
            }
        }
    };
}
binary!(Add, add, +);
binary!(Sub, sub, -);
binary!(Mul, mul, *);
binary!(Div, div, /);

impl Neg for Portable {
    type Output = Portable;
    #[inline(always)]
    fn neg(self) -> Portable {
        Portable(map(self.0, |a| -a))
    }
}

impl BitAnd for PortableMask {
    type Output = PortableMask;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        PortableMask(std::array::from_fn(|i| self.0[i] & o.0[i]))
    }
}

impl BitOr for PortableMask {
    type Output = PortableMask;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        PortableMask(std::array::from_fn(|i| self.0[i] | o.0[i]))
    }
}

impl Not for PortableMask {
    type Output = PortableMask;
    #[inline(always)]
    fn not(self) -> Self {
        PortableMask(self.0.map(|b| !b))
    }
}

impl LaneMask for PortableMask {
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().any(|&b| b)
    }
    #[inline(always)]
    fn from_bools(b: [bool; LANES]) -> Self {
        PortableMask(b)
    }
    #[inline(always)]
    fn to_bools(self) -> [bool; LANES] {
        self.0
    }
}

/// Mantissa bits of an `f32`.
const MANTISSA_MASK: u32 = 0x007f_ffff;
/// The exponent bits of 1.0.
const ONE_BITS: u32 = 0x3f80_0000;
/// The exponent bias of `f32`.
const EXPONENT_BIAS: i32 = 127;
/// Bits of the mantissa field.
const MANTISSA_BITS: u32 = 23;

impl Lanes for Portable {
    type Mask = PortableMask;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        Portable([x; LANES])
    }
    #[inline(always)]
    fn load(a: &[f32; LANES]) -> Self {
        Portable(*a)
    }
    #[inline(always)]
    fn to_array(self) -> [f32; LANES] {
        self.0
    }
    #[inline(always)]
    fn from_fn(f: impl Fn(usize) -> f32) -> Self {
        Portable(std::array::from_fn(f))
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        Portable(std::array::from_fn(|i| self.0[i] * b.0[i] + c.0[i]))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Portable(map(self.0, f32::sqrt))
    }
    #[inline(always)]
    fn rsqrt(self) -> Self {
        Portable(map(self.0, |x| 1.0 / x.sqrt()))
    }
    #[inline(always)]
    fn recip(self) -> Self {
        Portable(map(self.0, |x| 1.0 / x))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Portable(zip(self.0, o.0, |a, b| if a > b { a } else { b }))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Portable(zip(self.0, o.0, |a, b| if a < b { a } else { b }))
    }
    #[inline(always)]
    fn lt(self, o: Self) -> PortableMask {
        cmp(self.0, o.0, |a, b| a < b)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> PortableMask {
        cmp(self.0, o.0, |a, b| a > b)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> PortableMask {
        cmp(self.0, o.0, |a, b| a == b)
    }
    #[inline(always)]
    fn select(m: PortableMask, a: Self, b: Self) -> Self {
        Portable(std::array::from_fn(
            |i| if m.0[i] { a.0[i] } else { b.0[i] },
        ))
    }
    #[inline(always)]
    fn round(self) -> Self {
        Portable(map(self.0, f32::round_ties_even))
    }
    #[inline(always)]
    fn floor(self) -> Self {
        Portable(map(self.0, f32::floor))
    }
    #[inline(always)]
    fn split_exponent(self) -> (Self, Self) {
        let bits = self.0.map(f32::to_bits);
        let e = bits.map(|b| ((b >> MANTISSA_BITS) as i32 - EXPONENT_BIAS) as f32);
        let m = bits.map(|b| f32::from_bits((b & MANTISSA_MASK) | ONE_BITS));
        (Portable(e), Portable(m))
    }
    #[inline(always)]
    fn scale_pow2(self, n: Self) -> Self {
        Portable(std::array::from_fn(|i| {
            let scale = f32::from_bits(((n.0[i] as i32 + EXPONENT_BIAS) as u32) << MANTISSA_BITS);
            self.0[i] * scale
        }))
    }
    #[inline(always)]
    fn load_pairs(a: &[[f32; 2]; LANES]) -> (Self, Self) {
        (
            Portable(std::array::from_fn(|i| a[i][0])),
            Portable(std::array::from_fn(|i| a[i][1])),
        )
    }
    #[inline(always)]
    fn store_xyz(x: Self, y: Self, z: Self, out: &mut [f32; 3 * LANES]) {
        for i in 0..LANES {
            out[3 * i] = x.0[i];
            out[3 * i + 1] = y.0[i];
            out[3 * i + 2] = z.0[i];
        }
    }
    #[inline(always)]
    fn transpose10(rows: &[&[u32; 10]; LANES]) -> [Self; 10] {
        std::array::from_fn(|k| Portable(std::array::from_fn(|l| f32::from_bits(rows[l][k]))))
    }
    #[inline(always)]
    fn bits_eq(self, mask: u32, value: u32) -> Self::Mask {
        PortableMask(self.0.map(|x| x.to_bits() & mask == value))
    }
    #[inline(always)]
    fn gather(self, table: &[f32]) -> Self {
        let Some(last) = super::gather_last(table) else {
            return Portable([0.0; LANES]);
        };
        Portable(self.0.map(|x| table[super::gather_index(x, last)]))
    }
    #[inline(always)]
    fn gather_pairs(self, table: &[f32]) -> (Self, Self) {
        let Some(last) = super::gather_pairs_last(table) else {
            return (Portable([0.0; LANES]), Portable([0.0; LANES]));
        };
        let i = self.0.map(|x| super::gather_index(x, last));
        (
            Portable(i.map(|i| table[i])),
            Portable(i.map(|i| table[i + 1])),
        )
    }
}
