//! A linear HDR image: what every back end renders into and the encoders read.

use crate::{Color, OutputTransform};
use glam::Vec3;

/// A `width × height` image of linear RGB, row-major, row 0 at the top.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width · height` linear colours.
    pub pixels: Vec<Color>,
}

impl Image {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Self {
        Image {
            width,
            height,
            pixels: vec![Vec3::ZERO; width as usize * height as usize],
        }
    }

    /// Resizes to `width × height`, reusing the allocation where it is large enough; the
    /// contents are unspecified afterwards (back ends overwrite every pixel).
    pub fn resize(&mut self, width: u32, height: u32) {
        self.width = width;
        self.height = height;
        self.pixels
            .resize(width as usize * height as usize, Vec3::ZERO);
    }

    /// The pixel at column `x`, row `y`.
    #[inline]
    pub fn get(&self, x: u32, y: u32) -> Color {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// Sets the pixel at column `x`, row `y`.
    #[inline]
    pub fn set(&mut self, x: u32, y: u32, c: Color) {
        let w = self.width as usize;
        self.pixels[y as usize * w + x as usize] = c;
    }

    /// 8-bit RGB bytes through `transform`, row-major.
    pub fn to_rgb8(&self, transform: OutputTransform) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() * 3);
        for c in &self.pixels {
            out.extend_from_slice(&transform.to_rgb8(*c));
        }
        out
    }
}
