//! Triangle rasterization into a tile's depth and id buffers: vertices snapped to 1/256 of a
//! sample, exact integer edge functions evaluated at sample centres, the top-left fill rule (a
//! sample exactly on an edge shared by two triangles is drawn by exactly one of them), and a
//! depth test on the inverse view depth interpolated as a plane in screen space (1/z is affine
//! there, which is what makes the interpolation perspective-correct).
//!
//! Screen space here is the sample grid with `y` down. A triangle that is counter-clockwise
//! seen from its front has negative signed area in it; such triangles are flipped to positive
//! area before edge setup, so inside always means "every edge function ≥ 0".

use crate::tiles::TileRect;

/// Fractional bits of the snapped vertex coordinates.
pub const SUBPIXEL_BITS: u32 = 8;
/// One sample in fixed point.
const ONE: i64 = 1 << SUBPIXEL_BITS;
/// Half a sample in fixed point: sample centres sit at `i·ONE + HALF`.
const HALF: i64 = ONE / 2;
/// Bounding boxes of at most this many samples take the small-triangle path (in lanes on AVX2:
/// [`crate::raster8`]). Sixteen was measured best (boxes up to 6, 10, 12, 16, 20 samples: the
/// sphere mesh of the benchmarks, whose triangles' boxes are mostly 2–6 samples a side, gains up
/// to 20; the dense mesh loses past 16).
pub(crate) const SMALL_BOX: i64 = 16;
/// Offset that makes every guard-band coordinate positive before rounding, so that a plain
/// truncating conversion rounds to nearest (`f64::round` is a library call on baseline x86).
pub(crate) const ROUND_OFFSET: f64 = (1u64 << 40) as f64;

/// A vertex in the sample grid: position snapped to 1/256 sample, inverse view depth, and
/// clip outcodes. `repr(C)`: the binning pass loads a vertex as one 16-byte vector
/// (`geometry8`, the AVX2 geometry stage).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct ScreenVertex {
    /// Column, in 1/256 samples (meaningful only without [`OUT_GUARD`]).
    pub x: i32,
    /// Row, in 1/256 samples.
    pub y: i32,
    /// `1 / z_view`: the depth key, larger is nearer.
    pub key: f32,
    /// [`OUT_NEAR`] and [`OUT_GUARD`] bits.
    pub outside: u32,
}

impl ScreenVertex {
    /// The vertex at sample-grid position `(x, y)` (inside the guard band) with depth key `key`.
    #[inline]
    pub fn new(x: f32, y: f32, key: f32) -> ScreenVertex {
        ScreenVertex {
            x: fixed(x) as i32,
            y: fixed(y) as i32,
            key,
            outside: 0,
        }
    }
}

/// Outcode: the vertex is nearer than the near plane (or behind the eye).
pub const OUT_NEAR: u32 = 1;
/// Outcode: the vertex projects outside the guard band.
pub const OUT_GUARD: u32 = 2;

/// A coordinate in fixed point, rounded to the nearest 1/256.
#[inline]
fn fixed(v: f32) -> i64 {
    ((v as f64 * ONE as f64 + ROUND_OFFSET + 0.5) as i64) - ROUND_OFFSET as i64
}

/// The first sample index whose centre is at or after fixed coordinate `c`: `⌈(c − ½)/1⌉`.
#[inline]
fn first_sample(c: i64) -> i64 {
    (c - HALF + ONE - 1) >> SUBPIXEL_BITS
}

/// The last sample index whose centre is at or before fixed coordinate `c`.
#[inline]
fn last_sample(c: i64) -> i64 {
    (c - HALF) >> SUBPIXEL_BITS
}

/// Where a triangle lands: which way it faces and the samples its bounding box holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Footprint {
    /// Counter-clockwise as seen (its front faces the eye).
    pub front: bool,
    /// First column (inclusive).
    pub i0: i32,
    /// Last column (inclusive).
    pub i1: i32,
    /// First row.
    pub j0: i32,
    /// Last row.
    pub j1: i32,
}

/// Snapped coordinates and signed double area.
#[inline]
fn snap(v: &[ScreenVertex; 3]) -> ([i64; 3], [i64; 3], i64) {
    let xs = [v[0].x as i64, v[1].x as i64, v[2].x as i64];
    let ys = [v[0].y as i64, v[1].y as i64, v[2].y as i64];
    let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (ys[1] - ys[0]) * (xs[2] - xs[0]);
    (xs, ys, area)
}

/// The footprint of a triangle clipped to the samples `[0, w) × [0, h)`, or `None` when it has
/// no area or its bounding box holds no sample centre.
#[inline]
pub fn footprint(v: &[ScreenVertex; 3], w: u32, h: u32) -> Option<Footprint> {
    let (xs, ys, area) = snap(v);
    if area == 0 {
        return None;
    }
    let i0 = first_sample(xs[0].min(xs[1]).min(xs[2])).max(0);
    let i1 = last_sample(xs[0].max(xs[1]).max(xs[2])).min(w as i64 - 1);
    let j0 = first_sample(ys[0].min(ys[1]).min(ys[2])).max(0);
    let j1 = last_sample(ys[0].max(ys[1]).max(ys[2])).min(h as i64 - 1);
    if i0 > i1 || j0 > j1 {
        return None;
    }
    Some(Footprint {
        front: area < 0,
        i0: i0 as i32,
        i1: i1 as i32,
        j0: j0 as i32,
        j1: j1 as i32,
    })
}

/// A tile's visibility buffers: one depth key, one primitive id and the barycentric coordinates
/// of the triangle there per sample, row-major over the tile's rectangle.
pub struct TileTarget<'a> {
    /// The samples this tile covers.
    pub rect: TileRect,
    /// Depth keys (`1/z`, 0 = nothing yet).
    pub depth: &'a mut [f32],
    /// Primitive ids, or empty for a depth-only target (a shadow map).
    pub ids: &'a mut [u32],
    /// Where a triangle won the sample: `(u·key, v·key)`, the perspective-correct weights of
    /// its vertices 1 and 2 (vertex 0 has `1 − u − v`) times the sample's depth key, or
    /// [`NO_BARY`] for a clipped piece (whose vertices are not the triangle's). Empty when
    /// `ids` is. Not meaningful elsewhere.
    pub bary: &'a mut [[f32; 2]],
}

/// The barycentric pair of a clipped piece: the shading pass intersects the ray instead.
pub const NO_BARY: [f32; 2] = [f32::NAN, f32::NAN];

/// Draws one triangle into `t` with id `id`: samples inside it (top-left rule) whose depth key
/// is larger than the buffer's get its key, id and barycentric coordinates (`exact`: `v` are
/// the triangle's own vertices in its order; otherwise [`NO_BARY`]). Back faces are skipped
/// when `cull_back`.
pub fn draw_triangle(
    v: &[ScreenVertex; 3],
    id: u32,
    cull_back: bool,
    exact: bool,
    t: &mut TileTarget,
) {
    // Two instantiations: a depth-only target (shadow maps) keeps the inner loops minimal.
    if t.ids.is_empty() {
        draw::<false>(v, id, cull_back, exact, t)
    } else {
        draw::<true>(v, id, cull_back, exact, t)
    }
}

/// [`draw_triangle`] into a target with ids, always inlined: for the rasterizer's per-tile loop,
/// which calls it once per binned triangle (a million times a frame for a dense mesh).
#[inline(always)]
pub(crate) fn draw_with_ids(
    v: &[ScreenVertex; 3],
    id: u32,
    cull_back: bool,
    exact: bool,
    t: &mut TileTarget,
) {
    debug_assert!(!t.ids.is_empty());
    draw::<true>(v, id, cull_back, exact, t)
}

/// [`draw_triangle`] into a depth-only target (a shadow map), always inlined: how a map draws
/// its triangles one by one (the portable path, clipped pieces, and the larger triangles of
/// the eight-at-a-time drawing, [`crate::raster8::draw8`]).
#[inline(always)]
pub(crate) fn draw_depth(v: &[ScreenVertex; 3], t: &mut TileTarget) {
    debug_assert!(t.ids.is_empty());
    draw::<false>(v, 0, false, false, t)
}

#[inline(always)]
fn draw<const IDS: bool>(
    v: &[ScreenVertex; 3],
    id: u32,
    cull_back: bool,
    exact: bool,
    t: &mut TileTarget,
) {
    let (mut xs, mut ys, area) = snap(v);
    if area == 0 || (cull_back && area > 0) {
        return;
    }
    let mut v = *v;
    let swapped = area < 0;
    if swapped {
        xs.swap(1, 2);
        ys.swap(1, 2);
        v.swap(1, 2);
    }
    let keys = [v[0].key, v[1].key, v[2].key];
    let r = t.rect;
    let i0 = first_sample(xs[0].min(xs[1]).min(xs[2])).max(r.x0 as i64);
    let i1 = last_sample(xs[0].max(xs[1]).max(xs[2])).min(r.x1 as i64 - 1);
    let j0 = first_sample(ys[0].min(ys[1]).min(ys[2])).max(r.y0 as i64);
    let j1 = last_sample(ys[0].max(ys[1]).max(ys[2])).min(r.y1 as i64 - 1);
    if i0 > i1 || j0 > j1 {
        return;
    }
    // Edge k runs from vertex k to vertex k+1; E(p) = dx·(py − ay) − dy·(px − ax) ≥ 0 inside.
    let cx = i0 * ONE + HALF;
    let cy = j0 * ONE + HALF;
    let mut e_row = [0i64; 3];
    let mut di = [0i64; 3];
    let mut dj = [0i64; 3];
    let mut biases = [0i64; 3];
    for k in 0..3 {
        let (a, b) = (k, (k + 1) % 3);
        let dx = xs[b] - xs[a];
        let dy = ys[b] - ys[a];
        // Top edge (horizontal, interior below) or left edge (interior to the right): samples
        // exactly on it are inside; on any other edge they are not.
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        let bias = if top_left { 0 } else { -1 };
        e_row[k] = dx * (cy - ys[a]) - dy * (cx - xs[a]) + bias;
        biases[k] = bias;
        di[k] = -dy * ONE;
        dj[k] = dx * ONE;
    }
    let stride = r.width() as usize;
    let inv_area = 1.0 / area.abs() as f32;
    // What the shading pass needs of the weights: `(u·key, v·key)` for the triangle's own
    // vertices 1 and 2 (it divides by the key, eight lanes at once). The screen weight of drawn
    // vertex 1 is edge 2's function, of drawn vertex 2 edge 0's; set-up may have swapped them.
    // A clipped piece gets NaN scales, so its pair is NaN ([`NO_BARY`]).
    let scale = |k: usize| if exact { keys[k] * inv_area } else { f32::NAN };
    let (eu, su, ev, sv) = if swapped {
        (0, scale(2), 2, scale(1))
    } else {
        (2, scale(1), 0, scale(2))
    };
    let win = Winner {
        id,
        eu,
        ev,
        bu: biases[eu],
        bv: biases[ev],
        su,
        sv,
    };
    if (i1 - i0 + 1) * (j1 - j0 + 1) <= SMALL_BOX {
        // Small triangles (most of a finely tessellated mesh) cover few samples: test each one
        // directly, and weigh the keys by the edge functions (the barycentric coordinates
        // times the area) only where a sample is covered, skipping the depth-plane set-up.
        let width = (i1 - i0 + 1) as usize;
        for j in j0..=j1 {
            let start = (j - r.y0 as i64) as usize * stride + (i0 - r.x0 as i64) as usize;
            win.put_box_row::<IDS>(t, start..start + width, e_row, &di, |e| {
                let w: [f32; 3] = std::array::from_fn(|k| (e[k] - biases[k]) as f32);
                (w[1] * keys[0] + w[2] * keys[1] + w[0] * keys[2]) * inv_area
            });
            for k in 0..3 {
                e_row[k] += dj[k];
            }
        }
        return;
    }
    let plane = DepthPlane::new(&v, &xs, &ys, area.abs(), i0, j0);
    let last = i1 - i0;
    for j in j0..=j1 {
        let row = (j - r.y0 as i64) as usize * stride;
        let kj = plane.base + (j - j0) as f32 * plane.dj;
        // The inside samples of a row are one run (the triangle is convex): solve each edge
        // for where it starts or stops being non-negative instead of testing every sample of
        // the bounding box (thin triangles have boxes far larger than their runs).
        if let Some((lo, hi)) = row_run(&e_row, &di, last) {
            let start = row + (i0 + lo - r.x0 as i64) as usize;
            let end = start + (hi - lo) as usize + 1;
            win.put_run::<IDS>(
                t,
                start..end,
                kj + lo as f32 * plane.di,
                plane.di,
                |k| e_row[k] + lo * di[k],
                &di,
            );
        }
        e_row[0] += dj[0];
        e_row[1] += dj[1];
        e_row[2] += dj[2];
    }
}

/// The run `[lo, hi]` of steps `s` in `0..=last` where every edge function
/// `e_row[k] + s·di[k]` is non-negative, or `None` when no step is.
#[inline(always)]
fn row_run(e_row: &[i64; 3], di: &[i64; 3], last: i64) -> Option<(i64, i64)> {
    let (mut lo, mut hi) = (0i64, last);
    for k in 0..3 {
        let (e, d) = (e_row[k], di[k]);
        if d > 0 {
            // Rising edge: inside from the first s with e + s·d ≥ 0, ⌈−e/d⌉.
            if e < 0 {
                lo = lo.max((-e + d - 1) / d);
            }
        } else if e < 0 {
            // Falling or constant edge already negative: it never rises again.
            return None;
        } else if d < 0 {
            // Falling edge: inside up to the last s with e + s·d ≥ 0, ⌊e/−d⌋.
            hi = hi.min(e / -d);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// What a sample a triangle wins gets besides its key: the id and the barycentric pair, made
/// from the edge functions `eu`, `ev` (less their fill-rule biases) and the scales `su`, `sv`.
struct Winner {
    id: u32,
    eu: usize,
    ev: usize,
    bu: i64,
    bv: i64,
    su: f32,
    sv: f32,
}

impl Winner {
    /// The depth test and the writes of the run of samples `idx` of one row, every one of them
    /// inside the triangle: keys `key0 + s·dkey` for the run's `s`-th sample, the barycentric
    /// pair from the edge functions `e0(k)` at the run's first sample, stepped by `di` in
    /// `f32` (within a few ulp of the exact pair [`Winner::put_box_row`] writes). One slice per
    /// buffer, so the loop has no bounds checks.
    #[inline(always)]
    fn put_run<const IDS: bool>(
        &self,
        t: &mut TileTarget,
        idx: std::ops::Range<usize>,
        key0: f32,
        dkey: f32,
        e0: impl Fn(usize) -> i64,
        di: &[i64; 3],
    ) {
        let depth = &mut t.depth[idx.clone()];
        if !IDS {
            for (s, d) in depth.iter_mut().enumerate() {
                let key = key0 + s as f32 * dkey;
                if key > *d {
                    *d = key;
                }
            }
            return;
        }
        let ids = &mut t.ids[idx.clone()];
        let bary = &mut t.bary[idx];
        let u0 = (e0(self.eu) - self.bu) as f32 * self.su;
        let v0 = (e0(self.ev) - self.bv) as f32 * self.sv;
        let (du, dv) = (di[self.eu] as f32 * self.su, di[self.ev] as f32 * self.sv);
        for (s, ((d, id), b)) in depth.iter_mut().zip(ids).zip(bary).enumerate() {
            let sf = s as f32;
            let key = key0 + sf * dkey;
            // (A NaN key fails the test, as it must.)
            if key > *d {
                *d = key;
                *id = self.id;
                *b = [u0 + sf * du, v0 + sf * dv];
            }
        }
    }

    /// The samples `idx` of one row of a small triangle's box: those inside it (edge functions
    /// `e`, stepped by `di` per sample) whose key `key(e)` passes the depth test get the key,
    /// the id and the barycentric pair `((e_u − b_u)·s_u, (e_v − b_v)·s_v)`, through one slice
    /// per buffer.
    #[inline(always)]
    fn put_box_row<const IDS: bool>(
        &self,
        t: &mut TileTarget,
        idx: std::ops::Range<usize>,
        mut e: [i64; 3],
        di: &[i64; 3],
        key: impl Fn(&[i64; 3]) -> f32,
    ) {
        let depth = &mut t.depth[idx.clone()];
        let (ids, bary) = if IDS {
            (&mut t.ids[idx.clone()], &mut t.bary[idx])
        } else {
            (&mut [][..], &mut [][..])
        };
        for (s, d) in depth.iter_mut().enumerate() {
            if (e[0] | e[1] | e[2]) >= 0 {
                let k = key(&e);
                // (A NaN key fails the test, as it must.)
                if k > *d {
                    *d = k;
                    if IDS {
                        ids[s] = self.id;
                        bary[s] = [
                            (e[self.eu] - self.bu) as f32 * self.su,
                            (e[self.ev] - self.bv) as f32 * self.sv,
                        ];
                    }
                }
            }
            for k in 0..3 {
                e[k] += di[k];
            }
        }
    }
}

/// The depth key as a plane over the sample grid: `base` at the first sample, `di`/`dj` per
/// sample right/down, solved on the snapped vertices (whose area is exact and nonzero).
struct DepthPlane {
    base: f32,
    di: f32,
    dj: f32,
}

impl DepthPlane {
    /// The plane through the three vertices' keys at their snapped positions (`xs`, `ys` in
    /// fixed point, `area` their doubled area, nonzero), evaluated from sample `(i0, j0)`.
    fn new(
        v: &[ScreenVertex; 3],
        xs: &[i64; 3],
        ys: &[i64; 3],
        area: i64,
        i0: i64,
        j0: i64,
    ) -> DepthPlane {
        // In `f64`: a clipped piece can reach the guard band (2¹⁹ samples away) with the huge
        // key of a point just in front of the eye, and evaluated on screen, where the key is
        // small, its large terms cancel — in `f32` by up to a percent of the key (enough for a
        // face to win the depth test against what lies just in front of it).
        let scale = 1.0 / ONE as f64;
        let (x1, y1) = (
            (xs[1] - xs[0]) as f64 * scale,
            (ys[1] - ys[0]) as f64 * scale,
        );
        let (x2, y2) = (
            (xs[2] - xs[0]) as f64 * scale,
            (ys[2] - ys[0]) as f64 * scale,
        );
        let k0 = v[0].key as f64;
        let (k1, k2) = (v[1].key as f64 - k0, v[2].key as f64 - k0);
        // `area` is in fixed² units; the gradient wants samples².
        let inv_det = (ONE * ONE) as f64 / area as f64;
        let kx = (k1 * y2 - k2 * y1) * inv_det;
        let ky = (k2 * x1 - k1 * x2) * inv_det;
        let px = ((i0 * ONE + HALF) - xs[0]) as f64 * scale;
        let py = ((j0 * ONE + HALF) - ys[0]) as f64 * scale;
        DepthPlane {
            base: (k0 + kx * px + ky * py) as f32,
            di: kx as f32,
            dj: ky as f32,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Edges `−5 + 2s` (rising), `9 − 3s` (falling), `1` (constant) over `s ∈ 0..=10`: the
    /// first is ≥ 0 from s = ⌈5/2⌉ = 3, the second up to s = ⌊9/3⌋ = 3, so the run is 3..=3.
    #[test]
    fn run_is_where_every_edge_is_non_negative() {
        assert_eq!(row_run(&[-5, 9, 1], &[2, -3, 0], 10), Some((3, 3)));
    }

    /// A constant negative edge leaves the row empty.
    #[test]
    fn negative_constant_edge_empties_the_row() {
        assert_eq!(row_run(&[0, 9, -1], &[2, -3, 0], 10), None);
    }

    /// A rising edge that turns non-negative only past the box clips the run away.
    #[test]
    fn run_past_the_box_is_empty() {
        assert_eq!(row_run(&[-50, 0, 0], &[2, 0, 0], 10), None);
    }
}
