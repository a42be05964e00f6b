//! The [`Renderer`] trait every back end implements, so the CLI, the cross-back-end tests and a
//! viewer drive all of them through one loop; and the [`Progress`] sink they report to.

use crate::{Image, LimitError};
use thiserror::Error;

/// Why a render failed.
#[derive(Debug, Error)]
pub enum RenderError {
    /// The work would exceed a [`crate::Limits`] (resolution, samples, memory).
    #[error(transparent)]
    Limit(#[from] LimitError),
    /// The scene uses something this back end cannot draw.
    #[error("the {backend} back end does not support {what}")]
    Unsupported {
        /// The back end's name.
        backend: &'static str,
        /// What it lacks.
        what: String,
    },
    /// The scene is inconsistent (a bug in its loader, or a hand-built scene).
    #[error("invalid scene: {0}")]
    InvalidScene(String),
}

/// Counters a back end keeps about its last frame and its set-up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderStats {
    /// Primary rays (or camera samples) of the last frame.
    pub primary_rays: u64,
    /// Shadow rays of the last frame.
    pub shadow_rays: u64,
    /// Reflection and refraction rays of the last frame.
    pub secondary_rays: u64,
    /// Milliseconds the acceleration structure took to build (0 where there is none).
    pub build_ms: f64,
    /// Bytes held by the acceleration structure.
    pub accel_bytes: u64,
}

impl RenderStats {
    /// All rays of the last frame.
    pub fn total_rays(&self) -> u64 {
        self.primary_rays + self.shadow_rays + self.secondary_rays
    }
}

/// Where a long render reports how far it has got. Implementations must be cheap and
/// thread-safe: back ends call [`Progress::advance`] from worker threads.
pub trait Progress: Sync {
    /// The render has `total` units of work (tiles, rows…).
    fn start(&self, total: u64);
    /// `n` more units are done.
    fn advance(&self, n: u64);
    /// The render is over.
    fn finish(&self);
}

/// A [`Progress`] that reports nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoProgress;

impl Progress for NoProgress {
    fn start(&self, _total: u64) {}
    fn advance(&self, _n: u64) {}
    fn finish(&self) {}
}

/// A back end, set up for one scene (its acceleration structures built in its constructor).
///
/// Threads: a back end uses the ambient rayon pool, so a caller picks the thread count with
/// `rayon::ThreadPool::install`. Output must be the same bytes for any thread count.
pub trait Renderer: Send + Sync {
    /// The back end's name, as `--backend` spells it.
    fn name(&self) -> &'static str;

    /// Renders one frame into `target`, resizing it to the scene's resolution and reusing its
    /// allocation between frames.
    fn render_into(
        &mut self,
        target: &mut Image,
        progress: &dyn Progress,
    ) -> Result<(), RenderError>;

    /// Renders one frame into a new image.
    fn render(&mut self, progress: &dyn Progress) -> Result<Image, RenderError> {
        let mut image = Image::default();
        self.render_into(&mut image, progress)?;
        Ok(image)
    }

    /// Forgets the per-view work the last frame left for the next (for a rasterizer, the
    /// transformed, clipped and binned geometry it reuses while the camera stands still), so the
    /// next frame does all of it, as if the camera had moved. `phong bench` calls this before
    /// every frame it times: a real-time frame pays for its geometry, as an OpenGL frame does.
    fn forget_view(&mut self) {}

    /// Counters of the set-up and of the last frame.
    fn stats(&self) -> RenderStats {
        RenderStats::default()
    }
}
