//! One shadow map: the depth of the nearest bounded surface (mesh or sphere) along each texel's
//! ray from the light, rasterized like the camera's view — triangles through the same fixed-point
//! rasterizer, spheres ray-cast per texel — and the filtered lookup that turns it into a light's
//! visibility at a point, one point at a time ([`Map::visibility`]) or sixteen in lanes
//! ([`Map::visibility_lanes`], the shading pass's: the same operations, the same bits).

use crate::clip::ClipPlanes;
use crate::raster::{draw_triangle, ScreenVertex, TileTarget, OUT_NEAR, SUBPIXEL_BITS};
use crate::scene_data::SceneData;
use crate::simd::{finite, LaneMask, Lanes, V3};
use crate::surface::ray_sphere_hit;
use crate::tiles::TileRect;
use glam::Vec3;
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
    /// Renders every mesh and sphere of `data` into a new `size × size` map.
    pub fn render(data: &SceneData, proj: Projection, size: u32) -> Map {
        let mut map = Map {
            proj,
            size,
            depth: vec![proj.empty_key(); size as usize * size as usize],
        };
        let clip: Vec<glam::Vec4> = data.positions.iter().map(|&p| proj.clip(p, size)).collect();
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
        match proj {
            Projection::Ortho { .. } => {
                // The map covers the scene's bounds, so no vertex needs clipping.
                let verts: Vec<ScreenVertex> = clip.iter().map(screen).collect();
                for tri in &data.triangles {
                    let v = tri.map(|k| verts[k as usize]);
                    draw_triangle(&v, 0, false, false, &mut target);
                }
            }
            Projection::Persp { znear, .. } => {
                let planes = ClipPlanes::new(znear, size, size);
                // Each vertex's outcode (high bits) or, where it has none, its screen position
                // and the sides of the map it lies beyond (low bits); only triangles of vertices
                // without outcodes use screen positions, so the others get none (about half of
                // a scene lies behind any one cube face). Most of a scene lies off any one face
                // or behind it: a triangle beyond one side has no texel centre in its box, and
                // one wholly nearer than the near plane clips to nothing — both are skipped
                // here, where drawing or clipping them would write nothing.
                let edge = (size as i32) << SUBPIXEL_BITS;
                let (codes, verts): (Vec<u8>, Vec<ScreenVertex>) = clip
                    .iter()
                    .map(|c| match planes.outcode(*c) {
                        0 => {
                            let v = screen(c);
                            let sides = (v.x < 0) as u8
                                | ((v.x > edge) as u8) << 1
                                | ((v.y < 0) as u8) << 2
                                | ((v.y > edge) as u8) << 3;
                            (sides, v)
                        }
                        out => ((out as u8) << 4, ScreenVertex::default()),
                    })
                    .unzip();
                let near = (OUT_NEAR as u8) << 4;
                for tri in &data.triangles {
                    let [a, b, c] = tri.map(|k| codes[k as usize]);
                    if (a | b | c) >> 4 == 0 {
                        if a & b & c == 0 {
                            let v = tri.map(|k| verts[k as usize]);
                            draw_triangle(&v, 0, false, false, &mut target);
                        }
                    } else if a & b & c & near == 0 {
                        let c = tri.map(|k| clip[k as usize]);
                        planes.clip(c, &mut |piece| {
                            draw_triangle(&piece, 0, false, false, &mut target)
                        });
                    }
                }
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
        let (x0, y0) = (x0 as i64, y0 as i64);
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
        let top = lit(x0, y0) * (1.0 - fx) + lit(x0 + 1, y0) * fx;
        let bottom = lit(x0, y0 + 1) * (1.0 - fx) + lit(x0 + 1, y0 + 1) * fx;
        top * (1.0 - fy) + bottom * fy
    }

    /// [`Map::visibility`] of sixteen points `p` (normals `n`) at once, read only in the lanes
    /// of `live` (the others hold 1): every lane computed by the scalar lookup's operations in
    /// its order — no fused multiply-add, a true division — so each lane is the bits
    /// `visibility` gives for it; the four texels of each lane are read by [`Lanes::gather`].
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
        let (ix0, ix1) = (x0.max(zero).min(last), x1.max(zero).min(last));
        let (iy0, iy1) = (y0.max(zero).min(last), y1.max(zero).min(last));
        let top = self.tap(ix0, iy0, in_x0 & in_y0, z, bias) * (one - fx)
            + self.tap(ix1, iy0, in_x1 & in_y0, z, bias) * fx;
        let bottom = self.tap(ix0, iy1, in_x0 & in_y1, z, bias) * (one - fx)
            + self.tap(ix1, iy1, in_x1 & in_y1, z, bias) * fx;
        V::select(ok, top * (one - fy) + bottom * fy, one)
    }

    /// One filter tap of [`Map::visibility_lanes`]: 1 where texel `(ix, iy)` (clamped into the
    /// map) lets depth `z` through with `bias`, or where the tap is not `valid` (off the map).
    #[inline(always)]
    fn tap<V: Lanes>(&self, ix: V, iy: V, valid: V::Mask, z: V, bias: V) -> V {
        let (zero, one) = (V::splat(0.0), V::splat(1.0));
        // Exact: the index is below 2²⁴ for maps of at most 4096 texels a side (and inside the
        // map: `ix`, `iy` are clamped to it).
        let occ = (iy * V::splat(self.size as f32) + ix).gather(&self.depth);
        // `z <= occ + bias`, false for NaN.
        let through = super::ge(occ + bias, z);
        V::select(valid & through, one, V::select(valid, zero, one))
    }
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

/// The screen vertex of clip-space point `c` (in front of the near plane, inside the guard band).
#[inline]
fn screen(c: &glam::Vec4) -> ScreenVertex {
    let inv_w = 1.0 / c.w;
    ScreenVertex::new(c.x * inv_w, c.y * inv_w, c.z * inv_w)
}
