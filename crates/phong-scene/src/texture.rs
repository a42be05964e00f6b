//! Texture maps from image files (PNG, JPEG, BMP, TGA, EXR through the `image` crate) into
//! [`phong_model::Texture`]: linear RGB, row 0 at the top as the image stores it.
//!
//! Colour maps (`diffuse_map`, `specular_map`, `ambient_map`; `map_Kd`, `map_Ks`, `map_Ka`) are
//! sRGB-encoded in 8- and 16-bit files and are decoded with
//! [`phong_model::output::srgb_decode`]; float files (EXR) are linear already. `shininess_map`
//! (`map_Ns`) holds plain numbers and is read as linear. Each file is loaded once per scene even
//! where several materials use it.

use glam::Vec3;
use image::{ColorType, ImageReader};
use phong_model::output::srgb_decode;
use phong_model::Texture;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// How the numbers in an image file are to be read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Encoding {
    /// A colour map: sRGB-encoded unless the file stores floats.
    Srgb,
    /// Plain values (a shininess map).
    Linear,
}

/// The textures of one load, by file and encoding.
#[derive(Debug, Default)]
pub(crate) struct TextureCache {
    loaded: HashMap<(PathBuf, Encoding), Arc<Texture>>,
}

impl TextureCache {
    /// The texture in `path`, decoded once. The error says what failed, without the path
    /// (the caller names it with the key or MTL line that asked for it).
    pub fn load(&mut self, path: &Path, encoding: Encoding) -> Result<Arc<Texture>, String> {
        let key = (path.to_path_buf(), encoding);
        if let Some(t) = self.loaded.get(&key) {
            return Ok(Arc::clone(t));
        }
        let t = Arc::new(decode(path, encoding)?);
        self.loaded.insert(key, Arc::clone(&t));
        Ok(t)
    }
}

/// Reads and decodes one image file.
fn decode(path: &Path, encoding: Encoding) -> Result<Texture, String> {
    let reader = ImageReader::open(path)
        .map_err(|e| format!("cannot read the texture: {e}"))?
        // The extension may lie; the first bytes do not.
        .with_guessed_format()
        .map_err(|e| format!("cannot read the texture: {e}"))?;
    let image = reader.decode().map_err(|e| {
        format!("cannot decode the texture: {e} (PNG, JPEG, BMP, TGA and EXR are supported)")
    })?;
    let (width, height) = (image.width(), image.height());
    if width == 0 || height == 0 {
        return Err("the texture has no pixels".into());
    }
    let is_float = matches!(image.color(), ColorType::Rgb32F | ColorType::Rgba32F);
    let decode_srgb = encoding == Encoding::Srgb && !is_float;
    let texels = image
        .to_rgb32f()
        .pixels()
        .map(|p| {
            let v = Vec3::from_array(p.0);
            if decode_srgb {
                Vec3::new(srgb_decode(v.x), srgb_decode(v.y), srgb_decode(v.z))
            } else {
                v
            }
        })
        .collect();
    Ok(Texture::new(width, height, texels))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2×1 PNG with sRGB 188 (linear 0.5) and 255: decoded to linear, row 0 first; the same
    /// file read as linear keeps 188/255.
    #[test]
    fn srgb_png_decodes_to_linear() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.png");
        let img = image::RgbImage::from_raw(2, 1, vec![188, 188, 188, 255, 255, 255]).unwrap();
        img.save(&path).unwrap();
        let mut cache = TextureCache::default();
        let t = cache.load(&path, Encoding::Srgb).unwrap();
        assert_eq!((t.width, t.height), (2, 1));
        // srgb_decode(188/255) = ((0.7373 + 0.055)/1.055)^2.4 ≈ 0.5029.
        assert!((t.texels[0].x - 0.5029).abs() < 1e-3, "{}", t.texels[0]);
        assert!((t.texels[1].x - 1.0).abs() < 1e-6);
        let lin = cache.load(&path, Encoding::Linear).unwrap();
        assert!((lin.texels[0].x - 188.0 / 255.0).abs() < 1e-6);
    }

    /// A file that is not an image is an error, not a panic.
    #[test]
    fn garbage_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.png");
        std::fs::write(&path, b"not a png at all").unwrap();
        let e = TextureCache::default()
            .load(&path, Encoding::Srgb)
            .unwrap_err();
        assert!(e.contains("decode"), "{e}");
    }
}
