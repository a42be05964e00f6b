//! The traps of the model, named where they matter at the explained pixel (`phong check` names
//! the scene-wide ones):
//!
//! - a light behind the surface (`n·l ≤ 0`) whose `r·v` (or `n·h`) is positive: the `n·l` gate
//!   is what stops a false highlight there;
//! - a spot whose `exponent` fades the light to nothing before the cone's edge (the point is
//!   inside the cone yet gets less than 1/255 of the light);
//! - attenuation above 1 (a small constant term near the light: it blows up);
//! - a shininess below 1 with a specular colour: the "highlight" covers the whole lit side.

use super::text::{num, object_name};
use phong_model::{Light, Scene, SpecularModel};
use phong_trace::explain::{HitExplanation, PathStep};
use phong_trace::PixelExplanation;

/// Below this a contribution is invisible in 8-bit output.
const INVISIBLE: f32 = 1.0 / 255.0;
/// Attenuation factors above this are reported (the light is brighter than its colour here).
const ATT_WARN: f32 = 1.0 + 1e-3;
/// Shininess below this spreads the highlight over the whole lit side.
const BROAD_SHININESS: f32 = 1.0;

/// The warnings for every hit of sample 1's path (the one explained in full).
pub fn at_pixel(scene: &Scene, e: &PixelExplanation) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(first) = e.samples.first() {
        path(scene, &first.path, &mut out);
    }
    out
}

fn path(scene: &Scene, p: &PathStep, out: &mut Vec<String>) {
    let Some(h) = &p.hit else { return };
    hit(scene, h, p.depth, out);
    for b in [&h.reflection, &h.refraction].into_iter().flatten() {
        path(scene, &b.path, out);
    }
}

fn hit(scene: &Scene, h: &HitExplanation, depth: u32, out: &mut Vec<String>) {
    let at = if depth == 1 {
        format!("at {}", object_name(scene, h.object))
    } else {
        format!("at {} (bounce {})", object_name(scene, h.object), depth - 1)
    };
    let m = &h.material;
    let alpha = m.shininess;
    let has_specular = m.specular.max_element() > 0.0;
    let mut lit_specular = false;
    for l in h.lights.iter().filter(|l| l.kept) {
        let Some(sample) = l.sample else { continue };
        let Some(light) = scene.lights.get(l.index) else {
            continue;
        };
        let name = format!("light {} ({})", l.index + 1, l.kind);
        let reaches = sample.factor > 0.0;
        if reaches && h.front && l.n_dot_l <= 0.0 && has_specular && l.cos_specular > 0.0 {
            let (what, dot) = match scene.settings.specular {
                SpecularModel::Phong => ("Phong", "r·v"),
                SpecularModel::Blinn => ("Blinn", "n·h"),
            };
            let would = phong_model::light::pow0(l.cos_specular, alpha);
            out.push(format!(
                "{at}: {name} is behind the surface (n·l = {}): no diffuse, and the n·l gate \
                 stops a false {what} highlight ({dot} = {} would have given S = {}^{alpha} = {})",
                num(l.n_dot_l),
                num(l.cos_specular),
                num(l.cos_specular),
                num(would)
            ));
        }
        if let Light::Spot(spot) = light {
            let exponent = spot.cone.exponent;
            if exponent > 0.0 && l.spot > 0.0 && l.spot < INVISIBLE {
                let edge = phong_model::light::pow0(spot.cone.cos_cutoff.max(0.0), exponent);
                out.push(format!(
                    "{at}: {name}: the point is inside the cone, but exponent {exponent} leaves a \
                     spot factor of {} here (below 1/255; {} at the cutoff), so the cone's edge \
                     is invisible; lower the exponent or narrow `cutoff` to where the light \
                     shows",
                    num(l.spot),
                    num(edge)
                ));
            }
        }
        if reaches && l.attenuation > ATT_WARN {
            let coefficients = match light {
                Light::Point(p) => p.attenuation.coefficients,
                Light::Spot(s) => s.attenuation.coefficients,
                _ => [1.0, 0.0, 0.0],
            };
            out.push(format!(
                "{at}: {name}: att = {} at d = {} (attenuation {coefficients:?}): more than 1, \
                 so the light is brighter here than its colour; with a small constant term \
                 1/(a + b·d + c·d²) blows up near the light; raise a (e.g. to 1)",
                num(l.attenuation),
                num(sample.distance)
            ));
        }
        if l.terms.specular.max_element() > 0.0 {
            lit_specular = true;
        }
    }
    if has_specular && alpha < BROAD_SHININESS && lit_specular {
        out.push(format!(
            "{at}: shininess {alpha} makes S = max(0, r·v)^{alpha} close to 1 wherever n·l > 0 \
             (exactly 1 for 0, as 0^0 = 1): the highlight covers the whole lit side; use a \
             shininess of 1 or more (typical: 8 to 128)"
        ));
    }
}
