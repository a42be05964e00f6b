//! Builds the back end `--backend` names for a scene (`gpu`: wgpu, headless; where no adapter
//! exists it fails in one line that suggests `--backend raster`).

use crate::args::BackendKind;
use anyhow::Result;
use phong_model::{Renderer, Scene};
use std::sync::Arc;

/// The renderer of `kind` for `scene`, with its acceleration structures built.
pub fn create(kind: BackendKind, scene: Arc<Scene>) -> Result<Box<dyn Renderer>> {
    match kind {
        BackendKind::Trace => Ok(Box::new(phong_trace::Tracer::new(scene)?)),
        BackendKind::Raster => Ok(Box::new(phong_raster::Rasterizer::new(scene)?)),
        BackendKind::Gpu => match phong_gpu::GpuRenderer::new(scene) {
            Ok(r) => Ok(Box::new(r)),
            // One clear line, with the way out.
            Err(phong_gpu::GpuError::NoAdapter(why)) => Err(anyhow::anyhow!(
                "no GPU adapter found ({why}); use --backend raster, or install a Vulkan driver (Debian: mesa-vulkan-drivers)"
            )),
            Err(e) => Err(e.into()),
        },
    }
}
