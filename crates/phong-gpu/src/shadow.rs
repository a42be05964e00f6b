//! The shadow maps on the device: the planned maps ([`phong_model::raster_plan`], the plan the
//! CPU rasterizer draws too) packed as
//! [`GpuShadowMap`]s, two depth-texture arrays (single maps, cube faces) and one depth-only
//! render pass per map, drawn once per scene when it is uploaded (the maps depend on the scene,
//! not the camera, as in the CPU rasterizer). With shadows off the arrays are 1×1 stand-ins.

use crate::context::GpuError;
use crate::layout::{
    GpuShadowMap, GpuSphere, GpuSphereDraw, SHADOW_CUBE, SHADOW_IN_FACES, SHADOW_IN_SINGLES,
    SHADOW_NONE, SHADOW_ORTHO, SHADOW_PERSP,
};
use crate::pipelines::{Pipelines, DEPTH_FORMAT};
use glam::Vec3;
use phong_model::gpu_layout::vec4;
use phong_model::raster_plan::{LightPlan, Projection, ShadowPlan};
use phong_model::Scene;
use wgpu::util::DeviceExt;

/// What the shading pass reads of the shadow maps.
pub struct ShadowResources {
    /// The [`GpuShadowMap`] table.
    pub maps: wgpu::Buffer,
    /// Directional and spot maps, one layer each.
    pub singles: wgpu::TextureView,
    /// Cube faces, one layer each.
    pub faces: wgpu::TextureView,
}

/// One map to draw: its table index, which array and layer.
struct Draw {
    map: u32,
    faces: bool,
    layer: u32,
    spheres: std::ops::Range<u32>,
}

fn pack(proj: &Projection, size: u32, array: u32, layer: u32) -> GpuShadowMap {
    let ndc = proj.ndc_from_world(size).to_cols_array_2d();
    let side = size as f32;
    match *proj {
        Projection::Ortho {
            origin,
            s,
            u,
            f,
            scale,
            range,
        } => GpuShadowMap {
            ndc_from_world: ndc,
            origin: vec4(origin, scale),
            s: vec4(s, 0.0),
            u: vec4(u, range),
            f: vec4(f, side),
            info: [SHADOW_ORTHO, layer, 0, array],
        },
        Projection::Persp {
            eye,
            s,
            u,
            f,
            tan_half,
            znear,
        } => GpuShadowMap {
            ndc_from_world: ndc,
            origin: vec4(eye, tan_half),
            s: vec4(s, znear),
            u: vec4(u, 0.0),
            f: vec4(f, side),
            info: [SHADOW_PERSP, layer, 0, array],
        },
    }
}

/// The map table of `plan` (light headers first, then cube faces) and the maps to draw.
fn table(plan: &ShadowPlan, lights: usize) -> (Vec<GpuShadowMap>, Vec<(Projection, u32, Draw)>) {
    let mut maps = vec![GpuShadowMap::default(); lights.max(1)];
    let mut draws = Vec::new();
    let (mut single_layer, mut face_layer) = (0u32, 0u32);
    for (j, light) in plan.lights.iter().enumerate() {
        match light {
            LightPlan::None => maps[j].info = [SHADOW_NONE, 0, 0, 0],
            LightPlan::Single(proj) => {
                maps[j] = pack(proj, plan.single_size, SHADOW_IN_SINGLES, single_layer);
                draws.push((*proj, plan.single_size, draw(j as u32, false, single_layer)));
                single_layer += 1;
            }
            LightPlan::Cube { position, faces } => {
                let first = maps.len() as u32;
                maps[j] = GpuShadowMap {
                    origin: vec4(*position, 0.0),
                    info: [SHADOW_CUBE, 0, first, 0],
                    ..GpuShadowMap::default()
                };
                for proj in faces.iter() {
                    let index = maps.len() as u32;
                    maps.push(pack(proj, plan.face_size, SHADOW_IN_FACES, face_layer));
                    draws.push((*proj, plan.face_size, draw(index, true, face_layer)));
                    face_layer += 1;
                }
            }
        }
    }
    (maps, draws)
}

fn draw(map: u32, faces: bool, layer: u32) -> Draw {
    Draw {
        map,
        faces,
        layer,
        spheres: 0..0,
    }
}

/// A depth array of `layers` layers of side `size` (at least one 1×1 layer).
fn depth_array(dev: &wgpu::Device, label: &str, size: u32, layers: u32) -> wgpu::Texture {
    let side = if layers == 0 { 1 } else { size };
    dev.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: side,
            height: side,
            depth_or_array_layers: layers.max(1),
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: DEPTH_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    })
}

/// Plans, allocates and (with `shadows` on) draws every shadow map of `scene`. Must run inside
/// [`crate::GpuContext::checked`]: it submits the passes on `queue`.
#[allow(clippy::too_many_arguments)]
pub fn build(
    dev: &wgpu::Device,
    queue: &wgpu::Queue,
    p: &Pipelines,
    scene_group: &wgpu::BindGroup,
    scene: &Scene,
    spheres: &[GpuSphere],
    triangles: u32,
    shadows: bool,
) -> Result<ShadowResources, GpuError> {
    let plan = if shadows {
        ShadowPlan::new(scene)
    } else {
        ShadowPlan::empty()
    };
    let (singles, faces) = plan.counts();
    let limits = dev.limits();
    if singles.max(faces) > limits.max_texture_array_layers
        || plan.single_size.max(plan.face_size) > limits.max_texture_dimension_2d
    {
        return Err(GpuError::TooLarge(format!(
            "{singles} shadow maps and {faces} cube faces exceed the device's {} layers",
            limits.max_texture_array_layers
        )));
    }
    let (maps, mut draws) = table(&plan, scene.lights.len());
    let mut sphere_draws = Vec::new();
    for (proj, size, d) in &mut draws {
        let first = sphere_draws.len() as u32;
        for (k, s) in spheres.iter().enumerate() {
            let c = Vec3::new(s.center_radius[0], s.center_radius[1], s.center_radius[2]);
            if let Some(rect) = proj.sphere_rect(c, s.center_radius[3], *size) {
                sphere_draws.push(GpuSphereDraw {
                    rect,
                    sphere: [k as u32, d.map, 0, 0],
                });
            }
        }
        d.spheres = first..sphere_draws.len() as u32;
    }
    let maps_buf = dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("phong shadow maps"),
        contents: bytemuck::cast_slice(&maps),
        usage: wgpu::BufferUsages::STORAGE,
    });
    let spheres_buf = dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("phong shadow spheres"),
        contents: bytemuck::cast_slice(if sphere_draws.is_empty() {
            &[GpuSphereDraw {
                rect: [0; 4],
                sphere: [0; 4],
            }]
        } else {
            sphere_draws.as_slice()
        }),
        usage: wgpu::BufferUsages::STORAGE,
    });
    let single_tex = depth_array(dev, "phong single maps", plan.single_size, singles);
    let face_tex = depth_array(dev, "phong cube faces", plan.face_size, faces);
    if !draws.is_empty() {
        let group = dev.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("phong shadow maps"),
            layout: &p.shadow_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: maps_buf.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: spheres_buf.as_entire_binding(),
                },
            ],
        });
        let mut encoder = dev.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("phong shadow maps"),
        });
        for (_, _, d) in &draws {
            let tex = if d.faces { &face_tex } else { &single_tex };
            let view = tex.create_view(&wgpu::TextureViewDescriptor {
                dimension: Some(wgpu::TextureViewDimension::D2),
                base_array_layer: d.layer,
                array_layer_count: Some(1),
                ..Default::default()
            });
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("phong shadow map"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &view,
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
            pass.set_bind_group(0, scene_group, &[]);
            pass.set_bind_group(1, &group, &[]);
            if triangles > 0 {
                pass.set_pipeline(&p.shadow_triangles);
                pass.draw(0..3 * triangles, d.map..d.map + 1);
            }
            if !d.spheres.is_empty() {
                pass.set_pipeline(&p.shadow_spheres);
                pass.draw(0..4, d.spheres.clone());
            }
        }
        queue.submit([encoder.finish()]);
    }
    let array_view = |t: &wgpu::Texture| {
        t.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2Array),
            ..Default::default()
        })
    };
    Ok(ShadowResources {
        maps: maps_buf,
        singles: array_view(&single_tex),
        faces: array_view(&face_tex),
    })
}
