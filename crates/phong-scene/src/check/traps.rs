//! Warnings that teach: the traps of the Phong model, named where a scene falls into them.
//!
//! - A shininess below 1 with a specular colour: `S = max(0, r·v)^α` is close to 1 (exactly 1
//!   for α = 0, as `0^0 = 1`) wherever `n·l > 0`, so the "highlight" is the whole lit side.
//! - A spot whose `exponent` makes `(cos γ)^exponent` fall below 1/255 before the cutoff: the
//!   cone's edge is invisible and the spot looks narrower than its `cutoff`.
//! - A light on the far side of a plane from the camera: the side the camera sees gets no
//!   diffuse or specular from it; the `n·l` gate is what keeps `r·v` (which can still be
//!   positive there) from painting a false highlight.
//!
//! (Attenuation that blows up near a surface is `exploding_attenuation` in the parent module.)

use super::Places;
use crate::errors::Warning;
use crate::locate::{keys, path_in};
use phong_model::{Light, Object, Scene};

/// Below this a spot factor is invisible in 8-bit output.
const INVISIBLE: f32 = 1.0 / 255.0;
/// Shininess below this spreads the highlight over the whole lit side.
const BROAD_SHININESS: f32 = 1.0;
/// Half strength, for the spot's half-angle in messages.
const HALF: f32 = 0.5;

/// Every trap of `scene`, appended to `out`.
pub(super) fn check(scene: &Scene, places: &Places<'_>, out: &mut Vec<Warning>) {
    broad_highlights(scene, places, out);
    invisible_spot_edges(scene, places, out);
    lights_behind_planes(scene, places, out);
}

/// A material with a specular colour and a shininess below 1.
fn broad_highlights(scene: &Scene, places: &Places<'_>, out: &mut Vec<Warning>) {
    for m in &scene.materials {
        if m.specular.max_element() <= 0.0 || m.shininess >= BROAD_SHININESS {
            continue;
        }
        let in_file = places
            .source
            .is_some_and(|s| s.table_order("material").contains(&m.name));
        let location = if in_file {
            places.at(&keys(&["material", &m.name, "shininess"]))
        } else {
            format!("{}: material `{}`", places.name, m.name)
        };
        let alpha = m.shininess;
        out.push(Warning::new(
            location,
            format!(
                "shininess {alpha} makes S = max(0, r·v)^{alpha} close to 1 wherever n·l > 0 \
                 (exactly 1 for 0, as 0^0 = 1), so the highlight covers the whole lit side in \
                 the specular colour; use a shininess of 1 or more (typical: 8 to 128)"
            ),
        ));
    }
}

/// A spot whose exponent fades it out before its cutoff.
fn invisible_spot_edges(scene: &Scene, places: &Places<'_>, out: &mut Vec<Warning>) {
    for (j, light) in scene.lights.iter().enumerate() {
        let Light::Spot(spot) = light else { continue };
        let (cos_cutoff, e) = (spot.cone.cos_cutoff, spot.cone.exponent);
        if e <= 0.0 {
            continue;
        }
        let edge = cos_cutoff.max(0.0).powf(e);
        if edge >= INVISIBLE {
            continue;
        }
        // (cos γ)^e = f  ⇔  γ = acos(f^(1/e)).
        let angle_at = |f: f32| f.powf(1.0 / e).acos().to_degrees();
        let cutoff = cos_cutoff.acos().to_degrees();
        out.push(Warning::new(
            places.at(&path_in("light", j, "exponent")),
            format!(
                "exponent {e} makes the spot factor at the cutoff cos({cutoff:.1}°)^{e} = \
                 {edge:.2e}, below 1/255, so the cone's edge is invisible: the light is at half \
                 strength {:.1}° off the axis and gone by {:.1}°; lower the exponent, or set \
                 cutoff to about {:.1}° (and `inner` for a soft edge)",
                angle_at(HALF),
                angle_at(INVISIBLE),
                angle_at(INVISIBLE)
            ),
        ));
    }
}

/// A point, spot or directional light on the other side of a plane from the camera.
fn lights_behind_planes(scene: &Scene, places: &Places<'_>, out: &mut Vec<Warning>) {
    let eye = scene.camera.eye;
    for (k, o) in scene.objects.iter().enumerate() {
        let Object::Plane(plane) = o else { continue };
        let n = plane.normal.normalize_or_zero();
        let eye_side = (eye - plane.point).dot(n);
        for (j, light) in scene.lights.iter().enumerate() {
            let (ld, ls, _) = light.colors();
            if ld.max_element() <= 0.0 && ls.max_element() <= 0.0 {
                continue;
            }
            let light_side = match light {
                Light::Ambient(_) => continue,
                Light::Directional(d) => -d.direction.dot(n),
                Light::Point(p) => (p.position - plane.point).dot(n),
                Light::Spot(s) => (s.position - plane.point).dot(n),
            };
            if eye_side * light_side >= 0.0 {
                continue;
            }
            out.push(Warning::new(
                places.at(&path_in("light", j, light_key(light))),
                format!(
                    "the {} light is on the far side of the plane [[object]] #{} from the \
                     camera, so the side the camera sees gets no diffuse or specular from it \
                     (n·l < 0 there); the n·l gate is also what stops a false highlight where \
                     r·v > 0; move the light to the camera's side if it should light the plane",
                    light.type_name(),
                    k + 1
                ),
            ));
        }
    }
}

/// The key that places a light: its position, or a directional light's direction.
fn light_key(light: &Light) -> &'static str {
    match light {
        Light::Directional(_) => "direction",
        _ => "position",
    }
}
