//! Textures: linear RGB texels sampled bilinearly with repeat wrapping (OpenGL's `GL_REPEAT` +
//! `GL_LINEAR`), with `v = 0` at the bottom row as OBJ and OpenGL have it.

use glam::{Vec2, Vec3};

/// A texture of linear RGB texels (colour maps are sRGB-decoded by the loader).
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    /// Width in texels, ≥ 1.
    pub width: u32,
    /// Height in texels, ≥ 1.
    pub height: u32,
    /// Row-major texels, the first row at the top of the image.
    pub texels: Vec<Vec3>,
}

impl Texture {
    /// A texture from row-major texels.
    ///
    /// # Panics
    /// If `texels.len() != width * height` or either side is 0.
    pub fn new(width: u32, height: u32, texels: Vec<Vec3>) -> Self {
        assert!(
            width > 0 && height > 0,
            "a texture needs at least one texel"
        );
        assert_eq!(
            texels.len(),
            width as usize * height as usize,
            "texel count"
        );
        Texture {
            width,
            height,
            texels,
        }
    }

    /// The texel at integer coordinates, wrapped into range.
    #[inline]
    fn texel(&self, x: i64, y: i64) -> Vec3 {
        let w = self.width as i64;
        let h = self.height as i64;
        let xi = x.rem_euclid(w) as usize;
        let yi = y.rem_euclid(h) as usize;
        self.texels[yi * self.width as usize + xi]
    }

    /// Bilinear sample at `uv` (repeat wrap; `v` up, so `v = 1` is the top row).
    #[inline]
    pub fn sample(&self, uv: Vec2) -> Vec3 {
        if !uv.is_finite() {
            return self.texels[0];
        }
        // Texel centres sit at half-integers, as in OpenGL.
        let x = uv.x as f64 * self.width as f64 - 0.5;
        let y = (1.0 - uv.y as f64) * self.height as f64 - 0.5;
        let x0 = x.floor();
        let y0 = y.floor();
        let fx = (x - x0) as f32;
        let fy = (y - y0) as f32;
        let (x0, y0) = (x0 as i64, y0 as i64);
        let top = self.texel(x0, y0).lerp(self.texel(x0 + 1, y0), fx);
        let bottom = self.texel(x0, y0 + 1).lerp(self.texel(x0 + 1, y0 + 1), fx);
        top.lerp(bottom, fy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2×1 texture black|white: the centre between the texels is their mean, and a texel
    /// centre gives the texel itself.
    #[test]
    fn bilinear_between_texel_centres() {
        let t = Texture::new(2, 1, vec![Vec3::ZERO, Vec3::ONE]);
        assert!((t.sample(Vec2::new(0.5, 0.5)) - Vec3::splat(0.5)).length() < 1e-6);
        assert!((t.sample(Vec2::new(0.25, 0.5)) - Vec3::ZERO).length() < 1e-6);
        assert!((t.sample(Vec2::new(0.75, 0.5)) - Vec3::ONE).length() < 1e-6);
        // Repeat: u = 1.25 is u = 0.25.
        assert!((t.sample(Vec2::new(1.25, 0.5)) - Vec3::ZERO).length() < 1e-6);
    }

    /// `v = 1` is the first (top) row of the image.
    #[test]
    fn v_points_up() {
        let t = Texture::new(1, 2, vec![Vec3::ONE, Vec3::ZERO]);
        assert!((t.sample(Vec2::new(0.5, 0.75)) - Vec3::ONE).length() < 1e-6);
        assert!((t.sample(Vec2::new(0.5, 0.25)) - Vec3::ZERO).length() < 1e-6);
    }
}
