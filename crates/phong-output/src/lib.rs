//! Writes phong images to disk: `.png` as 8-bit RGB through the scene's output transform, `.exr`
//! as linear, unclamped 32-bit float RGB. The format follows the file extension.
//!
//! Every write goes to a temporary file beside the target and is renamed into place, so a failed
//! or interrupted render never leaves a half-written image behind.

mod atomic;

pub use atomic::write_atomically;

use phong_model::{Image, OutputTransform};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// The image formats phong writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// 8-bit RGB PNG through the output transform.
    Png,
    /// Linear float RGB OpenEXR, unclamped.
    Exr,
}

/// Why an image could not be written.
#[derive(Debug, Error)]
pub enum OutputError {
    /// The extension names no format phong writes.
    #[error("{path}: unknown image format `{ext}`; use a file name ending in .png or .exr")]
    UnknownFormat {
        /// The output path.
        path: PathBuf,
        /// Its extension (empty if none).
        ext: String,
    },
    /// The encoder failed.
    #[error("{path}: could not encode the image: {message}")]
    Encode {
        /// The output path.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
    /// The file system refused.
    #[error("{path}: could not write: {source}")]
    Io {
        /// The output path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
}

impl Format {
    /// The format for `path`, from its extension (case-insensitive).
    pub fn for_path(path: &Path) -> Result<Format, OutputError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        match ext.as_str() {
            "png" => Ok(Format::Png),
            "exr" => Ok(Format::Exr),
            _ => Err(OutputError::UnknownFormat {
                path: path.to_path_buf(),
                ext,
            }),
        }
    }
}

/// PNG bytes of `image` through `transform`.
pub fn encode_png(image: &Image, transform: OutputTransform) -> Result<Vec<u8>, String> {
    let rgb = image.to_rgb8(transform);
    let mut out = Vec::new();
    let encoder = image::codecs::png::PngEncoder::new(&mut out);
    image::ImageEncoder::write_image(
        encoder,
        &rgb,
        image.width,
        image.height,
        image::ExtendedColorType::Rgb8,
    )
    .map_err(|e| e.to_string())?;
    Ok(out)
}

/// OpenEXR bytes of `image`: linear 32-bit float RGB, unclamped.
pub fn encode_exr(image: &Image) -> Result<Vec<u8>, String> {
    use exr::prelude::*;
    let (w, h) = (image.width as usize, image.height as usize);
    let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
        let c = image.pixels[y * w + x];
        (c.x, c.y, c.z)
    });
    let layer = Layer::new(
        (w, h),
        LayerAttributes::named("rgb"),
        Encoding::SMALL_LOSSLESS,
        channels,
    );
    let mut out = std::io::Cursor::new(Vec::new());
    exr::image::Image::from_layer(layer)
        .write()
        .non_parallel()
        .to_buffered(&mut out)
        .map_err(|e| e.to_string())?;
    Ok(out.into_inner())
}

/// Writes `image` to `path` in the format its extension names, atomically.
pub fn write_image(
    path: &Path,
    image: &Image,
    transform: OutputTransform,
) -> Result<(), OutputError> {
    let format = Format::for_path(path)?;
    let bytes = match format {
        Format::Png => encode_png(image, transform),
        Format::Exr => encode_exr(image),
    }
    .map_err(|message| OutputError::Encode {
        path: path.to_path_buf(),
        message,
    })?;
    write_atomically(path, &bytes).map_err(|source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::Vec3;

    fn test_image() -> Image {
        let mut img = Image::new(3, 2);
        img.set(0, 0, Vec3::new(0.5, 2.0, -1.0));
        img.set(2, 1, Vec3::new(0.25, 0.0, 1.0));
        img
    }

    /// PNG pixels are the output transform of the linear values (0.5 → 188 in sRGB, clamped).
    #[test]
    fn png_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.png");
        write_image(&path, &test_image(), OutputTransform::Srgb).unwrap();
        let back = image::open(&path).unwrap().to_rgb8();
        assert_eq!(back.get_pixel(0, 0).0, [188, 255, 0]);
        assert_eq!(back.get_pixel(2, 1).0, [137, 0, 255]);
        assert_eq!(back.get_pixel(1, 0).0, [0, 0, 0]);
    }

    /// EXR keeps linear values unclamped, above 1 and below 0.
    #[test]
    fn exr_is_linear_and_unclamped() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.exr");
        write_image(&path, &test_image(), OutputTransform::Srgb).unwrap();
        let img = image::open(&path).unwrap().to_rgb32f();
        assert_eq!(img.get_pixel(0, 0).0, [0.5, 2.0, -1.0]);
        assert_eq!(img.get_pixel(2, 1).0, [0.25, 0.0, 1.0]);
    }

    /// An unknown extension is refused and nothing is written.
    #[test]
    fn unknown_extension() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.jpg");
        let e = write_image(&path, &test_image(), OutputTransform::Srgb).unwrap_err();
        assert!(e.to_string().contains(".png or .exr"), "{e}");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }
}
