//! The camera of one frame as the rasterizer uses it: `clip_from_world = clip_from_view ·
//! view_from_world`, the sample grid (pixels × the anti-aliasing grid), the near and far
//! distances picked from the scene bounds (both from [`phong_model::raster_plan`], the plan the
//! GPU back end shares), and the primary ray of each sample.
//!
//! View space has `x` along the camera's right vector `s`, `y` along its up vector `u` and `z`
//! along the forward vector `f` (so visible points have `z > 0`). Clip space is chosen so that
//! `x/w` and `y/w` are sample-grid coordinates (pixel centres at +0.5, as `MODEL.md` places
//! them) and `z/w = 1/z_view`: the depth buffer stores this inverse view depth, larger is nearer,
//! which is affine in screen space for triangles and is `1/t` for a ray `eye + t·D` with `D·f = 1`
//! for the analytic shapes, so both kinds of primitive are depth-tested on the same scale.

use crate::aa::SampleGrid;
use glam::{Mat4, Vec3, Vec4};
use phong_model::camera::CameraRays;
use phong_model::raster_plan::{near_far, view_from_world};
use phong_model::Scene;

/// One frame's camera.
#[derive(Clone, Debug)]
pub struct View {
    /// The primary rays of the output image (`MODEL.md`).
    pub rays: CameraRays,
    /// The anti-aliasing grid.
    pub grid: SampleGrid,
    /// Samples across (`width · grid.a`).
    pub grid_w: u32,
    /// Samples down (`height · grid.b`).
    pub grid_h: u32,
    /// World to clip space.
    pub clip_from_world: Mat4,
    /// `x_s = cx + kx · x/z`: the sample column of the optical axis.
    pub cx: f32,
    /// Samples per unit of `x/z`.
    pub kx: f32,
    /// `y_s = cy − ky · y/z`: the sample row of the optical axis.
    pub cy: f32,
    /// Samples per unit of `y/z`.
    pub ky: f32,
    /// Near clipping distance (view depth).
    pub znear: f32,
    /// The farthest view depth of the bounded objects (for reference; 1/z depth needs no far plane).
    pub zfar: f32,
    /// Unnormalized ray direction (with `D·f = 1`) through sample `(0, 0)`'s centre.
    pub d0: Vec3,
    /// Change of that direction per sample to the right.
    pub dx: Vec3,
    /// Change of that direction per sample down.
    pub dy: Vec3,
}

impl View {
    /// The view of `scene`'s camera at its resolution with `grid`, given the scene bounds.
    pub fn new(scene: &Scene, grid: SampleGrid, bounds: Option<(Vec3, Vec3)>) -> View {
        let (w, h) = (scene.settings.width, scene.settings.height);
        let rays = scene.camera.rays(w, h);
        let (f, s, u) = (rays.forward, rays.right, rays.up);
        let e = rays.eye;
        let view_from_world = view_from_world(e, s, u, f);
        let (ga, gb) = (grid.a as f32, grid.b as f32);
        let grid_w = w * grid.a;
        let grid_h = h * grid.b;
        let t = rays.tan_half_fov;
        let aspect = rays.aspect;
        // x_s = a·W/2 · (1 + x/(z·t·A)),  y_s = b·H/2 · (1 − y/(z·t)).
        let cx = 0.5 * grid_w as f32;
        let cy = 0.5 * grid_h as f32;
        let kx = cx / (t * aspect);
        let ky = cy / t;
        let clip_from_view = Mat4::from_cols(
            Vec4::new(kx, 0.0, cx, 0.0),
            Vec4::new(0.0, -ky, cy, 0.0),
            Vec4::new(0.0, 0.0, 0.0, 1.0),
            Vec4::new(0.0, 0.0, 1.0, 0.0),
        )
        .transpose();
        let clip_from_world = clip_from_view * view_from_world;
        let (znear, zfar) = near_far(e, f, bounds);
        // D(i, j) = f + sx·s + sy·u with sx = (2X/W − 1)·t·A, X = (i + ½)/a, and likewise sy.
        let sx_step = 2.0 * t * aspect / (w as f32 * ga);
        let sy_step = 2.0 * t / (h as f32 * gb);
        let d_corner = f - t * aspect * s + t * u;
        let d0 = d_corner + 0.5 * sx_step * s - 0.5 * sy_step * u;
        View {
            rays,
            grid,
            grid_w,
            grid_h,
            clip_from_world,
            cx,
            kx,
            cy,
            ky,
            znear,
            zfar,
            d0,
            dx: sx_step * s,
            dy: -sy_step * u,
        }
    }

    /// The image point (in output pixels) of sample `(i, j)`'s centre.
    #[inline]
    pub fn image_point(&self, i: u32, j: u32) -> (f32, f32) {
        (
            (i as f32 + 0.5) / self.grid.a as f32,
            (j as f32 + 0.5) / self.grid.b as f32,
        )
    }

    /// The unit primary ray direction through sample `(i, j)`, exactly as `MODEL.md` (and the
    /// ray tracer) computes it for that image point.
    #[inline]
    pub fn unit_ray(&self, i: u32, j: u32) -> Vec3 {
        let (x, y) = self.image_point(i, j);
        self.rays.direction(x, y)
    }

    /// The unnormalized ray direction with `D·f = 1` through sample `(i, j)`.
    #[inline]
    pub fn depth_ray(&self, i: u32, j: u32) -> Vec3 {
        self.d0 + i as f32 * self.dx + j as f32 * self.dy
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::Camera;

    /// A point on the optical axis projects to the image centre, and its depth key is 1/z.
    #[test]
    fn axis_projects_to_centre() {
        let mut scene = Scene::default();
        scene.settings.width = 40;
        scene.settings.height = 20;
        scene.camera = Camera::default();
        let v = View::new(&scene, SampleGrid::new(1), None);
        let f = (scene.camera.target - scene.camera.eye).normalize();
        let p = scene.camera.eye + 3.0 * f;
        let c = v.clip_from_world * p.extend(1.0);
        assert!((c.x / c.w - 20.0).abs() < 1e-4, "{c}");
        assert!((c.y / c.w - 10.0).abs() < 1e-4, "{c}");
        assert!((c.z / c.w - 1.0 / 3.0).abs() < 1e-6, "{c}");
    }

    /// Projecting a point on a sample's ray lands on that sample's centre (the rasterizer and
    /// the tracer then look at the same point), and `depth_ray` is that ray scaled to `D·f = 1`.
    #[test]
    fn rays_and_projection_agree() {
        let mut scene = Scene::default();
        scene.settings.width = 64;
        scene.settings.height = 48;
        let v = View::new(&scene, SampleGrid::new(4), None);
        for (i, j) in [(0u32, 0u32), (17, 5), (127, 95), (64, 48)] {
            let d = v.unit_ray(i, j);
            let p = v.rays.eye + 7.5 * d;
            let c = v.clip_from_world * p.extend(1.0);
            assert!((c.x / c.w - (i as f32 + 0.5)).abs() < 1e-3, "{i} {j}: {c}");
            assert!((c.y / c.w - (j as f32 + 0.5)).abs() < 1e-3, "{i} {j}: {c}");
            let dr = v.depth_ray(i, j);
            assert!((dr.dot(v.rays.forward) - 1.0).abs() < 1e-5);
            assert!((dr.normalize() - d).length() < 1e-5);
        }
    }
}
