//! A small deterministic generator (xorshift) for the unit tests of the SIMD kernels and of
//! [`crate::spot_cull`] (the integration tests' `common::rng` is not reachable from a unit
//! test).

/// Xorshift64 state; any non-zero seed.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// A value in `lo..hi`.
    pub fn range(&mut self, lo: i64, hi: i64) -> i32 {
        (lo + (self.next() % (hi - lo) as u64) as i64) as i32
    }
}
