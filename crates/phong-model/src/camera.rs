//! The pinhole camera of `MODEL.md`: `eye`, `target`, `up`, vertical `fov`, and the primary ray
//! through an image point.

use glam::Vec3;

/// A pinhole camera. `fov` is the vertical field of view in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The centre of projection.
    pub eye: Vec3,
    /// The point looked at.
    pub target: Vec3,
    /// Picks the roll; must not be parallel to `target − eye`.
    pub up: Vec3,
    /// Vertical field of view, radians, in (0, π).
    pub fov: f32,
}

impl Default for Camera {
    /// `eye (0,1,5)`, `target` the origin, `up +y`, `fov 45°`: the example of `MODEL.md`.
    fn default() -> Self {
        Camera {
            eye: Vec3::new(0.0, 1.0, 5.0),
            target: Vec3::ZERO,
            up: Vec3::Y,
            fov: 45f32.to_radians(),
        }
    }
}

/// The camera set up for one image size: everything the per-pixel ray needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraRays {
    /// Ray origin.
    pub eye: Vec3,
    /// `f`, the unit forward vector.
    pub forward: Vec3,
    /// `s`, the unit right vector.
    pub right: Vec3,
    /// `u`, the unit up vector of the image.
    pub up: Vec3,
    /// `t = tan(fov/2)`.
    pub tan_half_fov: f32,
    /// `A = width / height`.
    pub aspect: f32,
    /// Image width in pixels.
    pub width: f32,
    /// Image height in pixels.
    pub height: f32,
}

impl Camera {
    /// `(f, s, u)`: `f = normalize(target − eye)`, `s = normalize(f × up)`, `u = s × f`.
    pub fn basis(&self) -> (Vec3, Vec3, Vec3) {
        let f = (self.target - self.eye).normalize();
        let s = f.cross(self.up).normalize();
        let u = s.cross(f);
        (f, s, u)
    }

    /// The camera prepared for a `width × height` image.
    pub fn rays(&self, width: u32, height: u32) -> CameraRays {
        let (forward, right, up) = self.basis();
        CameraRays {
            eye: self.eye,
            forward,
            right,
            up,
            tan_half_fov: (self.fov * 0.5).tan(),
            aspect: width as f32 / height as f32,
            width: width as f32,
            height: height as f32,
        }
    }
}

impl CameraRays {
    /// The unit direction of the primary ray through image point `(x, y)` in pixels (pixel
    /// centres at +0.5): `normalize(f + (2x/W − 1)·t·A·s + (1 − 2y/H)·t·u)`.
    #[inline]
    pub fn direction(&self, x: f32, y: f32) -> Vec3 {
        let sx = (2.0 * x / self.width - 1.0) * self.tan_half_fov * self.aspect;
        let sy = (1.0 - 2.0 * y / self.height) * self.tan_half_fov;
        (self.forward + sx * self.right + sy * self.up).normalize()
    }
}
