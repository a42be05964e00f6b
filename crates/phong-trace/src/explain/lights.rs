//! One light's part at an explained hit: its factors and vectors for the report, and its terms
//! through the normative `shade_terms` on that light alone.

use super::{LightExplanation, Visibility};
use glam::Vec3;
use phong_model::{shade_terms, Color, Light, ShadingMaterial, SpecularModel, SurfacePoint, Terms};

/// Light `j`'s part at `point`: its factors and vectors, and its terms through the normative
/// `shade_terms` on that light alone, with the visibility the full call recorded (so the
/// per-light terms, added in scene order, are the full call's sums exactly).
pub(super) fn explain_light(
    j: usize,
    light: &Light,
    point: &SurfacePoint,
    material: &ShadingMaterial,
    model: SpecularModel,
    kept: bool,
    visibility: Visibility,
) -> LightExplanation {
    let (n, _) = point.facing_normal();
    let v = point.view;
    let sample = light.sample(point.position);
    let (attenuation, spot) = match light {
        Light::Point(p) => (
            p.attenuation.factor(sample.map_or(0.0, |s| s.distance)),
            1.0,
        ),
        Light::Spot(sp) => {
            let d = sample.map_or(0.0, |s| s.distance);
            let cos = sample.map_or(0.0, |s| (-s.l).dot(sp.direction));
            (sp.attenuation.factor(d), sp.cone.factor(cos))
        }
        _ => (1.0, 1.0),
    };
    let (n_dot_l, r_or_h, cos_specular) = match sample {
        None => (0.0, Vec3::ZERO, 0.0),
        Some(s) => {
            let n_dot_l = n.dot(s.l);
            match model {
                SpecularModel::Phong => {
                    let r = 2.0 * n_dot_l * n - s.l;
                    (n_dot_l, r, r.dot(v))
                }
                SpecularModel::Blinn => {
                    let h = (s.l + v).normalize_or_zero();
                    (n_dot_l, h, n.dot(h))
                }
            }
        }
    };
    let mut terms = if kept {
        let answer = !matches!(visibility, Visibility::Blocked(_));
        shade_terms(
            point,
            material,
            std::slice::from_ref(light),
            model,
            &mut |_, _| answer,
        )
    } else {
        Terms::default()
    };
    terms.emission = Color::ZERO;
    LightExplanation {
        index: j,
        kind: light.type_name(),
        kept,
        sample,
        attenuation,
        spot,
        n_dot_l,
        r_or_h,
        cos_specular,
        visibility,
        terms,
    }
}
