//! The scripted run (`--screenshot`): wait for the first complete frame, save it (and the whole
//! window if asked), then close the window. What went wrong is kept for the exit status.

use eframe::egui::ColorImage;
use phong_model::{Image, OutputTransform, Vec3};
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// Frames to wait for the window screenshot before giving up (the integration answers within a
/// frame or two; this only guards against one that never does).
const SCREENSHOT_FRAMES: u32 = 600;
/// The largest 8-bit channel value, to turn window pixels back into linear floats.
const MAX_BYTE: f32 = 255.0;

/// Where the scripted run saves.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Script {
    /// The rendered image, at the scene's resolution.
    pub screenshot: Option<PathBuf>,
    /// The whole window, as egui drew it.
    pub window_screenshot: Option<PathBuf>,
}

/// Where the scripted run is.
#[derive(Debug)]
pub enum Stage {
    /// Waiting for the first complete frame.
    Rendering,
    /// The window screenshot was requested this many frames ago.
    Capturing(u32),
    /// Done: close the window.
    Done,
}

/// The result the run reports when the window closes: the first error, if any.
pub type Outcome = Arc<Mutex<Option<String>>>;

/// Records `message` as the run's error (the first one wins).
pub fn fail(outcome: &Outcome, message: String) {
    if let Ok(mut slot) = outcome.lock() {
        slot.get_or_insert(message);
    }
}

/// The window's pixels as a linear [`Image`], written with [`OutputTransform::Linear`] so the
/// PNG holds exactly the bytes on screen.
pub fn window_image(shot: &ColorImage) -> Image {
    let [w, h] = shot.size;
    let mut image = Image::new(w as u32, h as u32);
    for (dst, src) in image.pixels.iter_mut().zip(&shot.pixels) {
        *dst = Vec3::new(
            f32::from(src.r()) / MAX_BYTE,
            f32::from(src.g()) / MAX_BYTE,
            f32::from(src.b()) / MAX_BYTE,
        );
    }
    image
}

/// Writes `image` to `path` as PNG through `transform`; the message names the file.
pub fn save_png(
    path: &std::path::Path,
    image: &Image,
    transform: OutputTransform,
) -> Result<(), String> {
    phong_output::write_image(path, image, transform).map_err(|e| e.to_string())
}

impl Stage {
    /// One frame later while capturing; `Err` once the window screenshot has waited too long.
    pub fn tick(&mut self) -> Result<(), String> {
        if let Stage::Capturing(n) = self {
            *n += 1;
            if *n > SCREENSHOT_FRAMES {
                *self = Stage::Done;
                return Err(format!(
                    "the window screenshot did not arrive within {SCREENSHOT_FRAMES} frames"
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use eframe::egui::Color32;

    /// A window pixel of bytes (255, 128, 0) reads back as (1, 128/255, 0) and is written as the
    /// same bytes through the linear transform.
    #[test]
    fn window_pixels_round_trip_to_the_same_bytes() {
        let shot = ColorImage::new([2, 1], vec![Color32::from_rgb(255, 128, 0); 2]);
        let image = window_image(&shot);
        assert_eq!((image.width, image.height), (2, 1));
        assert_eq!(
            image.to_rgb8(OutputTransform::Linear),
            vec![255, 128, 0, 255, 128, 0]
        );
    }

    #[test]
    fn the_first_error_is_kept() {
        let outcome = Outcome::default();
        fail(&outcome, "first".into());
        fail(&outcome, "second".into());
        assert_eq!(
            outcome.lock().ok().and_then(|o| o.clone()),
            Some("first".into())
        );
    }
}
