//! Runs the model's shared test vectors (`phong_model::shade_vectors`) through the WGSL twin of
//! `shade_masked`, one compute invocation per vector, so a test can hold the GPU's answers to the
//! same expectations and tolerances as the Rust function's.

use crate::context::{GpuContext, GpuError};
use phong_model::gpu_layout::{GpuLight, GpuMaterial, GpuSurfacePoint, GpuTermMask, SHADE_WGSL};
use phong_model::shade_vectors::ShadeVector;
use phong_model::Color;
use wgpu::util::DeviceExt;

/// The kernel: vector k's point, material and mask, its lights in the shared light table.
const KERNEL: &str = "
@group(0) @binding(0) var<storage, read> points: array<GpuSurfacePoint>;
@group(0) @binding(1) var<storage, read> mats: array<GpuMaterial>;
@group(0) @binding(2) var<storage, read> masks: array<GpuTermMask>;
@group(0) @binding(3) var<storage, read> lights: array<GpuLight>;
@group(0) @binding(4) var<storage, read_write> results: array<vec4<f32>>;

fn scene_light(j: u32) -> GpuLight { return lights[j]; }
fn visibility(j: u32, p: vec3<f32>, n: vec3<f32>, s: LightSample) -> f32 { return 1.0; }

@compute @workgroup_size(1)
fn vectors_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let k = gid.x;
    let g = points[k];
    let p = SurfacePoint(g.position.xyz, g.normal.xyz, g.view.xyz, g.flags.x != 0u);
    let c = shade_masked(p, untextured(mats[k]), g.flags.z, g.flags.w, g.flags.y, masks[k]);
    results[k] = vec4<f32>(c, 1.0);
}
";

/// The complete WGSL source of the test-vector kernel.
pub fn kernel_source() -> String {
    format!("{SHADE_WGSL}\n{KERNEL}")
}

/// The WGSL result of every vector, in order.
pub fn run_vectors(ctx: &GpuContext, vectors: &[ShadeVector]) -> Result<Vec<Color>, GpuError> {
    let mut points = Vec::new();
    let mut lights = vec![GpuLight::default()];
    for v in vectors {
        let first = lights.len() as u32;
        lights.extend(v.lights.iter().map(GpuLight::new));
        points.push(GpuSurfacePoint::new(
            &v.point,
            v.model,
            first,
            v.lights.len() as u32,
        ));
    }
    let mats: Vec<GpuMaterial> = vectors
        .iter()
        .map(|v| GpuMaterial::from_shading(&v.material))
        .collect();
    let masks: Vec<GpuTermMask> = vectors.iter().map(|v| GpuTermMask::new(&v.mask)).collect();
    let dev = &ctx.device;
    let bytes = (vectors.len().max(1) * 16) as u64;
    ctx.checked(|| {
        let module = dev.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("shade vectors"),
            source: wgpu::ShaderSource::Wgsl(kernel_source().into()),
        });
        let pipeline = dev.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("shade vectors"),
            layout: None,
            module: &module,
            entry_point: Some("vectors_main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let init = |label: &str, contents: &[u8]| {
            dev.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage: wgpu::BufferUsages::STORAGE,
            })
        };
        let bufs = [
            init("points", bytemuck::cast_slice(&points)),
            init("materials", bytemuck::cast_slice(&mats)),
            init("masks", bytemuck::cast_slice(&masks)),
            init("lights", bytemuck::cast_slice(&lights)),
        ];
        let results = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("results"),
            size: bytes,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let readback = dev.create_buffer(&wgpu::BufferDescriptor {
            label: Some("results readback"),
            size: bytes,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut entries: Vec<wgpu::BindGroupEntry> = bufs
            .iter()
            .enumerate()
            .map(|(k, b)| wgpu::BindGroupEntry {
                binding: k as u32,
                resource: b.as_entire_binding(),
            })
            .collect();
        entries.push(wgpu::BindGroupEntry {
            binding: 4,
            resource: results.as_entire_binding(),
        });
        let group = dev.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("shade vectors"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        });
        let mut enc = dev.create_command_encoder(&Default::default());
        {
            let mut pass = enc.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.dispatch_workgroups(vectors.len() as u32, 1, 1);
        }
        enc.copy_buffer_to_buffer(&results, 0, &readback, 0, bytes);
        ctx.queue.submit([enc.finish()]);
        readback
    })
    .and_then(|readback| {
        let slice = readback.slice(..);
        slice.map_async(wgpu::MapMode::Read, |_| {});
        dev.poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| GpuError::Wgpu(e.to_string()))?;
        let data = slice
            .get_mapped_range()
            .map_err(|e| GpuError::Wgpu(e.to_string()))?;
        let v: &[[f32; 4]] = bytemuck::cast_slice(&data);
        Ok(v.iter()
            .take(vectors.len())
            .map(|c| Color::new(c[0], c[1], c[2]))
            .collect())
    })
}
