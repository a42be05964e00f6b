//! Where in a pixel each sample goes: the centre for one sample; for `n > 1` one jittered
//! point in each cell of an `a × b` grid (`a·b = n`, `a` the largest divisor of `n` not above
//! `√n`, `a` columns by `b` rows), the jitter a hash of `(x, y, sample, seed)`.
//!
//! A hash, not a random-number generator: a sample's position depends on nothing but its own
//! coordinates, so the image is the same bytes for any thread count and tile order.

/// The seed mixed into every sample hash (any fixed value; changing it changes the noise).
const SEED: u64 = 0x5048_4f4e_4731_0001;

/// SplitMix64's increment (the golden ratio in 64 bits): steps the state per sample.
const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;
/// SplitMix64's first finaliser multiplier.
const MIX1: u64 = 0xBF58_476D_1CE4_E5B9;
/// SplitMix64's second finaliser multiplier.
const MIX2: u64 = 0x94D0_49BB_1331_11EB;
/// 24 bits: the precision of an `f32` in [0, 1).
const BITS_24: u64 = 0xFF_FFFF;
/// The largest `f32` below 1 (samples stay inside their pixel).
const BELOW_ONE: f32 = 1.0 - f32::EPSILON / 2.0;

/// The pixel centre offset of the single-sample case.
const CENTRE: f32 = 0.5;

/// Scale from a 24-bit integer to `[0, 1)`.
const UNIT_24: f32 = 1.0 / (1 << 24) as f32;

/// The stratification of `n` samples per pixel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Strata {
    /// Samples per pixel.
    pub samples: u32,
    /// Grid columns (`a`).
    pub columns: u32,
    /// Grid rows (`b = n / a`).
    pub rows: u32,
}

impl Strata {
    /// The grid for `samples` (at least 1).
    pub fn new(samples: u32) -> Strata {
        let n = samples.max(1);
        let mut a = (n as f64).sqrt() as u32;
        // Guard the float square root on both sides, then walk down to a divisor.
        while a * a > n {
            a -= 1;
        }
        while (a + 1) * (a + 1) <= n {
            a += 1;
        }
        // `is_multiple_of` is newer than the workspace's rust-version (1.85).
        #[allow(clippy::manual_is_multiple_of)]
        while n % a != 0 {
            a -= 1;
        }
        Strata {
            samples: n,
            columns: a,
            rows: n / a,
        }
    }

    /// The offset inside pixel `(x, y)` (in `[0, 1)²`, from its top-left corner) of `sample`.
    #[inline]
    pub fn offset(&self, x: u32, y: u32, sample: u32) -> (f32, f32) {
        if self.samples == 1 {
            return (CENTRE, CENTRE);
        }
        let h = hash(x, y, sample);
        // Two independent 24-bit fractions from the top and the low bits of the hash.
        let jx = (h >> 40) as u32 as f32 * UNIT_24;
        let jy = ((h >> 8) & BITS_24) as u32 as f32 * UNIT_24;
        let (col, row) = (sample % self.columns, sample / self.columns);
        // Clamp below 1: (col + jx) / a rounds up to 1.0 in rare cases.
        let ox = ((col as f32 + jx) / self.columns as f32).min(BELOW_ONE);
        let oy = ((row as f32 + jy) / self.rows as f32).min(BELOW_ONE);
        (ox, oy)
    }
}

/// A 64-bit hash of a sample's coordinates (the SplitMix64 finaliser over a packed key).
#[inline]
fn hash(x: u32, y: u32, sample: u32) -> u64 {
    let key = (u64::from(x) << 32 | u64::from(y)) ^ SEED;
    let mut z = key
        .wrapping_add(u64::from(sample).wrapping_mul(GOLDEN_GAMMA))
        .wrapping_add(GOLDEN_GAMMA);
    z = (z ^ (z >> 30)).wrapping_mul(MIX1);
    z = (z ^ (z >> 27)).wrapping_mul(MIX2);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// n = 12: √12 ≈ 3.46, the largest divisor ≤ 3.46 is 3, so 3 columns × 4 rows; a prime n
    /// = 7 gives 1 × 7; a square n = 16 gives 4 × 4.
    #[test]
    fn grid_shape() {
        assert_eq!((Strata::new(12).columns, Strata::new(12).rows), (3, 4));
        assert_eq!((Strata::new(7).columns, Strata::new(7).rows), (1, 7));
        assert_eq!((Strata::new(16).columns, Strata::new(16).rows), (4, 4));
        assert_eq!((Strata::new(1).columns, Strata::new(1).rows), (1, 1));
    }

    /// One sample sits at the pixel centre.
    #[test]
    fn single_sample_is_the_centre() {
        assert_eq!(Strata::new(1).offset(7, 9, 0), (0.5, 0.5));
    }

    /// Each of the 4 samples of a 2 × 2 grid lies in its own quarter of the pixel.
    #[test]
    fn samples_are_stratified() {
        let s = Strata::new(4);
        for (x, y) in [(0, 0), (13, 2), (1919, 1079)] {
            for k in 0..4 {
                let (ox, oy) = s.offset(x, y, k);
                let (col, row) = ((k % 2) as f32, (k / 2) as f32);
                assert!(ox >= col * 0.5 && ox < (col + 1.0) * 0.5, "{ox}");
                assert!(oy >= row * 0.5 && oy < (row + 1.0) * 0.5, "{oy}");
            }
        }
    }

    /// Neighbouring pixels get different jitter (the hash mixes x and y).
    #[test]
    fn jitter_differs_between_pixels() {
        let s = Strata::new(4);
        assert_ne!(s.offset(10, 10, 0), s.offset(11, 10, 0));
        assert_ne!(s.offset(10, 10, 0), s.offset(10, 11, 0));
    }
}
