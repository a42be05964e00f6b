//! Property tests of the Phong model: for random valid lights of all four types, materials,
//! points, normals and views, `shade` is finite and non-negative, linear in the light colours,
//! additive over lights, invariant under a rotation of the whole scene, and bounded by the value
//! with S = 1; the spot and attenuation factors stay in their ranges.

mod common;

use common::shade_local;
use phong_model::{
    AmbientLight, Attenuation, Color, DirectionalLight, Light, PointLight, ShadingMaterial,
    SpecularModel, SpotCone, SpotLight, SurfacePoint, Vec3,
};
use proptest::prelude::*;
use std::f32::consts::{PI, TAU};

/// The relative tolerance the brief sets for identities that hold exactly in real arithmetic.
const REL: f32 = 1e-4;
/// Below this absolute difference two results are equal whatever their ratio: the scale of
/// `f32` rounding (~1e-7) in results of order 1, met where a value is itself tiny (a highlight's
/// tail x^α, the last sliver of a range window) and its relative error is large.
const ABS_FLOOR: f32 = 1e-6;
/// Scene coordinates stay within this distance of the origin.
const EXTENT: f32 = 10.0;
/// Light and material colours stay below this.
const MAX_COLOR: f32 = 2.0;
/// The smallest constant attenuation coefficient: keeps `att ≤ 1/a` finite near a light.
const MIN_CONSTANT: f32 = 0.05;
/// Configurations this close to a discontinuity of the formula (the two-sided flip at n·v = 0,
/// the n·l gate, a hard spot edge) are skipped by the rotation test, where a rotation's rounding
/// may move them across.
const MARGIN: f32 = 1e-3;

/// `Vec3` with each coordinate drawn from `range`.
fn vec3(range: std::ops::Range<f32>) -> impl Strategy<Value = Vec3> {
    (range.clone(), range.clone(), range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// A uniformly distributed unit vector (z uniform in [−1, 1], azimuth uniform).
fn unit() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(r * phi.cos(), r * phi.sin(), z).normalize()
    })
}

/// A colour in [0, MAX_COLOR)³.
fn color() -> impl Strategy<Value = Color> {
    vec3(0.0..MAX_COLOR)
}

/// Valid attenuation: a ≥ MIN_CONSTANT, b, c ≥ 0, and a range or none.
fn attenuation() -> impl Strategy<Value = Attenuation> {
    (
        MIN_CONSTANT..2.0f32,
        0.0..1.0f32,
        0.0..1.0f32,
        proptest::option::of(0.5..50.0f32),
    )
        .prop_map(|(a, b, c, range)| Attenuation {
            coefficients: [a, b, c],
            range,
        })
}

/// A valid cone: cutoff in (1°, 90°], an optional inner cone up to 95% of it, exponent in [0, 64].
fn cone() -> impl Strategy<Value = SpotCone> {
    (
        1.0f32..=90.0,
        proptest::option::of(0.0f32..0.95),
        0.0f32..64.0,
    )
        .prop_map(|(cutoff, inner, exponent)| SpotCone {
            cos_cutoff: cutoff.to_radians().cos(),
            cos_inner: inner.map(|k| (k * cutoff).to_radians().cos()),
            exponent,
        })
}

/// Any of the four light types with random parameters.
fn light() -> impl Strategy<Value = Light> {
    prop_oneof![
        color().prop_map(|color| Light::Ambient(AmbientLight { color })),
        (
            vec3(-EXTENT..EXTENT),
            color(),
            color(),
            color(),
            attenuation()
        )
            .prop_map(
                |(position, diffuse, specular, ambient, attenuation)| Light::Point(PointLight {
                    position,
                    diffuse,
                    specular,
                    ambient,
                    attenuation,
                })
            ),
        (unit(), color(), color(), color()).prop_map(|(direction, diffuse, specular, ambient)| {
            Light::Directional(DirectionalLight {
                direction,
                diffuse,
                specular,
                ambient,
            })
        }),
        (
            (vec3(-EXTENT..EXTENT), unit()),
            (color(), color(), color()),
            (attenuation(), cone())
        )
            .prop_map(
                |((position, direction), (diffuse, specular, ambient), (attenuation, cone))| {
                    Light::Spot(SpotLight {
                        position,
                        direction,
                        diffuse,
                        specular,
                        ambient,
                        attenuation,
                        cone,
                    })
                }
            ),
    ]
}

/// One to five lights.
fn lights() -> impl Strategy<Value = Vec<Light>> {
    proptest::collection::vec(light(), 1..=5)
}

/// Shininess in [0, 128], with α = 0 (S = 1 wherever lit) drawn often enough to matter.
fn shininess() -> impl Strategy<Value = f32> {
    prop_oneof![1 => Just(0.0f32), 4 => 0.0f32..128.0]
}

/// A valid material: colours in [0, 1]³.
fn material() -> impl Strategy<Value = ShadingMaterial> {
    (
        vec3(0.0..1.0),
        vec3(0.0..1.0),
        vec3(0.0..1.0),
        shininess(),
        vec3(0.0..1.0),
    )
        .prop_map(
            |(ambient, diffuse, specular, shininess, emission)| ShadingMaterial {
                ambient,
                diffuse,
                specular,
                shininess,
                emission,
            },
        )
}

/// A shaded point with a random position, normal, view and sidedness.
fn point() -> impl Strategy<Value = SurfacePoint> {
    (vec3(-EXTENT..EXTENT), unit(), unit(), any::<bool>()).prop_map(
        |(position, normal, view, two_sided)| SurfacePoint {
            two_sided,
            ..SurfacePoint::new(position, normal, view)
        },
    )
}

/// Phong or Blinn-Phong.
fn model() -> impl Strategy<Value = SpecularModel> {
    prop_oneof![Just(SpecularModel::Phong), Just(SpecularModel::Blinn)]
}

/// A random rotation: a unit axis and an angle in [0, π].
fn rotation() -> impl Strategy<Value = glam::Quat> {
    (unit(), 0.0f32..=PI).prop_map(|(axis, angle)| glam::Quat::from_axis_angle(axis, angle))
}

/// Every colour of the light (`Ld`, `Ls`, `La_j`, or an ambient light's `La`) times `k`.
fn scaled(light: &Light, k: f32) -> Light {
    let mut light = light.clone();
    match &mut light {
        Light::Ambient(a) => a.color *= k,
        Light::Point(p) => {
            (p.diffuse, p.specular, p.ambient) = (k * p.diffuse, k * p.specular, k * p.ambient)
        }
        Light::Directional(d) => {
            (d.diffuse, d.specular, d.ambient) = (k * d.diffuse, k * d.specular, k * d.ambient)
        }
        Light::Spot(s) => {
            (s.diffuse, s.specular, s.ambient) = (k * s.diffuse, k * s.specular, k * s.ambient)
        }
    }
    light
}

/// The light with its position and direction rotated by `q`.
fn rotated(light: &Light, q: glam::Quat) -> Light {
    let mut light = light.clone();
    match &mut light {
        Light::Ambient(_) => {}
        Light::Point(p) => p.position = q * p.position,
        Light::Directional(d) => d.direction = (q * d.direction).normalize(),
        Light::Spot(s) => {
            s.position = q * s.position;
            s.direction = (q * s.direction).normalize();
        }
    }
    light
}

/// Whether every quantity the formula switches on is at least `MARGIN` from its switch point.
fn well_conditioned(point: &SurfacePoint, lights: &[Light]) -> bool {
    let n_dot_v = point.normal.dot(point.view);
    let (n, _) = point.facing_normal();
    n_dot_v.abs() > MARGIN
        && lights.iter().all(|light| {
            let Some(sample) = light.sample(point.position) else {
                return true;
            };
            let edge_ok = match light {
                Light::Spot(s) => {
                    let cos_gamma = (-sample.l).dot(s.direction);
                    (cos_gamma - s.cone.cos_cutoff).abs() > MARGIN
                }
                _ => true,
            };
            n.dot(sample.l).abs() > MARGIN && edge_ok
        })
}

/// Whether `a` and `b` agree channel by channel to `REL` relative, or within `ABS_FLOOR`.
fn close(a: Vec3, b: Vec3) -> bool {
    let diff = (a - b).abs();
    let bound = REL * a.abs().max(b.abs()) + Vec3::splat(ABS_FLOOR);
    diff.cmple(bound).all()
}

proptest! {
    /// `shade` is finite and ≥ 0 in every channel: every term is a product of non-negative
    /// factors (colours, att·spot, max(0, ·), a power of a clamped cosine).
    #[test]
    fn shade_is_finite_and_non_negative(
        p in point(), m in material(), ls in lights(), model in model()
    ) {
        let i = shade_local(&p, &m, &ls, model);
        prop_assert!(i.is_finite() && i.cmpge(Vec3::ZERO).all(), "I = {}", i);
    }

    /// Linear in light intensity: every term is linear in exactly one light colour, so scaling
    /// them all by k scales I − ke by k.
    #[test]
    fn linear_in_light_intensity(
        p in point(), m in material(), ls in lights(), model in model(), k in 0.1f32..10.0
    ) {
        let brighter: Vec<Light> = ls.iter().map(|l| scaled(l, k)).collect();
        let lhs = shade_local(&p, &m, &brighter, model) - m.emission;
        let rhs = k * (shade_local(&p, &m, &ls, model) - m.emission);
        prop_assert!(close(lhs, rhs), "shade(k·L) − ke = {}, k·(shade(L) − ke) = {}", lhs, rhs);
    }

    /// Additive over lights: I − ke is a sum over lights, so the lights A ∪ B give the sum of
    /// what A and B give alone.
    #[test]
    fn additive_over_lights(
        p in point(), m in material(), a in lights(), b in lights(), model in model()
    ) {
        let both: Vec<Light> = a.iter().chain(&b).cloned().collect();
        let lhs = shade_local(&p, &m, &both, model) - m.emission;
        let rhs = (shade_local(&p, &m, &a, model) - m.emission)
            + (shade_local(&p, &m, &b, model) - m.emission);
        prop_assert!(close(lhs, rhs), "A ∪ B: {}, A + B: {}", lhs, rhs);
    }

    /// Unchanged by a rotation of the whole scene: the formula reads only dot products and
    /// distances, which a rotation preserves. α stays ≤ 64 here so that f32 rounding of the
    /// rotated vectors, amplified α-fold by the power, stays inside the tolerance.
    #[test]
    fn invariant_under_rotation(
        p in point(), mut m in material(), ls in lights(), model in model(),
        q in rotation(), alpha in prop_oneof![Just(0.0f32), 1.0f32..64.0]
    ) {
        m.shininess = alpha;
        prop_assume!(well_conditioned(&p, &ls));
        let turned = SurfacePoint {
            position: q * p.position,
            normal: (q * p.normal).normalize(),
            view: (q * p.view).normalize(),
            two_sided: p.two_sided,
        };
        let turned_lights: Vec<Light> = ls.iter().map(|l| rotated(l, q)).collect();
        let before = shade_local(&p, &m, &ls, model);
        let after = shade_local(&turned, &m, &turned_lights, model);
        prop_assert!(close(before, after), "before {}, after {}", before, after);
    }

    /// Phong and Blinn are both ≤ the value with S = 1, since each S is a power of a cosine
    /// clamped to [0, 1]. α = 0 gives that value exactly: S = x⁰ = 1 wherever n·l > 0.
    #[test]
    fn highlight_is_at_most_the_unit_highlight(
        p in point(), m in material(), ls in lights()
    ) {
        let unit_highlight = ShadingMaterial { shininess: 0.0, ..m };
        let top = shade_local(&p, &unit_highlight, &ls, SpecularModel::Phong);
        // A cosine of unit vectors may round to 1 + ε; x^α then exceeds 1 by about α·ε.
        let slack = top * 1e-5;
        for model in [SpecularModel::Phong, SpecularModel::Blinn] {
            let i = shade_local(&p, &m, &ls, model);
            prop_assert!(i.cmple(top + slack).all(), "{:?}: {} > {}", model, i, top);
        }
    }

    /// The spot factor is in [0, 1] for any cone and any cos γ: 0 outside, and inside a power
    /// of a cosine in [0, 1] times a smoothstep in [0, 1].
    #[test]
    fn spot_factor_in_unit_interval(c in cone(), cos_gamma in -1.0f32..=1.0) {
        let f = c.factor(cos_gamma);
        prop_assert!((0.0..=1.0).contains(&f), "spot factor {}", f);
    }

    /// Without a range, att is in (0, 1/a]: the denominator a + b·d + c·d² is finite and ≥ a.
    #[test]
    fn attenuation_in_zero_to_inverse_a(mut att in attenuation(), d in 0.0f32..1000.0) {
        att.range = None;
        let f = att.factor(d);
        prop_assert!(f > 0.0 && f <= 1.0 / att.coefficients[0], "att({}) = {}", d, f);
    }

    /// With a range the window in [0, 1] multiplies it: att is in [0, 1/a].
    #[test]
    fn ranged_attenuation_in_zero_to_inverse_a(
        mut att in attenuation(), range in 0.5f32..50.0, d in 0.0f32..100.0
    ) {
        att.range = Some(range);
        let f = att.factor(d);
        prop_assert!(f >= 0.0 && f <= 1.0 / att.coefficients[0], "att({}) = {}", d, f);
    }
}
