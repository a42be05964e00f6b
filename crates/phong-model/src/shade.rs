//! The normative shading function: the formula of `MODEL.md`, evaluated once, here, for every
//! CPU back end (the GPU back end has a WGSL twin with the same names).
//!
//! ```text
//! I = ke + Σ_ambient ka ⊙ La
//!        + Σ_lights att · spot · ( ka ⊙ La_j + V_j · ( kd ⊙ Ld_j · max(0, n·l) + ks ⊙ Ls_j · S ) )
//! S = max(0, r·v)^α (Phong) or max(0, n·h)^α (Blinn-Phong); S = 0 when n·l ≤ 0; 0^0 = 1
//! ```

use crate::light::pow0;
use crate::{Color, Light, LightSample, ShadingMaterial};
use glam::Vec3;

/// Which specular term the formula uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SpecularModel {
    /// `S = max(0, r·v)^α` with `r = 2n(n·l) − l` (the default).
    #[default]
    Phong,
    /// `S = max(0, n·h)^α` with `h = normalize(l + v)`.
    Blinn,
}

impl SpecularModel {
    /// The name as the scene file spells it (`"phong"` or `"blinn"`).
    pub fn name(self) -> &'static str {
        match self {
            SpecularModel::Phong => "phong",
            SpecularModel::Blinn => "blinn",
        }
    }
}

/// The geometry at a shaded point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// The point p in world space.
    pub position: Vec3,
    /// The surface normal n, unit length, as the surface defines it (not yet flipped to the
    /// viewer: [`shade`] does that for two-sided surfaces).
    pub normal: Vec3,
    /// `v`, the unit vector from p towards the eye (or back along the incoming ray).
    pub view: Vec3,
    /// Two-sided (the default): where `n·v < 0`, `−n` is used. One-sided: such a back face gets
    /// only emission and ambient.
    pub two_sided: bool,
}

impl SurfacePoint {
    /// A two-sided point.
    ///
    /// `normal` and `view` must be unit length (checked in debug builds).
    pub fn new(position: Vec3, normal: Vec3, view: Vec3) -> Self {
        debug_assert!(
            normal.is_normalized(),
            "normal must be unit length: {normal}"
        );
        debug_assert!(view.is_normalized(), "view must be unit length: {view}");
        SurfacePoint {
            position,
            normal,
            view,
            two_sided: true,
        }
    }

    /// The normal facing the viewer and whether the point is lit as a front face.
    ///
    /// Two-sided surfaces flip `n` where `n·v < 0`; a one-sided back face is not lit.
    #[inline]
    pub fn facing_normal(&self) -> (Vec3, bool) {
        if self.normal.dot(self.view) < 0.0 {
            if self.two_sided {
                (-self.normal, true)
            } else {
                (self.normal, false)
            }
        } else {
            (self.normal, true)
        }
    }
}

/// The formula split into its terms; [`Terms::total`] is the shaded colour.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Terms {
    /// `ke`.
    pub emission: Color,
    /// `Σ ka ⊙ La` over ambient lights plus `Σ att·spot·ka ⊙ La_j` over the others.
    pub ambient: Color,
    /// `Σ att·spot·V·kd ⊙ Ld·max(0, n·l)`.
    pub diffuse: Color,
    /// `Σ att·spot·V·ks ⊙ Ls·S`.
    pub specular: Color,
}

impl Terms {
    /// The sum of the terms, `I`.
    #[inline]
    pub fn total(&self) -> Color {
        self.emission + self.ambient + self.diffuse + self.specular
    }
}

/// The specular factor `S` for unit `n`, `l`, `v` with `n·l > 0` (the gate is the caller's).
#[inline]
pub fn specular_factor(
    model: SpecularModel,
    n: Vec3,
    l: Vec3,
    v: Vec3,
    n_dot_l: f32,
    alpha: f32,
) -> f32 {
    let cos = match model {
        SpecularModel::Phong => {
            let r = 2.0 * n_dot_l * n - l;
            r.dot(v)
        }
        SpecularModel::Blinn => n.dot((l + v).normalize()),
    };
    // The clamp comes before the power (the lecture's warning): max(0, x)^α, 0^0 = 1.
    pow0(cos.max(0.0), alpha)
}

/// Evaluates the formula at `point` and returns it term by term.
///
/// `visible(j, sample)` is `V_j`: asked only for a light `j` that could light the point (front
/// face, `n·l > 0`, `att·spot > 0`), so a ray tracer casts a shadow ray only where it matters.
/// Pass `&mut |_, _| true` for local illumination.
pub fn shade_terms(
    point: &SurfacePoint,
    material: &ShadingMaterial,
    lights: &[Light],
    model: SpecularModel,
    visible: &mut dyn FnMut(usize, &LightSample) -> bool,
) -> Terms {
    let (n, front) = point.facing_normal();
    let v = point.view;
    let mut terms = Terms {
        emission: material.emission,
        ..Terms::default()
    };
    for (j, light) in lights.iter().enumerate() {
        let sample = match light {
            Light::Ambient(a) => {
                terms.ambient += material.ambient * a.color;
                continue;
            }
            other => match other.sample(point.position) {
                Some(s) => s,
                None => continue,
            },
        };
        // A NaN factor (a spot light exactly at p) is skipped like a zero one.
        if sample.factor.is_nan() || sample.factor <= 0.0 {
            continue;
        }
        let (ld, ls, la) = light.colors();
        terms.ambient += sample.factor * material.ambient * la;
        if !front {
            continue;
        }
        let n_dot_l = n.dot(sample.l);
        // A NaN n·l is skipped too: a point or spot light exactly at p has no direction l.
        if n_dot_l.is_nan() || n_dot_l <= 0.0 || !visible(j, &sample) {
            continue;
        }
        terms.diffuse += (sample.factor * n_dot_l) * material.diffuse * ld;
        if material.specular != Vec3::ZERO {
            let s = specular_factor(model, n, sample.l, v, n_dot_l, material.shininess);
            terms.specular += (sample.factor * s) * material.specular * ls;
        }
    }
    terms
}

/// Evaluates the formula at `point`: the one normative definition every CPU back end calls.
///
/// See [`shade_terms`] for `visible`.
#[inline]
pub fn shade(
    point: &SurfacePoint,
    material: &ShadingMaterial,
    lights: &[Light],
    model: SpecularModel,
    visible: &mut dyn FnMut(usize, &LightSample) -> bool,
) -> Color {
    shade_terms(point, material, lights, model, visible).total()
}
