//! One set of test vectors for the shading formula, run through the Rust [`crate::shade_masked`]
//! (`tests/wgsl_vectors.rs`) and, through a compute shader, through its WGSL twin (the GPU
//! back end's tests): each has its inputs, the expected colour derived by hand, a tolerance and
//! a line saying why the expectation holds.

use crate::light::smoothstep;
use crate::{
    AmbientLight, Attenuation, Color, DirectionalLight, Light, PointLight, ShadingMaterial,
    SpecularModel, SpotCone, SpotLight, SurfacePoint, TermMask, Vec3,
};
use std::f32::consts::FRAC_1_SQRT_2;

/// Absolute tolerance of most vectors: the formula is a few dot products, a `powf` and sums of
/// values ≤ 2, so `f32` rounding stays far below it; GPU `pow` (exp2 of y·log2 x) and `normalize`
/// (inverse square root) are allowed a few ulp more than the CPU's.
pub const TOLERANCE: f32 = 1e-4;

/// One test vector.
#[derive(Clone, Debug)]
pub struct ShadeVector {
    /// A short name for messages.
    pub name: &'static str,
    /// Why `expected` is right (the derivation in one line).
    pub why: &'static str,
    /// The shaded point.
    pub point: SurfacePoint,
    /// The coefficients there.
    pub material: ShadingMaterial,
    /// The lights.
    pub lights: Vec<Light>,
    /// Phong or Blinn-Phong.
    pub model: SpecularModel,
    /// The terms kept.
    pub mask: TermMask,
    /// The colour the formula gives.
    pub expected: Color,
    /// The largest allowed difference per channel.
    pub tolerance: f32,
}

fn matte(kd: f32) -> ShadingMaterial {
    ShadingMaterial {
        ambient: Vec3::splat(kd),
        diffuse: Vec3::splat(kd),
        specular: Vec3::ZERO,
        shininess: 32.0,
        emission: Vec3::ZERO,
    }
}

fn shiny(kd: f32, ks: f32, alpha: f32) -> ShadingMaterial {
    ShadingMaterial {
        specular: Vec3::splat(ks),
        shininess: alpha,
        ..matte(kd)
    }
}

fn up_point() -> SurfacePoint {
    SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y)
}

/// A directional light arriving from `l` (the unit vector towards it).
fn from(l: Vec3) -> Light {
    Light::Directional(DirectionalLight::new(-l))
}

fn spot(cutoff_deg: f32, inner_deg: Option<f32>, exponent: f32) -> Light {
    let mut cone = SpotCone::new(cutoff_deg.to_radians());
    cone.cos_inner = inner_deg.map(|d| d.to_radians().cos());
    cone.exponent = exponent;
    Light::Spot(SpotLight {
        position: Vec3::new(0.0, 2.0, 0.0),
        direction: -Vec3::Y,
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
        ambient: Vec3::ZERO,
        attenuation: Attenuation::default(),
        cone,
    })
}

fn vector(
    name: &'static str,
    why: &'static str,
    point: SurfacePoint,
    material: ShadingMaterial,
    lights: Vec<Light>,
    expected: Color,
) -> ShadeVector {
    ShadeVector {
        name,
        why,
        point,
        material,
        lights,
        model: SpecularModel::Phong,
        mask: TermMask::ALL,
        expected,
        tolerance: TOLERANCE,
    }
}

/// Every vector.
pub fn shade_vectors() -> Vec<ShadeVector> {
    let l45 = Vec3::new(1.0, 1.0, 0.0).normalize();
    let mirror_view = Vec3::new(-1.0, 1.0, 0.0).normalize();
    let overhead = || Light::Point(PointLight::new(Vec3::new(0.0, 2.0, 0.0)));
    // 60° from n towards −x, while the light's mirror r leans 45° towards +x.
    let behind_r = Vec3::new(-(0.75f32.sqrt()), 0.5, 0.0);
    let side_point = SurfacePoint::new(Vec3::new(2.0, 0.0, 0.0), Vec3::Y, Vec3::Y);
    let mut v = vec![
        vector("overhead point", "n·l = 1, att = 1: I = kd = 0.8",
            up_point(), matte(0.8), vec![overhead()], Vec3::splat(0.8)),
        vector("ambient light", "I = ka ⊙ La = (0.8·0.5, 0.8·0.25, 0.8·1)",
            up_point(), matte(0.8), vec![Light::Ambient(AmbientLight { color: Vec3::new(0.5, 0.25, 1.0) })],
            Vec3::new(0.4, 0.2, 0.8)),
        vector("emission only", "no lights: I = ke",
            up_point(), ShadingMaterial { emission: Vec3::new(0.1, 0.2, 0.3), ..matte(0.8) }, vec![],
            Vec3::new(0.1, 0.2, 0.3)),
        vector("phong mirror direction", "v = r: S = 1; n·l = 1/√2: I = 0.5/√2 + 1",
            SurfacePoint::new(Vec3::ZERO, Vec3::Y, mirror_view), shiny(0.5, 1.0, 50.0), vec![from(l45)],
            Vec3::splat(0.5 * FRAC_1_SQRT_2 + 1.0)),
        vector("phong off the mirror", "r·v = cos 45° = 1/√2, α = 2: S = 1/2, kd = 0",
            up_point(), shiny(0.0, 1.0, 2.0), vec![from(l45)], Vec3::splat(0.5)),
        vector("even alpha behind r", "v 60° from n, r 45° on the other side: r·v = −sin 15° clamps to 0 before the power, S = 0",
            SurfacePoint::new(Vec3::ZERO, Vec3::Y, behind_r),
            shiny(0.0, 1.0, 2.0), vec![from(Vec3::new(-1.0, 1.0, 0.0).normalize())], Vec3::ZERO),
        vector("zero shininess", "α = 0: S = 0^0 = 1 wherever n·l > 0, even with r·v < 0",
            SurfacePoint::new(Vec3::ZERO, Vec3::Y, behind_r),
            shiny(0.0, 1.0, 0.0), vec![from(Vec3::new(-1.0, 1.0, 0.0).normalize())], Vec3::ONE),
        vector("light behind the surface", "n·l < 0: no diffuse, no specular, only att·ka ⊙ La_j = 0.8·0.25",
            up_point(), shiny(0.8, 1.0, 8.0),
            vec![Light::Point(PointLight { ambient: Vec3::splat(0.25), ..PointLight::new(Vec3::new(0.0, -2.0, 0.0)) })],
            Vec3::splat(0.2)),
        vector("quadratic attenuation", "d = 2, [1, 0.5, 0.25]: att = 1/(1 + 1 + 1) = 1/3, I = 0.8/3",
            up_point(), matte(0.8),
            vec![Light::Point(PointLight { attenuation: Attenuation { coefficients: [1.0, 0.5, 0.25], range: None },
                ..PointLight::new(Vec3::new(0.0, 2.0, 0.0)) })],
            Vec3::splat(0.8 / 3.0)),
        vector("range window", "d = 1, R = 2: att = (1 − (1/2)⁴)² = (15/16)², I = 0.8·225/256",
            up_point(), matte(0.8),
            vec![Light::Point(PointLight { attenuation: Attenuation { coefficients: [1.0, 0.0, 0.0], range: Some(2.0) },
                ..PointLight::new(Vec3::new(0.0, 1.0, 0.0)) })],
            Vec3::splat(0.8 * 225.0 / 256.0)),
        vector("spot exponent", "γ = 45° inside a 60° cone, exponent 2: spot = 1/2, n·l = 1/√2",
            side_point, matte(0.8), vec![spot(60.0, None, 2.0)], Vec3::splat(0.8 * 0.5 * FRAC_1_SQRT_2)),
        vector("spot soft edge", "γ = 45° between inner 30° and cutoff 60°: spot = smoothstep(cos 60°, cos 30°, cos 45°)",
            side_point, matte(0.8), vec![spot(60.0, Some(30.0), 0.0)],
            Vec3::splat(0.8 * FRAC_1_SQRT_2 * smoothstep(0.5, 0.75f32.sqrt(), FRAC_1_SQRT_2))),
        vector("outside the spot cone", "γ = 45° outside a 30° cone: spot = 0, nothing at all",
            side_point, matte(0.8), vec![spot(30.0, None, 0.0)], Vec3::ZERO),
        vector("two-sided back face", "n·v < 0 flips n to face the viewer: lit as the front, I = 0.8",
            SurfacePoint::new(Vec3::ZERO, -Vec3::Y, Vec3::Y), matte(0.8), vec![overhead()], Vec3::splat(0.8)),
        vector("one-sided back face", "not flipped: only ke + ka ⊙ La = 0.1 + 0.8·0.5",
            SurfacePoint { two_sided: false, ..SurfacePoint::new(Vec3::ZERO, -Vec3::Y, Vec3::Y) },
            ShadingMaterial { emission: Vec3::splat(0.1), ..matte(0.8) },
            vec![Light::Ambient(AmbientLight { color: Vec3::splat(0.5) }), overhead()], Vec3::splat(0.5)),
    ];
    let mut blinn = vector(
        "blinn half vector",
        "n·h = cos 22.5° (h halves l at 45° and v = n), α = 2: S = cos² 22.5° = (1 + 1/√2)/2",
        up_point(),
        shiny(0.0, 1.0, 2.0),
        vec![from(l45)],
        Vec3::splat(0.5 * (1.0 + FRAC_1_SQRT_2)),
    );
    blinn.model = SpecularModel::Blinn;
    v.push(blinn);
    let lights = || {
        vec![
            Light::Ambient(AmbientLight {
                color: Vec3::splat(0.5),
            }),
            overhead(),
            overhead(),
        ]
    };
    let mut diffuse_only = vector(
        "mask: diffuse only",
        "ambient and emission dropped; two overhead lights: I = 2·0.8",
        up_point(),
        ShadingMaterial {
            emission: Vec3::splat(0.3),
            ..matte(0.8)
        },
        lights(),
        Vec3::splat(1.6),
    );
    diffuse_only.mask = TermMask {
        diffuse: true,
        ..TermMask::NONE
    };
    v.push(diffuse_only);
    let mut one_light = vector(
        "mask: light 0 alone",
        "only the ambient light: ka ⊙ La = 0.8·0.5, no emission",
        up_point(),
        ShadingMaterial {
            emission: Vec3::splat(0.3),
            ..matte(0.8)
        },
        lights(),
        Vec3::splat(0.4),
    );
    one_light.mask = TermMask::light_only(0);
    v.push(one_light);
    v
}
