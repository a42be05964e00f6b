//! Materials: the coefficients of the formula (`ka`, `kd`, `ks`, `α`, `ke`), the ray tracer's
//! mirror and glass weights, and the texture maps that modulate them.
//!
//! A [`Material`] belongs to the scene; [`Material::at`] evaluates its maps at a texture
//! coordinate and gives the [`ShadingMaterial`] that [`crate::shade`] takes.

use crate::{Color, NormalMap, Texture};
use glam::{Vec2, Vec3};
use std::sync::Arc;

/// The diffuse colour a material has when the file does not say: `kd = (0.8, 0.8, 0.8)`.
pub const DEFAULT_DIFFUSE: Vec3 = Vec3::splat(0.8);
/// The default shininess `α = 32`.
pub const DEFAULT_SHININESS: f32 = 32.0;
/// The default index of refraction, 1.5 (glass).
pub const DEFAULT_IOR: f32 = 1.5;

/// A material as the scene defines it.
#[derive(Clone, Debug, PartialEq)]
pub struct Material {
    /// The name in the scene file or MTL (for messages and summaries).
    pub name: String,
    /// `ka` (default: the material's `kd`).
    pub ambient: Color,
    /// `kd` (default 0.8 grey).
    pub diffuse: Color,
    /// `ks` (default black).
    pub specular: Color,
    /// `α ≥ 0` (default 32).
    pub shininess: f32,
    /// `ke` (default black).
    pub emission: Color,
    /// `kr`, the mirror weight (ray tracer).
    pub reflect: Color,
    /// `kt`, the refraction weight (ray tracer).
    pub transmit: Color,
    /// The index of refraction used with `transmit`.
    pub ior: f32,
    /// `map_Kd`: multiplies `kd` (linear RGB, already decoded from sRGB).
    pub diffuse_map: Option<Arc<Texture>>,
    /// `map_Ks`: multiplies `ks`.
    pub specular_map: Option<Arc<Texture>>,
    /// `map_Ka`: multiplies `ka`.
    pub ambient_map: Option<Arc<Texture>>,
    /// `map_Ns`: multiplies `α` (its red channel, linear).
    pub shininess_map: Option<Arc<Texture>>,
    /// Multiplies `ke` (glTF `emissiveTexture`; linear RGB, decoded from sRGB).
    pub emission_map: Option<Arc<Texture>>,
    /// A tangent-space normal map (glTF `normalTexture`, OBJ `bump`/`norm`); it needs the
    /// mesh's tangents and texture coordinates, see [`crate::perturb_normal`].
    pub normal_map: Option<NormalMap>,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            name: String::from("default"),
            ambient: DEFAULT_DIFFUSE,
            diffuse: DEFAULT_DIFFUSE,
            specular: Vec3::ZERO,
            shininess: DEFAULT_SHININESS,
            emission: Vec3::ZERO,
            reflect: Vec3::ZERO,
            transmit: Vec3::ZERO,
            ior: DEFAULT_IOR,
            diffuse_map: None,
            specular_map: None,
            ambient_map: None,
            shininess_map: None,
            emission_map: None,
            normal_map: None,
        }
    }
}

impl Material {
    /// Whether any map of the coefficients is attached (then [`Material::at`] needs a texture
    /// coordinate). The normal map is not counted: it changes the normal, not the coefficients.
    pub fn has_maps(&self) -> bool {
        self.diffuse_map.is_some()
            || self.specular_map.is_some()
            || self.ambient_map.is_some()
            || self.shininess_map.is_some()
            || self.emission_map.is_some()
    }

    /// The coefficients at texture coordinate `uv` (maps sampled bilinearly, repeating).
    #[inline]
    pub fn at(&self, uv: Vec2) -> ShadingMaterial {
        let mut m = ShadingMaterial {
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
            shininess: self.shininess,
            emission: self.emission,
        };
        if let Some(t) = &self.diffuse_map {
            m.diffuse *= t.sample(uv);
        }
        if let Some(t) = &self.specular_map {
            m.specular *= t.sample(uv);
        }
        if let Some(t) = &self.ambient_map {
            m.ambient *= t.sample(uv);
        }
        if let Some(t) = &self.shininess_map {
            m.shininess *= t.sample(uv).x;
        }
        if let Some(t) = &self.emission_map {
            m.emission *= t.sample(uv);
        }
        m
    }

    /// The coefficients where no texture coordinate exists (maps ignored).
    #[inline]
    pub fn untextured(&self) -> ShadingMaterial {
        ShadingMaterial {
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
            shininess: self.shininess,
            emission: self.emission,
        }
    }
}

/// The material coefficients at one shaded point, after texture lookup: what the formula reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadingMaterial {
    /// `ka`.
    pub ambient: Color,
    /// `kd`.
    pub diffuse: Color,
    /// `ks`.
    pub specular: Color,
    /// `α`.
    pub shininess: f32,
    /// `ke`.
    pub emission: Color,
}

impl Default for ShadingMaterial {
    /// The defaults of `MODEL.md`: `ka = kd = 0.8`, `ks = 0`, `α = 32`, `ke = 0`.
    fn default() -> Self {
        Material::default().untextured()
    }
}
