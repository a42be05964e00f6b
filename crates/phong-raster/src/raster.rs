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
/// Bounding boxes of at most this many samples take the small-triangle path.
const SMALL_BOX: i64 = 6;
/// Offset that makes every guard-band coordinate positive before rounding, so that a plain
/// truncating conversion rounds to nearest (`f64::round` is a library call on baseline x86).
const ROUND_OFFSET: f64 = (1u64 << 40) as f64;

/// A vertex in the sample grid: position snapped to 1/256 sample, inverse view depth, and
/// clip outcodes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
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

/// A tile's visibility buffers: one depth key and one primitive id per sample, row-major over
/// the tile's rectangle.
pub struct TileTarget<'a> {
    /// The samples this tile covers.
    pub rect: TileRect,
    /// Depth keys (`1/z`, 0 = nothing yet).
    pub depth: &'a mut [f32],
    /// Primitive ids, or empty for a depth-only target (a shadow map).
    pub ids: &'a mut [u32],
}

/// Draws one triangle into `t` with id `id`: samples inside it (top-left rule) whose depth key
/// is larger than the buffer's get its key and id. Back faces are skipped when `cull_back`.
pub fn draw_triangle(v: &[ScreenVertex; 3], id: u32, cull_back: bool, t: &mut TileTarget) {
    let (mut xs, mut ys, area) = snap(v);
    if area == 0 || (cull_back && area > 0) {
        return;
    }
    let mut v = *v;
    if area < 0 {
        xs.swap(1, 2);
        ys.swap(1, 2);
        v.swap(1, 2);
    }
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
    if (i1 - i0 + 1) * (j1 - j0 + 1) <= SMALL_BOX {
        // Small triangles (most of a dense mesh) cover at most a few samples: test each one
        // directly, and weigh the keys by the edge functions (the barycentric coordinates
        // times the area) only where a sample is covered, skipping the depth-plane set-up.
        let inv_area = 1.0 / area.abs() as f32;
        for j in j0..=j1 {
            let row = (j - r.y0 as i64) as usize * stride;
            for i in i0..=i1 {
                let (si, sj) = (i - i0, j - j0);
                let e: [i64; 3] = std::array::from_fn(|k| e_row[k] + si * di[k] + sj * dj[k]);
                if (e[0] | e[1] | e[2]) < 0 {
                    continue;
                }
                // Edge k's function (without the fill-rule bias) is the weight of the vertex
                // opposite it, k + 2.
                let w: [f32; 3] = std::array::from_fn(|k| (e[k] - biases[k]) as f32);
                let key = (w[1] * v[0].key + w[2] * v[1].key + w[0] * v[2].key) * inv_area;
                let idx = row + (i - r.x0 as i64) as usize;
                if key > t.depth[idx] {
                    t.depth[idx] = key;
                    if let Some(slot) = t.ids.get_mut(idx) {
                        *slot = id;
                    }
                }
            }
        }
        return;
    }
    let plane = DepthPlane::new(&v, &xs, &ys, area.abs(), i0, j0);
    for j in j0..=j1 {
        let mut e = e_row;
        let row = (j - r.y0 as i64) as usize * stride;
        let kj = plane.base + (j - j0) as f32 * plane.dj;
        // The inside samples of a row are one run (the triangle is convex): once a run has
        // started, the first outside sample ends the row.
        let mut started = false;
        for i in i0..=i1 {
            if (e[0] | e[1] | e[2]) >= 0 {
                started = true;
                let key = kj + (i - i0) as f32 * plane.di;
                let idx = row + (i - r.x0 as i64) as usize;
                if key > t.depth[idx] {
                    t.depth[idx] = key;
                    if let Some(slot) = t.ids.get_mut(idx) {
                        *slot = id;
                    }
                }
            } else if started {
                break;
            }
            e[0] += di[0];
            e[1] += di[1];
            e[2] += di[2];
        }
        e_row[0] += dj[0];
        e_row[1] += dj[1];
        e_row[2] += dj[2];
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
        let scale = 1.0 / ONE as f32;
        let (x1, y1) = (
            (xs[1] - xs[0]) as f32 * scale,
            (ys[1] - ys[0]) as f32 * scale,
        );
        let (x2, y2) = (
            (xs[2] - xs[0]) as f32 * scale,
            (ys[2] - ys[0]) as f32 * scale,
        );
        let (k0, k1, k2) = (v[0].key, v[1].key - v[0].key, v[2].key - v[0].key);
        // `area` is in fixed² units; the gradient wants samples².
        let inv_det = (ONE * ONE) as f32 / area as f32;
        let kx = (k1 * y2 - k2 * y1) * inv_det;
        let ky = (k2 * x1 - k1 * x2) * inv_det;
        let px = ((i0 * ONE + HALF) - xs[0]) as f32 * scale;
        let py = ((j0 * ONE + HALF) - ys[0]) as f32 * scale;
        DepthPlane {
            base: k0 + kx * px + ky * py,
            di: kx,
            dj: ky,
        }
    }
}
