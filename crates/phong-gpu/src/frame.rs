//! One frame's camera for the GPU passes, computed as the CPU rasterizer computes its view
//! (phong-raster's `view.rs` and `analytic.rs`, the same formulas in the same precision): the
//! sample grid of `samples`, the projection with `w` = view depth, the near distance from the
//! scene bounds (`phong_model::raster_plan::near_far`, the very function the rasterizer calls), the ray steps `D(i, j)` with `D·f = 1`, and each sphere's bounding rectangle
//! of samples (the impostor quads).

use crate::layout::{GpuFrame, GpuSphereDraw};
use glam::{Mat4, Vec3, Vec4};
use phong_model::gpu_layout::{specular_code, vec4, GpuTermMask};
use phong_model::raster_plan::{near_far, view_from_world};
use phong_model::Scene;

/// Samples added around a sphere's projected rectangle, so rounding never cuts a silhouette.
const RECT_MARGIN: f64 = 1.0;

/// The ordered supersampling grid of `samples` per pixel: `a` the largest divisor of `n` not
/// above `√n` (columns), `b = n / a` (rows), as the CPU rasterizer lays them out.
pub fn sample_grid(samples: u32) -> (u32, u32) {
    let n = samples.max(1);
    let mut a = 1;
    let mut d = 1u32;
    while d.saturating_mul(d) <= n {
        if n.is_multiple_of(d) {
            a = d;
        }
        d += 1;
    }
    (a, n / a)
}

/// The frame uniform and the sphere impostors of `scene`'s camera at its resolution.
pub fn frame(scene: &Scene, shadows: bool) -> (GpuFrame, Vec<GpuSphereDraw>) {
    let s = &scene.settings;
    let (w, h) = (s.width, s.height);
    let (a, b) = sample_grid(s.samples);
    let rays = scene.camera.rays(w, h);
    let (f, r, u, e) = (rays.forward, rays.right, rays.up, rays.eye);
    let view_from_world = view_from_world(e, r, u, f);
    let (grid_w, grid_h) = (w * a, h * b);
    let t = rays.tan_half_fov;
    let aspect = rays.aspect;
    let (znear, _) = near_far(e, f, scene.bounds());
    // x_ndc = x_v / (z_v·t·A), y_ndc = y_v / (z_v·t), z_ndc = znear / z_v, w = z_v.
    let ndc_from_view = Mat4::from_cols(
        Vec4::new(1.0 / (t * aspect), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 1.0 / t, 0.0, 0.0),
        Vec4::new(0.0, 0.0, 0.0, 1.0),
        Vec4::new(0.0, 0.0, znear, 0.0),
    );
    let ndc_from_world = ndc_from_view * view_from_world;
    let sx_step = 2.0 * t * aspect / grid_w as f32;
    let sy_step = 2.0 * t / grid_h as f32;
    let d_corner = f - t * aspect * r + t * u;
    let d0 = d_corner + 0.5 * sx_step * r - 0.5 * sy_step * u;
    let mut triangles = 0u32;
    let mut spheres = Vec::new();
    let mut planes = 0u32;
    for o in &scene.objects {
        match o {
            phong_model::Object::Mesh(m) => triangles += m.triangles.len() as u32,
            phong_model::Object::Sphere(sp) => spheres.push((sp.center, sp.radius)),
            phong_model::Object::Plane(_) => planes += 1,
        }
    }
    let cols = ndc_from_world.to_cols_array_2d();
    let frame = GpuFrame {
        ndc_from_world: cols,
        eye: vec4(e, 1.0),
        forward: vec4(f, 0.0),
        right: vec4(r, 0.0),
        up: vec4(u, 0.0),
        camera: [t, aspect, w as f32, h as f32],
        d0: vec4(d0, znear),
        dx: vec4(sx_step * r, 0.0),
        dy: vec4(-sy_step * u, 0.0),
        grid: [a, b, grid_w, grid_h],
        counts: [
            triangles,
            spheres.len() as u32,
            planes,
            scene.lights.len() as u32,
        ],
        settings: [specular_code(s.specular), u32::from(shadows), 0, 0],
        background: vec4(s.background, 0.0),
        mask: GpuTermMask::new(&s.terms).flags,
    };
    let grid = Grid {
        e,
        f,
        r,
        u,
        cx: 0.5 * grid_w as f32,
        cy: 0.5 * grid_h as f32,
        t,
        aspect,
        gw: grid_w,
        gh: grid_h,
    };
    let draws = spheres
        .iter()
        .enumerate()
        .filter_map(|(k, &(c, radius))| {
            grid.sphere_rect(c, radius).map(|rect| GpuSphereDraw {
                rect,
                sphere: [k as u32, 0, 0, 0],
            })
        })
        .collect();
    (frame, draws)
}

/// The camera of the sample grid, for the sphere rectangles.
struct Grid {
    e: Vec3,
    f: Vec3,
    r: Vec3,
    u: Vec3,
    cx: f32,
    cy: f32,
    t: f32,
    aspect: f32,
    gw: u32,
    gh: u32,
}

impl Grid {
    /// The inclusive sample rectangle `[i0, i1, j0, j1]` bounding a sphere's projection, or
    /// `None` when it is wholly behind the eye or off screen (phong-raster's `sphere_rect`).
    fn sphere_rect(&self, center: Vec3, radius: f32) -> Option<[i32; 4]> {
        let rel = (center - self.e).as_dvec3();
        let xv = rel.dot(self.r.as_dvec3());
        let yv = rel.dot(self.u.as_dvec3());
        let zv = rel.dot(self.f.as_dvec3());
        let rad = radius as f64;
        if zv + rad <= 0.0 {
            return None;
        }
        let (gw, gh) = (self.gw as f64, self.gh as f64);
        let (mut x0, mut x1, mut y0, mut y1) = (0.0, gw, 0.0, gh);
        if zv - rad > 0.0 {
            let kx = (self.cx / (self.t * self.aspect)) as f64;
            let ky = (self.cy / self.t) as f64;
            let (lo, hi) = tangent_ratios(xv, zv, rad);
            x0 = self.cx as f64 + kx * lo;
            x1 = self.cx as f64 + kx * hi;
            let (lo, hi) = tangent_ratios(yv, zv, rad);
            y0 = self.cy as f64 - ky * hi;
            y1 = self.cy as f64 - ky * lo;
        }
        let i0 = ((x0 - 0.5 - RECT_MARGIN).ceil()).max(0.0);
        let i1 = ((x1 - 0.5 + RECT_MARGIN).floor()).min(gw - 1.0);
        let j0 = ((y0 - 0.5 - RECT_MARGIN).ceil()).max(0.0);
        let j1 = ((y1 - 0.5 + RECT_MARGIN).floor()).min(gh - 1.0);
        if !(i0 <= i1 && j0 <= j1) {
            return None;
        }
        Some([i0 as i32, i1 as i32, j0 as i32, j1 as i32])
    }
}

/// The range of `a/z` over the disk of radius `r` at `(a, z)`, for a disk wholly at `z > 0`.
fn tangent_ratios(a: f64, z: f64, r: f64) -> (f64, f64) {
    let phi = a.atan2(z);
    let delta = (r / (a * a + z * z).sqrt()).min(1.0).asin();
    ((phi - delta).tan(), (phi + delta).tan())
}
