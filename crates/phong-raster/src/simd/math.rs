//! `log2`, `exp2` and `pow` on sixteen lanes, accurate to a few ulp (no table, no approximation
//! beyond `f32` rounding; the polynomials are evaluated by Estrin's scheme for a short
//! dependency chain): the formula may not be approximated, so `max(0, r·v)^α` needs a real
//! power.
//!
//! The polynomials are Cephes' (`logf.c`, `exp2f.c`, S. L. Moshier), minimax fits on the
//! reduced ranges below; `tests` checks them against `f64` over the whole range the shader uses.

use super::{LaneMask, Lanes};

/// `√2`: mantissas above it are halved so the reduced argument lies in `[√½ − 1, √2 − 1]`.
const SQRT_2: f32 = std::f32::consts::SQRT_2;
/// `log2(e)`.
const LOG2_E: f32 = std::f32::consts::LOG2_E;
/// The smallest normal `f32`; smaller inputs are scaled by `2^23` first.
const MIN_NORMAL: f32 = f32::MIN_POSITIVE;
/// `2^23`, the scale that lifts a subnormal into the normal range.
const SUBNORMAL_SCALE: f32 = 8_388_608.0;
/// The exponent that [`SUBNORMAL_SCALE`] adds.
const SUBNORMAL_EXPONENT: f32 = 23.0;
/// Below this power of two `exp2` flushes to 0 (the result would be subnormal).
const EXP2_MIN: f32 = -126.0;
/// Above this power of two `exp2` saturates (the result would overflow).
const EXP2_MAX: f32 = 127.0;

/// Cephes `logf` polynomial for `ln(1 + f) − f + f²/2 = f³·P(f)`, highest degree first.
const LOG_P: [f32; 9] = [
    7.037_683_6e-2,
    -1.151_461e-1,
    1.167_699_9e-1,
    -1.242_014_1e-1,
    1.424_932_3e-1,
    -1.666_805_8e-1,
    2.000_071_4e-1,
    -2.499_999_4e-1,
    3.333_333e-1,
];

/// Cephes `exp2f` polynomial: `2^g − 1 = g·P(g)` for `g` in `[−½, ½]`, highest degree first.
const EXP2_P: [f32; 6] = [
    1.535_336_2e-4,
    1.339_887_4e-3,
    9.618_437e-3,
    5.550_332_5e-2,
    2.402_264_8e-1,
    6.931_472e-1,
];

/// `c` (highest degree first) at `x`, `x2 = x²`, by Estrin's scheme: pairs `c·x + c'` in
/// parallel, then pairs of pairs with `x²`, `x⁴`, `x⁸`: four dependent steps where Horner's rule
/// takes eight, for the same polynomial (it rounds differently, within the tests' bounds). The
/// power sits on the longest dependency chain of the light loop, whose latency, not its
/// operation count, bounds a group's time.
#[inline(always)]
fn estrin9<V: Lanes>(x: V, x2: V, c: &[f32; 9]) -> V {
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    // Degrees: c[8] + c[7]x, c[6] + c[5]x, c[4] + c[3]x, c[2] + c[1]x, and c[0]x⁸.
    let p10 = V::splat(c[7]).mul_add(x, V::splat(c[8]));
    let p32 = V::splat(c[5]).mul_add(x, V::splat(c[6]));
    let p54 = V::splat(c[3]).mul_add(x, V::splat(c[4]));
    let p76 = V::splat(c[1]).mul_add(x, V::splat(c[2]));
    let q0 = p32.mul_add(x2, p10);
    let q1 = p76.mul_add(x2, p54);
    let r = q1.mul_add(x4, q0);
    V::splat(c[0]).mul_add(x8, r)
}

/// [`estrin9`] for six coefficients: three dependent steps where Horner's rule takes five.
#[inline(always)]
fn estrin6<V: Lanes>(x: V, c: &[f32; 6]) -> V {
    let x2 = x * x;
    let x4 = x2 * x2;
    let p10 = V::splat(c[4]).mul_add(x, V::splat(c[5]));
    let p32 = V::splat(c[2]).mul_add(x, V::splat(c[3]));
    let p54 = V::splat(c[0]).mul_add(x, V::splat(c[1]));
    let q0 = p32.mul_add(x2, p10);
    p54.mul_add(x4, q0)
}

/// `log2(x)` for positive finite `x` (subnormals included); 0 gives a large negative number
/// that [`pow0`] never uses.
#[inline(always)]
pub fn log2<V: Lanes>(x: V) -> V {
    let tiny = x.lt(V::splat(MIN_NORMAL));
    let x = V::select(tiny, x * V::splat(SUBNORMAL_SCALE), x);
    let (mut e, mut m) = x.split_exponent();
    e = V::select(tiny, e - V::splat(SUBNORMAL_EXPONENT), e);
    // Fold m from [1, 2) into [√½, √2) so that f = m − 1 is small on both sides of 0.
    let big = m.gt(V::splat(SQRT_2));
    m = V::select(big, m * V::splat(0.5), m);
    e = V::select(big, e + V::splat(1.0), e);
    let f = m - V::splat(1.0);
    let z = f * f;
    let p = estrin9(f, z, &LOG_P);
    // ln(1 + f) = f − f²/2 + f³·P(f).
    let tail = p * f * z - V::splat(0.5) * z;
    let ln_m = f + tail;
    ln_m.mul_add(V::splat(LOG2_E), e)
}

/// `2^t` for finite `t`: 0 below `2^−126`, saturating at `2^127·(1+…)` above.
#[inline(always)]
pub fn exp2<V: Lanes>(t: V) -> V {
    let underflow = t.lt(V::splat(EXP2_MIN));
    let t = t.min(V::splat(EXP2_MAX)).max(V::splat(EXP2_MIN));
    let n = t.round();
    let g = t - n;
    let p = estrin6(g, &EXP2_P);
    let two_g = p.mul_add(g, V::splat(1.0));
    V::select(underflow, V::splat(0.0), two_g.scale_pow2(n))
}

/// `x^y` for `x ≥ 0`, `y ≥ 0`, with `0^0 = 1` and `0^y = 0` for `y > 0` (the model's `pow0`).
#[inline(always)]
pub fn pow0<V: Lanes>(x: V, y: V) -> V {
    let zero = V::splat(0.0);
    let one = V::splat(1.0);
    let r = exp2(y * log2(x));
    let r = V::select(x.eq(zero), zero, r);
    V::select(y.eq(zero), one, r)
}

/// The largest exponent [`powi`] is used for: its error grows with the exponent (below
/// `n·2⁻²⁴` relative; 256 keeps it under `1.6·10⁻⁵`).
pub const POWI_MAX: u32 = 256;

/// `x^n` for `x ≥ 0` and a whole `n ≥ 1`, by repeated squaring: `⌊log₂ n⌋` squarings and one
/// multiply per further set bit of `n` (7 multiplies for `n = 128`, where [`pow0`]'s `log2` and
/// `exp2` take about fifty operations). The relative error is below `n·2⁻²⁴` (each product
/// rounds once and the rounding of a factor is raised to its power), subnormal results
/// included; [`pow0`] is within a few ulp.
#[inline(always)]
pub fn powi<V: Lanes>(x: V, n: u32) -> V {
    debug_assert!(n >= 1);
    let mut base = x;
    let mut e = n;
    while e & 1 == 0 {
        base = base * base;
        e >>= 1;
    }
    let mut acc = base;
    e >>= 1;
    while e != 0 {
        base = base * base;
        if e & 1 != 0 {
            acc = acc * base;
        }
        e >>= 1;
    }
    acc
}

/// The whole exponent `n` in `0..=POWI_MAX` that every lane of `y` holds, if they all hold the
/// same one: a group of samples on one material with the integer shininess most scenes give.
#[inline(always)]
pub fn whole_exponent<V: Lanes>(y: V) -> Option<u32> {
    let y0 = y.to_array()[0];
    whole(y0).filter(|_| !(!y.eq(V::splat(y0))).any())
}

/// `y` as a whole exponent in `0..=POWI_MAX`, if it is one.
#[inline(always)]
pub fn whole(y: f32) -> Option<u32> {
    (y >= 0.0 && y <= POWI_MAX as f32 && y.fract() == 0.0).then_some(y as u32)
}

/// `x^y` for `x ≥ 0` as [`pow0`] defines it, where `whole` is [`whole_exponent`] of `y`:
/// [`powi`] for whole exponents (`x⁰ = 1`, `0⁰` included), [`pow0`] otherwise.
#[inline(always)]
pub fn pow_whole_or<V: Lanes>(x: V, y: V, whole: Option<u32>) -> V {
    match whole {
        Some(0) => V::splat(1.0),
        Some(n) => powi(x, n),
        None => pow0(x, y),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::portable::Portable;

    /// Relative error of `got` against the `f64` value `want`.
    fn rel(got: f32, want: f64) -> f64 {
        ((got as f64 - want) / want).abs()
    }

    /// `log2` over 24 octaves and the subnormals: the absolute error is within 2 ulp of 1
    /// (log2 near 1 is near 0, so an absolute bound is the meaningful one there).
    #[test]
    fn log2_accuracy() {
        let mut worst = 0.0f64;
        let mut x = 1e-40f32;
        while x < 1e8 {
            let got = log2(Portable::splat(x)).0[0];
            let want = (x as f64).log2();
            let err = (got as f64 - want).abs() / want.abs().max(1.0);
            worst = worst.max(err);
            x *= 1.000_37;
        }
        assert!(worst < 2.5e-7, "worst log2 error {worst:e}");
    }

    /// `exp2` over its whole normal range: relative error within 2 ulp (2.4e-7).
    #[test]
    fn exp2_accuracy() {
        let mut worst = 0.0f64;
        let mut t = -125.9f32;
        while t < 127.0 {
            let got = exp2(Portable::splat(t)).0[0];
            worst = worst.max(rel(got, (t as f64).exp2()));
            t += 0.000_917;
        }
        assert!(worst < 2.4e-7, "worst exp2 error {worst:e}");
    }

    /// `pow0` against `f64::powf` for the shader's inputs: cosines in (0, 1], exponents up to
    /// 1000. The error of `y·log2(x)` grows with `|y·log2 x|`, so the bound is relative to the
    /// size of the exponent: `1e-7·(1 + |y·log2 x|)` where the result is not subnormal.
    #[test]
    fn pow_accuracy() {
        let mut x = 1e-6f32;
        while x <= 1.0 {
            for y in [0.5f32, 1.0, 2.0, 7.3, 32.0, 128.0, 1000.0] {
                let want = (x as f64).powf(y as f64);
                if want < 1e-37 {
                    continue;
                }
                let got = pow0(Portable::splat(x), Portable::splat(y)).0[0];
                let size = (y as f64 * (x as f64).log2()).abs();
                assert!(
                    rel(got, want) < 1e-7 * (1.0 + size),
                    "pow({x}, {y}) = {got}, want {want}"
                );
            }
            x *= 1.001_3;
        }
    }

    /// The rules of `0^y`: `0^0 = 1`, `0^y = 0` for `y > 0`, and `x^0 = 1`.
    #[test]
    fn pow_zero_rules() {
        let r = pow0(Portable::splat(0.0), Portable::splat(0.0)).0[0];
        assert_eq!(r, 1.0);
        let r = pow0(Portable::splat(0.0), Portable::splat(3.0)).0[0];
        assert_eq!(r, 0.0);
        let r = pow0(Portable::splat(0.37), Portable::splat(0.0)).0[0];
        assert_eq!(r, 1.0);
        let r = pow0(Portable::splat(1.0), Portable::splat(64.0)).0[0];
        assert_eq!(r, 1.0);
    }

    /// `powi` against `f64::powf` for every exponent it is used for, cosines in (0, 1] and a
    /// few above 1: within `n·2⁻²⁴` relative wherever the result is normal; `0ⁿ = 0`.
    #[test]
    fn powi_accuracy() {
        for n in 1..=POWI_MAX {
            let mut x = 1e-3f32;
            while x <= 1.01 {
                let want = (x as f64).powi(n as i32);
                let got = powi(Portable::splat(x), n).0[0];
                if want >= f32::MIN_POSITIVE as f64 && want < f32::MAX as f64 {
                    let bound = n as f64 * f32::EPSILON as f64 / 2.0;
                    assert!(rel(got, want) <= bound, "{x}^{n} = {got}, want {want}");
                }
                x *= 1.013;
            }
            assert_eq!(powi(Portable::splat(0.0), n).0[0], 0.0);
        }
    }

    /// `whole_exponent` finds a shared whole exponent and nothing else, and `pow_whole_or`
    /// keeps `pow0`'s rules and values.
    #[test]
    fn whole_exponents() {
        assert_eq!(whole_exponent(Portable::splat(32.0)), Some(32));
        assert_eq!(whole_exponent(Portable::splat(0.0)), Some(0));
        assert_eq!(
            whole_exponent(Portable::splat(POWI_MAX as f32)),
            Some(POWI_MAX)
        );
        assert_eq!(whole_exponent(Portable::splat(POWI_MAX as f32 + 1.0)), None);
        assert_eq!(whole_exponent(Portable::splat(7.5)), None);
        assert_eq!(whole_exponent(Portable::splat(f32::NAN)), None);
        let mixed = Portable::from_fn(|l| if l == 5 { 16.0 } else { 32.0 });
        assert_eq!(whole_exponent(mixed), None);
        for (x, y) in [
            (0.0f32, 0.0f32),
            (0.0, 3.0),
            (0.37, 0.0),
            (0.8, 12.0),
            (0.5, 7.5),
        ] {
            let (xv, yv) = (Portable::splat(x), Portable::splat(y));
            let got = pow_whole_or(xv, yv, whole_exponent(yv)).0[0];
            let want = pow0(xv, yv).0[0];
            assert!(
                (got - want).abs() <= 1e-6 * want.abs(),
                "{x}^{y}: {got} vs {want}"
            );
        }
    }
}
