//! A minimal `f64` three-vector: the evaluator's only maths type.
//!
//! Deliberately written here instead of borrowed from glam or phong-model, so that the
//! reference check shares no code with what it checks.

use std::ops::{Add, Mul, Neg, Sub};

/// A point, direction or linear RGB colour in double precision.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3 {
    /// x, or red.
    pub x: f64,
    /// y, or green.
    pub y: f64,
    /// z, or blue.
    pub z: f64,
}

impl V3 {
    /// All zeros: the origin, or black.
    pub const ZERO: V3 = V3::new(0.0, 0.0, 0.0);
    /// All ones: white.
    pub const ONE: V3 = V3::new(1.0, 1.0, 1.0);

    /// Builds a vector from its components.
    pub const fn new(x: f64, y: f64, z: f64) -> V3 {
        V3 { x, y, z }
    }

    /// The dot product.
    pub fn dot(self, o: V3) -> f64 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// The right-handed cross product.
    pub fn cross(self, o: V3) -> V3 {
        V3::new(
            self.y * o.z - self.z * o.y,
            self.z * o.x - self.x * o.z,
            self.x * o.y - self.y * o.x,
        )
    }

    /// The Euclidean length.
    pub fn length(self) -> f64 {
        self.dot(self).sqrt()
    }

    /// This vector scaled to unit length; `None` for a zero (or non-finite) vector.
    pub fn try_normalize(self) -> Option<V3> {
        let len = self.length();
        (len > 0.0 && len.is_finite()).then(|| self * (1.0 / len))
    }

    /// This vector scaled to unit length.
    ///
    /// # Panics
    /// On a zero vector: callers only pass vectors that are non-zero by construction.
    pub fn normalize(self) -> V3 {
        self.try_normalize()
            .expect("normalize() of a zero vector is an evaluator bug")
    }

    /// The per-channel (Hadamard) product, `⊙` in MODEL.md.
    pub fn hadamard(self, o: V3) -> V3 {
        V3::new(self.x * o.x, self.y * o.y, self.z * o.z)
    }

    /// The largest absolute component (used for the scale-aware ray offset).
    pub fn max_abs_component(self) -> f64 {
        self.x.abs().max(self.y.abs()).max(self.z.abs())
    }

    /// The components as an array, in x, y, z (r, g, b) order.
    pub fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

impl Add for V3 {
    type Output = V3;
    fn add(self, o: V3) -> V3 {
        V3::new(self.x + o.x, self.y + o.y, self.z + o.z)
    }
}

impl Sub for V3 {
    type Output = V3;
    fn sub(self, o: V3) -> V3 {
        V3::new(self.x - o.x, self.y - o.y, self.z - o.z)
    }
}

impl Neg for V3 {
    type Output = V3;
    fn neg(self) -> V3 {
        V3::new(-self.x, -self.y, -self.z)
    }
}

impl Mul<f64> for V3 {
    type Output = V3;
    fn mul(self, s: f64) -> V3 {
        V3::new(self.x * s, self.y * s, self.z * s)
    }
}
