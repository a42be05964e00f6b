//! The binning pass's per-triangle test on eight triangles at once (AVX2): which of them have
//! a vertex outside (to be clipped the scalar way), which have area and a sample in their
//! bounding box, which face the eye, and the tiles their boxes touch — the same integers as
//! [`crate::raster::footprint`] and [`TileGrid::tile_x`](crate::tiles::TileGrid::tile_x),
//! computed in `i32` and `i64` lanes (exact; `tests` checks them against the scalar code).
//!
//! A dense mesh bins a million triangles a frame, most of them a sample or two across: the
//! scalar test (a signed area in `i64`, a bounding box, its first and last samples and tiles)
//! was most of the binning time.

use crate::raster::{ScreenVertex, SUBPIXEL_BITS};
use std::arch::x86_64::*;

// The sample shifts below are written for 8 subpixel bits.
const _: () = assert!(SUBPIXEL_BITS == 8);

/// Eight triangles' footprints, bit `k` or entry `k` for triangle `k`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct Bins8 {
    /// A vertex is outside the near plane or the guard band: the rest is not meaningful.
    pub outside: u8,
    /// The triangle has area and its bounding box holds a sample centre of the grid.
    pub covers: u8,
    /// Counter-clockwise as seen (its front faces the eye).
    pub front: u8,
    /// First tile column of the bounding box.
    pub tx0: [i32; 8],
    /// Last tile column.
    pub tx1: [i32; 8],
    /// First tile row.
    pub ty0: [i32; 8],
    /// Last tile row.
    pub ty1: [i32; 8],
}

/// The x, y and outcode lanes of corner `j` of the eight triangles: each vertex is one
/// 16-byte load (`x, y, key, outside`), the eight are transposed in registers.
///
#[target_feature(enable = "avx2")]
#[inline]
fn corner(tris: &[[u32; 3]; 8], vertices: &[ScreenVertex], j: usize) -> [__m256i; 3] {
    let load = |k: usize| {
        let v: *const ScreenVertex = &vertices[tris[k][j] as usize];
        // SAFETY: `v` is a valid reference to a 16-byte `repr(C)` vertex.
        unsafe { _mm_loadu_si128(v.cast()) }
    };
    let (r0, r1, r2, r3) = (load(0), load(1), load(2), load(3));
    let (r4, r5, r6, r7) = (load(4), load(5), load(6), load(7));
    let a0 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(r0), r4);
    let a1 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(r1), r5);
    let a2 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(r2), r6);
    let a3 = _mm256_inserti128_si256::<1>(_mm256_castsi128_si256(r3), r7);
    // [x0 x1 y0 y1 | x4 x5 y4 y5], [key0 key1 out0 out1 | …], the same for 2, 3 and 6, 7.
    let t0 = _mm256_unpacklo_epi32(a0, a1);
    let t1 = _mm256_unpackhi_epi32(a0, a1);
    let t2 = _mm256_unpacklo_epi32(a2, a3);
    let t3 = _mm256_unpackhi_epi32(a2, a3);
    [
        _mm256_unpacklo_epi64(t0, t2),
        _mm256_unpackhi_epi64(t0, t2),
        _mm256_unpackhi_epi64(t1, t3),
    ]
}

/// The low bit of each 64-bit lane of `m` (all ones or all zeros), as four bits.
///
#[target_feature(enable = "avx2")]
#[inline]
fn mask64(m: __m256i) -> u32 {
    _mm256_movemask_pd(_mm256_castsi256_pd(m)) as u32
}

/// Four bits of the even triangles (0, 2, 4, 6) and four of the odd ones, interleaved into
/// eight.
fn interleave(even: u32, odd: u32) -> u8 {
    let mut m = 0u8;
    for i in 0..4 {
        m |= (((even >> i) & 1) << (2 * i)) as u8;
        m |= (((odd >> i) & 1) << (2 * i + 1)) as u8;
    }
    m
}

/// The footprints of `tris` (vertex indices into `vertices`) in a `w × h` sample grid cut into
/// tiles of `2^shift_w × 2^shift_h` samples.
///
/// (A target-feature function: calling it is `unsafe` where AVX2 is not known to be available.)
#[target_feature(enable = "avx2")]
pub(crate) fn bins8(
    tris: &[[u32; 3]; 8],
    vertices: &[ScreenVertex],
    w: u32,
    h: u32,
    (shift_w, shift_h): (u32, u32),
) -> Bins8 {
    let [x0, y0, o0] = corner(tris, vertices, 0);
    let [x1, y1, o1] = corner(tris, vertices, 1);
    let [x2, y2, o2] = corner(tris, vertices, 2);
    let zero = _mm256_setzero_si256();
    let outside = _mm256_or_si256(_mm256_or_si256(o0, o1), o2);
    let outside = !_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(outside, zero)));
    // Twice the signed area, (x1 − x0)(y2 − y0) − (y1 − y0)(x2 − x0), in i64: the differences
    // fit i32 inside the guard band, the products do not. `mul_epi32` multiplies the low
    // (even) lanes of each 64-bit pair; the odd lanes are shifted down first.
    let (dx1, dy2) = (_mm256_sub_epi32(x1, x0), _mm256_sub_epi32(y2, y0));
    let (dy1, dx2) = (_mm256_sub_epi32(y1, y0), _mm256_sub_epi32(x2, x0));
    let area = |a: __m256i, b: __m256i, c: __m256i, d: __m256i| {
        _mm256_sub_epi64(_mm256_mul_epi32(a, b), _mm256_mul_epi32(c, d))
    };
    let odd = |v: __m256i| _mm256_srli_epi64::<32>(v);
    let area_even = area(dx1, dy2, dy1, dx2);
    let area_odd = area(odd(dx1), odd(dy2), odd(dy1), odd(dx2));
    let flat = interleave(
        mask64(_mm256_cmpeq_epi64(area_even, zero)),
        mask64(_mm256_cmpeq_epi64(area_odd, zero)),
    );
    let front = interleave(
        mask64(_mm256_cmpgt_epi64(zero, area_even)),
        mask64(_mm256_cmpgt_epi64(zero, area_odd)),
    );
    // The bounding box's first and last sample centres, clamped to the grid.
    let min3 = |a, b, c| _mm256_min_epi32(_mm256_min_epi32(a, b), c);
    let max3 = |a, b, c| _mm256_max_epi32(_mm256_max_epi32(a, b), c);
    let half = 1i32 << (SUBPIXEL_BITS - 1);
    let up = _mm256_set1_epi32((1 << SUBPIXEL_BITS) - 1 - half);
    let down = _mm256_set1_epi32(half);
    let first = |c| _mm256_max_epi32(_mm256_srai_epi32::<8>(_mm256_add_epi32(c, up)), zero);
    let last = |c, n: u32| {
        let l = _mm256_srai_epi32::<8>(_mm256_sub_epi32(c, down));
        _mm256_min_epi32(l, _mm256_set1_epi32(n as i32 - 1))
    };
    let i0 = first(min3(x0, x1, x2));
    let i1 = last(max3(x0, x1, x2), w);
    let j0 = first(min3(y0, y1, y2));
    let j1 = last(max3(y0, y1, y2), h);
    let empty = _mm256_or_si256(_mm256_cmpgt_epi32(i0, i1), _mm256_cmpgt_epi32(j0, j1));
    let empty = _mm256_movemask_ps(_mm256_castsi256_ps(empty)) as u8;
    // Where the box holds samples they lie in the grid, so the tiles need no clamping.
    let tile = |v, s: u32| _mm256_srlv_epi32(v, _mm256_set1_epi32(s as i32));
    let store = |v| {
        let mut a = [0i32; 8];
        // SAFETY: `a` holds eight i32.
        unsafe { _mm256_storeu_si256(a.as_mut_ptr().cast(), v) };
        a
    };
    Bins8 {
        outside: outside as u8,
        covers: !(flat | empty),
        front,
        tx0: store(tile(i0, shift_w)),
        tx1: store(tile(i1, shift_w)),
        ty0: store(tile(j0, shift_h)),
        ty1: store(tile(j1, shift_h)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::{footprint, OUT_GUARD, OUT_NEAR};
    use crate::tiles::TileGrid;

    /// A small deterministic generator (xorshift).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn range(&mut self, lo: i64, hi: i64) -> i32 {
            (lo + (self.next() % (hi - lo) as u64) as i64) as i32
        }
    }

    /// Random triangles — tiny ones, slivers, degenerate ones, huge ones reaching the guard
    /// band, some off the grid, some with vertices outside — give the scalar footprint and
    /// tiles, bit for bit.
    #[test]
    fn matches_scalar_footprint() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let grid = TileGrid::new(1920, 1080, crate::aa::SampleGrid::new(1));
        let shifts = grid.shifts().unwrap();
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        let mut vertices = Vec::new();
        for _ in 0..30_000 {
            let size: i64 = match r.next() % 4 {
                0 => 600,
                1 => 4000,
                2 => 200_000,
                _ => 1 << 27,
            };
            let cx = r.range(-50_000, 1920 * 256 + 50_000) as i64;
            let cy = r.range(-50_000, 1080 * 256 + 50_000) as i64;
            let clamp = |v: i64| v.clamp(-(1 << 27), 1 << 27) as i32;
            let outside = match r.next() % 20 {
                0 => OUT_NEAR,
                1 => OUT_GUARD,
                _ => 0,
            };
            vertices.push(ScreenVertex {
                x: clamp(cx + r.range(-size, size + 1) as i64),
                y: clamp(cy + r.range(-size, size + 1) as i64),
                key: 1.0,
                outside,
            });
        }
        let n = vertices.len() as u64;
        let mut cases = 0;
        for round in 0..20_000 {
            let tris: [[u32; 3]; 8] = std::array::from_fn(|k| {
                let a = (r.next() % n) as u32;
                // Neighbours (small triangles), repeats (no area) and random far vertices.
                let pick = |r: &mut Rng| match r.next() % 8 {
                    0 => a,
                    1..=5 => ((a as u64 + 1 + r.next() % 3) % n) as u32,
                    _ => (r.next() % n) as u32,
                };
                let (b, c) = (pick(&mut r), pick(&mut r));
                if round % 3 == 0 && k % 2 == 0 {
                    [a, c, b]
                } else {
                    [a, b, c]
                }
            });
            // SAFETY: AVX2 was detected above.
            let got = unsafe { bins8(&tris, &vertices, grid.grid_w, grid.grid_h, shifts) };
            for (k, t) in tris.iter().enumerate() {
                let v = t.map(|i| vertices[i as usize]);
                let out = v.iter().any(|v| v.outside != 0);
                assert_eq!(got.outside >> k & 1 == 1, out, "outside, {v:?}");
                if out {
                    continue;
                }
                let want = footprint(&v, grid.grid_w, grid.grid_h);
                assert_eq!(got.covers >> k & 1 == 1, want.is_some(), "covers, {v:?}");
                if let Some(f) = want {
                    cases += 1;
                    assert_eq!(got.front >> k & 1 == 1, f.front, "front, {v:?}");
                    let tiles = (
                        grid.tile_x(f.i0),
                        grid.tile_x(f.i1),
                        grid.tile_y(f.j0),
                        grid.tile_y(f.j1),
                    );
                    let simd = (got.tx0[k], got.tx1[k], got.ty0[k], got.ty1[k]);
                    let simd = (simd.0 as u32, simd.1 as u32, simd.2 as u32, simd.3 as u32);
                    assert_eq!(simd, tiles, "tiles, {v:?}");
                }
            }
        }
        // Enough of every kind: the generator is not degenerate.
        assert!(cases > 20_000, "{cases} covering triangles");
    }
}
