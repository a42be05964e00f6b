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
/// Offset that makes every guard-band coordinate positive before rounding, so that a plain
/// truncating conversion rounds to nearest (`f64::round` is a library call on baseline x86).
const ROUND_OFFSET: f64 = (1u64 << 40) as f64;

/// A vertex in the sample grid: position, inverse view depth, and clip outcodes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ScreenVertex {
    /// Column, in samples.
    pub x: f32,
    /// Row, in samples.
    pub y: f32,
    /// `1 / z_view`: the depth key, larger is nearer.
    pub key: f32,
    /// [`OUT_NEAR`] and [`OUT_GUARD`] bits.
    pub outside: u32,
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
    let xs = [fixed(v[0].x), fixed(v[1].x), fixed(v[2].x)];
    let ys = [fixed(v[0].y), fixed(v[1].y), fixed(v[2].y)];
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
    /// Primitive ids.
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
    for k in 0..3 {
        let (a, b) = (k, (k + 1) % 3);
        let dx = xs[b] - xs[a];
        let dy = ys[b] - ys[a];
        // Top edge (horizontal, interior below) or left edge (interior to the right): samples
        // exactly on it are inside; on any other edge they are not.
        let top_left = dy < 0 || (dy == 0 && dx > 0);
        let bias = if top_left { 0 } else { -1 };
        e_row[k] = dx * (cy - ys[a]) - dy * (cx - xs[a]) + bias;
        di[k] = -dy * ONE;
        dj[k] = dx * ONE;
    }
    let plane = DepthPlane::new(&v, i0 as f64 + 0.5, j0 as f64 + 0.5);
    TRIS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    BOX.fetch_add(((i1-i0+1)*(j1-j0+1)) as u64, std::sync::atomic::Ordering::Relaxed);
    let stride = r.width() as usize;
    for j in j0..=j1 {
        let mut e = e_row;
        let row = (j - r.y0 as i64) as usize * stride;
        let kj = plane.base + (j - j0) as f32 * plane.dj;
        for i in i0..=i1 {
            if (e[0] | e[1] | e[2]) >= 0 {
                let key = kj + (i - i0) as f32 * plane.di;
                let idx = row + (i - r.x0 as i64) as usize;
                IN.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if key > t.depth[idx] {
                    t.depth[idx] = key;
                    t.ids[idx] = id;
                }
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
/// sample right/down. The gradient is solved in `f64` so thin triangles stay well-conditioned.
struct DepthPlane {
    base: f32,
    di: f32,
    dj: f32,
}

impl DepthPlane {
    fn new(v: &[ScreenVertex; 3], px: f64, py: f64) -> DepthPlane {
        let (x0, y0, k0) = (v[0].x as f64, v[0].y as f64, v[0].key as f64);
        let (x1, y1, k1) = (v[1].x as f64 - x0, v[1].y as f64 - y0, v[1].key as f64 - k0);
        let (x2, y2, k2) = (v[2].x as f64 - x0, v[2].y as f64 - y0, v[2].key as f64 - k0);
        let det = x1 * y2 - x2 * y1;
        if det == 0.0 {
            // Snapping gave area where the float positions have none: a flat key is fine.
            return DepthPlane {
                base: k0 as f32,
                di: 0.0,
                dj: 0.0,
            };
        }
        let kx = (k1 * y2 - k2 * y1) / det;
        let ky = (k2 * x1 - k1 * x2) / det;
        DepthPlane {
            base: (k0 + kx * (px - x0) + ky * (py - y0)) as f32,
            di: kx as f32,
            dj: ky as f32,
        }
    }
}

pub static TRIS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
pub static BOX: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
pub static IN: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
