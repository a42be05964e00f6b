//! One shadow map: the depth of the nearest bounded surface (mesh or sphere) along each texel's
//! ray from the light, rasterized like the camera's view — triangles through the same fixed-point
//! rasterizer, spheres ray-cast per texel — and the filtered lookup that turns it into a light's
//! visibility at a point.

use crate::clip::ClipPlanes;
use crate::raster::{draw_triangle, ScreenVertex, TileTarget};
use crate::scene_data::SceneData;
use crate::surface::ray_sphere_hit;
use crate::tiles::TileRect;
use glam::Vec3;
use phong_model::raster_plan::Projection;

/// The receiver is moved this many texels along its normal before the lookup (normal-offset
/// bias), which keeps a lit surface from shadowing itself where it slopes against the texels.
pub const NORMAL_OFFSET_TEXELS: f32 = 1.5;
/// And the occluder must be this many texels nearer the light than the receiver.
pub const DEPTH_BIAS_TEXELS: f32 = 1.0;

/// A square depth map.
#[derive(Clone, Debug)]
pub struct Map {
    /// How it sees the scene.
    pub proj: Projection,
    /// Texels per side.
    pub size: u32,
    /// Depth keys, row-major ([`Projection::key`]).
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
        let verts: Vec<(glam::Vec4, ScreenVertex)> = data
            .positions
            .iter()
            .map(|&p| {
                let c = proj.clip(p, size);
                let inv_w = 1.0 / c.w;
                (c, ScreenVertex::new(c.x * inv_w, c.y * inv_w, c.z * inv_w))
            })
            .collect();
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
                for tri in &data.triangles {
                    let v = tri.map(|k| verts[k as usize].1);
                    draw_triangle(&v, 0, false, false, &mut target);
                }
            }
            Projection::Persp { znear, .. } => {
                let planes = ClipPlanes::new(znear, size, size);
                for tri in &data.triangles {
                    let c = tri.map(|k| verts[k as usize].0);
                    if c.iter().all(|c| planes.outcode(*c) == 0) {
                        let v = tri.map(|k| verts[k as usize].1);
                        draw_triangle(&v, 0, false, false, &mut target);
                    } else {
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
            let occ = self.proj.depth_of_key(self.depth[(j * n + i) as usize]);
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
}
