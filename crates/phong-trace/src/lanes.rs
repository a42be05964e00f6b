//! Lane arithmetic: one trait for "a number or eight of them", so every intersection routine is
//! written once and gives bit-identical results for a single ray (`f32`) and for eight rays at a
//! time (the AVX2 [`crate::avx2::Avx8`] or the portable [`Soft8`]).
//!
//! Only IEEE-exact operations appear (add, sub, mul, div, sqrt, compares, selects): no fused
//! multiply-add, no approximate reciprocals, so a lane computes exactly what the scalar code
//! computes, on AVX2 or not.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Sub};

/// A number, or several lanes of numbers, with exactly rounded IEEE arithmetic.
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// One boolean per lane.
    type Mask: Copy + BitAnd<Output = Self::Mask> + BitOr<Output = Self::Mask>;
    /// Every lane `x`.
    fn splat(x: f32) -> Self;
    /// IEEE square root.
    fn sqrt(self) -> Self;
    /// `self < o ? self : o` (so a NaN in `self` gives `o`, as `minps` does).
    fn min(self, o: Self) -> Self;
    /// `self > o ? self : o`.
    fn max(self, o: Self) -> Self;
    /// The magnitude of `self` with the sign bit of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// Ordered `<` (false for NaN).
    fn lt(self, o: Self) -> Self::Mask;
    /// Ordered `<=`.
    fn le(self, o: Self) -> Self::Mask;
    /// Ordered `>`.
    fn gt(self, o: Self) -> Self::Mask;
    /// Ordered `>=`.
    fn ge(self, o: Self) -> Self::Mask;
    /// Ordered `==`.
    fn eq(self, o: Self) -> Self::Mask;
    /// `m ? a : b` per lane.
    fn select(m: Self::Mask, a: Self, b: Self) -> Self;
}

/// Eight lanes: what the packet traversal and the 8-wide node test need beyond [`Real`].
pub(crate) trait Lanes8: Real {
    /// Loads eight floats.
    fn load(a: &F8) -> Self;
    /// Stores eight floats.
    fn store(self, a: &mut F8);
    /// Loads eight `u32` as raw bits (primitive ids).
    fn load_bits(a: &U8) -> Self;
    /// Stores the raw bits as eight `u32`.
    fn store_bits(self, a: &mut U8);
    /// Every lane the raw bits `x`.
    fn splat_bits(x: u32) -> Self;
    /// Signed 32-bit `<` on the raw bits (ids are below 2³¹).
    fn lt_bits(self, o: Self) -> Self::Mask;
    /// Bit `i` set where lane `i` of `m` is true.
    fn bits(m: Self::Mask) -> u32;
    /// The mask whose lane `i` is bit `i` of `bits`.
    fn mask_from_bits(bits: u32) -> Self::Mask;
}

/// Eight `f32`, aligned for 256-bit loads.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct F8(pub [f32; 8]);

/// Eight `u32`, aligned for 256-bit loads.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[repr(C, align(32))]
pub(crate) struct U8(pub [u32; 8]);

impl Real for f32 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        // Not `f32::min`: its NaN rule differs from `minps`, and lanes must agree bit for bit.
        if self < o {
            self
        } else {
            o
        }
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        if self > o {
            self
        } else {
            o
        }
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f32::copysign(self, sign)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn le(self, o: Self) -> bool {
        self <= o
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
    }
    #[inline(always)]
    fn select(m: bool, a: Self, b: Self) -> Self {
        if m {
            a
        } else {
            b
        }
    }
}

/// A 3-vector of [`Real`]s, with the dot and cross products spelt out so that every lane type
/// evaluates them in the same order.
#[derive(Clone, Copy, Debug)]
pub(crate) struct V3<R> {
    /// x.
    pub x: R,
    /// y.
    pub y: R,
    /// z.
    pub z: R,
}

impl<R: Real> V3<R> {
    /// Every lane of every component from a scalar vector.
    #[inline(always)]
    pub fn splat(v: [f32; 3]) -> Self {
        V3 {
            x: R::splat(v[0]),
            y: R::splat(v[1]),
            z: R::splat(v[2]),
        }
    }
    /// `(x·x' + y·y') + z·z'`.
    #[inline(always)]
    pub fn dot(&self, o: &Self) -> R {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// The cross product.
    #[inline(always)]
    pub fn cross(&self, o: &Self) -> Self {
        V3 {
            x: self.y * o.z - self.z * o.y,
            y: self.z * o.x - self.x * o.z,
            z: self.x * o.y - self.y * o.x,
        }
    }
    /// Componentwise sum.
    #[inline(always)]
    pub fn add(&self, o: &Self) -> Self {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
    /// Componentwise difference.
    #[inline(always)]
    pub fn sub(&self, o: &Self) -> Self {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
    /// `self + s·o`, componentwise, unfused.
    #[inline(always)]
    pub fn add_scaled(&self, o: &Self, s: R) -> Self {
        V3 {
            x: self.x + o.x * s,
            y: self.y + o.y * s,
            z: self.z + o.z * s,
        }
    }
}

/// Eight lanes in plain arrays: the fallback where AVX2 is missing (and the reference the
/// AVX2 lanes are tested against).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Soft8(pub [f32; 8]);

/// The mask of [`Soft8`]: bit `i` for lane `i`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct SoftMask(pub u8);

impl BitAnd for SoftMask {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        SoftMask(self.0 & o.0)
    }
}

impl BitOr for SoftMask {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        SoftMask(self.0 | o.0)
    }
}

impl Soft8 {
    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Self {
        Soft8(self.0.map(f))
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        Soft8(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
    #[inline(always)]
    fn test(self, o: Self, f: impl Fn(f32, f32) -> bool) -> SoftMask {
        let mut m = 0u8;
        for i in 0..8 {
            m |= u8::from(f(self.0[i], o.0[i])) << i;
        }
        SoftMask(m)
    }
}

macro_rules! soft_binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Soft8 {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
soft_binop!(Add, add, +);
soft_binop!(Sub, sub, -);
soft_binop!(Mul, mul, *);
soft_binop!(Div, div, /);

impl Neg for Soft8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl Real for Soft8 {
    type Mask = SoftMask;
    #[inline(always)]
    fn splat(x: f32) -> Self {
        Soft8([x; 8])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f32::sqrt)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.zip(o, Real::min)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.zip(o, Real::max)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        self.zip(sign, f32::copysign)
    }
    #[inline(always)]
    fn lt(self, o: Self) -> SoftMask {
        self.test(o, |a, b| a < b)
    }
    #[inline(always)]
    fn le(self, o: Self) -> SoftMask {
        self.test(o, |a, b| a <= b)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> SoftMask {
        self.test(o, |a, b| a > b)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> SoftMask {
        self.test(o, |a, b| a >= b)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> SoftMask {
        self.test(o, |a, b| a == b)
    }
    #[inline(always)]
    fn select(m: SoftMask, a: Self, b: Self) -> Self {
        Soft8(std::array::from_fn(|i| {
            if m.0 >> i & 1 == 1 {
                a.0[i]
            } else {
                b.0[i]
            }
        }))
    }
}

impl Lanes8 for Soft8 {
    #[inline(always)]
    fn load(a: &F8) -> Self {
        Soft8(a.0)
    }
    #[inline(always)]
    fn store(self, a: &mut F8) {
        a.0 = self.0;
    }
    #[inline(always)]
    fn load_bits(a: &U8) -> Self {
        Soft8(a.0.map(f32::from_bits))
    }
    #[inline(always)]
    fn store_bits(self, a: &mut U8) {
        a.0 = self.0.map(f32::to_bits);
    }
    #[inline(always)]
    fn splat_bits(x: u32) -> Self {
        Soft8([f32::from_bits(x); 8])
    }
    #[inline(always)]
    fn lt_bits(self, o: Self) -> SoftMask {
        let mut m = 0u8;
        for i in 0..8 {
            m |= u8::from((self.0[i].to_bits() as i32) < (o.0[i].to_bits() as i32)) << i;
        }
        SoftMask(m)
    }
    #[inline(always)]
    fn bits(m: SoftMask) -> u32 {
        u32::from(m.0)
    }
    #[inline(always)]
    fn mask_from_bits(bits: u32) -> SoftMask {
        SoftMask(bits as u8)
    }
}
