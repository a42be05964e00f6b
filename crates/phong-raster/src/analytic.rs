//! Spheres and planes drawn exactly, not tessellated, so that they match the ray tracer: a
//! sphere is an impostor — the screen rectangle that bounds its projection, in which every
//! sample intersects its primary ray with the true sphere — and a plane is drawn at every
//! sample where its ray meets it in front of the eye. Both write the same depth key as
//! triangles, `1/t` for the ray `eye + t·D` with `D·f = 1`, i.e. `1/z_view`.
//!
//! The shading pass later recomputes the hit with the unit ray, as the tracer does
//! ([`crate::surface`]); this pass only decides visibility.

use crate::raster::TileTarget;
use crate::scene_data::{Primitive, SceneData};
use crate::surface::ray_sphere_hit;
use crate::tiles::TileGrid;
use crate::view::View;
use glam::{DVec3, Vec3};
use phong_model::raster_plan::ScreenCamera;

/// A sphere set up for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereDraw {
    /// `eye − centre`.
    pub oc: Vec3,
    /// `r²`.
    pub r2: f32,
    /// `|eye − centre|² − r²`.
    pub c0: f32,
    /// First and last sample column and row of its rectangle, inclusive.
    pub rect: [i32; 4],
    /// Its primitive id.
    pub id: u32,
}

/// A plane set up for one frame: its depth key is affine over the samples, `1/t` with
/// `t = (p₀ − eye)·n / (D·n)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlaneDraw {
    /// `n / ((p₀ − eye)·n)`: the key is `D·scaled_normal`.
    pub scaled_normal: DVec3,
    /// Its primitive id.
    pub id: u32,
}

/// The analytic shapes of a frame and the tiles each sphere touches.
#[derive(Clone, Debug, Default)]
pub struct Analytic {
    /// Visible spheres.
    pub spheres: Vec<SphereDraw>,
    /// Planes not seen exactly edge-on.
    pub planes: Vec<PlaneDraw>,
    /// Per tile, indices into `spheres`, in scene order.
    pub sphere_bins: Vec<Vec<u32>>,
}

impl Analytic {
    /// Sets up every sphere and plane of `data` for `view` and bins the spheres into `tiles`.
    pub fn setup(&mut self, data: &SceneData, view: &View, tiles: &TileGrid) {
        self.spheres.clear();
        self.planes.clear();
        self.sphere_bins.resize_with(tiles.count(), Vec::new);
        self.sphere_bins.iter_mut().for_each(Vec::clear);
        let eye = view.rays.eye;
        for (k, s) in data.spheres.iter().enumerate() {
            let Some(rect) = sphere_rect(view, s.center, s.radius) else {
                continue;
            };
            let oc = eye - s.center;
            let index = self.spheres.len() as u32;
            self.spheres.push(SphereDraw {
                oc,
                r2: s.radius * s.radius,
                c0: oc.dot(oc) - s.radius * s.radius,
                rect,
                id: data.id_of(Primitive::Sphere(k as u32)),
            });
            for ty in tiles.tile_y(rect[2])..=tiles.tile_y(rect[3]) {
                for tx in tiles.tile_x(rect[0])..=tiles.tile_x(rect[1]) {
                    self.sphere_bins[(ty * tiles.tiles_x + tx) as usize].push(index);
                }
            }
        }
        for (k, p) in data.planes.iter().enumerate() {
            let den = (p.point - eye).as_dvec3().dot(p.normal.as_dvec3());
            if den == 0.0 {
                continue;
            }
            self.planes.push(PlaneDraw {
                scaled_normal: p.normal.as_dvec3() / den,
                id: data.id_of(Primitive::Plane(k as u32)),
            });
        }
    }

    /// Draws the planes and then the spheres of tile `tile` into `t`.
    pub fn draw(&self, view: &View, tile: usize, t: &mut TileTarget) {
        let r = t.rect;
        let stride = r.width() as usize;
        for p in &self.planes {
            // The key is affine: evaluate it at the tile's first sample in f64, step in f32.
            let d = |i: u32, j: u32| {
                view.d0.as_dvec3() + view.dx.as_dvec3() * i as f64 + view.dy.as_dvec3() * j as f64
            };
            let k0 = d(r.x0, r.y0).dot(p.scaled_normal);
            let ki = view.dx.as_dvec3().dot(p.scaled_normal) as f32;
            let kj = view.dy.as_dvec3().dot(p.scaled_normal) as f32;
            let k0 = k0 as f32;
            for j in 0..r.height() {
                let kr = k0 + j as f32 * kj;
                let row = j as usize * stride;
                for i in 0..r.width() {
                    let key = kr + i as f32 * ki;
                    let idx = row + i as usize;
                    if key > t.depth[idx] {
                        t.depth[idx] = key;
                        t.ids[idx] = p.id;
                    }
                }
            }
        }
        for &k in &self.sphere_bins[tile] {
            draw_sphere(view, &self.spheres[k as usize], t);
        }
    }
}

/// Intersects each sample's ray in the sphere's rectangle with the sphere.
fn draw_sphere(view: &View, s: &SphereDraw, t: &mut TileTarget) {
    let r = t.rect;
    let i0 = (s.rect[0].max(r.x0 as i32)) as u32;
    let i1 = (s.rect[1].min(r.x1 as i32 - 1)) as u32;
    let j0 = (s.rect[2].max(r.y0 as i32)) as u32;
    let j1 = (s.rect[3].min(r.y1 as i32 - 1)) as u32;
    if i0 > i1 || j0 > j1 {
        return;
    }
    let stride = r.width() as usize;
    for j in j0..=j1 {
        let row = (j - r.y0) as usize * stride;
        for i in i0..=i1 {
            let d = view.depth_ray(i, j);
            let Some(tau) = ray_sphere_hit(s.oc, d, s.r2, s.c0) else {
                continue;
            };
            let key = 1.0 / tau;
            let idx = row + (i - r.x0) as usize;
            if key > t.depth[idx] {
                t.depth[idx] = key;
                t.ids[idx] = s.id;
            }
        }
    }
}

/// The sample rectangle `[i0, i1, j0, j1]` (inclusive, clamped to the grid) that bounds the
/// projection of a sphere, or `None` when it is wholly behind the eye or off screen: the
/// shared plan's [`ScreenCamera::sphere_rect`], which the GPU back end calls too.
pub fn sphere_rect(view: &View, center: Vec3, radius: f32) -> Option<[i32; 4]> {
    ScreenCamera {
        eye: view.rays.eye,
        right: view.rays.right,
        up: view.rays.up,
        forward: view.rays.forward,
        cx: view.cx,
        kx: view.kx,
        cy: view.cy,
        ky: view.ky,
        grid_w: view.grid_w,
        grid_h: view.grid_h,
    }
    .sphere_rect(center, radius)
}
