//! The scene file as TOML spells it: serde structs that mirror `MODEL.md` "Scene files" key for
//! key, before any default or check is applied (that is [`crate::resolve`]'s job).
//!
//! Every struct denies unknown keys. Lights and objects are *flat* structs with a `type` field
//! rather than a tagged enum: serde buffers a tagged enum's table before it looks inside, and the
//! TOML deserializer then loses the span of the offending key. A flat struct keeps every error
//! pointed at its key; [`crate::resolve`] then rejects keys that do not apply to the type.
//!
//! ```toml
//! [[light]]
//! type = "spot"            # ambient | point | directional | spot
//! position = [0.0, 4.0, 0.0]
//! direction = [0.0, -1.0, 0.0]
//! cutoff = 30.0            # degrees
//! color = 0.9              # a colour is [r, g, b] or one number (grey)
//! ```

use crate::values::{Rgb, Scale, Triple};
use serde::Deserialize;
use std::collections::BTreeMap;

/// A whole scene file.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SceneFile {
    /// `[camera]`.
    pub camera: Option<CameraDef>,
    /// `[render]`.
    pub render: Option<RenderDef>,
    /// `[[light]]`, in file order.
    #[serde(default)]
    pub light: Vec<LightDef>,
    /// `[material.NAME]` (the file order is recovered from the spans).
    #[serde(default)]
    pub material: BTreeMap<String, MaterialDef>,
    /// `[[object]]`, in file order.
    #[serde(default)]
    pub object: Vec<ObjectDef>,
}

/// `[camera]`: every key optional, defaults from `MODEL.md`'s example.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CameraDef {
    pub eye: Option<Triple>,
    pub target: Option<Triple>,
    pub up: Option<Triple>,
    /// Vertical field of view, degrees.
    pub fov: Option<f32>,
}

/// `[render]`: every key optional, defaults from `RenderSettings::default()`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RenderDef {
    pub width: Option<u32>,
    pub height: Option<u32>,
    pub background: Option<Rgb>,
    pub output: Option<OutputDef>,
    pub specular: Option<SpecularDef>,
    pub samples: Option<u32>,
    pub shadows: Option<bool>,
    pub max_depth: Option<u32>,
}

/// `output = "srgb" | "linear"`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum OutputDef {
    Srgb,
    Linear,
}

/// `specular = "phong" | "blinn"`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum SpecularDef {
    Phong,
    Blinn,
}

/// The `type` of a `[[light]]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum LightType {
    Ambient,
    Point,
    Directional,
    Spot,
}

/// Every key a light takes, in the order messages list them.
pub(crate) const LIGHT_KEYS: [&str; 13] = [
    "type",
    "color",
    "intensity",
    "diffuse",
    "specular",
    "ambient",
    "attenuation",
    "range",
    "position",
    "direction",
    "cutoff",
    "inner",
    "exponent",
];

impl LightType {
    /// The keys a light of this type takes (a subset of [`LIGHT_KEYS`]).
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            LightType::Ambient => &["type", "color", "intensity"],
            LightType::Point => &[
                "type",
                "position",
                "color",
                "intensity",
                "diffuse",
                "specular",
                "ambient",
                "attenuation",
                "range",
            ],
            LightType::Directional => &[
                "type",
                "direction",
                "color",
                "intensity",
                "diffuse",
                "specular",
                "ambient",
            ],
            LightType::Spot => &LIGHT_KEYS,
        }
    }

    /// The name as the file spells it.
    pub fn name(self) -> &'static str {
        match self {
            LightType::Ambient => "ambient",
            LightType::Point => "point",
            LightType::Directional => "directional",
            LightType::Spot => "spot",
        }
    }
}

/// A `[[light]]` table: the union of every type's keys.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct LightDef {
    #[serde(rename = "type")]
    pub kind: LightType,
    pub color: Option<Rgb>,
    pub intensity: Option<f32>,
    pub diffuse: Option<Rgb>,
    pub specular: Option<Rgb>,
    pub ambient: Option<Rgb>,
    pub attenuation: Option<Triple>,
    pub range: Option<f32>,
    pub position: Option<Triple>,
    pub direction: Option<Triple>,
    /// Degrees.
    pub cutoff: Option<f32>,
    /// Degrees.
    pub inner: Option<f32>,
    pub exponent: Option<f32>,
}

impl LightDef {
    /// The keys this table sets (`type` included).
    pub fn present_keys(&self) -> Vec<&'static str> {
        let set = [
            true,
            self.color.is_some(),
            self.intensity.is_some(),
            self.diffuse.is_some(),
            self.specular.is_some(),
            self.ambient.is_some(),
            self.attenuation.is_some(),
            self.range.is_some(),
            self.position.is_some(),
            self.direction.is_some(),
            self.cutoff.is_some(),
            self.inner.is_some(),
            self.exponent.is_some(),
        ];
        LIGHT_KEYS
            .iter()
            .zip(set)
            .filter_map(|(k, s)| s.then_some(*k))
            .collect()
    }
}

/// A `[material.NAME]` table.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MaterialDef {
    pub ambient: Option<Rgb>,
    pub diffuse: Option<Rgb>,
    pub specular: Option<Rgb>,
    pub shininess: Option<f32>,
    pub emission: Option<Rgb>,
    pub reflect: Option<Rgb>,
    pub transmit: Option<Rgb>,
    pub ior: Option<f32>,
    pub diffuse_map: Option<String>,
    pub specular_map: Option<String>,
    pub ambient_map: Option<String>,
    pub shininess_map: Option<String>,
}

/// The `type` of an `[[object]]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum ObjectType {
    Sphere,
    Plane,
    Mesh,
}

/// Every key an object takes, in the order messages list them.
pub(crate) const OBJECT_KEYS: [&str; 12] = [
    "type",
    "center",
    "radius",
    "point",
    "normal",
    "file",
    "translate",
    "rotate",
    "scale",
    "shading",
    "material",
    "two_sided",
];

impl ObjectType {
    /// The keys an object of this type takes.
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            ObjectType::Sphere => &["type", "center", "radius", "material", "two_sided"],
            ObjectType::Plane => &["type", "point", "normal", "material", "two_sided"],
            ObjectType::Mesh => &[
                "type",
                "file",
                "translate",
                "rotate",
                "scale",
                "shading",
                "material",
                "two_sided",
            ],
        }
    }

    /// The name as the file spells it.
    pub fn name(self) -> &'static str {
        match self {
            ObjectType::Sphere => "sphere",
            ObjectType::Plane => "plane",
            ObjectType::Mesh => "mesh",
        }
    }
}

/// `shading = "flat" | "gouraud" | "phong"`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum ShadingDef {
    Flat,
    Gouraud,
    Phong,
}

/// An `[[object]]` table: the union of every type's keys.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ObjectDef {
    #[serde(rename = "type")]
    pub kind: ObjectType,
    pub center: Option<Triple>,
    pub radius: Option<f32>,
    pub point: Option<Triple>,
    pub normal: Option<Triple>,
    pub file: Option<String>,
    pub translate: Option<Triple>,
    /// Degrees about x, then y, then z.
    pub rotate: Option<Triple>,
    pub scale: Option<Scale>,
    pub shading: Option<ShadingDef>,
    pub material: Option<String>,
    pub two_sided: Option<bool>,
}

impl ObjectDef {
    /// The keys this table sets (`type` included).
    pub fn present_keys(&self) -> Vec<&'static str> {
        let set = [
            true,
            self.center.is_some(),
            self.radius.is_some(),
            self.point.is_some(),
            self.normal.is_some(),
            self.file.is_some(),
            self.translate.is_some(),
            self.rotate.is_some(),
            self.scale.is_some(),
            self.shading.is_some(),
            self.material.is_some(),
            self.two_sided.is_some(),
        ];
        OBJECT_KEYS
            .iter()
            .zip(set)
            .filter_map(|(k, s)| s.then_some(*k))
            .collect()
    }
}
