//! The local illumination formula of MODEL.md ("The formula"), in `f64`.
//!
//! `I = ke + Σ_ambient ka⊙La + Σ_lights att·spot·(ka⊙La_j + V_j·(kd⊙Ld_j·max(0,n·l) + ks⊙Ls_j·S))`
//! with Phong `S = max(0, r·v)^α` or Blinn `S = max(0, n·h)^α`, and `S = 0` where `n·l ≤ 0`.

use super::scene::{Light, LocalLight, Material, Scene, Source, Spot};
use super::vec3::V3;

/// The geometry at a shaded point, as the tracer found it.
#[derive(Clone, Copy, Debug)]
pub struct Surface<'a> {
    /// The point.
    pub p: V3,
    /// The geometric normal as the shape defines it (sphere outward, plane as given).
    pub n: V3,
    /// Unit vector from p back along the incoming ray.
    pub v: V3,
    /// The surface's material.
    pub material: &'a Material,
    /// Whether back faces are shaded like front faces.
    pub two_sided: bool,
}

/// Where a light is seen from p: the unit direction to it and its distance (none = directional).
fn light_direction(p: V3, light: &LocalLight) -> (V3, Option<f64>) {
    match light.source {
        Source::Position(q) => {
            let to_light = q - p;
            let d = to_light.length();
            // A light exactly on the surface has no direction; it then lights nothing through
            // n·l, and its ambient term does not depend on l.
            (to_light.try_normalize().unwrap_or(V3::ZERO), Some(d))
        }
        Source::Direction(dir) => (-dir, None),
    }
}

/// `1 / (a + b·d + c·d²)`, times the range window `clamp(1 − (d/R)⁴, 0, 1)²` when R is given.
pub fn attenuation(light: &LocalLight, d: Option<f64>) -> f64 {
    let Some(d) = d else {
        return 1.0;
    };
    let [a, b, c] = light.attenuation;
    let base = 1.0 / (a + b * d + c * d * d);
    match light.range {
        None => base,
        Some(range) => {
            let window = (1.0 - (d / range).powi(4)).clamp(0.0, 1.0);
            base * window * window
        }
    }
}

/// The spot factor for a light seen along `l`: 0 outside the cone, `(cos γ)^exponent` inside,
/// times `smoothstep(cos cutoff, cos inner, cos γ)` when a soft edge is given.
pub fn spot_factor(spot: &Spot, l: V3) -> f64 {
    let cos_gamma = (-l).dot(spot.axis);
    if cos_gamma < spot.cos_cutoff {
        return 0.0;
    }
    // powf(0, 0) = 1 in Rust, which is MODEL.md's 0^0 = 1.
    let mut factor = cos_gamma.powf(spot.exponent);
    if let Some(cos_inner) = spot.cos_inner {
        factor *= smoothstep(spot.cos_cutoff, cos_inner, cos_gamma);
    }
    factor
}

/// GLSL's smoothstep: the cubic `t²(3 − 2t)` of `t = clamp((x − e0)/(e1 − e0), 0, 1)`.
pub fn smoothstep(e0: f64, e1: f64, x: f64) -> f64 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The specular factor S (before `ks ⊙ Ls`), for `n·l > 0`.
fn specular_factor(n: V3, l: V3, v: V3, shininess: f64, blinn: bool) -> f64 {
    let cosine = if blinn {
        let h = (l + v).try_normalize().unwrap_or(V3::ZERO);
        n.dot(h)
    } else {
        let r = n * (2.0 * n.dot(l)) - l;
        r.dot(v)
    };
    // The clamp comes before the power (MODEL.md), so an even α cannot light the wrong side.
    cosine.max(0.0).powf(shininess)
}

/// The local illumination I at a surface point.
///
/// `visible(origin_normal, l, distance)` answers the shadow query for one light (`true` = lit);
/// it is only asked where the light can contribute: `att·spot > 0` and `n·l > 0` on a front
/// face, with `origin_normal` the normal facing the viewer.
pub fn local(
    scene: &Scene,
    s: &Surface<'_>,
    mut visible: impl FnMut(V3, V3, Option<f64>) -> bool,
) -> V3 {
    let m = s.material;
    let mut n = s.n;
    let mut front = true;
    if n.dot(s.v) < 0.0 {
        if s.two_sided {
            n = -n;
        } else {
            // One-sided back face: emission and ambient terms only.
            front = false;
        }
    }
    let mut total = m.emission;
    for light in &scene.lights {
        let light = match light {
            Light::Ambient(la) => {
                total = total + m.ambient.hadamard(*la);
                continue;
            }
            Light::Local(light) => light,
        };
        let (l, d) = light_direction(s.p, light);
        let spot = light.spot.as_ref().map_or(1.0, |sp| spot_factor(sp, l));
        let weight = attenuation(light, d) * spot;
        if weight <= 0.0 {
            continue;
        }
        total = total + m.ambient.hadamard(light.ambient) * weight;
        let n_dot_l = n.dot(l);
        if !front || n_dot_l <= 0.0 {
            continue;
        }
        if scene.render.shadows && !visible(n, l, d) {
            continue;
        }
        let diffuse = m.diffuse.hadamard(light.diffuse) * n_dot_l;
        let spec = specular_factor(n, l, s.v, m.shininess, scene.render.blinn);
        let specular = m.specular.hadamard(light.specular) * spec;
        total = total + (diffuse + specular) * weight;
    }
    total
}
