//! The output transform: clamp to [0, 1], then the sRGB transfer function (the default) or
//! nothing (`linear`), then `round(255 · x)`; and the row-major 8-bit image.

use crate::common::{assert_close, TOL};
use phong_model::output::{srgb_decode, srgb_encode};
use phong_model::{Image, OutputTransform, Vec3};

/// sRGB of linear 0.5: 1.055 · 0.5^(1/2.4) − 0.055 = 0.735357, · 255 = 187.52 → 188.
#[test]
fn srgb_of_half_is_188() {
    assert_eq!(OutputTransform::Srgb.to_u8(0.5), 188);
}

/// Linear 0.5: 255 · 0.5 = 127.5, which rounds half up to 128.
#[test]
fn linear_of_half_is_128() {
    assert_eq!(OutputTransform::Linear.to_u8(0.5), 128);
}

/// Below 0.0031308 sRGB is the straight segment 12.92·x: 0.002 → 0.02584.
#[test]
fn srgb_linear_segment_near_black() {
    assert_close(srgb_encode(0.002), 12.92 * 0.002, TOL);
}

/// The two pieces of the sRGB curve meet at the threshold (no step in dark gradients): both
/// give 0.04045 at x = 0.0031308, so values just either side differ by their slope only.
#[test]
fn srgb_pieces_meet_at_the_threshold() {
    const THRESHOLD: f32 = 0.003_130_8;
    let below = srgb_encode(THRESHOLD);
    let above = srgb_encode(THRESHOLD * (1.0 + 1e-4));
    // The slope there is 12.92, so a 1e-4 relative step moves it by about 4e-6.
    assert_close(above, below, 1e-5);
}

/// Decoding: sRGB 0.5 is linear ((0.5 + 0.055)/1.055)^2.4 = 0.214041.
#[test]
fn srgb_decode_of_half() {
    assert_close(srgb_decode(0.5), 0.214_041, 1e-5);
}

/// Out of range clamps: above 1 is 255, negative and NaN are 0, in both transforms.
#[test]
fn out_of_range_clamps() {
    for t in [OutputTransform::Srgb, OutputTransform::Linear] {
        assert_eq!(
            (t.to_u8(7.0), t.to_u8(-1.0), t.to_u8(f32::NAN)),
            (255, 0, 0)
        );
    }
}

/// Each channel is encoded alone: linear (0.2, 0.4, 1.0) → 255 · x = (51, 102, 255).
#[test]
fn channels_are_encoded_independently() {
    let rgb = OutputTransform::Linear.to_rgb8(Vec3::new(0.2, 0.4, 1.0));
    assert_eq!(rgb, [51, 102, 255]);
}

/// `Image::to_rgb8` is row-major from the top: in a 2×2 image, pixel (x = 1, y = 0) is the
/// second RGB triple and (0, 1) the third.
#[test]
fn image_bytes_are_row_major() {
    let mut image = Image::new(2, 2);
    image.set(1, 0, Vec3::X);
    image.set(0, 1, Vec3::Z);
    let bytes = image.to_rgb8(OutputTransform::Linear);
    assert_eq!(bytes, [0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 0]);
}
