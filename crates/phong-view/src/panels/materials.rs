//! The material editor: every coefficient of every material (`ka kd ks α ke kr kt ior`); texture
//! maps are shown, not edited (they come from files).

use crate::widgets;
use eframe::egui::Ui;
use phong_model::Material;

/// Drag speed of the shininess exponent.
const SHININESS_SPEED: f64 = 0.5;
/// Drag speed of the index of refraction.
const IOR_SPEED: f64 = 0.005;
/// The range of the index of refraction the editor allows (vacuum to beyond diamond).
const IOR_RANGE: std::ops::RangeInclusive<f32> = 1.0..=4.0;
/// The largest shininess offered.
const MAX_SHININESS: f32 = 10_000.0;

/// Shows the editor; returns whether any material changed.
pub fn show(ui: &mut Ui, materials: &mut [Material]) -> bool {
    let mut changed = false;
    for (i, m) in materials.iter_mut().enumerate() {
        let title = format!("{} · {}", i + 1, m.name);
        widgets::section(ui, ("material", i), &title, false, |ui| {
            changed |= widgets::color(ui, "ambient (ka)", &mut m.ambient);
            changed |= widgets::color(ui, "diffuse (kd)", &mut m.diffuse);
            changed |= widgets::color(ui, "specular (ks)", &mut m.specular);
            changed |= widgets::number(
                ui,
                "shininess (α)",
                &mut m.shininess,
                0.0..=MAX_SHININESS,
                SHININESS_SPEED,
            );
            changed |= widgets::color(ui, "emission (ke)", &mut m.emission);
            changed |= widgets::color(ui, "reflect (kr)", &mut m.reflect);
            changed |= widgets::color(ui, "transmit (kt)", &mut m.transmit);
            changed |= widgets::number(ui, "ior", &mut m.ior, IOR_RANGE, IOR_SPEED);
            let maps: Vec<&str> = [
                (m.diffuse_map.is_some(), "diffuse_map"),
                (m.specular_map.is_some(), "specular_map"),
                (m.ambient_map.is_some(), "ambient_map"),
                (m.shininess_map.is_some(), "shininess_map"),
            ]
            .into_iter()
            .filter_map(|(on, name)| on.then_some(name))
            .collect();
            if !maps.is_empty() {
                ui.label(format!("textures: {}", maps.join(", ")));
            }
        });
    }
    changed
}
