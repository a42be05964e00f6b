//! The three images the viewer switches between (GPU, CPU raster, ray traced) and the back ends
//! behind them, kept alive between frames so an edit costs a `set_scene`, not a rebuild, where
//! the back end allows it.

use phong_model::{NoProgress, Renderer, Scene};
use std::sync::Arc;

/// Which back end renders the image.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Backend {
    /// `phong-gpu` through wgpu.
    Gpu,
    /// The tiled CPU rasterizer (`phong-raster`).
    #[default]
    Raster,
    /// The Whitted ray tracer (`phong-trace`), progressive in the window.
    Trace,
}

/// Every back end, in the order the switch shows them.
pub const BACKENDS: [Backend; 3] = [Backend::Gpu, Backend::Raster, Backend::Trace];

impl Backend {
    /// The name as `--backend` spells it.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Gpu => "gpu",
            Backend::Raster => "raster",
            Backend::Trace => "trace",
        }
    }

    /// The label of the switch.
    pub fn label(self) -> &'static str {
        match self {
            Backend::Gpu => "GPU",
            Backend::Raster => "CPU raster",
            Backend::Trace => "Ray traced",
        }
    }

    /// The back end `--backend NAME` names, if any.
    pub fn from_name(name: &str) -> Option<Backend> {
        BACKENDS.into_iter().find(|b| b.name() == name)
    }
}

/// The live back ends of the render thread. The rasterizer and the GPU back end take edited
/// scenes through `set_scene`; the ray tracer is built per scene (its BVH depends on it).
#[derive(Default)]
pub struct Backends {
    raster: Option<(Arc<Scene>, phong_raster::Rasterizer)>,
    gpu: crate::gpu::Gpu,
}

impl Backends {
    /// Renders `scene` with `backend` at `samples` per pixel into `target` (reused).
    pub fn render(
        &mut self,
        backend: Backend,
        scene: &Arc<Scene>,
        samples: u32,
        target: &mut phong_model::Image,
    ) -> Result<(), String> {
        let scene = with_samples(scene, samples);
        let err = |e: phong_model::RenderError| e.to_string();
        match backend {
            Backend::Raster => {
                match &mut self.raster {
                    Some((old, _)) if Arc::ptr_eq(old, &scene) => {}
                    Some((old, r)) => {
                        r.set_scene(scene.clone()).map_err(err)?;
                        *old = scene.clone();
                    }
                    None => {
                        let r = phong_raster::Rasterizer::new(scene.clone()).map_err(err)?;
                        self.raster = Some((scene.clone(), r));
                    }
                }
                match &mut self.raster {
                    Some((_, r)) => r.render_into(target, &NoProgress).map_err(err),
                    None => Err("the rasterizer was not created".into()),
                }
            }
            Backend::Trace => phong_trace::Tracer::new(scene)
                .and_then(|mut t| t.render_into(target, &NoProgress))
                .map_err(err),
            Backend::Gpu => self.gpu.render(&scene, target),
        }
    }
}

/// `scene` with `samples` per pixel: the same `Arc` when it already has them (so back ends see
/// an unchanged scene), a copy otherwise (meshes are shared, not copied).
fn with_samples(scene: &Arc<Scene>, samples: u32) -> Arc<Scene> {
    if scene.settings.samples == samples {
        return scene.clone();
    }
    let mut s = Scene::clone(scene);
    s.settings.samples = samples;
    Arc::new(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for b in BACKENDS {
            assert_eq!(Backend::from_name(b.name()), Some(b));
        }
        assert_eq!(Backend::from_name("vulkan"), None);
    }

    #[test]
    fn with_samples_keeps_the_arc_when_nothing_changes() {
        let scene = Arc::new(Scene::default());
        assert!(Arc::ptr_eq(&with_samples(&scene, 1), &scene));
        assert_eq!(with_samples(&scene, 16).settings.samples, 16);
    }
}
