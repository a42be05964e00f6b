//! The light editor: every light of the scene with every parameter `MODEL.md` gives its type,
//! its type menu, "remove", and "add" for each type.

use crate::light_edit::{change_kind, new_light, LightKind, KINDS};
use crate::widgets;
use eframe::egui::{self, Ui};
use phong_model::{Attenuation, Light, SpotCone};

/// Drag speed of attenuation coefficients.
const ATTENUATION_SPEED: f64 = 0.001;
/// Drag speed of angles (degrees) and exponents.
const ANGLE_SPEED: f64 = 0.2;
/// The widest spot cutoff, degrees (`MODEL.md`: in (0, 90]).
const MAX_CUTOFF_DEGREES: f32 = 90.0;
/// The narrowest spot cone, degrees (a cutoff of 0 would light nothing).
const MIN_CUTOFF_DEGREES: f32 = 0.1;
/// The smallest range a light may have.
const MIN_RANGE: f32 = 1e-3;

/// Shows the editor; returns whether any light changed.
pub fn show(ui: &mut Ui, lights: &mut Vec<Light>) -> bool {
    let mut changed = false;
    let mut remove = None;
    for (i, light) in lights.iter_mut().enumerate() {
        let title = format!("Light {} ({})", i + 1, light.type_name());
        widgets::section(ui, ("light", i), &title, false, |ui| {
            ui.horizontal(|ui| {
                let mut kind = LightKind::of(light);
                egui::ComboBox::from_id_salt(("light type", i))
                    .selected_text(kind.name())
                    .show_ui(ui, |ui| {
                        for k in KINDS {
                            ui.selectable_value(&mut kind, k, k.name());
                        }
                    });
                if kind != LightKind::of(light) {
                    *light = change_kind(light, kind);
                    changed = true;
                }
                if ui.button("Remove").clicked() {
                    remove = Some(i);
                }
            });
            changed |= parameters(ui, light);
        });
    }
    if let Some(i) = remove {
        lights.remove(i);
        changed = true;
    }
    ui.horizontal(|ui| {
        ui.label("Add:");
        for k in KINDS {
            if ui.button(k.name()).clicked() {
                lights.push(new_light(k));
                changed = true;
            }
        }
    });
    changed
}

/// Every parameter of one light.
fn parameters(ui: &mut Ui, light: &mut Light) -> bool {
    let mut c = false;
    match light {
        Light::Ambient(a) => c |= widgets::color(ui, "color (La)", &mut a.color),
        Light::Point(p) => {
            c |= widgets::vec3(ui, "position", &mut p.position);
            c |= widgets::color(ui, "diffuse (Ld)", &mut p.diffuse);
            c |= widgets::color(ui, "specular (Ls)", &mut p.specular);
            c |= widgets::color(ui, "ambient (La_j)", &mut p.ambient);
            c |= attenuation(ui, &mut p.attenuation);
        }
        Light::Directional(d) => {
            c |= widgets::direction(ui, "direction", &mut d.direction);
            c |= widgets::color(ui, "diffuse (Ld)", &mut d.diffuse);
            c |= widgets::color(ui, "specular (Ls)", &mut d.specular);
            c |= widgets::color(ui, "ambient (La_j)", &mut d.ambient);
        }
        Light::Spot(s) => {
            c |= widgets::vec3(ui, "position", &mut s.position);
            c |= widgets::direction(ui, "direction", &mut s.direction);
            c |= widgets::color(ui, "diffuse (Ld)", &mut s.diffuse);
            c |= widgets::color(ui, "specular (Ls)", &mut s.specular);
            c |= widgets::color(ui, "ambient (La_j)", &mut s.ambient);
            c |= attenuation(ui, &mut s.attenuation);
            c |= cone(ui, &mut s.cone);
        }
    }
    c
}

/// `[a, b, c]` (kept ≥ 0 and not all zero) and the optional range.
fn attenuation(ui: &mut Ui, att: &mut Attenuation) -> bool {
    let mut changed = false;
    let before = att.coefficients;
    ui.horizontal(|ui| {
        ui.label("attenuation a b c");
        for k in &mut att.coefficients {
            changed |= ui
                .add(
                    egui::DragValue::new(k)
                        .speed(ATTENUATION_SPEED)
                        .range(0.0..=f32::MAX),
                )
                .changed();
        }
    });
    if att.coefficients.iter().all(|&k| k == 0.0) {
        // All zero is refused by the loader (att would be infinite): keep the last valid one.
        att.coefficients = before;
    }
    ui.horizontal(|ui| {
        let mut has_range = att.range.is_some();
        if ui.checkbox(&mut has_range, "range").changed() {
            att.range = has_range.then_some(att.range.unwrap_or(10.0));
            changed = true;
        }
        if let Some(r) = &mut att.range {
            changed |= ui
                .add(
                    egui::DragValue::new(r)
                        .speed(ANGLE_SPEED)
                        .range(MIN_RANGE..=f32::MAX),
                )
                .changed();
        }
    });
    changed
}

/// Cutoff and inner angles (degrees in the editor, cosines in the model) and the exponent.
fn cone(ui: &mut Ui, cone: &mut SpotCone) -> bool {
    let mut changed = false;
    let mut cutoff = cone.cos_cutoff.clamp(-1.0, 1.0).acos().to_degrees();
    if widgets::number(
        ui,
        "cutoff°",
        &mut cutoff,
        MIN_CUTOFF_DEGREES..=MAX_CUTOFF_DEGREES,
        ANGLE_SPEED,
    ) {
        cone.cos_cutoff = cutoff.to_radians().cos();
        changed = true;
    }
    ui.horizontal(|ui| {
        let mut soft = cone.cos_inner.is_some();
        if ui.checkbox(&mut soft, "inner°").changed() {
            cone.cos_inner = soft.then(|| (cutoff * 0.8).to_radians().cos());
            changed = true;
        }
        if let Some(cos_inner) = &mut cone.cos_inner {
            let mut inner = cos_inner.clamp(-1.0, 1.0).acos().to_degrees();
            // `inner` must stay below `cutoff` (the loader's rule).
            let max = (cutoff - MIN_CUTOFF_DEGREES).max(0.0);
            let drag = egui::DragValue::new(&mut inner)
                .speed(ANGLE_SPEED)
                .range(0.0..=max);
            if ui.add(drag).changed() {
                *cos_inner = inner.to_radians().cos();
                changed = true;
            }
        }
    });
    changed |= widgets::number(
        ui,
        "exponent",
        &mut cone.exponent,
        0.0..=f32::MAX,
        ANGLE_SPEED,
    );
    changed
}
