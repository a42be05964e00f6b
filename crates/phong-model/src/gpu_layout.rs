//! The GPU's view of the model: lights, materials, the term mask and a shading point packed into
//! `#[repr(C)]` structs of 16-byte fields (`[f32; 4]` / `[u32; 4]`: glam's `Vec3` is 12 bytes,
//! WGSL's `vec3<f32>` is 16-aligned), with compile-time size checks, and the WGSL twin of
//! [`crate::shade()`] ([`SHADE_WGSL`]) that reads them.
//!
//! The WGSL structs of the same names must have the same field offsets and the WGSL constants the
//! same values: `tests/wgsl_layout.rs` reads both with naga and compares, so they cannot drift.

use crate::{Light, Material, ShadingMaterial, SpecularModel, SurfacePoint, TermMask};
use bytemuck::{Pod, Zeroable};

/// The WGSL twin of `shade.rs`: the same function names (`pow0`, `specular_factor`,
/// `light_sample`, `shade_terms`, `shade`, `shade_masked`). The shader that includes it defines
/// the two hooks `fn scene_light(j: u32) -> GpuLight` and
/// `fn visibility(j: u32, p: vec3<f32>, n: vec3<f32>, s: LightSample) -> f32`.
pub const SHADE_WGSL: &str = include_str!("shade.wgsl");

/// [`GpuLight::kind`] of an ambient light.
pub const LIGHT_AMBIENT: u32 = 0;
/// [`GpuLight::kind`] of a point light.
pub const LIGHT_POINT: u32 = 1;
/// [`GpuLight::kind`] of a directional light.
pub const LIGHT_DIRECTIONAL: u32 = 2;
/// [`GpuLight::kind`] of a spot light.
pub const LIGHT_SPOT: u32 = 3;
/// The WGSL code of [`SpecularModel::Phong`].
pub const SPECULAR_PHONG: u32 = 0;
/// The WGSL code of [`SpecularModel::Blinn`].
pub const SPECULAR_BLINN: u32 = 1;
/// [`GpuTermMask`] bit: keep the emission (and the background of camera rays that miss).
pub const MASK_EMISSION: u32 = 1;
/// [`GpuTermMask`] bit: keep the ambient term.
pub const MASK_AMBIENT: u32 = 2;
/// [`GpuTermMask`] bit: keep the diffuse term.
pub const MASK_DIFFUSE: u32 = 4;
/// [`GpuTermMask`] bit: keep the specular term.
pub const MASK_SPECULAR: u32 = 8;
/// [`GpuTermMask`]'s light filter when every light is kept.
pub const ALL_LIGHTS: u32 = u32::MAX;
/// A [`GpuMaterial`] map slot without a texture.
pub const NO_TEXTURE: u32 = u32::MAX;

/// One light. Positions and directions in world space, colours linear RGB (`w` unused).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuLight {
    /// Point and spot lights: the position.
    pub position: [f32; 4],
    /// Directional and spot lights: the unit direction the light travels.
    pub direction: [f32; 4],
    /// `Ld`.
    pub diffuse: [f32; 4],
    /// `Ls`.
    pub specular: [f32; 4],
    /// `La_j` (for an ambient light, its `La`).
    pub ambient: [f32; 4],
    /// `[a, b, c, R]`: the attenuation coefficients and the range (used where `flags.y` is 1).
    pub attenuation: [f32; 4],
    /// `[cos cutoff, cos inner, exponent, 0]` of a spot (`cos inner` used where `flags.z` is 1).
    pub cone: [f32; 4],
    /// `[kind, has range, has inner cone, 0]`, kind one of the `LIGHT_*` constants.
    pub kind: [u32; 4],
}

/// The coefficients of one material, and its texture maps (indices into the texture table).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuMaterial {
    /// `ka`.
    pub ambient: [f32; 4],
    /// `kd`.
    pub diffuse: [f32; 4],
    /// `ks`.
    pub specular: [f32; 4],
    /// `ke`.
    pub emission: [f32; 4],
    /// `[α, normal-map scale, 0, 0]` (the scale is [`crate::NormalMap::scale`], or the
    /// default where there is no normal map).
    pub shininess: [f32; 4],
    /// `[map_Kd, map_Ks, map_Ka, map_Ns]`, each a texture index or [`NO_TEXTURE`].
    pub maps: [u32; 4],
    /// `[emission map, normal map, NO_TEXTURE, NO_TEXTURE]`.
    pub maps2: [u32; 4],
}

/// The terms a render keeps at the first hit ([`TermMask`] without reflection/transmission,
/// which a local back end does not have).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuTermMask {
    /// `[MASK_* bits, the only light kept or ALL_LIGHTS, 0, 0]`.
    pub flags: [u32; 4],
}

/// A shading point as the test-vector kernel reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuSurfacePoint {
    /// p.
    pub position: [f32; 4],
    /// n, unit, not yet turned to the viewer.
    pub normal: [f32; 4],
    /// v, unit, towards the eye.
    pub view: [f32; 4],
    /// `[two-sided (0/1), SPECULAR_* model, first light, light count]`.
    pub flags: [u32; 4],
}

// The sizes WGSL gives these structs (every field 16 bytes, 16-aligned); the naga test checks
// the offsets field by field.
const _: () = assert!(std::mem::size_of::<GpuLight>() == 128);
const _: () = assert!(std::mem::size_of::<GpuMaterial>() == 112);
const _: () = assert!(std::mem::size_of::<GpuTermMask>() == 16);
const _: () = assert!(std::mem::size_of::<GpuSurfacePoint>() == 64);

/// `v` as a 16-byte field with `w`.
#[inline]
pub fn vec4(v: glam::Vec3, w: f32) -> [f32; 4] {
    [v.x, v.y, v.z, w]
}

impl GpuLight {
    /// Packs a light.
    pub fn new(light: &Light) -> GpuLight {
        let mut g = GpuLight::default();
        let (ld, ls, la) = light.colors();
        g.diffuse = vec4(ld, 0.0);
        g.specular = vec4(ls, 0.0);
        g.ambient = vec4(la, 0.0);
        g.attenuation = [1.0, 0.0, 0.0, 0.0];
        let attenuation = |g: &mut GpuLight, a: &crate::Attenuation| {
            let [a0, a1, a2] = a.coefficients;
            g.attenuation = [a0, a1, a2, a.range.unwrap_or(0.0)];
            g.kind[1] = u32::from(a.range.is_some());
        };
        match light {
            Light::Ambient(_) => g.kind[0] = LIGHT_AMBIENT,
            Light::Point(p) => {
                g.kind[0] = LIGHT_POINT;
                g.position = vec4(p.position, 1.0);
                attenuation(&mut g, &p.attenuation);
            }
            Light::Directional(d) => {
                g.kind[0] = LIGHT_DIRECTIONAL;
                g.direction = vec4(d.direction, 0.0);
            }
            Light::Spot(s) => {
                g.kind[0] = LIGHT_SPOT;
                g.position = vec4(s.position, 1.0);
                g.direction = vec4(s.direction, 0.0);
                attenuation(&mut g, &s.attenuation);
                let cone = &s.cone;
                g.cone = [
                    cone.cos_cutoff,
                    cone.cos_inner.unwrap_or(1.0),
                    cone.exponent,
                    0.0,
                ];
                g.kind[2] = u32::from(cone.cos_inner.is_some());
            }
        }
        g
    }
}

impl GpuMaterial {
    /// Packs the coefficients at one point (no maps).
    pub fn from_shading(m: &ShadingMaterial) -> GpuMaterial {
        GpuMaterial {
            ambient: vec4(m.ambient, 0.0),
            diffuse: vec4(m.diffuse, 0.0),
            specular: vec4(m.specular, 0.0),
            emission: vec4(m.emission, 0.0),
            shininess: [m.shininess, 0.0, 0.0, 0.0],
            maps: [NO_TEXTURE; 4],
            maps2: [NO_TEXTURE; 4],
        }
    }

    /// Packs a scene material with its maps' texture indices (`[map_Kd, map_Ks, map_Ka, map_Ns]`,
    /// the emission map and the normal map) and its normal map's scale.
    pub fn from_material(
        m: &Material,
        maps: [u32; 4],
        emission_map: u32,
        normal_map: u32,
    ) -> GpuMaterial {
        let mut g = GpuMaterial {
            maps,
            maps2: [emission_map, normal_map, NO_TEXTURE, NO_TEXTURE],
            ..GpuMaterial::from_shading(&m.untextured())
        };
        g.shininess[1] = m
            .normal_map
            .as_ref()
            .map_or(crate::DEFAULT_NORMAL_SCALE, |n| n.scale);
        g
    }
}

impl GpuTermMask {
    /// Packs a term mask (reflection and transmission have no GPU term: they are dropped).
    pub fn new(mask: &TermMask) -> GpuTermMask {
        let bits = [
            (mask.emission, MASK_EMISSION),
            (mask.ambient, MASK_AMBIENT),
            (mask.diffuse, MASK_DIFFUSE),
            (mask.specular, MASK_SPECULAR),
        ]
        .iter()
        .filter(|(on, _)| *on)
        .fold(0, |acc, (_, bit)| acc | bit);
        let light = mask
            .light
            .map_or(ALL_LIGHTS, |j| u32::try_from(j).unwrap_or(ALL_LIGHTS - 1));
        GpuTermMask {
            flags: [bits, light, 0, 0],
        }
    }
}

/// The WGSL code of a specular model.
pub fn specular_code(model: SpecularModel) -> u32 {
    match model {
        SpecularModel::Phong => SPECULAR_PHONG,
        SpecularModel::Blinn => SPECULAR_BLINN,
    }
}

impl GpuSurfacePoint {
    /// Packs a point lit by `count` lights starting at `first` in the light table.
    pub fn new(p: &SurfacePoint, model: SpecularModel, first: u32, count: u32) -> GpuSurfacePoint {
        GpuSurfacePoint {
            position: vec4(p.position, 1.0),
            normal: vec4(p.normal, 0.0),
            view: vec4(p.view, 0.0),
            flags: [u32::from(p.two_sided), specular_code(model), first, count],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{PointLight, SpotCone, SpotLight, Vec3};

    /// A spot with a soft edge and a range sets both flags and keeps its cosines.
    #[test]
    fn spot_packs_flags_and_cone() {
        let mut cone = SpotCone::new(0.5);
        cone.cos_inner = Some(0.95);
        let att = crate::Attenuation {
            range: Some(7.0),
            ..Default::default()
        };
        let g = GpuLight::new(&Light::Spot(SpotLight {
            position: Vec3::ONE,
            direction: -Vec3::Y,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            ambient: Vec3::ZERO,
            attenuation: att,
            cone,
        }));
        assert_eq!(g.kind, [LIGHT_SPOT, 1, 1, 0]);
        assert_eq!(g.cone[0], 0.5f32.cos());
        assert_eq!(g.cone[1], 0.95);
        assert_eq!(g.attenuation, [1.0, 0.0, 0.0, 7.0]);
    }

    /// A point light without range leaves the range flag clear.
    #[test]
    fn point_without_range() {
        let g = GpuLight::new(&Light::Point(PointLight::new(Vec3::new(1.0, 2.0, 3.0))));
        assert_eq!(g.kind, [LIGHT_POINT, 0, 0, 0]);
        assert_eq!(g.position, [1.0, 2.0, 3.0, 1.0]);
    }

    /// The diffuse-only pass of light 2 is bit 4 and index 2; the whole model is every bit.
    #[test]
    fn masks() {
        let mut m = TermMask::light_only(2);
        m.ambient = false;
        m.specular = false;
        assert_eq!(GpuTermMask::new(&m).flags, [MASK_DIFFUSE, 2, 0, 0]);
        assert_eq!(
            GpuTermMask::new(&TermMask::ALL).flags,
            [15, ALL_LIGHTS, 0, 0]
        );
    }
}
