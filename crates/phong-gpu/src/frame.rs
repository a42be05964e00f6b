//! One frame's camera for the GPU passes, computed as the CPU rasterizer computes its view
//! (phong-raster's `view.rs` and `analytic.rs`, the same formulas in the same precision): the
//! sample grid of `samples`, the projection with `w` = view depth, the near distance from the
//! scene bounds (`phong_model::raster_plan::near_far`, the very function the rasterizer calls), the ray steps `D(i, j)` with `D·f = 1`, and each sphere's bounding rectangle
//! of samples (the impostor quads).

use crate::layout::{GpuFrame, GpuSphereDraw};
use glam::{Mat4, Vec4};
use phong_model::gpu_layout::{specular_code, vec4, GpuTermMask};
use phong_model::raster_plan::{near_far, sample_grid, view_from_world, ScreenCamera};
use phong_model::Scene;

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
    let (cx, cy) = (0.5 * grid_w as f32, 0.5 * grid_h as f32);
    let grid = ScreenCamera {
        eye: e,
        right: r,
        up: u,
        forward: f,
        cx,
        kx: cx / (t * aspect),
        cy,
        ky: cy / t,
        grid_w,
        grid_h,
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
