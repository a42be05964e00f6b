//! [`Tracer`], the ray-tracing back end: builds the BVH once, then renders frames in 16 × 16
//! tiles spread over the rayon pool, each tile as four 8 × 8 packet blocks.

use crate::accel::{Accel, SimdLevel};
use crate::block::{lane_of, render_block, Block, BLOCK_H, BLOCK_W};
use crate::sampling::Strata;
use crate::validate;
use crate::whitted::{Counters, Shader};
use phong_model::{Color, Image, Progress, RenderError, RenderStats, Renderer, Scene};
use rayon::prelude::*;
use std::sync::Arc;

/// The side of a tile (the unit of work and of progress), in pixels; a multiple of the 8-pixel
/// packet blocks.
pub const TILE: u32 = 16;

// `is_multiple_of` is newer than the workspace's rust-version (1.85).
#[allow(clippy::manual_is_multiple_of)]
const _: () = assert!(
    TILE % BLOCK_W == 0 && TILE % BLOCK_H == 0,
    "tiles are whole blocks"
);

/// Whitted ray tracer for a [`Scene`]: closest hits through a BVH8 of its spheres and
/// triangles (planes beside it), hard shadows, mirrors and glass.
///
/// Shadows are on unless the scene's settings turn them off.
#[derive(Debug)]
pub struct Tracer {
    scene: Arc<Scene>,
    accel: Accel,
    shadows: bool,
    stats: RenderStats,
}

impl Tracer {
    /// Builds the BVH.
    ///
    /// Errors: [`RenderError::InvalidScene`] for an inconsistent scene (an index out of range,
    /// a non-finite vertex, a zero-sized image, no valid camera); [`RenderError::Unsupported`]
    /// for more primitives or a deeper `max_depth` than the tracer handles.
    pub fn new(scene: Arc<Scene>) -> Result<Tracer, RenderError> {
        Tracer::with_simd(scene, SimdLevel::detect())
    }

    /// As [`Tracer::new`], with the traversal on `simd` (a level the CPU lacks falls back to
    /// [`SimdLevel::Portable`]). Every level computes the same bytes; this exists to show it.
    pub fn with_simd(scene: Arc<Scene>, simd: SimdLevel) -> Result<Tracer, RenderError> {
        validate::settings(&scene)?;
        let accel = Accel::with_simd(&scene, simd)?;
        let stats = RenderStats {
            build_ms: accel.build_ms(),
            accel_bytes: accel.memory_bytes(),
            ..RenderStats::default()
        };
        Ok(Tracer {
            shadows: scene.shadows(true),
            scene,
            accel,
            stats,
        })
    }

    /// The scene being rendered.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The geometry queries (closest and any hit) of the scene.
    pub fn accel(&self) -> &Accel {
        &self.accel
    }

    pub(crate) fn shader(&self) -> Shader<'_> {
        Shader {
            scene: &self.scene,
            accel: &self.accel,
            shadows: self.shadows,
        }
    }

    /// The colour of the pixel `(x, y)` exactly as [`Renderer::render_into`] computes it (all
    /// samples averaged): the pixel's 8 × 8 block is traced the same way. A pixel outside the
    /// image gets the background.
    pub fn trace_pixel(&self, x: u32, y: u32) -> Color {
        let s = &self.scene.settings;
        if x >= s.width || y >= s.height {
            return s.background;
        }
        let block = Block::containing(x, y, s.width, s.height);
        let cam = self.scene.camera.rays(s.width, s.height);
        let colors = render_block(
            &self.shader(),
            &cam,
            &Strata::new(s.samples),
            &block,
            &Counters::default(),
        );
        colors[lane_of(x - block.x0, y - block.y0)]
    }

    /// Renders the `TILE`-row band `band` into `rows` (its pixels, `width` per row); returns
    /// the shadow and secondary rays cast.
    fn render_band(&self, band: usize, rows: &mut [Color], progress: &dyn Progress) -> (u64, u64) {
        let s = &self.scene.settings;
        let (width, height) = (s.width, s.height);
        let cam = self.scene.camera.rays(width, height);
        let strata = Strata::new(s.samples);
        let shader = self.shader();
        let counters = Counters::default();
        let y_band = band as u32 * TILE;
        for tx in 0..width.div_ceil(TILE) {
            for by in (0..TILE).step_by(BLOCK_H as usize) {
                for bx in (0..TILE).step_by(BLOCK_W as usize) {
                    let (x0, y0) = (tx * TILE + bx, y_band + by);
                    if x0 >= width || y0 >= height {
                        continue;
                    }
                    let block = Block::containing(x0, y0, width, height);
                    let colors = render_block(&shader, &cam, &strata, &block, &counters);
                    for ly in 0..block.h {
                        let row = (y0 - y_band + ly) as usize * width as usize + x0 as usize;
                        for lx in 0..block.w {
                            rows[row + lx as usize] = colors[lane_of(lx, ly)];
                        }
                    }
                }
            }
            progress.advance(1);
        }
        (counters.shadow.get(), counters.secondary.get())
    }
}

impl Renderer for Tracer {
    fn name(&self) -> &'static str {
        "trace"
    }

    fn render_into(
        &mut self,
        target: &mut Image,
        progress: &dyn Progress,
    ) -> Result<(), RenderError> {
        let s = &self.scene.settings;
        let (width, height, samples) = (s.width, s.height, s.samples);
        target.resize(width, height);
        let tiles = u64::from(width.div_ceil(TILE)) * u64::from(height.div_ceil(TILE));
        progress.start(tiles);
        let band_len = width as usize * TILE as usize;
        let this = &*self;
        let (shadow, secondary) = target
            .pixels
            .par_chunks_mut(band_len)
            .enumerate()
            .map(|(band, rows)| this.render_band(band, rows, progress))
            .reduce(|| (0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
        progress.finish();
        self.stats.primary_rays = u64::from(width) * u64::from(height) * u64::from(samples);
        self.stats.shadow_rays = shadow;
        self.stats.secondary_rays = secondary;
        Ok(())
    }

    fn stats(&self) -> RenderStats {
        self.stats
    }
}
