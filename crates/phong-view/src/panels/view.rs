//! The view panel: the back-end switch (GPU / CPU raster / ray traced), the shading mode
//! (Phong or Blinn-Phong), the output transform, which terms and lights the image keeps, the
//! render settings, and the file actions (screenshot, save scene, reload).

use crate::backend::{Backend, BACKENDS};
use crate::widgets;
use eframe::egui::{self, Ui};
use phong_model::{OutputTransform, Scene, SpecularModel, TermMask};

/// What the user asked for besides editing the scene.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Actions {
    /// The scene changed (re-render).
    pub changed: bool,
    /// Save the rendered image to the screenshot path.
    pub screenshot: bool,
    /// Save the whole window to the screenshot path (with `.window` before the extension).
    pub window_screenshot: bool,
    /// Save the edited scene to the save path.
    pub save: bool,
    /// Reload the scene file now.
    pub reload: bool,
}

/// The panel's own state.
#[derive(Clone, Debug)]
pub struct ViewPanel {
    /// The chosen back end.
    pub backend: Backend,
    /// Where screenshots go.
    pub screenshot_path: String,
    /// Where "save scene" writes.
    pub save_path: String,
}

/// Passes the panel offers as one click: label and mask.
fn presets(lights: usize) -> Vec<(String, TermMask)> {
    let only = |f: fn(&mut TermMask)| {
        let mut m = TermMask::NONE;
        f(&mut m);
        m
    };
    let mut v = vec![
        ("all".to_owned(), TermMask::ALL),
        ("ambient".to_owned(), only(|m| m.ambient = true)),
        ("diffuse".to_owned(), only(|m| m.diffuse = true)),
        ("specular".to_owned(), only(|m| m.specular = true)),
        ("emission".to_owned(), only(|m| m.emission = true)),
    ];
    for j in 0..lights {
        v.push((format!("light {}", j + 1), TermMask::light_only(j)));
    }
    v
}

impl ViewPanel {
    /// Shows the panel; `gpu_error` is why the GPU image is missing, if it is.
    pub fn show(&mut self, ui: &mut Ui, scene: &mut Scene, gpu_error: Option<&str>) -> Actions {
        let mut a = Actions::default();
        ui.horizontal(|ui| {
            for b in BACKENDS {
                a.changed |= ui
                    .selectable_value(&mut self.backend, b, b.label())
                    .changed();
            }
        });
        if let (Backend::Gpu, Some(e)) = (self.backend, gpu_error) {
            ui.colored_label(egui::Color32::LIGHT_RED, e);
        }
        let s = &mut scene.settings;
        ui.horizontal(|ui| {
            ui.label("specular");
            a.changed |= ui
                .radio_value(&mut s.specular, SpecularModel::Phong, "Phong")
                .changed();
            a.changed |= ui
                .radio_value(&mut s.specular, SpecularModel::Blinn, "Blinn-Phong")
                .changed();
        });
        ui.horizontal(|ui| {
            ui.label("output");
            a.changed |= ui
                .radio_value(&mut s.output, OutputTransform::Srgb, "sRGB")
                .changed();
            a.changed |= ui
                .radio_value(&mut s.output, OutputTransform::Linear, "linear")
                .changed();
        });
        a.changed |= terms(ui, &mut s.terms, scene.lights.len());
        let s = &mut scene.settings;
        widgets::section(ui, "render settings", "Render settings", false, |ui| {
            let mut shadows = s.shadows.unwrap_or(true);
            if ui.checkbox(&mut shadows, "shadows").changed() {
                s.shadows = Some(shadows);
                a.changed = true;
            }
            ui.horizontal(|ui| {
                ui.label("max depth");
                a.changed |= ui
                    .add(egui::DragValue::new(&mut s.max_depth).range(1..=16))
                    .changed();
            });
            ui.horizontal(|ui| {
                ui.label("size");
                a.changed |= ui
                    .add(egui::DragValue::new(&mut s.width).range(16..=4096))
                    .changed();
                a.changed |= ui
                    .add(egui::DragValue::new(&mut s.height).range(16..=4096))
                    .changed();
            });
            a.changed |= widgets::color(ui, "background", &mut s.background);
            let mut fov = scene.camera.fov.to_degrees();
            if widgets::number(ui, "fov°", &mut fov, 1.0..=170.0, 0.2) {
                scene.camera.fov = fov.to_radians();
                a.changed = true;
            }
        });
        ui.separator();
        ui.horizontal(|ui| {
            ui.text_edit_singleline(&mut self.screenshot_path);
            a.screenshot = ui.button("Screenshot").clicked();
            a.window_screenshot = ui.button("Window").clicked();
        });
        ui.horizontal(|ui| {
            ui.text_edit_singleline(&mut self.save_path);
            a.save = ui.button("Save scene").clicked();
            a.reload = ui.button("Reload").clicked();
        });
        a
    }
}

/// The term checkboxes, the one-light menu and the one-click passes.
fn terms(ui: &mut Ui, mask: &mut TermMask, lights: usize) -> bool {
    let before = *mask;
    ui.horizontal_wrapped(|ui| {
        ui.label("show");
        for (label, mask_value) in presets(lights) {
            if ui.selectable_label(*mask == mask_value, label).clicked() {
                *mask = mask_value;
            }
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut mask.emission, "emission");
        ui.checkbox(&mut mask.ambient, "ambient");
        ui.checkbox(&mut mask.diffuse, "diffuse");
        ui.checkbox(&mut mask.specular, "specular");
        ui.checkbox(&mut mask.reflection, "reflection");
        ui.checkbox(&mut mask.transmission, "transmission");
    });
    let shown = mask
        .light
        .map_or_else(|| "every light".to_owned(), |j| format!("light {}", j + 1));
    egui::ComboBox::from_id_salt("one light")
        .selected_text(shown)
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut mask.light, None, "every light");
            for j in 0..lights {
                ui.selectable_value(&mut mask.light, Some(j), format!("light {}", j + 1));
            }
        });
    if mask.light.is_some_and(|j| j >= lights) {
        mask.light = None;
    }
    *mask != before
}
