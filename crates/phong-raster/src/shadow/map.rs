//! One shadow map: the depth of the nearest bounded surface (mesh or sphere) along each texel's
//! ray from the light, rasterized like the camera's view — triangles through the same fixed-point
//! rasterizer (on AVX2 the geometry stage's eight-lane transform and the visibility pass's
//! eight-at-a-time drawing, depth only), cluster by cluster ([`super::clusters`]), spheres
//! ray-cast per texel — and the filtered lookup that turns it into a light's visibility at a
//! point, one point at a time ([`Map::visibility`]) or sixteen in lanes
//! ([`Map::visibility_lanes`], the shading pass's: the same operations, the same bits).

use super::clusters::{Cluster, Clusters, MAX_TRIANGLES, MAX_VERTICES};
use crate::clip::ClipPlanes;
use crate::geometry::screen_vertex;
use crate::raster::{draw_depth, ScreenVertex, TileTarget, OUT_GUARD, OUT_NEAR, SUBPIXEL_BITS};
use crate::scene_data::SceneData;
use crate::simd::{finite, LaneMask, Lanes, Level, V3};
use crate::surface::ray_sphere_hit;
use crate::tiles::TileRect;
use glam::{Mat4, Vec3, Vec4};
use phong_model::raster_plan::Projection;

/// The receiver is moved this many texels along its normal before the lookup (normal-offset
/// bias), which keeps a lit surface from shadowing itself where it slopes against the texels.
pub const NORMAL_OFFSET_TEXELS: f32 = 1.5;
/// And the occluder must be this many texels nearer the light than the receiver.
pub const DEPTH_BIAS_TEXELS: f32 = 1.0;

// `Map::visibility_lanes` computes texel indices in `f32`: exact below 2²⁴ texels.
const _: () = assert!(
    phong_model::raster_plan::MAP_SIZE <= 4096 && phong_model::raster_plan::CUBE_FACE_SIZE <= 4096
);

/// A square depth map.
#[derive(Clone, Debug)]
pub struct Map {
    /// How it sees the scene.
    pub proj: Projection,
    /// Texels per side.
    pub size: u32,
    /// The depth of the nearest surface along each texel's ray (`+∞` where there is none),
    /// row-major: the rasterizer's depth keys ([`Projection::key`]) turned into depths once the
    /// map is drawn, so that a lookup compares without a division.
    pub depth: Vec<f32>,
}

impl Map {
    /// Renders every mesh and sphere of `data` (its triangles cut into `clusters`) into a new
    /// `size × size` map.
    pub fn render(data: &SceneData, clusters: &Clusters, proj: Projection, size: u32) -> Map {
        Map::render_at(Level::detect(), data, clusters, proj, size)
    }

    /// [`Map::render`] on SIMD level `level`. Clusters whose box lies beyond one of the map's
    /// planes are skipped; the others' vertices go through the geometry stage's transform and
    /// their triangles through the visibility pass's drawing, depth only — on AVX2 eight at a
    /// time, computing the portable path's bits, so that both levels give the same map.
    pub fn render_at(
        level: Level,
        data: &SceneData,
        clusters: &Clusters,
        proj: Projection,
        size: u32,
    ) -> Map {
        let mut map = Map {
            proj,
            size,
            depth: vec![proj.empty_key(); size as usize * size as usize],
        };
        // A level this CPU lacks (a caller's choice) falls back to the portable path.
        let level = level.supported();
        let ortho = matches!(proj, Projection::Ortho { .. });
        let space = MapSpace::new(&proj, size);
        // An orthographic map covers the scene's bounds (its `w` is 1, its keys `z`): its
        // near plane is `w ≥ 0`, and no vertex of the scene lies beyond its guard band, so no
        // vertex gets a clip code (and none is clipped: `ClipPlanes::clip` makes keys of
        // `1/w`, a perspective map's).
        let (planes, znear) = match proj {
            Projection::Ortho { .. } => (ClipPlanes::new(0.0, size, size), f32::NEG_INFINITY),
            Projection::Persp { znear, .. } => (ClipPlanes::new(znear, size, size), znear),
        };
        let rect = TileRect {
            x0: 0,
            y0: 0,
            x1: size,
            y1: size,
        };
        let mut target = TileTarget {
            rect,
            depth: &mut map.depth,
            ids: &mut [],
            bary: &mut [],
        };
        let mut verts = [ScreenVertex::default(); MAX_VERTICES];
        let mut codes = [0u8; MAX_VERTICES];
        // The depth test keeps the larger key, so the order triangles are drawn in does not
        // change the map.
        for cluster in &clusters.list {
            if beyond_a_plane(&space, cluster, znear, size) {
                continue;
            }
            let (global, tris) = clusters.parts(cluster);
            let n = global.len();
            map_vertices(
                level,
                &space,
                &planes,
                ortho,
                &data.positions,
                global,
                size,
                &mut verts,
                &mut codes,
            );
            let verts = &verts[..n];
            // Which triangles to draw unclipped (no vertex with a clip code, and not all beyond
            // one side of the map: no texel centre in the box) and which to clip (not wholly
            // nearer than the near plane, which clips to nothing), listed without branches:
            // most of a cluster that reaches into a cube face lies off it or behind it, so
            // these tests are coin tosses.
            let (mut unclipped, mut clipped) = ([[0u32; 3]; MAX_TRIANGLES], [0u8; MAX_TRIANGLES]);
            let (mut n_draw, mut n_clip) = (0, 0);
            for (k, tri) in tris.iter().enumerate() {
                let [a, b, c] = tri.map(|v| codes[v as usize]);
                let (any, all) = (a | b | c, a & b & c);
                let draw = any & CLIP_CODES == 0 && all == 0;
                debug_assert!(
                    !ortho || any & CLIP_CODES == 0,
                    "an orthographic map's vertex clipped"
                );
                let clip = !ortho && any & CLIP_CODES != 0 && all & OUT_NEAR as u8 == 0;
                unclipped[n_draw] = tri.map(u32::from);
                n_draw += draw as usize;
                clipped[n_clip] = k as u8;
                n_clip += clip as usize;
            }
            if level == Level::Avx2 {
                for run in unclipped[..n_draw].chunks(8) {
                    let batch = std::array::from_fn(|i| run[i.min(run.len() - 1)]);
                    draw_batch(&batch, run.len(), verts, &mut target);
                }
            } else {
                for tri in &unclipped[..n_draw] {
                    draw_depth(&tri.map(|v| verts[v as usize]), &mut target);
                }
            }
            for &k in &clipped[..n_clip] {
                // In the clip space of the transform.
                let c = tris[k as usize]
                    .map(|v| space.clip(data.positions[global[v as usize] as usize]));
                planes.clip(c, &mut |piece| draw_depth(&piece, &mut target));
            }
        }
        for s in &data.spheres {
            map.draw_sphere(s.center, s.radius);
        }
        for d in &mut map.depth {
            *d = proj.depth_of_key(*d);
        }
        map
    }

    /// Ray-casts one sphere into the map.
    fn draw_sphere(&mut self, center: Vec3, radius: f32) {
        let Some([i0, i1, j0, j1]) = self.proj.sphere_rect(center, radius, self.size) else {
            return;
        };
        let r2 = radius * radius;
        for j in j0 as u32..=j1 as u32 {
            for i in i0 as u32..=i1 as u32 {
                let (o, d) = self.proj.texel_ray(i, j, self.size);
                let oc = o - center;
                let Some(t) = ray_sphere_hit(oc, d, r2, oc.dot(oc) - r2) else {
                    continue;
                };
                let z = self.proj.depth(o) + t;
                let key = self.proj.key(z);
                let idx = (j * self.size + i) as usize;
                if key > self.depth[idx] {
                    self.depth[idx] = key;
                }
            }
        }
    }

    /// The fraction of the light reaching `p` (normal `n`, facing the viewer) through this map:
    /// the depth comparisons of the four texels around `p`'s projection, weighted bilinearly
    /// (percentage-closer filtering). Outside the map nothing bounded can block the light: 1.
    pub fn visibility(&self, p: Vec3, n: Vec3) -> f32 {
        let z0 = self.proj.depth(p);
        let ws = self.proj.texel_size(z0, self.size);
        let q = p + n * (NORMAL_OFFSET_TEXELS * ws);
        let c = self.proj.clip(q, self.size);
        if c.w.is_nan() || c.w <= 0.0 {
            return 1.0;
        }
        if let Projection::Persp { znear, .. } = self.proj {
            if c.w <= znear {
                return 1.0;
            }
        }
        let z = self.proj.depth(q);
        let bias = DEPTH_BIAS_TEXELS * self.proj.texel_size(z, self.size);
        let x = c.x / c.w - 0.5;
        let y = c.y / c.w - 0.5;
        if !(x.is_finite() && y.is_finite()) {
            return 1.0;
        }
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        // Saturating: a point far off the map (x = 10³⁰) gives `i64::MAX`, whose neighbour
        // must stay off the map rather than overflow.
        let (x0, y0) = (x0 as i64, y0 as i64);
        let (x1, y1) = (x0.saturating_add(1), y0.saturating_add(1));
        let n = self.size as i64;
        let lit = |i: i64, j: i64| -> f32 {
            if i < 0 || j < 0 || i >= n || j >= n {
                return 1.0;
            }
            let occ = self.depth[(j * n + i) as usize];
            if z <= occ + bias {
                1.0
            } else {
                0.0
            }
        };
        let top = lit(x0, y0) * (1.0 - fx) + lit(x1, y0) * fx;
        let bottom = lit(x0, y1) * (1.0 - fx) + lit(x1, y1) * fx;
        top * (1.0 - fy) + bottom * fy
    }

    /// [`Map::visibility`] of sixteen points `p` (normals `n`) at once, read only in the lanes
    /// of `live` (the others hold 1): every lane computed by the scalar lookup's operations in
    /// its order — no fused multiply-add, a true division — so each lane is the bits
    /// `visibility` gives for it; each lane's two rows of two texels are read by
    /// [`Lanes::gather_pairs`] (by [`Lanes::gather`] in a map under two texels a side).
    /// (No closures here: one compiled apart from the caller would lose its CPU features.)
    #[inline(always)]
    pub fn visibility_lanes<V: Lanes>(&self, p: &V3<V>, n: &V3<V>, live: V::Mask) -> V {
        let (zero, one) = (V::splat(0.0), V::splat(1.0));
        let size = self.size as f32;
        // The texel coordinates of the offset point, its depth, the depth bias and the lanes
        // the map covers (the others see the light: 1).
        let (x, y, z, bias, ok) = match self.proj {
            Projection::Ortho {
                origin,
                s,
                u,
                f,
                scale,
                ..
            } => {
                let ws = 1.0 / scale;
                let q = *p + n.scale(V::splat(NORMAL_OFFSET_TEXELS * ws));
                let r = q - V3::splat(origin);
                let cx = r.dot(V3::splat(s)) * V::splat(scale);
                let cy = -r.dot(V3::splat(u)) * V::splat(scale);
                let z = r.dot(V3::splat(f));
                // `c.w` is 1: `c.x / c.w` is `c.x`.
                let (x, y) = (cx - V::splat(0.5), cy - V::splat(0.5));
                let bias = V::splat(DEPTH_BIAS_TEXELS * ws);
                (x, y, z, bias, finite(x) & finite(y))
            }
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                znear,
            } => {
                let eye = V3::splat(eye);
                let z0 = (*p - eye).dot(V3::splat(f));
                let ws = texel_persp(z0, tan_half, size);
                let q = *p + n.scale(V::splat(NORMAL_OFFSET_TEXELS) * ws);
                let r = q - eye;
                let (rx, ry, z) = (
                    r.dot(V3::splat(s)),
                    r.dot(V3::splat(u)),
                    r.dot(V3::splat(f)),
                );
                let c = 0.5 * size;
                let k = c / tan_half;
                let cz = V::splat(c) * z;
                let (cx, cy) = (cz + V::splat(k) * rx, cz - V::splat(k) * ry);
                // `c.w` is the depth `z`: in front of the light and beyond the near plane.
                let front = z.gt(zero) & z.gt(V::splat(znear));
                let (x, y) = (cx / z - V::splat(0.5), cy / z - V::splat(0.5));
                let bias = V::splat(DEPTH_BIAS_TEXELS) * texel_persp(z, tan_half, size);
                (x, y, z, bias, front & finite(x) & finite(y))
            }
        };
        let ok = ok & live;
        if !ok.any() {
            return one;
        }
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x1, y1) = (x0 + one, y0 + one);
        // Texel rows and columns inside the map; the others see the light. (Integer-valued
        // floats: compared exactly, and far outside the map where the scalar lookup's `i64`
        // would saturate.)
        let last = V::splat(size - 1.0);
        let (in_x0, in_x1) = (inside(x0, last), inside(x1, last));
        let (in_y0, in_y1) = (inside(y0, last), inside(y1, last));
        let (iy0, iy1) = (y0.max(zero).min(last), y1.max(zero).min(last));
        // The texels of columns x0 and x1 (clamped into the map) on rows iy0 and iy1. Exact
        // indices: below 2²⁴ for maps of at most 4096 texels a side.
        let side = V::splat(self.size as f32);
        let ((d00, d10), (d01, d11)) = if self.size >= 2 {
            // One pair a row, from column bx = x0 clamped into [0, last − 1]: texels bx and
            // bx + 1, the same texels as two reads. Column x0 is the pair's first unless x0 is
            // the last column; x1 the second unless x0 is −1 (x1 is then column 0). (No
            // closures or array maps here: they would not be inlined into the AVX2 code.)
            let bx = x0.max(zero).min(last - one);
            let (at_end, before) = (x0.eq(last), x0.lt(zero));
            let (a0, b0) = (iy0 * side + bx).gather_pairs(&self.depth);
            let (a1, b1) = (iy1 * side + bx).gather_pairs(&self.depth);
            (
                (V::select(at_end, b0, a0), V::select(before, a0, b0)),
                (V::select(at_end, b1, a1), V::select(before, a1, b1)),
            )
        } else {
            let (ix0, ix1) = (x0.max(zero).min(last), x1.max(zero).min(last));
            let (r0, r1) = (iy0 * side, iy1 * side);
            (
                (
                    (r0 + ix0).gather(&self.depth),
                    (r0 + ix1).gather(&self.depth),
                ),
                (
                    (r1 + ix0).gather(&self.depth),
                    (r1 + ix1).gather(&self.depth),
                ),
            )
        };
        let top =
            tap(d00, in_x0 & in_y0, z, bias) * (one - fx) + tap(d10, in_x1 & in_y0, z, bias) * fx;
        let bottom =
            tap(d01, in_x0 & in_y1, z, bias) * (one - fx) + tap(d11, in_x1 & in_y1, z, bias) * fx;
        V::select(ok, top * (one - fy) + bottom * fy, one)
    }
}

/// One filter tap of [`Map::visibility_lanes`]: 1 where the texel's depth `occ` lets depth `z`
/// through with `bias`, or where the tap is not `valid` (off the map).
#[inline(always)]
fn tap<V: Lanes>(occ: V, valid: V::Mask, z: V, bias: V) -> V {
    let (zero, one) = (V::splat(0.0), V::splat(1.0));
    // `z <= occ + bias`, false for NaN.
    let through = super::ge(occ + bias, z);
    V::select(valid & through, one, V::select(valid, zero, one))
}

/// [`Projection::texel_size`] of a perspective map in lanes, by its operations.
#[inline(always)]
fn texel_persp<V: Lanes>(z: V, tan_half: f32, size: f32) -> V {
    V::splat(2.0) * z.max(V::splat(0.0)) * V::splat(tan_half) / V::splat(size)
}

/// Integer-valued lanes in `[0, last]`.
#[inline(always)]
fn inside<V: Lanes>(t: V, last: V) -> V::Mask {
    !t.lt(V::splat(0.0)) & !t.gt(last)
}

/// The clip codes of a map vertex ([`OUT_NEAR`], [`OUT_GUARD`]) in its code byte; the bits
/// from [`SIDE_SHIFT`] up say which sides of the map a vertex without them lies beyond.
const CLIP_CODES: u8 = (OUT_NEAR | OUT_GUARD) as u8;
/// Where the side bits start: left, right, top, bottom.
const SIDE_SHIFT: u8 = 4;

/// The CPU rasterizer's clip space of a map ([`Projection::clip`]) in the form the geometry
/// stage's transform takes: a matrix `m` (no translation) applied to `p − origin` (the light's
/// position, or the corner of an orthographic map), with glam's order of operations. Taking the
/// origin off first, as `Projection::clip` does, keeps the precision of a scene far from the
/// world's origin.
#[derive(Clone, Copy, Debug)]
struct MapSpace {
    m: Mat4,
    origin: Vec3,
}

impl MapSpace {
    fn new(proj: &Projection, size: u32) -> MapSpace {
        // Rows r of the clip coordinates `r · (p − origin)` as the columns of a matrix; `w` is
        // the fourth row, or the constant 1.
        let rows = |r: [Vec3; 3], w: Option<Vec3>| {
            let w_row = w.unwrap_or(Vec3::ZERO);
            Mat4::from_cols(
                Vec4::new(r[0].x, r[1].x, r[2].x, w_row.x),
                Vec4::new(r[0].y, r[1].y, r[2].y, w_row.y),
                Vec4::new(r[0].z, r[1].z, r[2].z, w_row.z),
                Vec4::new(0.0, 0.0, 0.0, if w.is_some() { 0.0 } else { 1.0 }),
            )
        };
        match *proj {
            Projection::Ortho {
                origin,
                s,
                u,
                f,
                scale,
                ..
            } => MapSpace {
                m: rows([s * scale, -u * scale, -f], None),
                origin,
            },
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                ..
            } => {
                let c = 0.5 * size as f32;
                let k = c / tan_half;
                // (c·z + k·x, c·z − k·y, 1, z) of (x, y, z) = (r·s, r·u, r·f): the third row is
                // the constant 1 (a zero row, translation 1).
                let mut m = rows([f * c + s * k, f * c - u * k, Vec3::ZERO], Some(f));
                m.w_axis.z = 1.0;
                MapSpace { m, origin: eye }
            }
        }
    }

    /// The clip coordinates of world point `p`.
    #[inline]
    fn clip(&self, p: Vec3) -> Vec4 {
        self.m * (p - self.origin).extend(1.0)
    }
}

/// Whether every corner of `cluster`'s box lies beyond one plane of the map by a margin (two
/// texels beyond a side, or nearer than half of `znear`; `−∞` for none): then none of its
/// triangles can reach a texel centre, whatever the rounding of its vertices.
fn beyond_a_plane(space: &MapSpace, cluster: &Cluster, znear: f32, size: u32) -> bool {
    let (lo, hi) = (cluster.lo, cluster.hi);
    let edge = size as f32 + 2.0;
    let mut beyond = 0x1f;
    for k in 0..8 {
        let p = Vec3::new(
            if k & 1 == 0 { lo.x } else { hi.x },
            if k & 2 == 0 { lo.y } else { hi.y },
            if k & 4 == 0 { lo.z } else { hi.z },
        );
        let c = space.clip(p);
        let out = (c.x + 2.0 * c.w < 0.0) as u32
            | ((c.x > edge * c.w) as u32) << 1
            | ((c.y + 2.0 * c.w < 0.0) as u32) << 2
            | ((c.y > edge * c.w) as u32) << 3
            | ((c.w < 0.5 * znear) as u32) << 4;
        beyond &= out;
        if beyond == 0 {
            return false;
        }
    }
    true
}

/// The screen vertices on the map of the positions `global` picks (at most [`MAX_VERTICES`])
/// into `out` — the geometry stage's transform by `m` (eight at a time on AVX2, the same bits),
/// the key `1/w` or (`ortho`) `z` — and their code bytes into `codes`: the clip codes, or the
/// sides of the `size × size` map beyond which a vertex without them lies.
#[allow(clippy::too_many_arguments)]
#[inline]
fn map_vertices(
    level: Level,
    space: &MapSpace,
    planes: &ClipPlanes,
    ortho: bool,
    positions: &[Vec3],
    global: &[u32],
    size: u32,
    out: &mut [ScreenVertex; MAX_VERTICES],
    codes: &mut [u8; MAX_VERTICES],
) {
    let n = global.len();
    #[cfg_attr(not(target_arch = "x86_64"), allow(unused_mut))]
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if level == Level::Avx2 {
        // Eight at a time; the last group repeats its last vertex.
        for (g, o) in global.chunks(8).zip(out.chunks_exact_mut(8)) {
            let p: [Vec3; 8] =
                std::array::from_fn(|i| positions[g[i.min(g.len() - 1)] as usize] - space.origin);
            let o = o.try_into().unwrap();
            // SAFETY: `Level::Avx2` is detected only where the CPU has AVX2.
            unsafe {
                if ortho {
                    crate::geometry8::transform8::<true>(&space.m, planes, &p, o)
                } else {
                    crate::geometry8::transform8::<false>(&space.m, planes, &p, o)
                }
            };
        }
        done = n;
    }
    let _ = level;
    for (o, &g) in out[done..n].iter_mut().zip(&global[done..]) {
        let c = space.clip(positions[g as usize]);
        *o = if ortho {
            screen_vertex::<true>(c, planes)
        } else {
            screen_vertex::<false>(c, planes)
        };
    }
    let edge = (size as i32) << SUBPIXEL_BITS;
    for (c, v) in codes.iter_mut().zip(&out[..n]) {
        let sides = (v.x < 0) as u8
            | ((v.x > edge) as u8) << 1
            | ((v.y < 0) as u8) << 2
            | ((v.y > edge) as u8) << 3;
        *c = if v.outside == 0 {
            sides << SIDE_SHIFT
        } else {
            v.outside as u8
        };
    }
}

/// Draws the first `n` triangles of `batch` into the depth-only `target` (AVX2 only).
#[inline]
fn draw_batch(batch: &[[u32; 3]; 8], n: usize, verts: &[ScreenVertex], target: &mut TileTarget) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: batches are made only on `Level::Avx2`, detected where the CPU has AVX2.
    unsafe {
        crate::raster8::draw8::<false>(batch, &[0; 8], n, verts, target);
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = (batch, n, verts, target);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;
    use phong_model::raster_plan::{LightPlan, ShadowPlan};
    use phong_model::{DirectionalLight, Light, Material, Mesh, Object, PointLight, Scene};
    use std::sync::Arc;

    /// A bumpy grid of small triangles, a few large and long thin ones, and a fan around the
    /// point light (triangles that cross its cube faces' near planes and the faces' seams).
    fn scene() -> SceneData {
        let mut s = Scene::default();
        s.materials.push(Material::default());
        let mut m = Mesh {
            name: "test".into(),
            ..Mesh::default()
        };
        let mut rng = Rng(0x51ed_2701_9b3c_44a7);
        let mut f = |lo: f32, hi: f32| lo + (hi - lo) * (rng.next() % 1_000_001) as f32 * 1e-6;
        let n = 80;
        for j in 0..=n {
            for i in 0..=n {
                let (x, z) = (i as f32 * 0.15 - 6.0, j as f32 * 0.15 - 6.0);
                m.positions.push(Vec3::new(x, f(0.0, 0.4), z));
            }
        }
        for j in 0..n {
            for i in 0..n {
                let a = (j * (n + 1) + i) as u32;
                let (b, c, d) = (a + 1, a + n as u32 + 2, a + n as u32 + 1);
                m.triangles.push([a, b, c]);
                m.triangles.push([a, c, d]);
            }
        }
        let tri = |m: &mut Mesh, v: [Vec3; 3]| {
            let k = m.positions.len() as u32;
            m.positions.extend(v);
            m.triangles.push([k, k + 1, k + 2]);
        };
        let light = Vec3::new(0.5, 3.0, 2.0);
        for _ in 0..200 {
            // Large, thin and around-the-light triangles.
            let c = Vec3::new(f(-5.0, 5.0), f(0.5, 4.0), f(-5.0, 5.0));
            let d = |f: &mut dyn FnMut(f32, f32) -> f32, r: f32| {
                Vec3::new(f(-r, r), f(-r, r), f(-r, r))
            };
            tri(&mut m, [c, c + d(&mut f, 3.0), c + d(&mut f, 3.0)]);
            tri(&mut m, [c, c + d(&mut f, 0.02), c + d(&mut f, 4.0)]);
            let l = light + d(&mut f, 0.3);
            tri(&mut m, [l, l + d(&mut f, 1.5), l + d(&mut f, 1.5)]);
        }
        m.normals = vec![Vec3::Y; m.positions.len()];
        m.triangle_materials = vec![0; m.triangles.len()];
        s.objects.push(Object::Mesh(Arc::new(m)));
        s.lights = vec![
            Light::Directional(DirectionalLight::new(Vec3::new(-0.4, -1.0, -0.3))),
            Light::Point(PointLight::new(light)),
        ];
        SceneData::new(Arc::new(s)).expect("the scene is valid")
    }

    /// The map of every triangle drawn one by one — no clusters skipped, no triangle skipped
    /// for lying beyond a side, every one with a clip code clipped — as depths' bits.
    fn reference(data: &SceneData, proj: Projection, size: u32) -> Vec<u32> {
        let ortho = matches!(proj, Projection::Ortho { .. });
        let space = MapSpace::new(&proj, size);
        let planes = match proj {
            Projection::Ortho { .. } => ClipPlanes::new(0.0, size, size),
            Projection::Persp { znear, .. } => ClipPlanes::new(znear, size, size),
        };
        let mut depth = vec![proj.empty_key(); (size * size) as usize];
        let mut t = TileTarget {
            rect: TileRect {
                x0: 0,
                y0: 0,
                x1: size,
                y1: size,
            },
            depth: &mut depth,
            ids: &mut [],
            bary: &mut [],
        };
        for tri in &data.triangles {
            let c = tri.map(|k| space.clip(data.positions[k as usize]));
            let v = c.map(|c| {
                if ortho {
                    screen_vertex::<true>(c, &planes)
                } else {
                    screen_vertex::<false>(c, &planes)
                }
            });
            if v.iter().all(|v| v.outside == 0) {
                draw_depth(&v, &mut t);
            } else {
                planes.clip(c, &mut |piece| draw_depth(&piece, &mut t));
            }
        }
        depth
            .iter()
            .map(|&k| proj.depth_of_key(k).to_bits())
            .collect()
    }

    /// Maps drawn on the portable path and (where the CPU has it) on AVX2 — vertices eight at
    /// a time, triangles by the eight-lane depth-only drawing — hold the very keys (as bits)
    /// of drawing every triangle one by one (so skipping clusters and triangles beyond the map
    /// changes nothing), for an orthographic map and a cube's six perspective faces at two
    /// sizes; and they hold something (a fifth of the directional map, some of every face).
    #[test]
    fn lanes_and_portable_draw_the_reference_map() {
        let avx2 = Level::detect() == Level::Avx2;
        let data = scene();
        let clusters = Clusters::new(&data);
        let plan = ShadowPlan::for_lights(&data.scene.lights, data.bounds);
        let mut checked = 0;
        for p in &plan.lights {
            // An orthographic projection is made for its map's side; a face's for any.
            let (projs, sizes) = match p {
                LightPlan::Single(proj) => (vec![*proj], vec![plan.single_size]),
                LightPlan::Cube { faces, .. } => (faces.to_vec(), vec![256, plan.face_size]),
                LightPlan::None => (vec![], vec![]),
            };
            let single = matches!(p, LightPlan::Single(_));
            for size in sizes {
                for &proj in &projs {
                    let want = reference(&data, proj, size);
                    let bits = |m: &Map| m.depth.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
                    let b = Map::render_at(Level::Portable, &data, &clusters, proj, size);
                    assert!(bits(&b) == want, "portable: {proj:?} at {size}");
                    if avx2 {
                        let a = Map::render_at(Level::Avx2, &data, &clusters, proj, size);
                        assert!(bits(&a) == want, "AVX2: {proj:?} at {size}");
                    }
                    let drawn = b.depth.iter().filter(|d| d.is_finite()).count();
                    let texels = (size * size) as usize;
                    if single {
                        assert!(drawn > texels / 5, "{drawn} of {texels}: {proj:?}");
                    } else {
                        assert!(drawn > 0, "nothing drawn: {proj:?}");
                    }
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 13);
    }

    /// The map's clip space agrees with [`Projection::clip`] to within rounding of the
    /// distance from the light (or the map's corner), near the origin and for a scene and a
    /// light 10⁴ units away from it.
    #[test]
    fn map_space_is_the_projections_clip_space() {
        let mut rng = Rng(0x0000_ddb1_a5e5);
        let mut f = |lo: f32, hi: f32| lo + (hi - lo) * (rng.next() % 1_000_001) as f32 * 1e-6;
        for offset in [Vec3::ZERO, Vec3::new(1e4, -3e3, 7e3)] {
            let lights = [
                Light::Directional(DirectionalLight::new(Vec3::new(-0.4, -1.0, -0.3))),
                Light::Point(PointLight::new(offset + Vec3::new(0.5, 3.0, 2.0))),
            ];
            let bounds = Some((offset - Vec3::splat(6.0), offset + Vec3::splat(6.0)));
            let plan = ShadowPlan::for_lights(&lights, bounds);
            for p in &plan.lights {
                let (projs, size) = match p {
                    LightPlan::Single(proj) => (vec![*proj], plan.single_size),
                    LightPlan::Cube { faces, .. } => (faces.to_vec(), plan.face_size),
                    LightPlan::None => continue,
                };
                for proj in projs {
                    let space = MapSpace::new(&proj, size);
                    for _ in 0..200 {
                        let q = offset + Vec3::new(f(-6.0, 6.0), f(-6.0, 6.0), f(-6.0, 6.0));
                        let (got, want) = (space.clip(q), proj.clip(q, size));
                        // Screen positions within 1/100 texel (half a unit or more in front
                        // of the light), keys within 1e-5 relative.
                        let (gx, gy) = (got.x / got.w, got.y / got.w);
                        let (wx, wy) = (want.x / want.w, want.y / want.w);
                        if want.w > 0.5 {
                            assert!((gx - wx).abs() < 1e-2 && (gy - wy).abs() < 1e-2, "{q}");
                        }
                        let (gk, wk) = (got.z / got.w, want.z / want.w);
                        assert!(
                            (gk - wk).abs() <= 1e-5 * wk.abs().max(1.0),
                            "{q}: {gk} {wk}"
                        );
                    }
                }
            }
        }
    }

    /// Lookups of [`Map::visibility_lanes`] for points whose filters reach every column and
    /// row of a small map, its first and last included and one past each side (and, a lane
    /// a round, far off the map, infinite or NaN, and a lane not live): sixteen lanes at a
    /// time (portable, and AVX2 where the CPU has it) give the scalar [`Map::visibility`]'s
    /// bits (1 in the lane not live). The map holds random depths, so a filter that read a
    /// neighbouring texel instead of its own would change the partly lit results.
    #[test]
    fn lanes_read_the_edge_texels() {
        use crate::simd::portable::Portable;
        use crate::simd::{LaneMask, Lanes, LANES, V3};

        #[inline(always)]
        fn lanes<V: Lanes>(map: &Map, p: &[Vec3; LANES], live: [bool; LANES]) -> [f32; LANES] {
            let p = V3 {
                x: V::from_fn(|l| p[l].x),
                y: V::from_fn(|l| p[l].y),
                z: V::from_fn(|l| p[l].z),
            };
            let n = V3::splat(Vec3::ZERO);
            map.visibility_lanes::<V>(&p, &n, V::Mask::from_bools(live))
                .to_array()
        }
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        fn lanes_avx2(map: &Map, p: &[Vec3; LANES], live: [bool; LANES]) -> [f32; LANES] {
            lanes::<crate::simd::avx2::Avx>(map, p, live)
        }

        let mut rng = Rng(0x51_7cc1_b727_220a);
        let avx2 = Level::detect() == Level::Avx2;
        let mut partial = 0;
        // A map of one texel reads its taps one by one, not in pairs.
        for size in [8u32, 2, 1] {
            let mut unit = || (rng.next() % 1_000_000) as f32 * 1e-6;
            // Texel (x, y) of point p is (p.x, −p.y), its depth p.z (an ortho map one unit a
            // texel; the lookups' normals are zero, so the points are not offset).
            let map = Map {
                proj: Projection::Ortho {
                    origin: Vec3::ZERO,
                    s: Vec3::X,
                    u: Vec3::Y,
                    f: Vec3::Z,
                    scale: 1.0,
                    range: 10.0,
                },
                size,
                depth: (0..size * size).map(|_| 2.0 * unit()).collect(),
            };
            for round in 0..400 {
                // Filters from one texel before the first column (row) to the last.
                let mut p: [Vec3; LANES] = std::array::from_fn(|l| {
                    let x0 = ((round * LANES + l) % (size as usize + 2)) as f32 - 1.0;
                    let y0 = ((round + l * 3) % (size as usize + 2)) as f32 - 1.0;
                    Vec3::new(x0 + 0.5 + unit(), -(y0 + 0.5 + unit()), 2.0 * unit())
                });
                // One lane a round far off the map, infinite or NaN; one not live.
                let odd = [1e30, -1e30, f32::INFINITY, f32::NAN];
                p[round % LANES].x = odd[round % 4];
                p[(round + 5) % LANES].y = odd[(round + 1) % 4];
                let mut live = [true; LANES];
                live[(round + 9) % LANES] = false;
                let want: [u32; LANES] = std::array::from_fn(|l| {
                    if live[l] {
                        map.visibility(p[l], Vec3::ZERO).to_bits()
                    } else {
                        1f32.to_bits()
                    }
                });
                partial += want
                    .iter()
                    .filter(|&&v| v != 0f32.to_bits() && v != 1f32.to_bits())
                    .count();
                let bits = |a: [f32; LANES]| a.map(f32::to_bits);
                assert_eq!(
                    bits(lanes::<Portable>(&map, &p, live)),
                    want,
                    "portable: {p:?}"
                );
                #[cfg(target_arch = "x86_64")]
                if avx2 {
                    // SAFETY: AVX2 and FMA were detected.
                    let got = unsafe { lanes_avx2(&map, &p, live) };
                    assert_eq!(bits(got), want, "AVX2: {p:?}");
                }
            }
        }
        assert!(partial > 400 * LANES / 8, "{partial} partly lit lookups");
    }
}
