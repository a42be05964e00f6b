//! Tables with one entry per material and light, row-major by material: what the shading pass
//! works out once a frame for groups of sixteen samples of one material, instead of once a
//! group and light — the cosine floors of the highlights ([`crate::spec_floor`]) and the
//! products of the material's coefficients with the lights' colours
//! ([`crate::shade8::LightProducts`]). Rebuilt every frame (a viewer may change materials and
//! lights), reusing the allocation.

use phong_model::{Light, ShadingMaterial};

/// Tables larger than this many entries (materials × lights) are not built: a material's row is
/// then empty, which the light loop reads as "work it out here" (always correct).
const MAX_ENTRIES: usize = 1 << 22;

/// One entry per material and light.
#[derive(Clone, Debug)]
pub struct MaterialLights<T> {
    lights: usize,
    entries: Vec<T>,
}

impl<T> Default for MaterialLights<T> {
    fn default() -> Self {
        MaterialLights {
            lights: 0,
            entries: Vec::new(),
        }
    }
}

impl<T> MaterialLights<T> {
    /// Rebuilds the table for `materials` and `lights`: entry `(m, j)` is
    /// `entry(&materials[m], &lights[j])`.
    pub fn update(
        &mut self,
        materials: &[ShadingMaterial],
        lights: &[Light],
        entry: impl Fn(&ShadingMaterial, &Light) -> T,
    ) {
        self.lights = lights.len();
        self.entries.clear();
        if materials.len().saturating_mul(lights.len()) > MAX_ENTRIES {
            self.lights = 0;
            return;
        }
        for m in materials {
            self.entries.extend(lights.iter().map(|l| entry(m, l)));
        }
    }

    /// Material `m`'s row, one entry per light; empty when there is no table.
    #[inline]
    pub fn of(&self, m: u32) -> &[T] {
        let start = m as usize * self.lights;
        self.entries.get(start..start + self.lights).unwrap_or(&[])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::PointLight;

    /// Rows are per material, an entry per light; a material past the table has no row, and an
    /// empty table none at all.
    #[test]
    fn rows_per_material() {
        let ms = [1.0, 2.0].map(|shininess| ShadingMaterial {
            shininess,
            ..ShadingMaterial::default()
        });
        let lights = [10.0, 20.0, 30.0].map(|x| Light::Point(PointLight::new(glam::Vec3::X * x)));
        let mut t = MaterialLights::default();
        t.update(&ms, &lights, |m, l| m.shininess + l.position().unwrap().x);
        assert_eq!(t.of(0), &[11.0, 21.0, 31.0]);
        assert_eq!(t.of(1), &[12.0, 22.0, 32.0]);
        assert!(t.of(2).is_empty());
        assert!(MaterialLights::<f32>::default().of(0).is_empty());
    }
}
