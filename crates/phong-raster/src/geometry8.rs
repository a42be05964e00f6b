//! The geometry stage's kernels on eight vertices or triangles at once (AVX2), computing the
//! same bits as the scalar code beside them (`tests` checks both bit for bit):
//!
//! - [`transform8`]: eight mesh vertices to screen vertices — glam's `Mat4 · Vec4` with its
//!   order of operations, the outcodes with glam's dot product, `1/w`, and the fixed-point
//!   snap ([`ScreenVertex::new`]) in `f64` lanes.
//! - [`bins8`]: which of eight triangles have a vertex outside (to be clipped the scalar way),
//!   which have area and a sample in their bounding box, which face the eye, and the tiles
//!   their boxes touch — the integers of [`crate::raster::footprint`] and
//!   [`TileGrid::tile_x`](crate::tiles::TileGrid::tile_x), in `i32` and `i64` lanes — and,
//!   beyond the scalar test, which small ones certainly cover no sample ([`misses_samples`];
//!   `tests` draws each of those to check it), and which lie wholly in the tile of the first
//!   that covers one (the binner then appends them at once).
//!
//! A dense mesh transforms half a million vertices and bins a million triangles a frame, most
//! of them a sample or two across: the scalar versions were most of the geometry stage.

use crate::clip::ClipPlanes;
use crate::raster::{ScreenVertex, OUT_GUARD, OUT_NEAR, ROUND_OFFSET, SUBPIXEL_BITS};
use glam::{Mat4, Vec3};
use std::arch::x86_64::*;

// The sample shifts below are written for 8 subpixel bits.
const _: () = assert!(SUBPIXEL_BITS == 8);

/// Eight screen vertices from eight world positions: `out[k]` is what the scalar transform of
/// the geometry stage makes of `pos[k]` (clip position `m · (p, 1)`, outcodes against
/// `planes`, and the snapped screen vertex where none is set). Its depth key is `1/w`, or with
/// `KEY_Z` `z · (1/w)` (an orthographic shadow map's, whose clip `z` is the key and `w` is 1).
#[target_feature(enable = "avx2")]
pub(crate) fn transform8<const KEY_Z: bool>(
    m: &Mat4,
    planes: &ClipPlanes,
    pos: &[Vec3; 8],
    out: &mut [ScreenVertex; 8],
) {
    // The positions as x, y, z lanes: three loads per half and the usual blend-and-shuffle
    // deinterleave of four xyz triples.
    let f: &[f32; 24] = bytemuck::cast_ref(pos);
    // SAFETY: `f` holds 24 floats; the loads read 0..12 and 12..24.
    let (a, b, c) = unsafe {
        let ld = |i: usize| _mm_loadu_ps(f.as_ptr().add(i));
        (
            _mm256_set_m128(ld(12), ld(0)),
            _mm256_set_m128(ld(16), ld(4)),
            _mm256_set_m128(ld(20), ld(8)),
        )
    };
    // Per half: a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3.
    let px = _mm256_blend_ps::<0b0010_0010>(_mm256_blend_ps::<0b0100_0100>(a, b), c);
    let px = _mm256_permute_ps::<0b01_10_11_00>(px);
    let py = _mm256_blend_ps::<0b0100_0100>(_mm256_blend_ps::<0b1001_1001>(a, b), c);
    let py = _mm256_permute_ps::<0b10_11_00_01>(py);
    let pz = _mm256_blend_ps::<0b1001_1001>(_mm256_blend_ps::<0b0010_0010>(a, b), c);
    let pz = _mm256_permute_ps::<0b11_00_01_10>(pz);
    // glam's `Mat4 · Vec4`: ((x_axis·x + y_axis·y) + z_axis·z) + w_axis·1, unfused.
    let s = _mm256_set1_ps;
    let row = |k: usize| {
        let col = |axis: glam::Vec4| s(axis[k]);
        let r = _mm256_add_ps(
            _mm256_mul_ps(col(m.x_axis), px),
            _mm256_mul_ps(col(m.y_axis), py),
        );
        let r = _mm256_add_ps(r, _mm256_mul_ps(col(m.z_axis), pz));
        _mm256_add_ps(r, _mm256_mul_ps(col(m.w_axis), s(1.0)))
    };
    let (cx, cy, cz, cw) = (row(0), row(1), row(2), row(3));
    // glam's `Vec4::dot`: (x·x' + z·z') + (y·y' + w·w'); outside where negative or NaN.
    let outside = |p: glam::Vec4| {
        let xz = _mm256_add_ps(_mm256_mul_ps(cx, s(p.x)), _mm256_mul_ps(cz, s(p.z)));
        let yw = _mm256_add_ps(_mm256_mul_ps(cy, s(p.y)), _mm256_mul_ps(cw, s(p.w)));
        _mm256_cmp_ps::<_CMP_NGE_UQ>(_mm256_add_ps(xz, yw), _mm256_setzero_ps())
    };
    let pl = planes.planes();
    let near = outside(pl[0]);
    let guard = pl[1..]
        .iter()
        .fold(_mm256_setzero_ps(), |g, p| _mm256_or_ps(g, outside(*p)));
    let code = _mm256_or_si256(
        _mm256_and_si256(
            _mm256_castps_si256(near),
            _mm256_set1_epi32(OUT_NEAR as i32),
        ),
        _mm256_and_si256(
            _mm256_castps_si256(guard),
            _mm256_set1_epi32(OUT_GUARD as i32),
        ),
    );
    let inside = _mm256_cmpeq_epi32(code, _mm256_setzero_si256());
    let inv_w = _mm256_div_ps(s(1.0), cw);
    // `fixed`: ((v as f64 · 256 + 2^40) + 0.5) truncated, less 2^40 — exact in f64 lanes.
    let fixed_half = |v: __m128| {
        let d = _mm256_mul_pd(
            _mm256_cvtps_pd(v),
            _mm256_set1_pd((1 << SUBPIXEL_BITS) as f64),
        );
        let d = _mm256_add_pd(
            _mm256_add_pd(d, _mm256_set1_pd(ROUND_OFFSET)),
            _mm256_set1_pd(0.5),
        );
        let d = _mm256_round_pd::<{ _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC }>(d);
        _mm256_cvtpd_epi32(_mm256_sub_pd(d, _mm256_set1_pd(ROUND_OFFSET)))
    };
    let fixed = |v: __m256| {
        let lo = fixed_half(_mm256_castps256_ps128(v));
        let hi = fixed_half(_mm256_extractf128_ps::<1>(v));
        _mm256_set_m128i(hi, lo)
    };
    let keep = |v: __m256i| _mm256_and_si256(v, inside);
    let x = keep(fixed(_mm256_mul_ps(cx, inv_w)));
    let y = keep(fixed(_mm256_mul_ps(cy, inv_w)));
    let key = if KEY_Z {
        _mm256_mul_ps(cz, inv_w)
    } else {
        inv_w
    };
    let key = keep(_mm256_castps_si256(key));
    // Back to 16-byte vertices: [x y key out] per vertex, the pairs (0, 4), (1, 5), … per
    // register.
    let xy_lo = _mm256_unpacklo_epi32(x, y);
    let xy_hi = _mm256_unpackhi_epi32(x, y);
    let ko_lo = _mm256_unpacklo_epi32(key, code);
    let ko_hi = _mm256_unpackhi_epi32(key, code);
    let v04 = _mm256_unpacklo_epi64(xy_lo, ko_lo);
    let v15 = _mm256_unpackhi_epi64(xy_lo, ko_lo);
    let v26 = _mm256_unpacklo_epi64(xy_hi, ko_hi);
    let v37 = _mm256_unpackhi_epi64(xy_hi, ko_hi);
    let o: *mut ScreenVertex = out.as_mut_ptr();
    // SAFETY: `out` holds eight 16-byte `repr(C)` vertices; each store writes one.
    unsafe {
        for (k, v) in [v04, v15, v26, v37].into_iter().enumerate() {
            _mm_storeu_si128(o.add(k).cast(), _mm256_castsi256_si128(v));
            _mm_storeu_si128(o.add(k + 4).cast(), _mm256_extracti128_si256::<1>(v));
        }
    }
}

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
    /// The triangles whose box lies in one tile, the one of the first triangle that covers a
    /// sample and has no vertex outside (none when there is no such triangle).
    pub alone: u8,
}

/// The x, y, depth-key and outcode lanes of corner `j` of the eight triangles: each vertex is
/// one 16-byte load (`x, y, key, outside`), the eight are transposed in registers.
///
/// # Safety
/// AVX2 must be available (it is inlined into [`bins8`] and [`crate::raster8::draw8`]).
#[inline(always)]
pub(crate) unsafe fn corner(
    tris: &[[u32; 3]; 8],
    vertices: &[ScreenVertex],
    j: usize,
) -> [__m256i; 4] {
    // SAFETY: AVX2 is available (the caller's contract); each load reads one valid 16-byte
    // `repr(C)` vertex.
    unsafe {
        let load = |k: usize| {
            let v: *const ScreenVertex = &vertices[tris[k][j] as usize];
            _mm_loadu_si128(v.cast())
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
            _mm256_unpacklo_epi64(t1, t3),
            _mm256_unpackhi_epi64(t1, t3),
        ]
    }
}

/// The low bit of each 64-bit lane of `m` (all ones or all zeros), as four bits.
///
/// # Safety
/// AVX2 must be available (it is inlined into [`bins8`]).
#[inline(always)]
unsafe fn mask64(m: __m256i) -> u32 {
    // SAFETY: AVX2 is available (the caller's contract).
    unsafe { _mm256_movemask_pd(_mm256_castsi256_pd(m)) as u32 }
}

/// Eight `i32` lanes as an array.
///
/// # Safety
/// AVX must be available (it is inlined into the AVX2 kernels here and in
/// [`crate::raster8`]).
#[inline(always)]
pub(crate) unsafe fn lanes_i32(v: __m256i) -> [i32; 8] {
    let mut a = [0i32; 8];
    // SAFETY: `a` holds eight i32; AVX is available (the caller's contract).
    unsafe { _mm256_storeu_si256(a.as_mut_ptr().cast(), v) };
    a
}

/// Where eight triangles lie, from their corners' fixed-point `xs`, `ys`.
pub(crate) struct Extent8 {
    /// The bounding box's smallest and largest x.
    pub min_x: __m256i,
    /// … x.
    pub max_x: __m256i,
    /// … and y.
    pub min_y: __m256i,
    /// … y.
    pub max_y: __m256i,
    /// All ones for the triangles under 64 samples across (most of a dense mesh's), whose
    /// edge-function products fit `i32`.
    pub small: __m256i,
    /// Twice the signed area, `(x1 − x0)(y2 − y0) − (y1 − y0)(x2 − x0)`, in `i32`: exact for
    /// the `small` triangles.
    pub area: __m256i,
}

/// [`Extent8`] of eight triangles.
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn extent8(xs: [__m256i; 3], ys: [__m256i; 3]) -> Extent8 {
    let min3 = |a, b, c| _mm256_min_epi32(_mm256_min_epi32(a, b), c);
    let max3 = |a, b, c| _mm256_max_epi32(_mm256_max_epi32(a, b), c);
    let (min_x, max_x) = (min3(xs[0], xs[1], xs[2]), max3(xs[0], xs[1], xs[2]));
    let (min_y, max_y) = (min3(ys[0], ys[1], ys[2]), max3(ys[0], ys[1], ys[2]));
    let limit = _mm256_set1_epi32(1 << 14);
    let small = _mm256_and_si256(
        _mm256_cmpgt_epi32(limit, _mm256_sub_epi32(max_x, min_x)),
        _mm256_cmpgt_epi32(limit, _mm256_sub_epi32(max_y, min_y)),
    );
    let d = |v: [__m256i; 3], k: usize| _mm256_sub_epi32(v[k], v[0]);
    let area = _mm256_sub_epi32(
        _mm256_mullo_epi32(d(xs, 1), d(ys, 2)),
        _mm256_mullo_epi32(d(ys, 1), d(xs, 2)),
    );
    Extent8 {
        min_x,
        max_x,
        min_y,
        max_y,
        small,
        area,
    }
}

/// The first sample index whose centre is at or after fixed coordinate `c`, per lane (the
/// lanes of [`crate::raster`]'s `first_sample`).
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn first_sample8(c: __m256i) -> __m256i {
    let up = (1 << SUBPIXEL_BITS) - 1 - (1 << (SUBPIXEL_BITS - 1));
    _mm256_srai_epi32::<8>(_mm256_add_epi32(c, _mm256_set1_epi32(up)))
}

/// The last sample index whose centre is at or before fixed coordinate `c`, per lane.
#[target_feature(enable = "avx2")]
#[inline]
pub(crate) fn last_sample8(c: __m256i) -> __m256i {
    _mm256_srai_epi32::<8>(_mm256_sub_epi32(
        c,
        _mm256_set1_epi32(1 << (SUBPIXEL_BITS - 1)),
    ))
}

/// The triangles that certainly cover no sample although their bounding boxes hold some: a
/// mesh of triangles about a sample in size has many (a fifth of the dense bench mesh's),
/// and not binning them spares the visibility pass their set-up. Only triangles less than
/// 64 samples across (so that their edge functions fit `i32`) whose boxes hold at most 2×2
/// samples are tested, at each of those samples, with every edge function of the triangle's
/// orientation `≥ 0` as inside — the fill rule's strict test on some edges ignored, so a
/// sample the rasterizer would count is never missed (a triangle kept here and covering
/// nothing is drawn as before, to no effect).
///
/// `small` marks the triangles under 64 samples across, `area` their signed doubled areas
/// (exact in `i32` for those).
#[target_feature(enable = "avx2")]
#[inline]
fn misses_samples(
    xs: [__m256i; 3],
    ys: [__m256i; 3],
    small: __m256i,
    area: __m256i,
    [i0, i1, j0, j1]: [__m256i; 4],
) -> u8 {
    let s = _mm256_set1_epi32;
    let (wide, tall) = (_mm256_sub_epi32(i1, i0), _mm256_sub_epi32(j1, j0));
    let tested = _mm256_and_si256(
        small,
        _mm256_and_si256(
            _mm256_cmpgt_epi32(s(2), wide),
            _mm256_cmpgt_epi32(s(2), tall),
        ),
    );
    if _mm256_testz_si256(tested, tested) != 0 {
        return 0;
    }
    // The orientation: all ones where the signed area is negative (exact in i32 here).
    let flip = _mm256_srai_epi32::<31>(area);
    // The first sample centre of the box, and the other three's presence.
    let one = 1 << SUBPIXEL_BITS;
    let cx = _mm256_add_epi32(_mm256_slli_epi32::<8>(i0), s(one / 2));
    let cy = _mm256_add_epi32(_mm256_slli_epi32::<8>(j0), s(one / 2));
    let has_right = _mm256_cmpgt_epi32(wide, _mm256_setzero_si256());
    let has_below = _mm256_cmpgt_epi32(tall, _mm256_setzero_si256());
    // Per sample, the OR of the three oriented edge functions: negative where one is.
    let mut or = [_mm256_setzero_si256(); 4];
    for k in 0..3 {
        let (a, b) = (k, (k + 1) % 3);
        let dx = _mm256_sub_epi32(xs[b], xs[a]);
        let dy = _mm256_sub_epi32(ys[b], ys[a]);
        let e00 = _mm256_sub_epi32(
            _mm256_mullo_epi32(dx, _mm256_sub_epi32(cy, ys[a])),
            _mm256_mullo_epi32(dy, _mm256_sub_epi32(cx, xs[a])),
        );
        // One sample right: −dy·ONE; one down: +dx·ONE.
        let e10 = _mm256_sub_epi32(e00, _mm256_slli_epi32::<8>(dy));
        let e01 = _mm256_add_epi32(e00, _mm256_slli_epi32::<8>(dx));
        let e11 = _mm256_sub_epi32(e01, _mm256_slli_epi32::<8>(dy));
        for (o, e) in or.iter_mut().zip([e00, e10, e01, e11]) {
            // Negated where the area is: (e ^ flip) − flip.
            let e = _mm256_sub_epi32(_mm256_xor_si256(e, flip), flip);
            *o = _mm256_or_si256(*o, e);
        }
    }
    let none = s(-1);
    // A sample outside the box counts as outside (sign bit set).
    let or10 = _mm256_or_si256(or[1], _mm256_andnot_si256(has_right, none));
    let or01 = _mm256_or_si256(or[2], _mm256_andnot_si256(has_below, none));
    let or11 = _mm256_or_si256(
        or[3],
        _mm256_andnot_si256(_mm256_and_si256(has_right, has_below), none),
    );
    // Every sample has a negative edge: AND of the ORs is negative.
    let all_out = _mm256_and_si256(_mm256_and_si256(or[0], or10), _mm256_and_si256(or01, or11));
    let misses = _mm256_and_si256(tested, _mm256_srai_epi32::<31>(all_out));
    _mm256_movemask_ps(_mm256_castsi256_ps(misses)) as u8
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
    // SAFETY (here and for `mask64`): this function runs only with AVX2.
    let [x0, y0, _, o0] = unsafe { corner(tris, vertices, 0) };
    let [x1, y1, _, o1] = unsafe { corner(tris, vertices, 1) };
    let [x2, y2, _, o2] = unsafe { corner(tris, vertices, 2) };
    let zero = _mm256_setzero_si256();
    let outside = _mm256_or_si256(_mm256_or_si256(o0, o1), o2);
    let outside = !_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(outside, zero)));
    // The bounding box, and which triangles are under 64 samples across.
    let Extent8 {
        min_x,
        max_x,
        min_y,
        max_y,
        small,
        area: area32,
    } = extent8([x0, x1, x2], [y0, y1, y2]);
    // Twice the signed area: `area32` where all eight are small, else in i64 (the differences
    // fit i32 inside the guard band, the products do not; `mul_epi32` multiplies the low
    // (even) lanes of each 64-bit pair, the odd lanes are shifted down first).
    let bits = |m: __m256i| _mm256_movemask_ps(_mm256_castsi256_ps(m)) as u8;
    let (flat, front) = if bits(small) == 0xff {
        (
            bits(_mm256_cmpeq_epi32(area32, zero)),
            bits(_mm256_cmpgt_epi32(zero, area32)),
        )
    } else {
        let (dx1, dy2) = (_mm256_sub_epi32(x1, x0), _mm256_sub_epi32(y2, y0));
        let (dy1, dx2) = (_mm256_sub_epi32(y1, y0), _mm256_sub_epi32(x2, x0));
        let area = |a: __m256i, b: __m256i, c: __m256i, d: __m256i| {
            _mm256_sub_epi64(_mm256_mul_epi32(a, b), _mm256_mul_epi32(c, d))
        };
        let odd = |v: __m256i| _mm256_srli_epi64::<32>(v);
        let area_even = area(dx1, dy2, dy1, dx2);
        let area_odd = area(odd(dx1), odd(dy2), odd(dy1), odd(dx2));
        unsafe {
            (
                interleave(
                    mask64(_mm256_cmpeq_epi64(area_even, zero)),
                    mask64(_mm256_cmpeq_epi64(area_odd, zero)),
                ),
                interleave(
                    mask64(_mm256_cmpgt_epi64(zero, area_even)),
                    mask64(_mm256_cmpgt_epi64(zero, area_odd)),
                ),
            )
        }
    };
    // The bounding box's first and last sample centres, clamped to the grid.
    let clamp = |v, n: u32| _mm256_min_epi32(v, _mm256_set1_epi32(n as i32 - 1));
    let i0 = _mm256_max_epi32(first_sample8(min_x), zero);
    let i1 = clamp(last_sample8(max_x), w);
    let j0 = _mm256_max_epi32(first_sample8(min_y), zero);
    let j1 = clamp(last_sample8(max_y), h);
    let empty = _mm256_or_si256(_mm256_cmpgt_epi32(i0, i1), _mm256_cmpgt_epi32(j0, j1));
    let empty = _mm256_movemask_ps(_mm256_castsi256_ps(empty)) as u8;
    let misses = misses_samples([x0, x1, x2], [y0, y1, y2], small, area32, [i0, i1, j0, j1]);
    // Where the box holds samples they lie in the grid, so the tiles need no clamping.
    let tile = |v, s: u32| _mm256_srlv_epi32(v, _mm256_set1_epi32(s as i32));
    // SAFETY: AVX2 is available here.
    let store = |v| unsafe { lanes_i32(v) };
    let (tx0, tx1) = (tile(i0, shift_w), tile(i1, shift_w));
    let (ty0, ty1) = (tile(j0, shift_h), tile(j1, shift_h));
    let covers = !(flat | empty | misses);
    let live = covers & !(outside as u8);
    let alone = if live == 0 {
        0
    } else {
        let k0 = _mm256_set1_epi32(live.trailing_zeros() as i32);
        let (x, y) = (
            _mm256_permutevar8x32_epi32(tx0, k0),
            _mm256_permutevar8x32_epi32(ty0, k0),
        );
        let eq = |a, b| _mm256_cmpeq_epi32(a, b);
        bits(_mm256_and_si256(
            _mm256_and_si256(eq(tx0, x), eq(tx1, x)),
            _mm256_and_si256(eq(ty0, y), eq(ty1, y)),
        ))
    };
    Bins8 {
        outside: outside as u8,
        covers,
        front,
        tx0: store(tx0),
        tx1: store(tx1),
        ty0: store(ty0),
        ty1: store(ty1),
        alone,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::footprint;
    use crate::test_rng::Rng;
    use crate::tiles::TileGrid;

    /// The scalar transform of the geometry stage, for one position.
    fn scalar_vertex(m: &Mat4, planes: &ClipPlanes, p: Vec3) -> ScreenVertex {
        crate::geometry::screen_vertex::<false>(*m * p.extend(1.0), planes)
    }

    /// Random positions around and behind a camera — in view, beyond the guard band, behind
    /// the eye, on the eye plane — give the scalar screen vertices bit for bit.
    #[test]
    fn transform_matches_scalar() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        let (w, h) = (1920.0f32, 1080.0f32);
        // Looking down at 36°: a rotation about x after moving the eye to the origin.
        let eye = Vec3::new(0.3, 17.0, 23.0);
        let (sin, cos) = 0.63f32.sin_cos();
        let rotate = Mat4::from_cols_array(&[
            1.0, 0.0, 0.0, 0.0, //
            0.0, cos, sin, 0.0, //
            0.0, -sin, cos, 0.0, //
            0.0, 0.0, 0.0, 1.0,
        ]);
        let view = rotate * Mat4::from_translation(-eye);
        // Clip x, y in samples (w = view depth), as the rasterizer's clip_from_view.
        let proj = Mat4::from_cols_array(&[
            w * 0.6,
            0.0,
            0.0,
            0.0, //
            0.0,
            -h * 1.1,
            0.0,
            0.0, //
            w * -0.5,
            h * -0.5,
            0.0,
            -1.0, //
            0.0,
            0.0,
            1.0,
            0.0,
        ]);
        let m = proj * view;
        let planes = ClipPlanes::new(0.05, w as u32, h as u32);
        let mut r = Rng(12345);
        let mut f = |scale: f32| ((r.next() % 2_000_001) as f32 / 1_000_000.0 - 1.0) * scale;
        let mut inside = 0;
        for round in 0..50_000 {
            let pos: [Vec3; 8] = std::array::from_fn(|k| match (round + k) % 5 {
                0 => Vec3::new(f(20.0), f(3.0), f(20.0)),
                1 => Vec3::new(f(2000.0), f(2000.0), f(2000.0)),
                2 => eye + Vec3::new(f(0.1), f(0.1), f(0.1)),
                3 => Vec3::new(f(1e6), f(1.0), f(1e6)),
                _ => Vec3::new(f(5.0), f(1.0), f(5.0)),
            });
            let mut got = [ScreenVertex::default(); 8];
            // SAFETY: AVX2 was detected above.
            unsafe { transform8::<false>(&m, &planes, &pos, &mut got) };
            for (p, g) in pos.iter().zip(&got) {
                let want = scalar_vertex(&m, &planes, *p);
                inside += (want.outside == 0) as usize;
                assert_eq!(
                    (g.x, g.y, g.key.to_bits(), g.outside),
                    (want.x, want.y, want.key.to_bits(), want.outside),
                    "{p}"
                );
            }
        }
        assert!(inside > 100_000, "{inside} vertices inside");
    }

    /// The samples the rasterizer covers of a triangle with footprint `f` (drawn into a target
    /// over its bounding box).
    fn covered_samples(v: &[ScreenVertex; 3], f: crate::raster::Footprint) -> usize {
        let rect = crate::tiles::TileRect {
            x0: f.i0 as u32,
            y0: f.j0 as u32,
            x1: f.i1 as u32 + 1,
            y1: f.j1 as u32 + 1,
        };
        let n = (rect.width() * rect.height()) as usize;
        let (mut depth, mut ids, mut bary) = (vec![0.0; n], vec![0; n], vec![[0.0; 2]; n]);
        let mut target = crate::raster::TileTarget {
            rect,
            depth: &mut depth,
            ids: &mut ids,
            bary: &mut bary,
        };
        crate::raster::draw_triangle(v, 1, false, true, &mut target);
        depth.iter().filter(|&&d| d != 0.0).count()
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
        // Clusters of three vertices around a centre, from a fraction of a sample across to
        // the whole guard band.
        let mut vertices = Vec::new();
        for _ in 0..10_000 {
            let size: i64 = match r.next() % 7 {
                0 => 100,
                1 => 300,
                2 => 600,
                3 => 1500,
                4 => 4000,
                5 => 200_000,
                _ => 1 << 27,
            };
            let cx = r.range(-50_000, 1920 * 256 + 50_000) as i64;
            let cy = r.range(-50_000, 1080 * 256 + 50_000) as i64;
            // A third of the clusters on a half-sample lattice: edges through sample centres,
            // where the fill rule decides.
            let snap = if r.next().is_multiple_of(3) { !127 } else { !0 };
            for _ in 0..3 {
                let clamp = |v: i64| (v.clamp(-(1 << 27), 1 << 27) & snap) as i32;
                let outside = match r.next() % 60 {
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
        }
        let n = vertices.len() as u64;
        let (mut cases, mut misses, mut small_batches) = (0, 0, 0);
        for round in 0..20_000 {
            let tris: [[u32; 3]; 8] = std::array::from_fn(|k| {
                // A cluster's three vertices (in either order), a repeat (no area) or a
                // random far vertex.
                let a = (r.next() % (n / 3) * 3) as u32;
                let mut pick = |j: u32| match r.next() % 16 {
                    0 => a,
                    1 => (r.next() % n) as u32,
                    _ => a + j,
                };
                let (b, c) = (pick(1), pick(2));
                if (round + k) % 2 == 0 {
                    [a, c, b]
                } else {
                    [a, b, c]
                }
            });
            // SAFETY: AVX2 was detected above.
            let got = unsafe { bins8(&tris, &vertices, grid.grid_w, grid.grid_h, shifts) };
            // Batches of eight small triangles take the i32 area.
            let small = |t: &[u32; 3]| {
                let v = t.map(|i| vertices[i as usize]);
                let extent = |c: fn(&ScreenVertex) -> i32| {
                    let (lo, hi) = (v.iter().map(c).min(), v.iter().map(c).max());
                    hi.unwrap() - lo.unwrap()
                };
                extent(|v| v.x) < 1 << 14 && extent(|v| v.y) < 1 << 14
            };
            small_batches += tris.iter().all(small) as u32;
            // `alone`: the live triangles whose box is the one tile of the first live one's.
            let live = got.covers & !got.outside;
            if live != 0 {
                let k0 = live.trailing_zeros() as usize;
                for k in (0..8).filter(|&k| live >> k & 1 != 0) {
                    let one = got.tx0[k] == got.tx1[k] && got.ty0[k] == got.ty1[k];
                    let same = (got.tx0[k], got.ty0[k]) == (got.tx0[k0], got.ty0[k0]);
                    assert_eq!(got.alone >> k & 1 == 1, one && same, "alone, lane {k}");
                }
            }
            for (k, t) in tris.iter().enumerate() {
                let v = t.map(|i| vertices[i as usize]);
                let out = v.iter().any(|v| v.outside != 0);
                assert_eq!(got.outside >> k & 1 == 1, out, "outside, {v:?}");
                if out {
                    continue;
                }
                let want = footprint(&v, grid.grid_w, grid.grid_h);
                if let (Some(f), 0) = (want, got.covers >> k & 1) {
                    // Dropped as covering no sample: drawing it must change nothing.
                    misses += 1;
                    assert_eq!(
                        covered_samples(&v, f),
                        0,
                        "dropped a covering triangle {v:?}"
                    );
                    continue;
                }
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
        assert!(
            small_batches > 100,
            "{small_batches} batches of small triangles"
        );
        assert!(
            misses > 1_000,
            "{misses} triangles dropped as covering nothing"
        );
    }
}
