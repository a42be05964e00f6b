//! How a shadow map looks at the scene: orthographic along a directional light's rays, or a
//! square perspective frustum from a spot light or from a point light (one per cube face).
//!
//! Two clip spaces are given for the same projection, one per back end. The CPU rasterizer's
//! ([`Projection::clip`]) has `x/w`, `y/w` in texel coordinates (centres at +0.5, `y` down) and
//! `z/w` a key affine over the map and larger nearer the light: `1/z` for perspective, `−z`
//! for orthographic ([`Projection::key`]). wgpu's ([`Projection::ndc_from_world`]) has `x, y`
//! in normalized device coordinates over the map and depth `znear / z` (perspective) or
//! `1 − z / range` (orthographic), also larger nearer.

use glam::{Mat4, Vec3, Vec4};

/// A shadow map's projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Parallel rays along `f`; texel `(x, y)` is `((p − origin)·s, −(p − origin)·u)·scale`.
    Ortho {
        /// The corner of the map (texel (0, 0)) at depth 0.
        origin: Vec3,
        /// Right.
        s: Vec3,
        /// Up.
        u: Vec3,
        /// The way the light travels (depth increases along it).
        f: Vec3,
        /// Texels per world unit.
        scale: f32,
        /// A depth beyond every bounded surface (wgpu's depth `1 − z / range` stays above 0,
        /// the cleared "nothing here" value).
        range: f32,
    },
    /// A square frustum from `eye` along `f`.
    Persp {
        /// The light's position.
        eye: Vec3,
        /// Right.
        s: Vec3,
        /// Up.
        u: Vec3,
        /// The axis.
        f: Vec3,
        /// `tan` of half the field of view.
        tan_half: f32,
        /// The nearest depth drawn.
        znear: f32,
    },
}

/// A right-handed orthonormal pair `(s, u)` perpendicular to unit `f`.
pub fn basis(f: Vec3) -> (Vec3, Vec3) {
    let helper = if f.y.abs() < 0.9 { Vec3::Y } else { Vec3::X };
    let s = f.cross(helper).normalize();
    let u = s.cross(f);
    (s, u)
}

impl Projection {
    /// The CPU rasterizer's clip coordinates of `p` on a `size × size` map.
    #[inline]
    pub fn clip(&self, p: Vec3, size: u32) -> Vec4 {
        match *self {
            Projection::Ortho {
                origin,
                s,
                u,
                f,
                scale,
                ..
            } => {
                let r = p - origin;
                Vec4::new(r.dot(s) * scale, -r.dot(u) * scale, -r.dot(f), 1.0)
            }
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                ..
            } => {
                let r = p - eye;
                let (x, y, z) = (r.dot(s), r.dot(u), r.dot(f));
                let c = 0.5 * size as f32;
                let k = c / tan_half;
                Vec4::new(c * z + k * x, c * z - k * y, 1.0, z)
            }
        }
    }

    /// World to wgpu clip space for a `size × size` map: `x, y` over the map (y up), depth
    /// `znear / z` (perspective) or `1 − z / range` (orthographic), larger nearer the light.
    pub fn ndc_from_world(&self, size: u32) -> Mat4 {
        match *self {
            Projection::Ortho {
                origin,
                s,
                u,
                f,
                scale,
                range,
            } => {
                // Texel x = r·s·scale → x_ndc = 2x/size − 1; texel y = −r·u·scale (down)
                // → y_ndc = 1 − 2y/size.
                let k = 2.0 * scale / size as f32;
                let m = Mat4::from_cols(
                    Vec4::new(k, 0.0, 0.0, 0.0),
                    Vec4::new(0.0, k, 0.0, 0.0),
                    Vec4::new(0.0, 0.0, -1.0 / range, 0.0),
                    Vec4::new(-1.0, 1.0, 1.0, 1.0),
                );
                m * super::view_from_world(origin, s, u, f)
            }
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                znear,
            } => {
                let m = Mat4::from_cols(
                    Vec4::new(1.0 / tan_half, 0.0, 0.0, 0.0),
                    Vec4::new(0.0, 1.0 / tan_half, 0.0, 0.0),
                    Vec4::new(0.0, 0.0, 0.0, 1.0),
                    Vec4::new(0.0, 0.0, znear, 0.0),
                );
                m * super::view_from_world(eye, s, u, f)
            }
        }
    }

    /// The depth of `p` (distance along the projection axis).
    #[inline]
    pub fn depth(&self, p: Vec3) -> f32 {
        match *self {
            Projection::Ortho { origin, f, .. } => (p - origin).dot(f),
            Projection::Persp { eye, f, .. } => (p - eye).dot(f),
        }
    }

    /// World size of one texel at depth `z`.
    #[inline]
    pub fn texel_size(&self, z: f32, size: u32) -> f32 {
        match *self {
            Projection::Ortho { scale, .. } => 1.0 / scale,
            Projection::Persp { tan_half, .. } => 2.0 * z.max(0.0) * tan_half / size as f32,
        }
    }

    /// The ray through texel centre `(i, j)`: origin and direction, the direction scaled so that
    /// the ray parameter is the depth (`D·f = 1`).
    #[inline]
    pub fn texel_ray(&self, i: u32, j: u32, size: u32) -> (Vec3, Vec3) {
        let (x, y) = (i as f32 + 0.5, j as f32 + 0.5);
        match *self {
            Projection::Ortho {
                origin,
                s,
                u,
                f,
                scale,
                ..
            } => (origin + (x / scale) * s - (y / scale) * u, f),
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
                (eye, f + ((x - c) / k) * s - ((y - c) / k) * u)
            }
        }
    }

    /// The CPU map's depth key of depth `z` (larger is nearer).
    #[inline]
    pub fn key(&self, z: f32) -> f32 {
        match self {
            Projection::Ortho { .. } => -z,
            Projection::Persp { .. } => 1.0 / z,
        }
    }

    /// The depth a CPU map's key stands for (`+∞` where nothing was drawn).
    #[inline]
    pub fn depth_of_key(&self, key: f32) -> f32 {
        match self {
            Projection::Ortho { .. } => -key,
            Projection::Persp { .. } => {
                if key > 0.0 {
                    1.0 / key
                } else {
                    f32::INFINITY
                }
            }
        }
    }

    /// The key an empty CPU map holds.
    pub fn empty_key(&self) -> f32 {
        match self {
            Projection::Ortho { .. } => f32::NEG_INFINITY,
            Projection::Persp { .. } => 0.0,
        }
    }

    /// The texel rectangle `[i0, i1, j0, j1]` (inclusive, clamped) that bounds a sphere, or
    /// `None` if it lies wholly outside. Conservative: `x/z` over the sphere is at most
    /// `(xc + r)/(zc − r)` when that numerator is positive, `(xc + r)/(zc + r)` otherwise.
    pub fn sphere_rect(&self, center: Vec3, radius: f32, size: u32) -> Option<[i32; 4]> {
        let last = size as f32 - 1.0;
        let (x0, x1, y0, y1) = match *self {
            Projection::Ortho { scale, .. } => {
                let c = self.clip(center, size);
                let r = radius * scale;
                (c.x - r, c.x + r, c.y - r, c.y + r)
            }
            Projection::Persp {
                eye,
                s,
                u,
                f,
                tan_half,
                ..
            } => {
                let rel = center - eye;
                let (xc, yc, zc) = (rel.dot(s), rel.dot(u), rel.dot(f));
                if zc + radius <= 0.0 {
                    return None;
                }
                let c = 0.5 * size as f32;
                let k = c / tan_half;
                if zc - radius <= 0.0 {
                    (0.0, size as f32, 0.0, size as f32)
                } else {
                    let hi = |a: f32| {
                        (a + radius)
                            / if a + radius >= 0.0 {
                                zc - radius
                            } else {
                                zc + radius
                            }
                    };
                    let lo = |a: f32| {
                        (a - radius)
                            / if a - radius <= 0.0 {
                                zc - radius
                            } else {
                                zc + radius
                            }
                    };
                    (
                        c + k * lo(xc),
                        c + k * hi(xc),
                        c - k * hi(yc),
                        c - k * lo(yc),
                    )
                }
            }
        };
        let i0 = (x0 - 1.5).floor().max(0.0);
        let i1 = (x1 + 0.5).ceil().min(last);
        let j0 = (y0 - 1.5).floor().max(0.0);
        let j1 = (y1 + 0.5).ceil().min(last);
        (i0 <= i1 && j0 <= j1).then_some([i0 as i32, i1 as i32, j0 as i32, j1 as i32])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn projections() -> [Projection; 2] {
        let f = Vec3::new(0.3, -1.0, 0.2).normalize();
        let (s, u) = basis(f);
        [
            Projection::Persp {
                eye: Vec3::new(1.0, 5.0, 0.0),
                s,
                u,
                f,
                tan_half: 0.7,
                znear: 0.1,
            },
            Projection::Ortho {
                origin: Vec3::new(-3.0, 6.0, 2.0),
                s,
                u,
                f,
                scale: 40.0,
                range: 10.0,
            },
        ]
    }

    /// A point on a texel's ray projects to that texel's centre, at the ray's depth.
    #[test]
    fn texel_rays_project_back() {
        for p in projections() {
            for (i, j) in [(0, 0), (37, 100), (255, 255)] {
                let (o, d) = p.texel_ray(i, j, 256);
                let q = o + 2.5 * d;
                let c = p.clip(q, 256);
                assert!(
                    (c.x / c.w - (i as f32 + 0.5)).abs() < 2e-3,
                    "{p:?} {i} {j} {c}"
                );
                assert!(
                    (c.y / c.w - (j as f32 + 0.5)).abs() < 2e-3,
                    "{p:?} {i} {j} {c}"
                );
                assert!((p.depth(q) - (p.depth(o) + 2.5)).abs() < 1e-4);
            }
        }
    }

    /// The two clip spaces put a point on the same texel: texel `x` is `(x_ndc + 1)·size/2`
    /// and texel `y` is `(1 − y_ndc)·size/2`.
    #[test]
    fn wgpu_clip_space_is_the_cpu_one_in_ndc() {
        let size = 256;
        for p in projections() {
            let m = p.ndc_from_world(size);
            for (i, j) in [(3, 9), (128, 40), (250, 251)] {
                let (o, d) = p.texel_ray(i, j, size);
                let c = m * (o + 1.5 * d).extend(1.0);
                let x = (c.x / c.w + 1.0) * 0.5 * size as f32;
                let y = (1.0 - c.y / c.w) * 0.5 * size as f32;
                assert!((x - (i as f32 + 0.5)).abs() < 2e-2, "{p:?} {i} {x}");
                assert!((y - (j as f32 + 0.5)).abs() < 2e-2, "{p:?} {j} {y}");
            }
        }
    }
}
