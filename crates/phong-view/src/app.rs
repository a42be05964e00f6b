//! The window: the panels on the left, the image filling the rest (drag to orbit, right- or
//! middle-drag to pan, scroll to zoom), the status line with the frame time; and the glue that
//! sends edits to the render thread, shows its frames, reloads the file and runs the script.

use crate::backend::Backend;
use crate::document::Document;
use crate::orbit;
use crate::panels::{lights, materials, view::ViewPanel};
use crate::script::{self, Outcome, Script, Stage};
use crate::worker::{Frame, Job, Report, Worker};
use eframe::egui::{self, ColorImage, PointerButton, Sense, TextureHandle, TextureOptions};
use phong_model::Scene;
use std::path::{Path, PathBuf};
use std::sync::{mpsc, Arc};

/// The width of the side panel, points.
const PANEL_WIDTH: f32 = 380.0;

/// A window screenshot that arrived, with the file it goes to.
type WindowShot = (PathBuf, Arc<ColorImage>);

/// Asks egui for the whole window; it arrives in a later frame through `tx`.
fn request_window_shot(tx: &mpsc::Sender<WindowShot>, ctx: &egui::Context, path: PathBuf) {
    let tx = tx.clone();
    let wake = ctx.clone();
    ctx.request_screenshot(move |image| {
        let _ = tx.send((path, image));
        wake.request_repaint();
    });
}

/// The viewer's state.
pub struct ViewerApp {
    doc: Document,
    scene: Scene,
    generation: u64,
    worker: Worker,
    panel: ViewPanel,
    texture: Option<TextureHandle>,
    /// The frame on screen (kept for screenshots; its image goes back to the worker when the
    /// next one arrives).
    shown: Option<Frame>,
    gpu_error: Option<String>,
    status: Option<String>,
    frame_ms: f32,
    script: Option<(Script, Stage)>,
    outcome: Outcome,
    window_shots: (mpsc::Sender<WindowShot>, mpsc::Receiver<WindowShot>),
}

impl ViewerApp {
    /// The viewer of `doc` (its scene possibly already edited by `--set-light`), showing
    /// `backend`, running `script` if given and recording failures in `outcome`.
    pub fn new(
        ctx: &egui::Context,
        doc: Document,
        scene: Scene,
        backend: Backend,
        script: Option<Script>,
        outcome: Outcome,
    ) -> ViewerApp {
        let wake_ctx = ctx.clone();
        let worker = Worker::start(move || wake_ctx.request_repaint());
        let panel = ViewPanel {
            backend,
            screenshot_path: "screenshot.png".into(),
            save_path: doc.default_save_path().display().to_string(),
        };
        let mut app = ViewerApp {
            doc,
            scene,
            generation: 0,
            worker,
            panel,
            texture: None,
            shown: None,
            gpu_error: None,
            status: None,
            frame_ms: 0.0,
            script: script.map(|s| (s, Stage::Rendering)),
            outcome,
            window_shots: mpsc::channel(),
        };
        app.submit();
        app
    }

    /// Sends the edited scene to the render thread.
    fn submit(&mut self) {
        self.generation += 1;
        self.worker.submit(Job {
            scene: Arc::new(self.scene.clone()),
            backend: self.panel.backend,
            generation: self.generation,
            progressive: self.script.is_none(),
        });
    }

    /// Takes the render thread's reports: shows frames newer than the one on screen.
    fn receive(&mut self, ctx: &egui::Context) {
        while let Some(report) = self.worker.poll() {
            match report {
                Report::Frame(frame) => {
                    if frame.backend == Backend::Gpu {
                        self.gpu_error = None;
                    }
                    if self
                        .shown
                        .as_ref()
                        .is_some_and(|s| s.generation > frame.generation)
                    {
                        self.worker.recycle(frame.image);
                        continue;
                    }
                    let rgb = frame.image.to_rgb8(self.scene.settings.output);
                    let size = [frame.image.width as usize, frame.image.height as usize];
                    let color = ColorImage::from_rgb(size, &rgb);
                    match &mut self.texture {
                        Some(t) => t.set(color, TextureOptions::LINEAR),
                        None => {
                            self.texture =
                                Some(ctx.load_texture("render", color, TextureOptions::LINEAR));
                        }
                    }
                    if let Some(old) = self.shown.replace(frame) {
                        self.worker.recycle(old.image);
                    }
                    self.status = None;
                }
                Report::Failed {
                    generation,
                    backend,
                    message,
                } => {
                    if backend == Backend::Gpu {
                        self.gpu_error = Some(message.clone());
                    }
                    if generation == self.generation {
                        self.status = Some(format!("{}: {message}", backend.label()));
                        if self.script.is_some() {
                            script::fail(&self.outcome, format!("{}: {message}", backend.name()));
                            self.script = None;
                            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                        }
                    }
                }
            }
        }
    }

    /// Reloads the scene file if it changed (on a parse error, shows it and keeps the scene).
    fn reload(&mut self, force: bool) {
        if !(self.doc.changed_on_disk() || force) {
            return;
        }
        let Some(path) = self.doc.path().map(Path::to_path_buf) else {
            return;
        };
        match Document::load(Some(&path)) {
            Ok(doc) => {
                let terms = self.scene.settings.terms;
                self.scene = doc.scene.clone();
                self.scene.settings.terms = terms;
                if terms.light.is_some_and(|j| j >= self.scene.lights.len()) {
                    self.scene.settings.terms.light = None;
                }
                self.doc = doc;
                self.status = Some(format!("reloaded {}", path.display()));
                self.submit();
            }
            Err(e) => self.status = Some(format!("reload failed, keeping the old scene: {e}")),
        }
    }

    /// Saves the image on screen to `path`.
    fn save_screenshot(&self, path: &Path) -> Result<(), String> {
        let frame = self
            .shown
            .as_ref()
            .ok_or("no image has been rendered yet")?;
        script::save_png(path, &frame.image, self.scene.settings.output)
    }

    /// Writes window screenshots that have arrived; returns whether one was written.
    fn write_window_shots(&mut self) -> bool {
        let mut wrote = false;
        while let Ok((path, shot)) = self.window_shots.1.try_recv() {
            let image = script::window_image(&shot);
            match script::save_png(&path, &image, phong_model::OutputTransform::Linear) {
                Ok(()) => self.status = Some(format!("saved {}", path.display())),
                Err(e) => {
                    script::fail(&self.outcome, e.clone());
                    self.status = Some(e);
                }
            }
            wrote = true;
        }
        wrote
    }

    /// Advances the scripted run.
    fn run_script(&mut self, ctx: &egui::Context) {
        let wrote = self.write_window_shots();
        let Some((script, stage)) = &mut self.script else {
            return;
        };
        let complete = self
            .shown
            .as_ref()
            .is_some_and(|f| f.last && f.generation == self.generation);
        let mut errors = Vec::new();
        match stage {
            Stage::Rendering if complete => {
                if let Some(path) = &script.screenshot {
                    let frame = self.shown.as_ref();
                    let result = frame.map_or(Err("no frame".to_owned()), |f| {
                        script::save_png(path, &f.image, self.scene.settings.output)
                    });
                    errors.extend(result.err());
                }
                *stage = match script.window_screenshot.clone() {
                    Some(path) => {
                        request_window_shot(&self.window_shots.0, ctx, path);
                        Stage::Capturing(0)
                    }
                    None => Stage::Done,
                };
            }
            Stage::Capturing(_) if wrote => *stage = Stage::Done,
            _ => errors.extend(stage.tick().err()),
        }
        for e in errors {
            script::fail(&self.outcome, e);
        }
        if matches!(stage, Stage::Done) {
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        } else {
            ctx.request_repaint();
        }
    }

    /// The status line: frame time, the back end's time, samples, messages.
    fn status_line(&self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("frame {:.1} ms", self.frame_ms));
            if let Some(f) = &self.shown {
                ui.label(format!(
                    "· {} {:.1} ms · {}×{} · {} spp{}",
                    f.backend.label(),
                    f.render_ms,
                    f.image.width,
                    f.image.height,
                    f.samples,
                    if f.last { "" } else { " (refining…)" }
                ));
            }
            if let Some(s) = &self.status {
                ui.label(format!("· {s}"));
            }
        });
    }

    /// The image, fitted to the panel, and the camera controls on it.
    fn image(&mut self, ui: &mut egui::Ui) -> bool {
        let Some(texture) = &self.texture else {
            ui.centered_and_justified(|ui| ui.label("rendering…"));
            return false;
        };
        let avail = ui.available_size();
        let [w, h] = texture.size().map(|x| x as f32);
        let scale = (avail.x / w).min(avail.y / h).max(f32::MIN_POSITIVE);
        let size = egui::vec2(w * scale, h * scale);
        let response = ui
            .centered_and_justified(|ui| {
                ui.add(
                    egui::Image::new((texture.id(), size))
                        .fit_to_exact_size(size)
                        .sense(Sense::click_and_drag()),
                )
            })
            .inner;
        let delta = response.drag_delta();
        let cam = &mut self.scene.camera;
        let mut changed = false;
        if delta != egui::Vec2::ZERO {
            if response.dragged_by(PointerButton::Primary) {
                orbit::orbit(
                    cam,
                    delta.x * orbit::ORBIT_RADIANS_PER_PIXEL,
                    delta.y * orbit::ORBIT_RADIANS_PER_PIXEL,
                );
                changed = true;
            } else if response.dragged_by(PointerButton::Secondary)
                || response.dragged_by(PointerButton::Middle)
            {
                orbit::pan(cam, delta.x, delta.y, size.y);
                changed = true;
            }
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                orbit::zoom(cam, scroll);
                changed = true;
            }
        }
        changed
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.frame_ms = ctx.input(|i| i.stable_dt) * 1e3;
        self.receive(&ctx);
        self.reload(false);
        let mut changed = false;
        egui::Panel::left("controls")
            .default_size(PANEL_WIDTH)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    let actions = self
                        .panel
                        .show(ui, &mut self.scene, self.gpu_error.as_deref());
                    changed |= actions.changed;
                    if actions.screenshot {
                        let path = PathBuf::from(&self.panel.screenshot_path);
                        self.status = Some(match self.save_screenshot(&path) {
                            Ok(()) => format!("saved {}", path.display()),
                            Err(e) => e,
                        });
                    }
                    if actions.window_screenshot {
                        let path = PathBuf::from(&self.panel.screenshot_path);
                        let path = path.with_extension("window.png");
                        request_window_shot(&self.window_shots.0, &ctx, path);
                    }
                    if actions.save {
                        let path = PathBuf::from(&self.panel.save_path);
                        self.status = Some(match self.doc.save(&path, &self.scene) {
                            Ok(()) => format!("saved {}", path.display()),
                            Err(e) => format!("save failed: {e}"),
                        });
                    }
                    if actions.reload {
                        self.reload(true);
                    }
                    ui.heading("Lights");
                    changed |= lights::show(ui, &mut self.scene.lights);
                    ui.heading("Materials");
                    changed |= materials::show(ui, &mut self.scene.materials);
                });
            });
        egui::Panel::bottom("status").show(ui, |ui| self.status_line(ui));
        egui::CentralPanel::default_margins().show(ui, |ui| changed |= self.image(ui));
        if changed {
            self.submit();
        }
        if self.script.is_some() {
            self.run_script(&ctx);
        } else {
            self.write_window_shots();
            // Keep polling the scene file's time while idle.
            ctx.request_repaint_after(crate::document::POLL_INTERVAL);
        }
    }
}
