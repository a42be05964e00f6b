//! glTF metallic-roughness materials into Phong [`Material`]s (the formulas are in
//! `docs/gltf.md`, with why):
//!
//! - `kd = base·(1 − metallic)`, `ka = kd` (`MODEL.md`'s default), `base` the linear
//!   `baseColorFactor` times the `baseColorTexture` (sRGB-decoded; it multiplies `ka` too);
//! - `ks = 0.04·(1 − metallic) + base·metallic` (the dielectric F0 of 4 % blended to the base
//!   colour by `metallic`; with a base texture and `metallic > 0` this is baked per texel);
//! - `α = 2/r⁴ − 2` with `r` the roughness (Blinn-Phong's exponent for the GGX/Beckmann width
//!   `r²`), kept within [`MIN_SHININESS`, `MAX_SHININESS`];
//! - `ke = emissiveFactor · emissive_strength` (`KHR_materials_emissive_strength`), times the
//!   `emissiveTexture`;
//! - `occlusionTexture`: `ka ·= 1 + strength·(ao − 1)` (its red channel);
//! - `normalTexture` with its `scale` becomes the material's [`NormalMap`];
//! - `alphaMode: BLEND`: `transmit = 1 − alpha` with `ior = 1` (see-through, unbent).
//!
//! The texture coordinates of a glTF material come with it: the set (`texCoord`) and the
//! `KHR_texture_transform` of its base colour texture (else of its first texture) are applied to
//! the primitive's coordinates at load ([`UvPlan`]), and `v` is turned up (`v' = 1 − v`).

use super::images::Images;
use crate::texture::Encoding;
use glam::{Affine2, Mat2, Vec2, Vec3};
use phong_model::{Material, NormalMap, Texture};
use std::sync::Arc;

/// The Fresnel reflectance of a dielectric at normal incidence, glTF's `F0 = 0.04`.
pub const DIELECTRIC_F0: f32 = 0.04;
/// The largest shininess a glTF material maps to (roughness 0 would be infinite).
pub const MAX_SHININESS: f32 = 2048.0;
/// The smallest: roughness 1 gives 0, whose highlight `S = 1` would tint the whole lit side.
pub const MIN_SHININESS: f32 = 1.0;

/// How a primitive's texture coordinates are read for its material.
#[derive(Clone, Copy, Debug)]
pub(crate) struct UvPlan {
    /// Which `TEXCOORD_n`.
    pub set: u32,
    /// `KHR_texture_transform`, applied before `v` is flipped.
    pub transform: Affine2,
    /// Whether the material has a normal map (then tangents are needed).
    pub normal_map: bool,
}

impl Default for UvPlan {
    fn default() -> Self {
        UvPlan {
            set: 0,
            transform: Affine2::IDENTITY,
            normal_map: false,
        }
    }
}

impl UvPlan {
    /// A glTF coordinate as phong reads it: transformed, then `v` up.
    pub fn apply(&self, uv: Vec2) -> Vec2 {
        let t = self.transform.transform_point2(uv);
        Vec2::new(t.x, 1.0 - t.y)
    }
}

/// `KHR_texture_transform`: `uv' = T(offset) · R(rotation) · S(scale) · uv`, with
/// `R = [[cos, sin], [−sin, cos]]` (rows) as the extension writes it.
pub(crate) fn texture_transform(info: &gltf::texture::Info<'_>) -> (u32, Affine2) {
    match info.texture_transform() {
        None => (info.tex_coord(), Affine2::IDENTITY),
        Some(t) => {
            let (s, c) = t.rotation().sin_cos();
            // Columns of R: (cos, −sin) and (sin, cos).
            let r = Mat2::from_cols(Vec2::new(c, -s), Vec2::new(s, c));
            let m = r * Mat2::from_diagonal(Vec2::from_array(t.scale()));
            let affine = Affine2::from_mat2_translation(m, Vec2::from_array(t.offset()));
            (t.tex_coord().unwrap_or(info.tex_coord()), affine)
        }
    }
}

/// `α = 2/r⁴ − 2`, kept within [`MIN_SHININESS`, `MAX_SHININESS`].
pub fn shininess(roughness: f32) -> f32 {
    let r = roughness.clamp(0.0, 1.0);
    let r4 = r * r * r * r;
    if r4 <= 2.0 / (MAX_SHININESS + 2.0) {
        MAX_SHININESS
    } else {
        (2.0 / r4 - 2.0).max(MIN_SHININESS)
    }
}

/// `ks = 0.04·(1 − m) + base·m`.
pub fn specular(base: Vec3, metallic: f32) -> Vec3 {
    Vec3::splat(DIELECTRIC_F0) * (1.0 - metallic) + base * metallic
}

/// A texture whose every texel is `f(texel)`.
fn mapped(t: &Texture, f: impl Fn(Vec3) -> Vec3) -> Arc<Texture> {
    Arc::new(Texture::new(
        t.width,
        t.height,
        t.texels.iter().map(|&v| f(v)).collect(),
    ))
}

/// `base` times `ao(uv)` sampled at `base`'s texel centres (the two maps share coordinates).
fn times_occlusion(base: &Texture, ao: &Texture, strength: f32) -> Arc<Texture> {
    let (w, h) = (base.width, base.height);
    let mut texels = Vec::with_capacity(base.texels.len());
    for y in 0..h {
        for x in 0..w {
            let uv = Vec2::new(
                (x as f32 + 0.5) / w as f32,
                1.0 - (y as f32 + 0.5) / h as f32,
            );
            let occ = 1.0 + strength * (ao.sample(uv).x - 1.0);
            texels.push(base.texels[(y * w + x) as usize] * occ);
        }
    }
    Arc::new(Texture::new(w, h, texels))
}

/// One glTF material as a Phong material and its coordinate plan. A texture that cannot be read
/// or decoded is an error naming the material and the map, as a missing texture of a TOML scene
/// or an MTL file is (a render without it would silently be a different picture).
pub(crate) fn convert(
    m: &gltf::Material<'_>,
    images: &mut Images<'_>,
    warnings: &mut Vec<String>,
) -> Result<(Material, UvPlan), String> {
    let index = m.index().map_or("default".to_owned(), |i| i.to_string());
    let name = m
        .name()
        .map_or_else(|| format!("material {index}"), str::to_owned);
    let pbr = m.pbr_metallic_roughness();
    let [r, g, b, alpha] = pbr.base_color_factor();
    let base = Vec3::new(r, g, b);
    let metallic = pbr.metallic_factor().clamp(0.0, 1.0);
    let roughness = pbr.roughness_factor();
    let mut out = Material {
        name: name.clone(),
        diffuse: base * (1.0 - metallic),
        ambient: base * (1.0 - metallic),
        specular: specular(base, metallic),
        shininess: shininess(roughness),
        emission: Vec3::from_array(m.emissive_factor()) * m.emissive_strength().unwrap_or(1.0),
        ..Material::default()
    };
    if m.alpha_mode() == gltf::material::AlphaMode::Blend && alpha < 1.0 {
        out.transmit = Vec3::splat(1.0 - alpha.clamp(0.0, 1.0));
        out.ior = 1.0;
    }
    // The coordinate plan: the base colour texture's, else the first texture's.
    let infos = [pbr.base_color_texture(), m.emissive_texture()];
    let mut plan = UvPlan::default();
    let first = infos.iter().flatten().next();
    if let Some(info) = first {
        (plan.set, plan.transform) = texture_transform(info);
    } else if let Some(n) = m.normal_texture() {
        plan.set = n.tex_coord();
    } else if let Some(o) = m.occlusion_texture() {
        plan.set = o.tex_coord();
    }
    let mut failure: Option<String> = None;
    let mut load = |what: &str, set: u32, t: gltf::Texture<'_>, enc: Encoding| {
        if set != plan.set {
            warnings.push(format!(
                "{name}: its {what} uses TEXCOORD_{set}, not TEXCOORD_{} as its other maps; \
                 it is read with TEXCOORD_{}",
                plan.set, plan.set
            ));
        }
        if !images.has_source(&t) {
            warnings.push(format!(
                "{name}: its {what} (texture {}) names no image (`source`; only an extension \
                 phong does not read would supply one): the map is left out",
                t.index()
            ));
            return None;
        }
        match images.get(&t, enc) {
            Ok(t) => Some(t),
            Err(e) => {
                failure.get_or_insert_with(|| format!("material `{name}`: its {what}: {e}"));
                None
            }
        }
    };
    let base_map = pbr.base_color_texture().and_then(|i| {
        load(
            "base colour texture",
            texture_transform(&i).0,
            i.texture(),
            Encoding::Srgb,
        )
    });
    if let Some(e) = m.emissive_texture() {
        out.emission_map = load(
            "emissive texture",
            texture_transform(&e).0,
            e.texture(),
            Encoding::Srgb,
        );
    }
    if let Some(n) = m.normal_texture() {
        out.normal_map = load(
            "normal texture",
            n.tex_coord(),
            n.texture(),
            Encoding::Linear,
        )
        .map(|texture| NormalMap {
            texture,
            scale: n.scale(),
        });
        plan.normal_map = out.normal_map.is_some();
    }
    let occlusion = m.occlusion_texture().and_then(|o| {
        let strength = o.strength().clamp(0.0, 1.0);
        load(
            "occlusion texture",
            o.tex_coord(),
            o.texture(),
            Encoding::Linear,
        )
        .map(|t| (t, strength))
    });
    if let Some(e) = failure {
        return Err(e);
    }
    if pbr.metallic_roughness_texture().is_some() {
        warnings.push(format!(
            "{name}: its metallicRoughnessTexture is not mapped (phong uses the factors)"
        ));
    }
    if let Some(t) = &base_map {
        out.diffuse_map = Some(Arc::clone(t));
        if metallic > 0.0 {
            // ks = 0.04·(1 − m) + base·tex·m per texel; the factor becomes 1.
            let f0 = Vec3::splat(DIELECTRIC_F0) * (1.0 - metallic);
            out.specular_map = Some(mapped(t, |v| f0 + base * v * metallic));
            out.specular = Vec3::ONE;
        }
    }
    out.ambient_map = match (&base_map, occlusion) {
        (Some(b), Some((ao, s))) => Some(times_occlusion(b, &ao, s)),
        (Some(b), None) => Some(Arc::clone(b)),
        (None, Some((ao, s))) => Some(mapped(&ao, |v| Vec3::splat(1.0 + s * (v.x - 1.0)))),
        (None, None) => None,
    };
    Ok((out, plan))
}
