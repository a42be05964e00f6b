//! Builds the back end `--backend` names for a scene.

use crate::args::BackendKind;
use anyhow::Result;
use phong_model::{Renderer, Scene};
use std::sync::Arc;

/// The renderer of `kind` for `scene`, with its acceleration structures built.
pub fn create(kind: BackendKind, scene: Arc<Scene>) -> Result<Box<dyn Renderer>> {
    match kind {
        BackendKind::Trace => Ok(Box::new(phong_trace::Tracer::new(scene)?)),
        BackendKind::Raster => Ok(Box::new(phong_raster::Rasterizer::new(scene)?)),
    }
}
