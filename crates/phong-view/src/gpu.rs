//! The GPU image: `phong-gpu`'s renderer behind the same [`phong_model::Renderer`] trait as the
//! CPU back ends, opened once and given each edited scene with `set_scene`.
//!
//! Opening a device can fail (no adapter, no driver): the reason is kept and shown in the
//! window as "GPU back end unavailable: <reason>" instead of asking the driver again on every
//! edit.

use phong_gpu::{GpuError, GpuRenderer};
use phong_model::{Image, NoProgress, Renderer, Scene};
use std::sync::Arc;

/// The GPU back end as the render thread holds it.
#[derive(Default)]
pub struct Gpu {
    state: State,
}

/// Whether a device was opened.
#[derive(Default)]
enum State {
    /// Not tried yet.
    #[default]
    Untried,
    /// Open, with the scene it holds.
    Open(Arc<Scene>, Box<GpuRenderer>),
    /// Opening failed; the message says why.
    Unavailable(String),
}

impl Gpu {
    /// Renders `scene` into `target`, opening the device on first use and uploading the scene
    /// again when it changed.
    pub fn render(&mut self, scene: &Arc<Scene>, target: &mut Image) -> Result<(), String> {
        match &mut self.state {
            State::Unavailable(reason) => return Err(reason.clone()),
            State::Open(old, r) if !Arc::ptr_eq(old, scene) => {
                r.set_scene(scene.clone()).map_err(|e| e.to_string())?;
                *old = scene.clone();
            }
            State::Open(..) => {}
            State::Untried => {
                match GpuRenderer::new(scene.clone()) {
                    Ok(r) => self.state = State::Open(scene.clone(), Box::new(r)),
                    // No device: asking again on the next edit would not help.
                    Err(e @ (GpuError::NoAdapter(_) | GpuError::Device { .. })) => {
                        let reason = format!("GPU back end unavailable: {e}");
                        self.state = State::Unavailable(reason.clone());
                        return Err(reason);
                    }
                    // The scene (shadows, size…): a later edit may fix it, so try again then.
                    Err(e) => return Err(format!("GPU back end unavailable: {e}")),
                }
            }
        }
        match &mut self.state {
            State::Open(_, r) => r
                .render_into(target, &NoProgress)
                .map_err(|e| e.to_string()),
            State::Unavailable(reason) => Err(reason.clone()),
            State::Untried => Err("GPU back end unavailable: the device was not opened".into()),
        }
    }
}
