//! The output transform of `MODEL.md`: linear HDR colour to 8-bit, through sRGB (the default) or
//! as plain linear values (what classic OpenGL shows).

use crate::Color;

/// How linear colour becomes 8-bit output. (EXR output is linear float whatever this says.)
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum OutputTransform {
    /// Clamp to [0, 1], apply the sRGB transfer function.
    #[default]
    Srgb,
    /// Clamp to [0, 1], no transfer function.
    Linear,
}

impl OutputTransform {
    /// The name as the scene file spells it.
    pub fn name(self) -> &'static str {
        match self {
            OutputTransform::Srgb => "srgb",
            OutputTransform::Linear => "linear",
        }
    }

    /// One channel, linear, to its encoded value in [0, 1] (NaN becomes 0).
    #[inline]
    pub fn encode(self, x: f32) -> f32 {
        // Not `clamp`, which keeps NaN: a NaN fails `x > 0` and becomes 0.
        let c = if x > 0.0 { x.min(1.0) } else { 0.0 };
        match self {
            OutputTransform::Srgb => srgb_encode(c),
            OutputTransform::Linear => c,
        }
    }

    /// One channel to 8 bits: `round(255 · encode(x))`.
    #[inline]
    pub fn to_u8(self, x: f32) -> u8 {
        (self.encode(x) * 255.0 + 0.5) as u8
    }

    /// A colour to 8-bit RGB.
    #[inline]
    pub fn to_rgb8(self, c: Color) -> [u8; 3] {
        [self.to_u8(c.x), self.to_u8(c.y), self.to_u8(c.z)]
    }
}

/// The sRGB transfer function (IEC 61966-2-1) on a value in [0, 1].
#[inline]
pub fn srgb_encode(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// The inverse of [`srgb_encode`]: an sRGB-encoded value in [0, 1] to linear.
#[inline]
pub fn srgb_decode(c: f32) -> f32 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sRGB curve's fixed points and its inverse.
    #[test]
    fn srgb_round_trip() {
        assert_eq!(OutputTransform::Srgb.to_u8(0.0), 0);
        assert_eq!(OutputTransform::Srgb.to_u8(1.0), 255);
        // Linear 0.5 is sRGB 0.7354 → 188.
        assert_eq!(OutputTransform::Srgb.to_u8(0.5), 188);
        assert_eq!(OutputTransform::Linear.to_u8(0.5), 128);
        for i in 0..=255 {
            let x = i as f32 / 255.0;
            assert!((srgb_encode(srgb_decode(x)) - x).abs() < 1e-5);
        }
    }

    /// Values above 1 clamp, NaN and negatives become 0.
    #[test]
    fn clamps() {
        assert_eq!(OutputTransform::Srgb.to_u8(7.0), 255);
        assert_eq!(OutputTransform::Srgb.to_u8(-1.0), 0);
        assert_eq!(OutputTransform::Linear.to_u8(f32::NAN), 0);
    }
}
