//! The small value types of the scene file: a colour (`[r, g, b]` or one number for a grey), a
//! triple (`[x, y, z]`), and a scale (one number or `[x, y, z]`).
//!
//! Each has a hand-written serde visitor so a wrong value says what would be valid ("a colour: a
//! number (grey) or an array of 3 numbers [r, g, b]") instead of serde's generic wording, and so
//! TOML integers are accepted where a number is expected (`radius = 1`).

use glam::Vec3;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::Deserialize;
use std::fmt;

/// A colour: `[r, g, b]`, or a single number `g` meaning `[g, g, g]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Rgb(pub Vec3);

/// Three numbers `[x, y, z]` (positions, directions, attenuation, angles).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Triple(pub Vec3);

/// A scale: one number (uniform) or `[x, y, z]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Scale(pub Vec3);

/// What the visitor accepts, for its `expecting` text.
#[derive(Clone, Copy)]
struct Shape {
    /// Whether one number stands for all three components.
    scalar: bool,
    /// The description of a valid value.
    expecting: &'static str,
}

/// How many numbers an array must have.
const COMPONENTS: usize = 3;

impl<'de> Visitor<'de> for Shape {
    type Value = Vec3;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.expecting)
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Vec3, E> {
        if self.scalar {
            Ok(Vec3::splat(v as f32))
        } else {
            Err(E::invalid_type(de::Unexpected::Float(v), &self))
        }
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Vec3, E> {
        if self.scalar {
            Ok(Vec3::splat(v as f32))
        } else {
            Err(E::invalid_type(de::Unexpected::Signed(v), &self))
        }
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Vec3, E> {
        if self.scalar {
            Ok(Vec3::splat(v as f32))
        } else {
            Err(E::invalid_type(de::Unexpected::Unsigned(v), &self))
        }
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec3, A::Error> {
        let mut v = [0f32; COMPONENTS];
        for (i, slot) in v.iter_mut().enumerate() {
            match seq.next_element::<Number>()? {
                Some(Number(x)) => *slot = x,
                None => return Err(de::Error::invalid_length(i, &self)),
            }
        }
        let mut extra = COMPONENTS;
        while seq.next_element::<de::IgnoredAny>()?.is_some() {
            extra += 1;
        }
        if extra > COMPONENTS {
            return Err(de::Error::invalid_length(extra, &self));
        }
        Ok(Vec3::from_array(v))
    }
}

/// One number inside an array: a float or an integer, read as `f32` (NaN and infinities pass
/// through here and are rejected, with the key's line, by the resolver).
struct Number(f32);

impl<'de> Deserialize<'de> for Number {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        // serde's f64 accepts TOML integers too.
        f64::deserialize(d).map(|x| Number(x as f32))
    }
}

impl<'de> Deserialize<'de> for Rgb {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Shape {
            scalar: true,
            expecting: "a colour: a number (grey) or an array of 3 numbers [r, g, b]",
        })
        .map(Rgb)
    }
}

impl<'de> Deserialize<'de> for Triple {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Shape {
            scalar: false,
            expecting: "an array of 3 numbers [x, y, z]",
        })
        .map(Triple)
    }
}

impl<'de> Deserialize<'de> for Scale {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(Shape {
            scalar: true,
            expecting: "a scale: a number or an array of 3 numbers [x, y, z]",
        })
        .map(Scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Deserialize)]
    struct T {
        c: Rgb,
    }

    /// One number is a grey: `c = 0.5` is `[0.5, 0.5, 0.5]`.
    #[test]
    fn grey_from_one_number() {
        let t: T = toml::from_str("c = 0.5").unwrap();
        assert_eq!(t.c.0, Vec3::splat(0.5));
    }

    /// Integers are numbers: `c = [1, 0, 2]`.
    #[test]
    fn integers_are_numbers() {
        let t: T = toml::from_str("c = [1, 0, 2]").unwrap();
        assert_eq!(t.c.0, Vec3::new(1.0, 0.0, 2.0));
    }

    /// Two or four components are refused with the valid shape in the message.
    #[test]
    fn wrong_length_names_the_shape() {
        for text in ["c = [1, 2]", "c = [1, 2, 3, 4]"] {
            let e = toml::from_str::<T>(text).err().unwrap();
            assert!(
                e.message().contains("array of 3 numbers"),
                "{}",
                e.message()
            );
        }
    }
}
