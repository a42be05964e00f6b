//! Which parts of the formula a render keeps: the passes of `--passes` and the viewer's "one
//! term alone" / "one light alone". Every back end honours [`TermMask`] at the first surface a
//! camera ray hits; deeper bounces (what a mirror or glass shows) always use the whole model, so
//! the lighting passes add up to the full image.

use crate::{Color, Light, LightSample, ShadingMaterial, SpecularModel, SurfacePoint, Terms};

/// The terms kept at a camera ray's first hit. [`TermMask::ALL`] (the default) is the full model.
///
/// The lighting passes partition the image: emission (which also owns the background seen by
/// camera rays that miss), ambient, diffuse, specular, reflection and transmission add up to the
/// full render, and so do `light:N` for every light plus emission, reflection and transmission.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TermMask {
    /// `ke`, and the background where a camera ray hits nothing.
    pub emission: bool,
    /// The ambient term of every (kept) light.
    pub ambient: bool,
    /// The diffuse term.
    pub diffuse: bool,
    /// The specular term.
    pub specular: bool,
    /// `kr` times what the mirror ray sees (that colour itself with the whole model).
    pub reflection: bool,
    /// `kt` times what the refracted ray sees.
    pub transmission: bool,
    /// Only this light (an index into `Scene::lights`) adds ambient, diffuse and specular;
    /// `None`: every light.
    pub light: Option<usize>,
}

impl Default for TermMask {
    fn default() -> Self {
        TermMask::ALL
    }
}

impl TermMask {
    /// The whole model.
    pub const ALL: TermMask = TermMask {
        emission: true,
        ambient: true,
        diffuse: true,
        specular: true,
        reflection: true,
        transmission: true,
        light: None,
    };

    /// Nothing at all (a start for building one pass).
    pub const NONE: TermMask = TermMask {
        emission: false,
        ambient: false,
        diffuse: false,
        specular: false,
        reflection: false,
        transmission: false,
        light: None,
    };

    /// Whether this is the whole model (back ends take their fast path then).
    #[inline]
    pub fn is_all(&self) -> bool {
        *self == TermMask::ALL
    }

    /// Whether light `j` contributes at all.
    #[inline]
    pub fn keeps_light(&self, j: usize) -> bool {
        self.light.is_none_or(|only| only == j)
    }

    /// The pass with the ambient, diffuse and specular terms of light `j` alone (`light:N`).
    pub fn light_only(j: usize) -> TermMask {
        TermMask {
            ambient: true,
            diffuse: true,
            specular: true,
            light: Some(j),
            ..TermMask::NONE
        }
    }

    /// The sum of the kept local terms of `terms` (computed with this mask's light filter).
    #[inline]
    pub fn total(&self, terms: &Terms) -> Color {
        let mut c = Color::ZERO;
        if self.emission {
            c += terms.emission;
        }
        if self.ambient {
            c += terms.ambient;
        }
        if self.diffuse {
            c += terms.diffuse;
        }
        if self.specular {
            c += terms.specular;
        }
        c
    }
}

/// [`crate::shade`] under a mask: only the kept lights are evaluated (so `visible` is asked only
/// for them) and only the kept local terms are summed. With [`TermMask::ALL`] this equals `shade`.
pub fn shade_masked(
    point: &SurfacePoint,
    material: &ShadingMaterial,
    lights: &[Light],
    model: SpecularModel,
    mask: &TermMask,
    visible: &mut dyn FnMut(usize, &LightSample) -> bool,
) -> Color {
    mask.total(&shade_terms_masked(
        point, material, lights, model, mask, visible,
    ))
}

/// [`crate::shade_terms`] with the lights `mask` drops left out (the channel flags are not
/// applied: every term of the kept lights is returned).
pub fn shade_terms_masked(
    point: &SurfacePoint,
    material: &ShadingMaterial,
    lights: &[Light],
    model: SpecularModel,
    mask: &TermMask,
    visible: &mut dyn FnMut(usize, &LightSample) -> bool,
) -> Terms {
    match mask.light {
        None => crate::shade_terms(point, material, lights, model, visible),
        Some(j) => {
            let Some(light) = lights.get(j) else {
                return Terms {
                    emission: material.emission,
                    ..Terms::default()
                };
            };
            // Evaluate the one light through the normative function, keeping its index for V_j.
            let mut terms = crate::shade_terms(
                point,
                material,
                std::slice::from_ref(light),
                model,
                &mut |_, s| visible(j, s),
            );
            terms.emission = material.emission;
            terms
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AmbientLight, PointLight, Vec3};

    fn setup() -> (SurfacePoint, ShadingMaterial, Vec<Light>) {
        let point = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
        let material = ShadingMaterial {
            emission: Vec3::new(0.1, 0.0, 0.0),
            ..ShadingMaterial::default()
        };
        let lights = vec![
            Light::Ambient(AmbientLight {
                color: Vec3::splat(0.5),
            }),
            Light::Point(PointLight::new(Vec3::new(0.0, 2.0, 0.0))),
            Light::Point(PointLight::new(Vec3::new(0.0, 3.0, 0.0))),
        ];
        (point, material, lights)
    }

    #[test]
    fn all_equals_shade() {
        let (p, m, l) = setup();
        let full = crate::shade(&p, &m, &l, SpecularModel::Phong, &mut |_, _| true);
        let masked = shade_masked(
            &p,
            &m,
            &l,
            SpecularModel::Phong,
            &TermMask::ALL,
            &mut |_, _| true,
        );
        assert_eq!(full, masked);
    }

    #[test]
    fn channel_passes_sum_to_the_whole() {
        let (p, m, l) = setup();
        let full = crate::shade(&p, &m, &l, SpecularModel::Blinn, &mut |_, _| true);
        let mut sum = Color::ZERO;
        for set in [
            |t: &mut TermMask| t.emission = true,
            |t: &mut TermMask| t.ambient = true,
            |t: &mut TermMask| t.diffuse = true,
            |t: &mut TermMask| t.specular = true,
        ] {
            let mut mask = TermMask::NONE;
            set(&mut mask);
            sum += shade_masked(&p, &m, &l, SpecularModel::Blinn, &mask, &mut |_, _| true);
        }
        assert!((sum - full).abs().max_element() < 1e-6, "{sum} vs {full}");
    }

    #[test]
    fn light_passes_plus_emission_sum_to_the_whole() {
        let (p, m, l) = setup();
        let full = crate::shade(&p, &m, &l, SpecularModel::Phong, &mut |_, _| true);
        let mut sum = m.emission;
        for j in 0..l.len() {
            let mask = TermMask::light_only(j);
            sum += shade_masked(&p, &m, &l, SpecularModel::Phong, &mask, &mut |_, _| true);
        }
        assert!((sum - full).abs().max_element() < 1e-6, "{sum} vs {full}");
    }

    #[test]
    fn light_filter_asks_visibility_with_the_scene_index() {
        let (p, m, l) = setup();
        let mut asked = Vec::new();
        let mask = TermMask::light_only(2);
        shade_masked(&p, &m, &l, SpecularModel::Phong, &mask, &mut |j, _| {
            asked.push(j);
            true
        });
        assert_eq!(asked, vec![2]);
    }
}
