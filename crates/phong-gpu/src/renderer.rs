//! The [`GpuRenderer`] (`--backend gpu`): the scene is uploaded once, in [`GpuRenderer::new`]
//! (or [`GpuRenderer::set_scene`]); a frame is one command buffer — the visibility pass into the
//! id target, the shading compute pass, a copy into a mappable buffer — and the read-back of the
//! linear RGB pixels into the caller's [`Image`]. The output transform is applied afterwards by
//! whoever encodes the image, exactly as for the CPU back ends.

use crate::context::{GpuContext, GpuError};
use crate::frame::frame;
use crate::layout::GpuSphereDraw;
use crate::pipelines::{Pipelines, DEPTH_FORMAT, ID_FORMAT, WORKGROUP};
use crate::upload::SceneArrays;
use glam::Vec3;
use phong_model::{Image, Limits, Progress, RenderError, RenderStats, Renderer, Scene};
use std::sync::Arc;
use wgpu::util::DeviceExt;

/// Bytes of one output pixel (three `f32`).
const PIXEL_BYTES: u64 = 12;

/// What one scene holds on the device.
struct Resources {
    scene_group: wgpu::BindGroup,
    shade_group: wgpu::BindGroup,
    id_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    output: wgpu::Buffer,
    readback: wgpu::Buffer,
    triangle_count: u32,
    sphere_draws: u32,
    plane_count: u32,
    size: (u32, u32),
    primary_rays: u64,
}

/// The GPU back end.
pub struct GpuRenderer {
    ctx: GpuContext,
    pipelines: Pipelines,
    scene: Arc<Scene>,
    res: Resources,
    stats: RenderStats,
}

impl GpuRenderer {
    /// Opens a device and uploads `scene`.
    pub fn new(scene: Arc<Scene>) -> Result<GpuRenderer, GpuError> {
        let ctx = GpuContext::new()?;
        GpuRenderer::with_context(ctx, scene)
    }

    /// Uploads `scene` to an already opened device.
    pub fn with_context(ctx: GpuContext, scene: Arc<Scene>) -> Result<GpuRenderer, GpuError> {
        let start = std::time::Instant::now();
        let pipelines = ctx.checked(|| Pipelines::new(&ctx.device))?;
        let res = upload(&ctx, &pipelines, &scene)?;
        let stats = RenderStats {
            build_ms: start.elapsed().as_secs_f64() * 1e3,
            ..RenderStats::default()
        };
        Ok(GpuRenderer {
            ctx,
            pipelines,
            scene,
            res,
            stats,
        })
    }

    /// Replaces the scene (a viewer moved a light or the camera), uploading it again.
    pub fn set_scene(&mut self, scene: Arc<Scene>) -> Result<(), GpuError> {
        self.res = upload(&self.ctx, &self.pipelines, &scene)?;
        self.scene = scene;
        Ok(())
    }

    /// The adapter in one line (name, driver, backend).
    pub fn adapter(&self) -> String {
        self.ctx.describe()
    }

    /// Renders one frame into `target` (linear RGB).
    pub fn render_frame(&mut self, target: &mut Image) -> Result<(), GpuError> {
        let (w, h) = self.res.size;
        let dev = &self.ctx.device;
        let mut encoder = dev.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("phong frame"),
        });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("phong visibility"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.res.id_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &self.res.depth_view,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(0.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.res.scene_group, &[]);
            // Planes, then spheres, then triangles: the CPU rasterizer's order (ties keep the first).
            if self.res.plane_count > 0 {
                pass.set_pipeline(&self.pipelines.planes);
                pass.draw(0..3, 0..self.res.plane_count);
            }
            if self.res.sphere_draws > 0 {
                pass.set_pipeline(&self.pipelines.spheres);
                pass.draw(0..4, 0..self.res.sphere_draws);
            }
            if self.res.triangle_count > 0 {
                pass.set_pipeline(&self.pipelines.triangles);
                pass.draw(0..3 * self.res.triangle_count, 0..1);
            }
        }
        {
            let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
                label: Some("phong shade"),
                timestamp_writes: None,
            });
            pass.set_pipeline(&self.pipelines.shade);
            pass.set_bind_group(0, &self.res.scene_group, &[]);
            pass.set_bind_group(1, &self.res.shade_group, &[]);
            pass.dispatch_workgroups(w.div_ceil(WORKGROUP), h.div_ceil(WORKGROUP), 1);
        }
        let bytes = w as u64 * h as u64 * PIXEL_BYTES;
        encoder.copy_buffer_to_buffer(&self.res.output, 0, &self.res.readback, 0, bytes);
        self.ctx
            .checked(|| self.ctx.queue.submit([encoder.finish()]))?;
        let slice = self.res.readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            // The receiver waits below; if it is gone there is nobody left to tell.
            let _ = tx.send(r);
        });
        dev.poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| GpuError::Wgpu(e.to_string()))?;
        rx.recv()
            .map_err(|e| GpuError::Wgpu(e.to_string()))?
            .map_err(|e| GpuError::Wgpu(e.to_string()))?;
        target.resize(w, h);
        {
            let data = slice
                .get_mapped_range()
                .map_err(|e| GpuError::Wgpu(e.to_string()))?;
            let floats: &[f32] = bytemuck::cast_slice(&data);
            for (px, c) in target.pixels.iter_mut().zip(floats.chunks_exact(3)) {
                *px = Vec3::new(c[0], c[1], c[2]);
            }
        }
        self.res.readback.unmap();
        self.stats.primary_rays = self.res.primary_rays;
        Ok(())
    }
}

/// A storage buffer of `data`, or of one zeroed element where it is empty (wgpu needs a size).
fn storage<T: bytemuck::Pod + Default>(
    dev: &wgpu::Device,
    label: &str,
    data: &[T],
) -> wgpu::Buffer {
    let one = [T::default()];
    let contents: &[T] = if data.is_empty() { &one } else { data };
    dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some(label),
        contents: bytemuck::cast_slice(contents),
        usage: wgpu::BufferUsages::STORAGE,
    })
}

fn upload(ctx: &GpuContext, p: &Pipelines, scene: &Scene) -> Result<Resources, GpuError> {
    let dev = &ctx.device;
    let arrays = SceneArrays::new(scene)?;
    let shadows = scene.shadows(false);
    let (frame_data, draws) = frame(scene, shadows);
    let [_, _, grid_w, grid_h] = frame_data.grid;
    let (w, h) = (scene.settings.width, scene.settings.height);
    let limits = dev.limits();
    if grid_w > limits.max_texture_dimension_2d || grid_h > limits.max_texture_dimension_2d {
        return Err(GpuError::TooLarge(format!(
            "a {grid_w}×{grid_h} sample grid exceeds the device's {} texels a side",
            limits.max_texture_dimension_2d
        )));
    }
    let largest = [
        std::mem::size_of_val(arrays.vertices.as_slice()),
        std::mem::size_of_val(arrays.triangles.as_slice()),
        std::mem::size_of_val(arrays.texels.as_slice()),
        std::mem::size_of_val(arrays.tangents.as_slice()),
        (w as usize * h as usize) * PIXEL_BYTES as usize,
    ];
    let cap = limits
        .max_storage_buffer_binding_size
        .min(limits.max_buffer_size);
    if let Some(big) = largest.iter().find(|&&b| b as u64 > cap) {
        return Err(GpuError::TooLarge(format!(
            "a {big}-byte buffer exceeds the device's {cap}"
        )));
    }
    ctx.checked(|| -> Result<Resources, GpuError> {
        let frame_buf = dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("phong frame"),
            contents: bytemuck::bytes_of(&frame_data),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let buffers = [
            storage(dev, "vertices", &arrays.vertices),
            storage(dev, "triangles", &arrays.triangles),
            storage(dev, "spheres", &arrays.spheres),
            storage(dev, "planes", &arrays.planes),
            storage::<GpuSphereDraw>(dev, "sphere draws", &draws),
            storage(dev, "materials", &arrays.materials),
            storage(dev, "lights", &arrays.lights),
            storage(dev, "textures", &arrays.textures),
            storage(dev, "texels", &arrays.texels),
            storage(dev, "tangents", &arrays.tangents),
        ];
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: frame_buf.as_entire_binding(),
        }];
        entries.extend(
            buffers
                .iter()
                .enumerate()
                .map(|(k, b)| wgpu::BindGroupEntry {
                    binding: k as u32 + 1,
                    resource: b.as_entire_binding(),
                }),
        );
        let scene_group = dev.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("phong scene"),
            layout: &p.scene_layout,
            entries: &entries,
        });
        let target = |label: &str, format: wgpu::TextureFormat, usage: wgpu::TextureUsages| {
            dev.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: grid_w,
                    height: grid_h,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
            .create_view(&Default::default())
        };
        let id_view = target(
            "phong ids",
            ID_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let depth_view = target(
            "phong depth",
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let bytes = w as u64 * h as u64 * PIXEL_BYTES;
        let output = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("phong pixels"),
            size: bytes,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("phong readback"),
            size: bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let shadow = crate::shadow::build(
            dev,
            &ctx.queue,
            p,
            &scene_group,
            scene,
            &arrays.spheres,
            arrays.triangles.len() as u32,
            shadows,
        )?;
        let shade_group = dev.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("phong shade targets"),
            layout: &p.shade_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&id_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: output.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: shadow.maps.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: wgpu::BindingResource::TextureView(&shadow.singles),
                },
                wgpu::BindGroupEntry {
                    binding: 4,
                    resource: wgpu::BindingResource::TextureView(&shadow.faces),
                },
            ],
        });
        Ok(Resources {
            scene_group,
            shade_group,
            id_view,
            depth_view,
            output,
            readback,
            triangle_count: arrays.triangles.len() as u32,
            sphere_draws: draws.len() as u32,
            plane_count: arrays.planes.len() as u32,
            size: (w, h),
            primary_rays: grid_w as u64 * grid_h as u64,
        })
    })?
}

/// Limits that only refuse an empty image: the caller (the CLI) applies the real ones.
const NO_LIMITS: Limits = Limits {
    max_side: u32::MAX,
    max_pixels: u64::MAX,
    max_samples: u32::MAX,
    max_triangles: u64::MAX,
    max_memory_bytes: u64::MAX,
};

impl Renderer for GpuRenderer {
    fn name(&self) -> &'static str {
        "gpu"
    }

    fn render_into(
        &mut self,
        target: &mut Image,
        progress: &dyn Progress,
    ) -> Result<(), RenderError> {
        let s = &self.scene.settings;
        NO_LIMITS.check_image(s.width, s.height, s.samples)?;
        progress.start(1);
        self.render_frame(target)
            .map_err(|e| RenderError::Unsupported {
                backend: "gpu",
                what: e.to_string(),
            })?;
        progress.advance(1);
        progress.finish();
        Ok(())
    }

    fn stats(&self) -> RenderStats {
        self.stats
    }
}
