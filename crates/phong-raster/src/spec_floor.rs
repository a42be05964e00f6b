//! Where a highlight is too faint to matter: per material and light, the cosine below which
//! `ks ⊙ Ls · att · spot · V · cosᵅ` is under [`NEGLIGIBLE`] in every channel, so a group of
//! sixteen samples whose cosines are all below it can skip the power (the dearest part of the
//! light loop: a `log2` and an `exp2`).
//!
//! The bound is exact, not a guess: `att ≤ 1/a` (the constant coefficient; with `a = 0`
//! attenuation is unbounded near the light and nothing is skipped), `spot ≤ 1`, `V ≤ 1`, so a
//! skipped term is below `NEGLIGIBLE = 2⁻³²` — 500 times below the rounding step of a value of
//! 1 in `f32`, and 2·10⁶ times below one 8-bit step. A lane of a group that is computed is
//! computed exactly; only whole groups under the floor get 0 for the term.

use crate::material_lights::MaterialLights;
use phong_model::{Light, ShadingMaterial};

/// The largest specular term a skip may drop, per light and channel (`2⁻³²`).
pub const NEGLIGIBLE: f32 = 1.0 / 4_294_967_296.0;

/// The cosine floors of a scene, one per material and light ([`MaterialLights`]).
#[derive(Clone, Debug, Default)]
pub struct SpecFloors(MaterialLights<f32>);

impl SpecFloors {
    /// Rebuilds the table for `materials` (their untextured coefficients) and `lights`,
    /// reusing the allocation.
    pub fn update(&mut self, materials: &[ShadingMaterial], lights: &[Light]) {
        self.0.update(materials, lights, floor);
    }

    /// The floors of material `m`, one per light; empty (nothing skipped) when there is no
    /// table.
    #[inline]
    pub fn of(&self, m: u32) -> &[f32] {
        self.0.of(m)
    }
}

/// The largest value `att · spot` can take for `light`: `1/a` for point and spot lights
/// (`a + b·d + c·d² ≥ a`), 1 for a directional light; infinite when `a = 0`.
fn max_factor(light: &Light) -> f32 {
    let a = match light {
        Light::Ambient(_) => return 0.0,
        Light::Directional(_) => return 1.0,
        Light::Point(p) => p.attenuation.coefficients[0],
        Light::Spot(s) => s.attenuation.coefficients[0],
    };
    if a > 0.0 {
        1.0 / a
    } else {
        f32::INFINITY
    }
}

/// The cosine floor of material `m` under `light`: `(NEGLIGIBLE / B)^(1/α)` with
/// `B = max(ks) · max(Ls) · max(att·spot)`. 0 (skip nothing) where `α ≤ 0` (then `S = 1`
/// everywhere) or `B` is unbounded; infinite (skip always) where `B = 0`: the term is 0.
pub fn floor(m: &ShadingMaterial, light: &Light) -> f32 {
    let (_, ls, _) = light.colors();
    let bound = m.specular.max_element() * ls.max_element() * max_factor(light);
    if m.shininess.is_nan() || m.shininess <= 0.0 || !bound.is_finite() {
        return 0.0;
    }
    if bound <= 0.0 {
        return f32::INFINITY;
    }
    // In f64, so the floor itself carries no f32 rounding in the exponent; rounded down so a
    // cosine at the floor is never one whose term exceeds NEGLIGIBLE.
    let e = ((NEGLIGIBLE as f64).ln() - (bound as f64).ln()) / m.shininess as f64;
    let f = e.exp();
    let f32_floor = f as f32;
    if f32_floor as f64 > f {
        f32_floor.next_down()
    } else {
        f32_floor
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;
    use phong_model::{Attenuation, PointLight};

    fn material(ks: f32, alpha: f32) -> ShadingMaterial {
        ShadingMaterial {
            specular: Vec3::splat(ks),
            shininess: alpha,
            ..ShadingMaterial::default()
        }
    }

    fn point(ls: f32, a: f32) -> Light {
        Light::Point(PointLight {
            specular: Vec3::splat(ls),
            attenuation: Attenuation {
                coefficients: [a, 0.0, 1.0],
                range: None,
            },
            ..PointLight::new(Vec3::ZERO)
        })
    }

    /// ks = 1, Ls = 1, a = 1 (B = 1) and α = 32: the floor is (2⁻³²)^(1/32) = ½.
    #[test]
    fn floor_of_a_unit_bound() {
        let f = floor(&material(1.0, 32.0), &point(1.0, 1.0));
        assert!((f - 0.5).abs() < 1e-6, "{f}");
        assert!(f <= 0.5);
    }

    /// At the floor the largest possible term is at most NEGLIGIBLE; just above it, more.
    #[test]
    fn the_term_at_the_floor_is_negligible() {
        for (ks, ls, a, alpha) in [
            (0.7, 2.4, 1.0, 8.0),
            (0.3, 40.0, 0.5, 128.0),
            (1.0, 1.0, 2.0, 2.0),
        ] {
            let f = floor(&material(ks, alpha), &point(ls, a));
            let b = ks as f64 * ls as f64 / a as f64;
            let at = b * (f as f64).powf(alpha as f64);
            assert!(at <= NEGLIGIBLE as f64, "{at:e} at {f}");
            let above = b * (f as f64 * 1.001).powf(alpha as f64);
            assert!(above > NEGLIGIBLE as f64, "{above:e} above {f}");
        }
    }

    /// No constant attenuation (a = 0): unbounded near the light, nothing is skipped; α = 0:
    /// S = 1 everywhere, nothing is skipped; no specular colour: always skipped.
    #[test]
    fn edge_cases() {
        assert_eq!(floor(&material(1.0, 32.0), &point(1.0, 0.0)), 0.0);
        assert_eq!(floor(&material(1.0, 0.0), &point(1.0, 1.0)), 0.0);
        assert_eq!(floor(&material(0.0, 32.0), &point(1.0, 1.0)), f32::INFINITY);
        assert_eq!(floor(&material(1.0, 32.0), &point(0.0, 1.0)), f32::INFINITY);
    }

    /// The table's rows are per material, one entry per light; no table means no floors.
    #[test]
    fn table_rows() {
        let mut t = SpecFloors::default();
        let ms = [material(1.0, 32.0), material(0.0, 8.0)];
        t.update(&ms, &[point(1.0, 1.0), point(1.0, 0.0)]);
        assert_eq!(t.of(1), &[f32::INFINITY, 0.0]);
        assert_eq!(t.of(0)[1], 0.0);
        assert!(t.of(2).is_empty());
        assert!(SpecFloors::default().of(0).is_empty());
    }
}
