//! Limits that refuse, up front and with a clear message, work that would not fit in memory or
//! would never finish: resolution, samples per pixel, triangles, and an estimate of the bytes.
//!
//! The defaults are generous for one machine; each can be raised (the CLI reads environment
//! variables `PHONG_MAX_PIXELS`, `PHONG_MAX_SAMPLES`, `PHONG_MAX_TRIANGLES`, `PHONG_MAX_MEMORY_MB`).

use crate::Scene;
use thiserror::Error;

/// A limit that a scene exceeds.
#[derive(Clone, Debug, Error, PartialEq)]
#[error("{what} is {value}, but the limit is {limit}: {hint}")]
pub struct LimitError {
    /// What was measured (`"the resolution"`, `"samples per pixel"`…).
    pub what: String,
    /// The value asked for.
    pub value: String,
    /// The limit (`"at least 1×1"`, `"1 to 65536"`, `"32768 pixels a side"`…).
    pub limit: String,
    /// How to get under it or raise it.
    pub hint: String,
}

/// The limits in force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    /// The most pixels in one side of the image.
    pub max_side: u32,
    /// The most pixels in the image (`width · height`).
    pub max_pixels: u64,
    /// The most samples per pixel.
    pub max_samples: u32,
    /// The most triangles over all meshes.
    pub max_triangles: u64,
    /// The most bytes the render may need (image, meshes, acceleration structures).
    pub max_memory_bytes: u64,
}

/// Bytes per pixel a render holds: the linear image (12 B) plus an 8-bit copy and slack.
pub const BYTES_PER_PIXEL: u64 = 20;
/// Bytes per triangle a loaded mesh and its BVH hold, at most (vertices, indices, BVH nodes).
pub const BYTES_PER_TRIANGLE: u64 = 160;

impl Default for Limits {
    /// 32768 pixels a side, 2²⁸ pixels (16384²), 65536 samples, 100 M triangles, 16 GiB.
    fn default() -> Self {
        Limits {
            max_side: 32_768,
            max_pixels: 1 << 28,
            max_samples: 65_536,
            max_triangles: 100_000_000,
            max_memory_bytes: 16 << 30,
        }
    }
}

impl Limits {
    /// Checks an image size and sample count.
    pub fn check_image(&self, width: u32, height: u32, samples: u32) -> Result<(), LimitError> {
        if width == 0 || height == 0 {
            return Err(LimitError {
                what: "the resolution".into(),
                value: format!("{width}×{height}"),
                limit: "at least 1×1".into(),
                hint: "set width and height to positive numbers".into(),
            });
        }
        if width > self.max_side || height > self.max_side {
            return Err(LimitError {
                what: "the resolution".into(),
                value: format!("{width}×{height}"),
                limit: format!("{} pixels a side", self.max_side),
                hint: "render a smaller image".into(),
            });
        }
        let pixels = width as u64 * height as u64;
        if pixels > self.max_pixels {
            return Err(LimitError {
                what: "the pixel count".into(),
                value: format!("{pixels} ({width}×{height})"),
                limit: format!("{} pixels", self.max_pixels),
                hint: "render a smaller image, or raise PHONG_MAX_PIXELS".into(),
            });
        }
        if samples == 0 || samples > self.max_samples {
            return Err(LimitError {
                what: "samples per pixel".into(),
                value: samples.to_string(),
                limit: format!("1 to {}", self.max_samples),
                hint: "use fewer samples, or raise PHONG_MAX_SAMPLES".into(),
            });
        }
        let bytes = pixels * BYTES_PER_PIXEL;
        if bytes > self.max_memory_bytes {
            return Err(LimitError {
                what: "the memory the image needs".into(),
                value: format!("{} MiB", bytes >> 20),
                limit: format!("{} MiB", self.max_memory_bytes >> 20),
                hint: "render a smaller image, or raise PHONG_MAX_MEMORY_MB".into(),
            });
        }
        Ok(())
    }

    /// Checks a triangle count (before or after loading).
    pub fn check_triangles(&self, triangles: u64) -> Result<(), LimitError> {
        if triangles > self.max_triangles {
            return Err(LimitError {
                what: "the triangle count".into(),
                value: triangles.to_string(),
                limit: self.max_triangles.to_string(),
                hint: "simplify the mesh, or raise PHONG_MAX_TRIANGLES".into(),
            });
        }
        let bytes = triangles.saturating_mul(BYTES_PER_TRIANGLE);
        if bytes > self.max_memory_bytes {
            return Err(LimitError {
                what: "the memory the meshes need".into(),
                value: format!("{} MiB", bytes >> 20),
                limit: format!("{} MiB", self.max_memory_bytes >> 20),
                hint: "simplify the mesh, or raise PHONG_MAX_MEMORY_MB".into(),
            });
        }
        Ok(())
    }

    /// Checks a whole scene: its image settings and its meshes together.
    pub fn check_scene(&self, scene: &Scene) -> Result<(), LimitError> {
        let s = &scene.settings;
        self.check_image(s.width, s.height, s.samples)?;
        let tris = scene.triangle_count() as u64;
        self.check_triangles(tris)?;
        let bytes = s.width as u64 * s.height as u64 * BYTES_PER_PIXEL + tris * BYTES_PER_TRIANGLE;
        if bytes > self.max_memory_bytes {
            return Err(LimitError {
                what: "the memory the render needs".into(),
                value: format!("{} MiB", bytes >> 20),
                limit: format!("{} MiB", self.max_memory_bytes >> 20),
                hint: "render a smaller image or a simpler mesh, or raise PHONG_MAX_MEMORY_MB"
                    .into(),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 100000×100000 image is refused up front; 1920×1080 is fine.
    #[test]
    fn absurd_resolution_refused() {
        let l = Limits::default();
        assert!(l.check_image(1920, 1080, 1).is_ok());
        let e = l.check_image(100_000, 100_000, 1).unwrap_err();
        assert!(e.to_string().contains("resolution"), "{e}");
        assert!(l.check_image(0, 10, 1).is_err());
        assert!(l.check_image(10, 10, 0).is_err());
        assert!(
            l.check_image(20000, 20000, 1).is_err(),
            "400 M pixels is over 2^28"
        );
    }
}
