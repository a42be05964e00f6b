//! The four light types of `MODEL.md` (ambient, point, directional, spot), their defaults, the
//! quadratic attenuation with its optional smooth `range`, and the spot cone.
//!
//! Angles are radians in code; the scene loader converts the degrees of the file once.

use crate::Color;
use glam::Vec3;

/// A light of the scene: a closed set, dispatched by `match`, so the same data can be packed for
/// the GPU later.
#[derive(Clone, Debug, PartialEq)]
pub enum Light {
    /// Adds `ka ⊙ La` everywhere.
    Ambient(AmbientLight),
    /// A point light with quadratic attenuation.
    Point(PointLight),
    /// A light at infinity shining along `direction` (`att = 1`).
    Directional(DirectionalLight),
    /// A point light restricted to a cone.
    Spot(SpotLight),
}

/// An ambient light: `La = color · intensity`.
#[derive(Clone, Debug, PartialEq)]
pub struct AmbientLight {
    /// `La`, already multiplied by the file's `intensity`.
    pub color: Color,
}

/// Quadratic attenuation `1 / (a + b·d + c·d²)`, times `clamp(1 − (d/R)⁴, 0, 1)²` with a range R.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attenuation {
    /// Constant, linear and quadratic coefficients `[a, b, c]`: all ≥ 0, not all 0.
    pub coefficients: [f32; 3],
    /// The range R beyond which the light adds nothing (`None`: unbounded).
    pub range: Option<f32>,
}

impl Default for Attenuation {
    /// `[1, 0, 0]` and no range: no attenuation at all.
    fn default() -> Self {
        Attenuation {
            coefficients: [1.0, 0.0, 0.0],
            range: None,
        }
    }
}

impl Attenuation {
    /// The attenuation factor at distance `d` from the light.
    #[inline]
    pub fn factor(&self, d: f32) -> f32 {
        let [a, b, c] = self.coefficients;
        let mut att = 1.0 / (a + b * d + c * d * d);
        if let Some(range) = self.range {
            let ratio = d / range;
            let ratio2 = ratio * ratio;
            let window = (1.0 - ratio2 * ratio2).clamp(0.0, 1.0);
            att *= window * window;
        }
        att
    }
}

/// A point light.
#[derive(Clone, Debug, PartialEq)]
pub struct PointLight {
    /// Position in world space.
    pub position: Vec3,
    /// `Ld`, the diffuse colour (default `color · intensity`).
    pub diffuse: Color,
    /// `Ls`, the specular colour (default `color · intensity`).
    pub specular: Color,
    /// `La_j`, the per-light ambient colour (default black), attenuated like the rest.
    pub ambient: Color,
    /// Distance falloff.
    pub attenuation: Attenuation,
}

impl PointLight {
    /// A white point light of intensity 1 at `position`, with every other parameter at its default.
    pub fn new(position: Vec3) -> Self {
        PointLight {
            position,
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            ambient: Vec3::ZERO,
            attenuation: Attenuation::default(),
        }
    }
}

/// A directional light: parallel rays travelling along `direction`.
#[derive(Clone, Debug, PartialEq)]
pub struct DirectionalLight {
    /// The way the light travels, unit length (so `l = −direction`).
    pub direction: Vec3,
    /// `Ld`.
    pub diffuse: Color,
    /// `Ls`.
    pub specular: Color,
    /// `La_j`, the per-light ambient colour.
    pub ambient: Color,
}

impl DirectionalLight {
    /// A white directional light travelling along `direction` (normalized here).
    pub fn new(direction: Vec3) -> Self {
        DirectionalLight {
            direction: direction.normalize(),
            diffuse: Vec3::ONE,
            specular: Vec3::ONE,
            ambient: Vec3::ZERO,
        }
    }
}

/// The cone of a spot light, with angles already turned into cosines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotCone {
    /// `cos(cutoff)`; the cutoff half-angle is in (0°, 90°].
    pub cos_cutoff: f32,
    /// `cos(inner)` of the soft edge's inner cone, if any (`inner < cutoff`).
    pub cos_inner: Option<f32>,
    /// The exponent on `cos γ` (default 0).
    pub exponent: f32,
}

impl SpotCone {
    /// A hard-edged cone of half-angle `cutoff` radians, exponent 0, no soft edge.
    pub fn new(cutoff: f32) -> Self {
        SpotCone {
            cos_cutoff: cutoff.cos(),
            cos_inner: None,
            exponent: 0.0,
        }
    }

    /// The spot factor for `cos γ = (−l)·axis`: 0 outside the cone, `(cos γ)^exponent` inside,
    /// times `smoothstep(cos cutoff, cos inner, cos γ)` with a soft edge. `0^0 = 1`.
    #[inline]
    pub fn factor(&self, cos_gamma: f32) -> f32 {
        if cos_gamma < self.cos_cutoff {
            return 0.0;
        }
        // cos γ ≥ cos 90° = 0 here; clamp guards the rounding of the dot product.
        let mut f = pow0(cos_gamma.max(0.0), self.exponent);
        if let Some(cos_inner) = self.cos_inner {
            f *= smoothstep(self.cos_cutoff, cos_inner, cos_gamma);
        }
        f
    }
}

/// A spot light: a point light times the spot factor of its cone.
#[derive(Clone, Debug, PartialEq)]
pub struct SpotLight {
    /// Position in world space.
    pub position: Vec3,
    /// The cone axis, the way the light travels, unit length.
    pub direction: Vec3,
    /// `Ld`.
    pub diffuse: Color,
    /// `Ls`.
    pub specular: Color,
    /// `La_j`, the per-light ambient colour.
    pub ambient: Color,
    /// Distance falloff.
    pub attenuation: Attenuation,
    /// The cone.
    pub cone: SpotCone,
}

/// What a light sends to one shaded point: the unit direction `l` towards it, the distance (for
/// shadow rays; infinite for a directional light) and the factor `att · spot`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample {
    /// Unit vector from the point to the light.
    pub l: Vec3,
    /// Distance to the light; `f32::INFINITY` for a directional light.
    pub distance: f32,
    /// `att · spot`, ≥ 0.
    pub factor: f32,
}

impl Light {
    /// The light as seen from `p`, or `None` for an ambient light (which has no direction).
    #[inline]
    pub fn sample(&self, p: Vec3) -> Option<LightSample> {
        match self {
            Light::Ambient(_) => None,
            Light::Directional(d) => Some(LightSample {
                l: -d.direction,
                distance: f32::INFINITY,
                factor: 1.0,
            }),
            Light::Point(pt) => {
                let to = pt.position - p;
                let distance = to.length();
                let l = to / distance;
                Some(LightSample {
                    l,
                    distance,
                    factor: pt.attenuation.factor(distance),
                })
            }
            Light::Spot(s) => {
                let to = s.position - p;
                let distance = to.length();
                let l = to / distance;
                let spot = s.cone.factor((-l).dot(s.direction));
                let factor = if spot > 0.0 {
                    spot * s.attenuation.factor(distance)
                } else {
                    0.0
                };
                Some(LightSample {
                    l,
                    distance,
                    factor,
                })
            }
        }
    }

    /// `(Ld, Ls, La_j)` of a non-ambient light; for an ambient light `(0, 0, La)`.
    #[inline]
    pub fn colors(&self) -> (Color, Color, Color) {
        match self {
            Light::Ambient(a) => (Vec3::ZERO, Vec3::ZERO, a.color),
            Light::Point(p) => (p.diffuse, p.specular, p.ambient),
            Light::Directional(d) => (d.diffuse, d.specular, d.ambient),
            Light::Spot(s) => (s.diffuse, s.specular, s.ambient),
        }
    }

    /// The position of a point or spot light.
    pub fn position(&self) -> Option<Vec3> {
        match self {
            Light::Point(p) => Some(p.position),
            Light::Spot(s) => Some(s.position),
            _ => None,
        }
    }

    /// The name of the light's type as the scene file spells it.
    pub fn type_name(&self) -> &'static str {
        match self {
            Light::Ambient(_) => "ambient",
            Light::Point(_) => "point",
            Light::Directional(_) => "directional",
            Light::Spot(_) => "spot",
        }
    }
}

/// `x^y` for `x ≥ 0` with `0^0 = 1` (as `f32::powf` already does; named to make the rule visible).
#[inline]
pub fn pow0(x: f32, y: f32) -> f32 {
    if y == 0.0 {
        1.0
    } else {
        x.powf(y)
    }
}

/// Hermite smoothstep from `edge0` to `edge1`, as GLSL defines it (0 below, 1 above).
#[inline]
pub fn smoothstep(edge0: f32, edge1: f32, x: f32) -> f32 {
    let t = ((x - edge0) / (edge1 - edge0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}
