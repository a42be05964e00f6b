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

/// Samples added around a sphere's projected rectangle, so that rounding in the bound never
/// cuts off a silhouette sample (coverage itself is decided per sample, exactly).
const RECT_MARGIN: f64 = 1.0;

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
/// projection of a sphere, or `None` when it is wholly behind the eye or off screen.
///
/// `x/z` over the sphere ranges over the same values as over its cross-section disk in the
/// view `xz` plane, whose extremes are the two tangents from the eye: `tan(φ ± δ)` with
/// `φ = atan2(x, z)` and `sin δ = r / |(x, z)|` (likewise for `y`). A sphere that reaches the
/// eye's plane (`z − r ≤ 0`) may cover any part of the screen and gets the whole of it.
pub fn sphere_rect(view: &View, center: Vec3, radius: f32) -> Option<[i32; 4]> {
    let rel = (center - view.rays.eye).as_dvec3();
    let xv = rel.dot(view.rays.right.as_dvec3());
    let yv = rel.dot(view.rays.up.as_dvec3());
    let zv = rel.dot(view.rays.forward.as_dvec3());
    let r = radius as f64;
    if zv + r <= 0.0 {
        return None;
    }
    let (gw, gh) = (view.grid_w as f64, view.grid_h as f64);
    let (mut x0, mut x1, mut y0, mut y1) = (0.0, gw, 0.0, gh);
    if zv - r > 0.0 {
        let (lo, hi) = tangent_ratios(xv, zv, r);
        x0 = view.cx as f64 + view.kx as f64 * lo;
        x1 = view.cx as f64 + view.kx as f64 * hi;
        let (lo, hi) = tangent_ratios(yv, zv, r);
        y0 = view.cy as f64 - view.ky as f64 * hi;
        y1 = view.cy as f64 - view.ky as f64 * lo;
    }
    // Samples whose centres (i + ½) lie in [x0, x1], widened by the margin.
    let i0 = ((x0 - 0.5 - RECT_MARGIN).ceil()).max(0.0);
    let i1 = ((x1 - 0.5 + RECT_MARGIN).floor()).min(gw - 1.0);
    let j0 = ((y0 - 0.5 - RECT_MARGIN).ceil()).max(0.0);
    let j1 = ((y1 - 0.5 + RECT_MARGIN).floor()).min(gh - 1.0);
    if !(i0 <= i1 && j0 <= j1) {
        return None;
    }
    Some([i0 as i32, i1 as i32, j0 as i32, j1 as i32])
}

/// The range of `a/z` over the disk of radius `r` at `(a, z)`, for a disk wholly at `z > 0`.
fn tangent_ratios(a: f64, z: f64, r: f64) -> (f64, f64) {
    let phi = a.atan2(z);
    let delta = (r / (a * a + z * z).sqrt()).min(1.0).asin();
    ((phi - delta).tan(), (phi + delta).tan())
}
