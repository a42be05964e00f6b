//! The evaluator's scene: MODEL.md's camera, render settings, lights, materials and objects.
//!
//! Every default is already applied (see `parse.rs`), so the shading code never guesses.

use super::vec3::V3;
use std::fmt;

/// Why a scene could not be turned into an evaluator scene.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneError(pub String);

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SceneError {}

/// The result of parsing part of a scene.
pub type Result<T> = std::result::Result<T, SceneError>;

/// A failed parse with this message.
pub fn err<T>(msg: impl Into<String>) -> Result<T> {
    Err(SceneError(msg.into()))
}

/// The pinhole camera of MODEL.md's Conventions section.
#[derive(Clone, Debug)]
pub struct Camera {
    /// Where the eye is.
    pub eye: V3,
    /// The point looked at.
    pub target: V3,
    /// Picks the roll.
    pub up: V3,
    /// Vertical field of view, degrees.
    pub fov_deg: f64,
}

/// The `[render]` settings the evaluator needs.
#[derive(Clone, Debug)]
pub struct Render {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// What rays that leave the scene see.
    pub background: V3,
    /// Blinn-Phong (`n·h`) instead of Phong (`r·v`).
    pub blinn: bool,
    /// Whether shadow rays are cast (ray tracer default: on).
    pub shadows: bool,
    /// The most surfaces one path may hit (1 = first hit alone).
    pub max_depth: u32,
}

/// Where the light of a non-ambient light comes from.
#[derive(Clone, Copy, Debug)]
pub enum Source {
    /// A point or spot light at this position.
    Position(V3),
    /// A directional light travelling along this unit direction.
    Direction(V3),
}

/// The cone of a spot light, angles already turned into cosines.
#[derive(Clone, Copy, Debug)]
pub struct Spot {
    /// The unit cone axis, the way the light travels.
    pub axis: V3,
    /// `cos(cutoff)`.
    pub cos_cutoff: f64,
    /// `cos(inner)`, when a soft edge is given.
    pub cos_inner: Option<f64>,
    /// The falloff exponent on `cos γ`.
    pub exponent: f64,
}

/// A point, directional or spot light: everything the per-light term needs.
#[derive(Clone, Debug)]
pub struct LocalLight {
    /// Position or direction.
    pub source: Source,
    /// The per-light ambient `La_j`.
    pub ambient: V3,
    /// `Ld_j`.
    pub diffuse: V3,
    /// `Ls_j`.
    pub specular: V3,
    /// `[a, b, c]` of `1 / (a + b·d + c·d²)`.
    pub attenuation: [f64; 3],
    /// The smooth cut-off range R, if any.
    pub range: Option<f64>,
    /// The cone, for spot lights.
    pub spot: Option<Spot>,
}

/// One `[[light]]` entry.
#[derive(Clone, Debug)]
pub enum Light {
    /// An ambient light: adds `ka ⊙ La` everywhere.
    Ambient(V3),
    /// Any other light.
    Local(LocalLight),
}

/// A material with every default of MODEL.md's Materials table applied.
#[derive(Clone, Debug)]
pub struct Material {
    /// ka.
    pub ambient: V3,
    /// kd.
    pub diffuse: V3,
    /// ks.
    pub specular: V3,
    /// α.
    pub shininess: f64,
    /// ke.
    pub emission: V3,
    /// kr.
    pub reflect: V3,
    /// kt.
    pub transmit: V3,
    /// Index of refraction for `transmit`.
    pub ior: f64,
}

/// The geometry of an object.
#[derive(Clone, Copy, Debug)]
pub enum Shape {
    /// A sphere.
    Sphere {
        /// Its centre.
        center: V3,
        /// Its radius (> 0).
        radius: f64,
    },
    /// An infinite plane.
    Plane {
        /// A point on it.
        point: V3,
        /// Its unit normal, as given (the "outward" side for refraction and one-sidedness).
        normal: V3,
    },
}

/// One `[[object]]` entry.
#[derive(Clone, Debug)]
pub struct Object {
    /// Its geometry.
    pub shape: Shape,
    /// Its material (resolved by name).
    pub material: Material,
    /// Whether back faces are lit like front faces (default true).
    pub two_sided: bool,
}

/// A whole scene.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// The render settings.
    pub render: Render,
    /// All lights, in file order.
    pub lights: Vec<Light>,
    /// All objects, in file order.
    pub objects: Vec<Object>,
}
