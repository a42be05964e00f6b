//! phong's GPU back end through wgpu (`--backend gpu`): headless, it renders any phong scene into
//! an offscreen target and reads the linear pixels back. Meshes are rasterized as triangles,
//! spheres and planes are exact ray-cast impostors with their own depth; a compute pass then
//! rebuilds every sample's surface from its primitive id, exactly as the CPU rasterizer does, and
//! lights it with the WGSL twin of the model's `shade` (`phong_model::gpu_layout::SHADE_WGSL`).
//! Shadows are the CPU rasterizer's shadow maps (same sizes, bias and PCF), drawn by depth-only
//! render passes once per scene ([`shadow`]).
//!
//! ```no_run
//! use phong_model::{Renderer, NoProgress, Scene};
//! use std::sync::Arc;
//! let mut gpu = phong_gpu::GpuRenderer::new(Arc::new(Scene::default()))?;
//! let image = gpu.render(&NoProgress)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod context;
pub mod frame;
pub mod layout;
pub mod pipelines;
pub mod renderer;
pub mod shadow;
pub mod upload;
pub mod vectors;

pub use context::{GpuContext, GpuError};
pub use renderer::GpuRenderer;
