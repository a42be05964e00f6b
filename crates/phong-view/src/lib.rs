//! `phong view`: an interactive viewer of phong scenes (eframe: winit + wgpu + egui).
//!
//! Orbit, pan and zoom the camera; edit every light (add, remove, change type, every
//! parameter of `MODEL.md`) and every material live; pick Phong or Blinn-Phong and the output
//! transform; show one term or one light alone; switch between the GPU image, the CPU raster
//! image and a progressive ray-traced image; save a screenshot or the edited scene (TOML);
//! the scene reloads when its file changes on disk. The frame time is on screen.
//!
//! A scripted run ([`ViewOptions::script`]) opens the window, renders, saves the screenshot
//! after the first complete frame and closes: what CI runs under Xvfb.
//!
//! Modules: [`app`] (the window), [`panels`] (the editors), [`worker`] (the render thread),
//! [`backend`] (the back ends), [`document`] (load, save, reload), [`orbit`], [`light_edit`],
//! [`set_light`] and [`script`] (the logic the UI drives, tested without a window).

pub mod app;
pub mod backend;
pub mod document;
pub mod gpu;
pub mod light_edit;
pub mod orbit;
pub mod panels;
pub mod script;
pub mod set_light;
pub mod widgets;
pub mod worker;

pub use backend::Backend;
pub use script::Script;
pub use set_light::{LightEdit, SetLightError};

use std::path::PathBuf;
use thiserror::Error;

/// The window's initial size, points (room for the panel beside an 800×600 image).
const WINDOW_SIZE: [f32; 2] = [1280.0, 760.0];

/// Which of eframe's renderers draws the window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum WindowRenderer {
    /// wgpu, falling back to OpenGL (glow) if wgpu cannot start.
    #[default]
    Auto,
    /// wgpu only.
    Wgpu,
    /// OpenGL (glow) only.
    Glow,
}

/// What `phong view` was asked to do.
#[derive(Clone, Debug, Default)]
pub struct ViewOptions {
    /// The scene (`.toml`) or model (`.obj`); `None`: the built-in demo.
    pub scene: Option<PathBuf>,
    /// The back end shown first.
    pub backend: Backend,
    /// Edits applied to the lights before the first frame.
    pub set_lights: Vec<LightEdit>,
    /// Save and close after the first complete frame (`None`: interactive).
    pub script: Option<Script>,
    /// The window's renderer.
    pub renderer: WindowRenderer,
}

/// Why the viewer could not run (or its scripted run failed).
#[derive(Debug, Error)]
pub enum ViewError {
    /// The scene did not load.
    #[error("{0}")]
    Scene(String),
    /// A `--set-light` edit was refused.
    #[error(transparent)]
    SetLight(#[from] SetLightError),
    /// The window or its graphics adapter could not be created.
    #[error("cannot open the viewer window: {0}")]
    Window(String),
    /// The scripted run failed (render or screenshot).
    #[error("{0}")]
    Script(String),
}

/// Opens the viewer and returns when its window closes.
pub fn run(options: ViewOptions) -> Result<(), ViewError> {
    let doc = document::Document::load(options.scene.as_deref()).map_err(ViewError::Scene)?;
    let mut scene = doc.scene.clone();
    for edit in &options.set_lights {
        edit.apply(&mut scene.lights)?;
    }
    let attempts: &[eframe::Renderer] = match options.renderer {
        WindowRenderer::Auto => &[eframe::Renderer::Wgpu, eframe::Renderer::Glow],
        WindowRenderer::Wgpu => &[eframe::Renderer::Wgpu],
        WindowRenderer::Glow => &[eframe::Renderer::Glow],
    };
    let mut failures = Vec::new();
    for &renderer in attempts {
        let outcome = script::Outcome::default();
        let native = eframe::NativeOptions {
            renderer,
            viewport: eframe::egui::ViewportBuilder::default()
                .with_inner_size(WINDOW_SIZE)
                .with_title(title(&doc)),
            ..eframe::NativeOptions::default()
        };
        let (doc, scene, backend) = (doc.clone(), scene.clone(), options.backend);
        let (run_script, run_outcome) = (options.script.clone(), outcome.clone());
        let result = eframe::run_native(
            "phong view",
            native,
            Box::new(move |cc| {
                Ok(Box::new(app::ViewerApp::new(
                    &cc.egui_ctx,
                    doc,
                    scene,
                    backend,
                    run_script,
                    run_outcome,
                )))
            }),
        );
        match result {
            Ok(()) => {
                let failed = outcome.lock().ok().and_then(|o| o.clone());
                return failed.map_or(Ok(()), |e| Err(ViewError::Script(e)));
            }
            // No event loop (no display): another renderer cannot help.
            Err(e @ eframe::Error::WinitEventLoop(_)) => {
                return Err(ViewError::Window(format!(
                    "{e} (is DISPLAY set? under CI run it with xvfb-run)"
                )))
            }
            Err(e) => {
                let name = renderer_name(renderer);
                eprintln!("phong view: the {name} renderer could not start: {e}");
                failures.push(format!("{name}: {e}"));
            }
        }
    }
    Err(ViewError::Window(failures.join("; ")))
}

/// `phong view — FILE`.
fn title(doc: &document::Document) -> String {
    match doc.path() {
        Some(p) => format!("phong view — {}", p.display()),
        None => "phong view — demo".into(),
    }
}

/// The renderer's name in messages.
fn renderer_name(r: eframe::Renderer) -> &'static str {
    match r {
        eframe::Renderer::Glow => "OpenGL (glow)",
        eframe::Renderer::Wgpu => "wgpu",
    }
}
