//! The checks every value of a scene file goes through after parsing (finite, positive, a usable
//! direction, a colour without negative channels), each failing with an error at the key's line
//! that says what would be valid.

use crate::errors::{SceneError, Warning};
use crate::locate::{describe, Seg, Source};
use glam::Vec3;

/// Builds errors and warnings located in one scene file.
pub(crate) struct Check<'s, 't> {
    /// The scene text with its spans.
    pub src: &'s Source<'t>,
}

impl Check<'_, '_> {
    /// An error about the value at `path` (located at the value).
    pub fn invalid(&self, path: &[Seg], message: impl Into<String>) -> SceneError {
        let (context, key) = describe(path);
        SceneError::Invalid {
            location: self.src.value_location(path),
            context,
            key,
            message: message.into(),
        }
    }

    /// An error about the key at `path` itself (located at the key).
    pub fn invalid_key(&self, path: &[Seg], message: impl Into<String>) -> SceneError {
        let (context, key) = describe(path);
        SceneError::Invalid {
            location: self.src.key_location(path),
            context,
            key,
            message: message.into(),
        }
    }

    /// A warning about the value at `path`: `file:line:col: table key `k``.
    pub fn warning(&self, path: &[Seg], message: impl Into<String>) -> Warning {
        let (context, key) = describe(path);
        let place = crate::errors::place(&context, &key);
        let place = place.trim_end_matches(": ");
        let location = self.src.value_location(path);
        let location = if place.is_empty() {
            location.to_string()
        } else {
            format!("{location}: {place}")
        };
        Warning::new(location, message)
    }

    /// A finite number > 0.
    pub fn positive(&self, path: &[Seg], v: f32) -> Result<f32, SceneError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.invalid(path, format!("must be a positive finite number, got {v}")))
        }
    }

    /// A finite number ≥ 0.
    pub fn non_negative(&self, path: &[Seg], v: f32) -> Result<f32, SceneError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.invalid(path, format!("must be a finite number ≥ 0, got {v}")))
        }
    }

    /// A colour: finite channels, none negative.
    pub fn color(&self, path: &[Seg], c: Vec3) -> Result<Vec3, SceneError> {
        if c.is_finite() && c.min_element() >= 0.0 {
            Ok(c)
        } else {
            Err(self.invalid(
                path,
                format!("must be a colour with finite channels ≥ 0, got {c}"),
            ))
        }
    }

    /// A point or offset: finite components.
    pub fn vector(&self, path: &[Seg], v: Vec3) -> Result<Vec3, SceneError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.invalid(path, format!("must be 3 finite numbers [x, y, z], got {v}")))
        }
    }

    /// A direction: finite and not zero; returned normalized.
    pub fn direction(&self, path: &[Seg], v: Vec3) -> Result<Vec3, SceneError> {
        let v = self.vector(path, v)?;
        v.try_normalize().ok_or_else(|| {
            self.invalid(
                path,
                format!("must be a non-zero vector (it is a direction), got {v}"),
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::locate::path_in;

    const TEXT: &str = "[[object]]\ntype = \"sphere\"\nradius = -1\n";

    /// A negative radius is refused at the value's column: `radius = ` is 9 characters.
    #[test]
    fn positive_refuses_negative_at_the_value() {
        let src = Source::parse("s.toml", TEXT).unwrap();
        let check = Check { src: &src };
        let e = check
            .positive(&path_in("object", 0, "radius"), -1.0)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "s.toml:3:10: [[object]] #1 key `radius`: must be a positive finite number, got -1"
        );
    }

    /// A zero vector is not a direction; a non-zero one comes back unit length.
    #[test]
    fn direction_normalizes() {
        let src = Source::parse("s.toml", TEXT).unwrap();
        let check = Check { src: &src };
        let p = path_in("object", 0, "normal");
        assert!(check.direction(&p, Vec3::ZERO).is_err());
        let d = check.direction(&p, Vec3::new(0.0, 3.0, 4.0)).unwrap();
        assert!((d - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
    }
}
