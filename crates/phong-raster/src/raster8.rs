//! The visibility pass's small triangles eight at a time (AVX2): the set-up of
//! [`crate::raster`]'s small-triangle path — snapped corners, orientation, the bounding box
//! clamped to the tile, the three edge functions with their fill-rule biases, `1/area` and the
//! barycentric scales — in `i32` and `f32` lanes, then every sample of each box (at most
//! [`SMALL_BOX`]) tested in lanes too. Only the samples a triangle covers are then visited, in
//! the triangles' order, for the depth test and the writes.
//!
//! A dense mesh bins over half a million triangles of a sample or two each into a frame's
//! tiles: drawn one by one, their set-up and the per-sample branches of their boxes were most of
//! the visibility pass. The lanes compute the scalar path's bits exactly — integers that fit
//! `i32` (the triangles taken here are under 64 samples across), and the same `f32` operations
//! in the same order (no fused multiply-adds) — and every other triangle (a larger box, a long
//! thin one) is drawn by [`draw_with_ids`] in its turn (without AVX2 the rasterizer draws them
//! all so). `tests` compares the two buffer for buffer.

use crate::geometry8::{corner, extent8, first_sample8, lanes_i32, last_sample8, Extent8};
use crate::raster::{
    draw_depth, draw_with_ids, ScreenVertex, TileTarget, SMALL_BOX, SUBPIXEL_BITS,
};
use std::arch::x86_64::*;

// The shifts below are written for 8 subpixel bits.
const _: () = assert!(SUBPIXEL_BITS == 8);

/// The most samples a box drawn in lanes holds.
const STEPS: usize = SMALL_BOX as usize;
// A lane's covered steps are 16 bits of a mask (the final loop of [`draw8`]).
const _: () = assert!(STEPS <= 16);

/// Eight lanes to an array.
///
/// # Safety
/// AVX must be available (it is inlined into [`draw8`]).
#[inline(always)]
unsafe fn lanes_f(v: __m256) -> [f32; 8] {
    let mut a = [0f32; 8];
    // SAFETY: `a` holds eight f32; AVX is available (the caller's contract).
    unsafe { _mm256_storeu_ps(a.as_mut_ptr(), v) };
    a
}

/// Draws the first `n` of the eight triangles `tris` (vertex indices into `vertices`, all
/// inside the guard band, as binned) with ids `ids` into `t`, in order: the same writes as
/// [`draw_with_ids`]`(&v, id, false, true, t)` for each in turn (no culling; the weights are
/// the triangle's own). With `IDS` false it draws into a depth-only target (a shadow map:
/// `t.ids` and `t.bary` empty, `ids` unread) the keys that
/// [`crate::raster::draw_triangle`]`(&v, 0, false, false, t)` draws.
///
/// Returns how many were drawn in lanes (the others by [`draw_with_ids`], or with `IDS` false
/// [`draw_depth`], or not at all where they certainly draw nothing): for tests.
///
/// (A target-feature function: calling it is `unsafe` where AVX2 is not known to be available.)
#[target_feature(enable = "avx2")]
pub(crate) fn draw8<const IDS: bool>(
    tris: &[[u32; 3]; 8],
    ids: &[u32; 8],
    n: usize,
    vertices: &[ScreenVertex],
    t: &mut TileTarget,
) -> u32 {
    // SAFETY: this function runs only with AVX2.
    let [x0, y0, k0, _] = unsafe { corner(tris, vertices, 0) };
    let [x1, y1, k1, _] = unsafe { corner(tris, vertices, 1) };
    let [x2, y2, k2, _] = unsafe { corner(tris, vertices, 2) };
    let s = _mm256_set1_epi32;
    let zero = _mm256_setzero_si256();
    // Only triangles under 64 samples across are drawn in lanes: every product below is exact
    // in i32 for them.
    let Extent8 {
        min_x,
        max_x,
        min_y,
        max_y,
        small,
        area,
    } = extent8([x0, x1, x2], [y0, y1, y2]);
    // Clockwise as drawn (negative area): vertices 1 and 2 change places.
    let swapped = _mm256_cmpgt_epi32(zero, area);
    let pick = |m: __m256i, a: __m256i, b: __m256i| {
        _mm256_castps_si256(_mm256_blendv_ps(
            _mm256_castsi256_ps(b),
            _mm256_castsi256_ps(a),
            _mm256_castsi256_ps(m),
        ))
    };
    let xs = [x0, pick(swapped, x2, x1), pick(swapped, x1, x2)];
    let ys = [y0, pick(swapped, y2, y1), pick(swapped, y1, y2)];
    let keys = [k0, pick(swapped, k2, k1), pick(swapped, k1, k2)].map(|k| _mm256_castsi256_ps(k));
    // The box's first and last samples, clamped to the tile.
    let r = t.rect;
    let i0 = _mm256_max_epi32(first_sample8(min_x), s(r.x0 as i32));
    let i1 = _mm256_min_epi32(last_sample8(max_x), s(r.x1 as i32 - 1));
    let j0 = _mm256_max_epi32(first_sample8(min_y), s(r.y0 as i32));
    let j1 = _mm256_min_epi32(last_sample8(max_y), s(r.y1 as i32 - 1));
    let bw = _mm256_add_epi32(_mm256_sub_epi32(i1, i0), s(1));
    let bh = _mm256_add_epi32(_mm256_sub_epi32(j1, j0), s(1));
    let nonempty = _mm256_and_si256(_mm256_cmpgt_epi32(bw, zero), _mm256_cmpgt_epi32(bh, zero));
    let count = _mm256_mullo_epi32(bw, bh);
    let has_area = _mm256_xor_si256(_mm256_cmpeq_epi32(area, zero), s(-1));
    let fits = _mm256_cmpgt_epi32(s(STEPS as i32 + 1), count);
    let in_lanes = _mm256_and_si256(
        _mm256_and_si256(small, nonempty),
        _mm256_and_si256(has_area, fits),
    );
    // The scalar path draws what the lanes do not, except what certainly draws nothing.
    let nothing = _mm256_and_si256(
        small,
        _mm256_xor_si256(_mm256_and_si256(nonempty, has_area), s(-1)),
    );
    let live = (1u32 << n) - 1;
    let in_lanes_bits = _mm256_movemask_ps(_mm256_castsi256_ps(in_lanes)) as u32 & live;
    let nothing_bits = _mm256_movemask_ps(_mm256_castsi256_ps(nothing)) as u32;
    let scalar_bits = live & !in_lanes_bits & !nothing_bits;
    if in_lanes_bits == 0 {
        // Larger triangles (a sphere mesh's): the set-up of the samples would go unused.
        draw_scalar::<IDS>(tris, ids, scalar_bits, vertices, t);
        return 0;
    }
    // Edge k runs from vertex k to vertex k+1; its function at the box's first sample, its
    // steps right (di) and down (dj), and its fill-rule bias (0 on top and left edges).
    let half = 1i32 << (SUBPIXEL_BITS - 1);
    let cx = _mm256_add_epi32(_mm256_slli_epi32::<8>(i0), s(half));
    let cy = _mm256_add_epi32(_mm256_slli_epi32::<8>(j0), s(half));
    let mut e = [zero; 3];
    let mut di = [zero; 3];
    let mut wrap = [zero; 3];
    let mut bias = [zero; 3];
    let bw1 = _mm256_sub_epi32(bw, s(1));
    for k in 0..3 {
        let (a, b) = (k, (k + 1) % 3);
        let dx = _mm256_sub_epi32(xs[b], xs[a]);
        let dy = _mm256_sub_epi32(ys[b], ys[a]);
        let top_left = _mm256_or_si256(
            _mm256_cmpgt_epi32(zero, dy),
            _mm256_and_si256(_mm256_cmpeq_epi32(dy, zero), _mm256_cmpgt_epi32(dx, zero)),
        );
        bias[k] = _mm256_xor_si256(top_left, s(-1));
        e[k] = _mm256_add_epi32(
            _mm256_sub_epi32(
                _mm256_mullo_epi32(dx, _mm256_sub_epi32(cy, ys[a])),
                _mm256_mullo_epi32(dy, _mm256_sub_epi32(cx, xs[a])),
            ),
            bias[k],
        );
        di[k] = _mm256_sub_epi32(zero, _mm256_slli_epi32::<8>(dy));
        // From the last sample of a row to the first of the next: one down, bw − 1 left.
        wrap[k] = _mm256_sub_epi32(_mm256_slli_epi32::<8>(dx), _mm256_mullo_epi32(bw1, di[k]));
    }
    let abs_area = _mm256_abs_epi32(area);
    let inv_area = _mm256_div_ps(_mm256_set1_ps(1.0), _mm256_cvtepi32_ps(abs_area));
    // The weights the shading pass reads, `(u·key, v·key)` of the triangle's own vertices 1
    // and 2: edge 2's function (0's where swapped) times `key1/area`, edge 0's (2's) times
    // `key2/area`.
    let su = _mm256_mul_ps(_mm256_castsi256_ps(k1), inv_area);
    let sv = _mm256_mul_ps(_mm256_castsi256_ps(k2), inv_area);
    let (bu, bv) = (
        pick(swapped, bias[0], bias[2]),
        pick(swapped, bias[2], bias[0]),
    );
    // Step through the boxes sample by sample, row-major, all lanes at once.
    let stride = r.width() as i32;
    let mut idx = _mm256_add_epi32(
        _mm256_mullo_epi32(_mm256_sub_epi32(j0, s(r.y0 as i32)), s(stride)),
        _mm256_sub_epi32(i0, s(r.x0 as i32)),
    );
    let idx_wrap = _mm256_sub_epi32(s(stride), bw1);
    let mut col = zero;
    let mut inside_bits = zero;
    let mut key = [[0f32; 8]; STEPS];
    let mut u = [[0f32; 8]; STEPS];
    let mut v = [[0f32; 8]; STEPS];
    let mut at = [[0i32; 8]; STEPS];
    // As many steps as the largest box drawn in lanes holds (most boxes of a dense mesh hold
    // two to four samples).
    // SAFETY (here and for the other `lanes_i32`, `lanes_f`): this function runs with AVX2.
    let steps = unsafe { lanes_i32(_mm256_and_si256(count, in_lanes)) }
        .into_iter()
        .max()
        .unwrap_or(0) as usize;
    for step in 0..steps.min(STEPS) {
        let valid = _mm256_cmpgt_epi32(count, s(step as i32));
        let or = _mm256_or_si256(_mm256_or_si256(e[0], e[1]), e[2]);
        let inside = _mm256_andnot_si256(_mm256_cmpgt_epi32(zero, or), valid);
        inside_bits = _mm256_or_si256(inside_bits, _mm256_and_si256(inside, s(1 << step)));
        // ((w1·k0 + w2·k1) + w0·k2) / area, w the edge functions less their biases.
        let w = |k: usize| _mm256_cvtepi32_ps(_mm256_sub_epi32(e[k], bias[k]));
        let sum = _mm256_add_ps(
            _mm256_add_ps(_mm256_mul_ps(w(1), keys[0]), _mm256_mul_ps(w(2), keys[1])),
            _mm256_mul_ps(w(0), keys[2]),
        );
        key[step] = unsafe { lanes_f(_mm256_mul_ps(sum, inv_area)) };
        if IDS {
            let (eu, ev) = (pick(swapped, e[0], e[2]), pick(swapped, e[2], e[0]));
            let weight = |e: __m256i, b: __m256i, scale| {
                _mm256_mul_ps(_mm256_cvtepi32_ps(_mm256_sub_epi32(e, b)), scale)
            };
            u[step] = unsafe { lanes_f(weight(eu, bu, su)) };
            v[step] = unsafe { lanes_f(weight(ev, bv, sv)) };
        }
        at[step] = unsafe { lanes_i32(idx) };
        // The next sample: one right, or the next row's first where this one ends a row.
        let next = _mm256_add_epi32(col, s(1));
        let wraps = _mm256_cmpeq_epi32(next, bw);
        col = _mm256_andnot_si256(wraps, next);
        for k in 0..3 {
            e[k] = _mm256_add_epi32(e[k], pick(wraps, wrap[k], di[k]));
        }
        idx = _mm256_add_epi32(idx, pick(wraps, idx_wrap, s(1)));
    }
    let inside_bits = unsafe { lanes_i32(inside_bits) };
    if scalar_bits == 0 {
        // Every triangle drawn is drawn in lanes: the covered samples of four lanes at a time
        // as one mask, lane-major (the triangles' order), so a batch's loop ends twice instead
        // of once a lane (each end a mispredicted branch where boxes cover 0–4 samples).
        for half in 0..2 {
            let mut m = 0u64;
            for q in 0..4 {
                let lane = half * 4 + q;
                let bits = if in_lanes_bits >> lane & 1 != 0 {
                    inside_bits[lane] as u32 as u64 & 0xffff
                } else {
                    0
                };
                m |= bits << (16 * q);
            }
            while m != 0 {
                let p = m.trailing_zeros() as usize;
                m &= m - 1;
                let (lane, step) = (half * 4 + p / 16, p % 16);
                write_sample::<IDS>(
                    t,
                    at[step][lane] as usize,
                    key[step][lane],
                    ids[lane],
                    [u[step][lane], v[step][lane]],
                );
            }
        }
        return in_lanes_bits.count_ones();
    }
    for (lane, &id) in ids.iter().enumerate().take(n) {
        let bit = 1u32 << lane;
        if in_lanes_bits & bit != 0 {
            let mut m = inside_bits[lane] as u32;
            while m != 0 {
                let step = m.trailing_zeros() as usize;
                m &= m - 1;
                let i = at[step][lane] as usize;
                write_sample::<IDS>(t, i, key[step][lane], id, [u[step][lane], v[step][lane]]);
            }
        } else if scalar_bits & bit != 0 {
            draw_scalar::<IDS>(tris, ids, bit, vertices, t);
        }
    }
    in_lanes_bits.count_ones()
}

/// The depth test and writes of one covered sample `i` of a triangle drawn in lanes: its key
/// `k`, and with `IDS` its id and weights.
#[inline(always)]
fn write_sample<const IDS: bool>(t: &mut TileTarget, i: usize, k: f32, id: u32, w: [f32; 2]) {
    // The depth test as selects (its outcome is a coin toss where a hilly mesh overlaps
    // itself). LLVM makes a branch of it all the same; `select_unpredictable` (two `cmov`s)
    // measured no faster on the dense mesh. (A NaN key fails it, as it must.)
    let pass = k > t.depth[i];
    if !IDS {
        if pass {
            t.depth[i] = k;
        }
        return;
    }
    let keep = (pass as u32).wrapping_sub(1);
    let (d, old_id, b) = (t.depth[i], t.ids[i], t.bary[i]);
    let pick =
        |new: f32, old: f32| f32::from_bits((new.to_bits() & !keep) | (old.to_bits() & keep));
    t.depth[i] = pick(k, d);
    t.ids[i] = (id & !keep) | (old_id & keep);
    t.bary[i] = [pick(w[0], b[0]), pick(w[1], b[1])];
}

/// Draws the triangles of `tris` whose bits `lanes` has the scalar way, in order.
#[inline(always)]
fn draw_scalar<const IDS: bool>(
    tris: &[[u32; 3]; 8],
    ids: &[u32; 8],
    mut lanes: u32,
    vertices: &[ScreenVertex],
    t: &mut TileTarget,
) {
    while lanes != 0 {
        let lane = lanes.trailing_zeros() as usize;
        lanes &= lanes - 1;
        let tri = tris[lane].map(|i| vertices[i as usize]);
        if IDS {
            draw_with_ids(&tri, ids[lane], false, true, t);
        } else {
            draw_depth(&tri, t);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::NO_BARY;
    use crate::test_rng::Rng;
    use crate::tiles::TileRect;

    /// Buffers of one tile.
    struct Buffers {
        depth: Vec<f32>,
        ids: Vec<u32>,
        bary: Vec<[f32; 2]>,
    }

    impl Buffers {
        fn new(n: usize) -> Buffers {
            Buffers {
                depth: vec![0.0; n],
                ids: vec![0; n],
                bary: vec![NO_BARY; n],
            }
        }
        fn target(&mut self, rect: TileRect) -> TileTarget<'_> {
            TileTarget {
                rect,
                depth: &mut self.depth,
                ids: &mut self.ids,
                bary: &mut self.bary,
            }
        }
    }

    /// Random triangles in and around a tile — mostly a few samples across, with corners on
    /// the half-sample lattice (edges through sample centres, the fill rule's cases), some
    /// degenerate, some larger or long and thin (the scalar path's), both orientations, keys
    /// that make them overlap — drawn eight at a time give the very buffers that drawing them
    /// one by one gives (depth keys and weights compared as bits; NaN weights included), in
    /// batches drawn wholly in lanes and in batches that mix in larger triangles.
    #[test]
    fn draws_what_the_scalar_path_draws() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let rect = TileRect {
            x0: 64,
            y0: 128,
            x1: 128,
            y1: 184,
        };
        let n = (rect.width() * rect.height()) as usize;
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let (mut in_lanes, mut drawn) = (0u32, 0usize);
        for round in 0..400 {
            let mut vertices = Vec::new();
            let mut tris = Vec::new();
            for _ in 0..64 {
                // A centre near the tile (some outside it), and corners around it.
                let cx = rng.range(60 * 256, 132 * 256);
                let cy = rng.range(124 * 256, 188 * 256);
                // Every fourth round only small ones, so that whole batches are drawn in lanes
                // (the final loop's one-mask path; the other rounds' batches mostly mix in a
                // larger triangle, the per-lane path).
                let spread = match rng.next() % 8 {
                    _ if round % 4 == 3 => 3 * 128,
                    0 => 40 * 256,
                    1 => 8 * 256,
                    2 | 3 => 3 * 256,
                    _ => 3 * 128,
                };
                let lattice = rng.next().is_multiple_of(3);
                let base = vertices.len() as u32;
                for _ in 0..3 {
                    let mut x = cx + rng.range(-spread, spread + 1);
                    let mut y = cy + rng.range(-spread, spread + 1);
                    if lattice {
                        x = x >> 7 << 7;
                        y = y >> 7 << 7;
                    }
                    let key = 0.01 + (rng.next() % 1000) as f32 * 1e-3;
                    vertices.push(ScreenVertex {
                        x,
                        y,
                        key,
                        outside: 0,
                    });
                }
                if rng.next().is_multiple_of(16) {
                    // Degenerate: two equal corners.
                    vertices[base as usize + 2] = vertices[base as usize + 1];
                }
                tris.push([base, base + 1, base + 2]);
            }
            let mut one = Buffers::new(n);
            let mut eight = Buffers::new(n);
            {
                let mut target = one.target(rect);
                for (k, tri) in tris.iter().enumerate() {
                    let v = tri.map(|i| vertices[i as usize]);
                    draw_with_ids(&v, 1 + k as u32, false, true, &mut target);
                }
            }
            {
                let mut target = eight.target(rect);
                // Batches of eight and a short last one.
                let len = if round % 2 == 0 { 64 } else { 61 };
                for start in (0..len).step_by(8) {
                    let count = (len - start).min(8);
                    let mut batch = [tris[start]; 8];
                    let mut ids = [0u32; 8];
                    for k in 0..count {
                        batch[k] = tris[start + k];
                        ids[k] = 1 + (start + k) as u32;
                    }
                    // SAFETY: AVX2 was detected above.
                    in_lanes +=
                        unsafe { draw8::<true>(&batch, &ids, count, &vertices, &mut target) };
                }
                if len < 64 {
                    // The one-by-one buffers drew all 64: draw the rest the scalar way.
                    for (k, tri) in tris.iter().enumerate().skip(len) {
                        let v = tri.map(|i| vertices[i as usize]);
                        draw_with_ids(&v, 1 + k as u32, false, true, &mut target);
                    }
                }
            }
            let bits = |b: &Buffers| {
                (
                    b.depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>(),
                    b.ids.clone(),
                    b.bary
                        .iter()
                        .map(|p| [p[0].to_bits(), p[1].to_bits()])
                        .collect::<Vec<_>>(),
                )
            };
            assert!(bits(&one) == bits(&eight), "round {round}: buffers differ");
            drawn += one.ids.iter().filter(|&&id| id != 0).count();
        }
        // Both paths are exercised, and the triangles draw something.
        assert!(
            in_lanes > 400 * 16 && in_lanes < 400 * 48,
            "{in_lanes} of {} triangles drawn in lanes",
            400 * 64
        );
        assert!(drawn > 400 * n / 20, "{drawn} samples drawn");
    }
}
