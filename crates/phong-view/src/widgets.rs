//! Small editors the panels share: a labelled `[x, y, z]` of drag values, a linear HDR colour
//! (a swatch for picking plus three drag values, since colours may exceed 1), one number.

use eframe::egui::{self, DragValue, Ui};
use phong_model::Vec3;

/// Drag speed of positions and directions (world units per pixel).
const POSITION_SPEED: f64 = 0.02;
/// Drag speed of colour channels and coefficients.
const COLOR_SPEED: f64 = 0.005;
/// The most a colour channel may be dragged to (HDR lights are allowed, within reason).
const MAX_COLOR: f32 = 1000.0;

/// `label x y z`; returns whether it changed.
pub fn vec3(ui: &mut Ui, label: &str, v: &mut Vec3) -> bool {
    ui.horizontal(|ui| {
        ui.label(label);
        let mut changed = false;
        for c in [&mut v.x, &mut v.y, &mut v.z] {
            changed |= ui.add(DragValue::new(c).speed(POSITION_SPEED)).changed();
        }
        changed
    })
    .inner
}

/// `label [swatch] r g b` for a linear colour ≥ 0; returns whether it changed.
pub fn color(ui: &mut Ui, label: &str, c: &mut Vec3) -> bool {
    ui.horizontal(|ui| {
        ui.label(label);
        let mut changed = false;
        // The swatch edits the colour clamped to [0, 1] (what a picker can show); a pick writes
        // it back, a channel above 1 is only changed through the drag values.
        let mut rgb = c.clamp(Vec3::ZERO, Vec3::ONE).to_array();
        if ui.color_edit_button_rgb(&mut rgb).changed() {
            *c = Vec3::from_array(rgb);
            changed = true;
        }
        for ch in [&mut c.x, &mut c.y, &mut c.z] {
            changed |= ui
                .add(DragValue::new(ch).speed(COLOR_SPEED).range(0.0..=MAX_COLOR))
                .changed();
        }
        changed
    })
    .inner
}

/// `label value` for one number in `range`; returns whether it changed.
pub fn number(
    ui: &mut Ui,
    label: &str,
    x: &mut f32,
    range: std::ops::RangeInclusive<f32>,
    speed: f64,
) -> bool {
    ui.horizontal(|ui| {
        ui.label(label);
        ui.add(DragValue::new(x).speed(speed).range(range))
            .changed()
    })
    .inner
}

/// A direction: edited as a vector, kept unit length (a zero vector is refused).
pub fn direction(ui: &mut Ui, label: &str, d: &mut Vec3) -> bool {
    let mut v = *d;
    if vec3(ui, label, &mut v) {
        if let Some(n) = v.try_normalize() {
            *d = n;
            return true;
        }
    }
    false
}

/// A collapsible section whose id is `id` (so titles may repeat).
pub fn section<R>(
    ui: &mut Ui,
    id: impl std::hash::Hash + std::fmt::Debug,
    title: &str,
    open: bool,
    body: impl FnOnce(&mut Ui) -> R,
) -> Option<R> {
    egui::CollapsingHeader::new(title)
        .id_salt(id)
        .default_open(open)
        .show(ui, body)
        .body_returned
}
