//! glTF images into [`phong_model::Texture`]s: from a `bufferView`, a `data:` URI or a file
//! beside the glTF, decoded by the `image` crate (PNG, JPEG and the other formats it reads),
//! each image once per encoding.
//!
//! Colour maps (base colour, emissive) are sRGB-encoded and decoded to linear; normal and
//! occlusion maps are linear data. An image wider or taller than [`MAX_TEXTURE_SIDE`], or
//! whose texels would need more than the memory limit, is refused before it is decoded.

use super::accessor::{view_bytes, BufferData};
use crate::texture::Encoding;
use glam::Vec3;
use image::ImageReader;
use phong_model::output::srgb_decode;
use phong_model::{Limits, Texture};
use std::collections::HashMap;
use std::io::Cursor;
use std::path::Path;
use std::sync::Arc;

/// The most texels a texture may have on a side.
pub const MAX_TEXTURE_SIDE: u32 = 16_384;
/// Bytes one decoded texel holds (three `f32`).
const BYTES_PER_TEXEL: u64 = 12;

/// The images of one glTF file, decoded on first use.
pub(crate) struct Images<'a> {
    pub base: Option<&'a Path>,
    pub buffers: &'a BufferData,
    pub limits: &'a Limits,
    /// Per texture, whether it names an image (`source` is optional in glTF 2.0).
    sourced: Vec<bool>,
    cache: HashMap<(usize, Encoding), Arc<Texture>>,
}

impl<'a> Images<'a> {
    /// The images of `root`, read relative to `base` (`None`: only embedded images).
    pub fn new(
        root: &gltf::json::Root,
        base: Option<&'a Path>,
        buffers: &'a BufferData,
        limits: &'a Limits,
    ) -> Self {
        let images = root.images.len();
        Images {
            base,
            buffers,
            limits,
            sourced: root
                .textures
                .iter()
                .map(|t| t.source.value() < images)
                .collect(),
            cache: HashMap::new(),
        }
    }

    /// Whether `texture` names an image. One without is valid glTF (an extension such as
    /// `KHR_texture_basisu` supplies the image), but phong has nothing to read; the gltf
    /// crate's `Texture::source` would panic on it.
    pub fn has_source(&self, texture: &gltf::Texture<'_>) -> bool {
        self.sourced.get(texture.index()).copied().unwrap_or(false)
    }

    /// The texture of `texture`'s image, or why it cannot be had.
    pub fn get(
        &mut self,
        texture: &gltf::Texture<'_>,
        encoding: Encoding,
    ) -> Result<Arc<Texture>, String> {
        if !self.has_source(texture) {
            return Err(format!("texture {} names no image", texture.index()));
        }
        let image = texture.source();
        let key = (image.index(), encoding);
        if let Some(t) = self.cache.get(&key) {
            return Ok(Arc::clone(t));
        }
        let what = format!("image {}", image.index());
        let bytes: Vec<u8> = match image.source() {
            gltf::image::Source::View { view, .. } => view_bytes(&view, self.buffers)
                .map_err(|e| format!("{what}: {e}"))?
                .to_vec(),
            gltf::image::Source::Uri { uri, .. } => {
                // The gltf crate reads `data:` URIs and relative (percent-encoded) paths.
                gltf::buffer::Data::from_source(gltf::buffer::Source::Uri(uri), self.base)
                    .map_err(|e| format!("{what} `{}`: cannot be read: {e}", short(uri)))?
                    .0
            }
        };
        let t = Arc::new(
            self.decode(&bytes, encoding)
                .map_err(|e| format!("{what}: {e}"))?,
        );
        self.cache.insert(key, Arc::clone(&t));
        Ok(t)
    }

    /// Decodes encoded image bytes, checking the size first.
    fn decode(&self, bytes: &[u8], encoding: Encoding) -> Result<Texture, String> {
        let reader = || {
            ImageReader::new(Cursor::new(bytes))
                .with_guessed_format()
                .map_err(|e| format!("cannot read the image: {e}"))
        };
        let (w, h) = reader()?
            .into_dimensions()
            .map_err(|e| format!("cannot decode the image: {e}"))?;
        let memory = w as u64 * h as u64 * BYTES_PER_TEXEL;
        if w == 0 || h == 0 {
            return Err("the image has no pixels".into());
        }
        if w > MAX_TEXTURE_SIDE || h > MAX_TEXTURE_SIDE || memory > self.limits.max_memory_bytes {
            return Err(format!(
                "the image is {w}×{h}, over the limit of {MAX_TEXTURE_SIDE} texels a side \
                 and {} bytes",
                self.limits.max_memory_bytes
            ));
        }
        let image = reader()?
            .decode()
            .map_err(|e| format!("cannot decode the image: {e}"))?;
        let is_float = matches!(
            image.color(),
            image::ColorType::Rgb32F | image::ColorType::Rgba32F
        );
        let srgb = encoding == Encoding::Srgb && !is_float;
        let texels = image
            .to_rgb32f()
            .pixels()
            .map(|p| {
                let v = Vec3::from_array(p.0);
                if srgb {
                    v.to_array().map(srgb_decode).into()
                } else {
                    v
                }
            })
            .collect();
        Ok(Texture::new(image.width(), image.height(), texels))
    }
}

/// A URI for a message: a `data:` URI is cut to its media type.
fn short(uri: &str) -> &str {
    match uri.find(',') {
        Some(i) if uri.starts_with("data:") => &uri[..i],
        _ => uri,
    }
}
