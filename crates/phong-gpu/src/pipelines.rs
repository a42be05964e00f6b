//! The shader modules, bind group layouts and pipelines of the two passes: visibility (triangles,
//! sphere impostors, planes into an id target with reversed depth) and shading (a compute pass
//! over the output pixels). WGSL sources are composed from `shaders/*.wgsl` and the model's
//! `shade.wgsl`.

use phong_model::gpu_layout::SHADE_WGSL;

/// The declarations both passes share.
pub const COMMON_WGSL: &str = include_str!("shaders/common.wgsl");
/// The visibility pass.
pub const VISIBILITY_WGSL: &str = include_str!("shaders/visibility.wgsl");
/// The shading pass.
pub const SHADE_PASS_WGSL: &str = include_str!("shaders/shade_pass.wgsl");
/// The shading pass's shadow-map lookup.
pub const SHADOW_LOOKUP_WGSL: &str = include_str!("shaders/shadow_lookup.wgsl");
/// The shadow-map passes.
pub const SHADOW_PASS_WGSL: &str = include_str!("shaders/shadow_pass.wgsl");

/// The id target's format: one primitive id per sample.
pub const ID_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Uint;
/// The depth format (`znear / z_view`, reversed: cleared to 0, nearer is larger).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The shading pass's workgroup side (`WORKGROUP` in `shade_pass.wgsl`).
pub const WORKGROUP: u32 = 8;
/// Storage buffers of bind group 0 (bindings 1 to 10).
const SCENE_STORAGE_BINDINGS: u32 = 10;

/// The complete source of the visibility pass.
pub fn visibility_source() -> String {
    format!("{COMMON_WGSL}\n{VISIBILITY_WGSL}")
}

/// The complete source of the shading pass.
pub fn shade_source() -> String {
    format!("{COMMON_WGSL}\n{SHADE_WGSL}\n{SHADOW_LOOKUP_WGSL}\n{SHADE_PASS_WGSL}")
}

/// The complete source of the shadow-map passes.
pub fn shadow_source() -> String {
    format!("{COMMON_WGSL}\n{SHADOW_PASS_WGSL}")
}

/// The pipelines and their layouts.
pub struct Pipelines {
    /// Group 0: the frame and the scene.
    pub scene_layout: wgpu::BindGroupLayout,
    /// Group 1 of the shading pass: the id target, the output pixels and the shadow maps.
    pub shade_layout: wgpu::BindGroupLayout,
    /// Group 1 of the shadow-map passes: the maps and their sphere impostors.
    pub shadow_layout: wgpu::BindGroupLayout,
    /// Triangles into the id target.
    pub triangles: wgpu::RenderPipeline,
    /// Sphere impostors.
    pub spheres: wgpu::RenderPipeline,
    /// Planes.
    pub planes: wgpu::RenderPipeline,
    /// The shading pass.
    pub shade: wgpu::ComputePipeline,
    /// Triangles into a shadow map.
    pub shadow_triangles: wgpu::RenderPipeline,
    /// Sphere impostors into a shadow map.
    pub shadow_spheres: wgpu::RenderPipeline,
}

/// A `texture_depth_2d_array` binding of the shading pass.
fn depth_array(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Depth,
            view_dimension: wgpu::TextureViewDimension::D2Array,
            multisampled: false,
        },
        count: None,
    }
}

fn storage(
    binding: u32,
    read_only: bool,
    visibility: wgpu::ShaderStages,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

impl Pipelines {
    /// Compiles both passes.
    pub fn new(device: &wgpu::Device) -> Pipelines {
        let all = wgpu::ShaderStages::VERTEX_FRAGMENT | wgpu::ShaderStages::COMPUTE;
        let mut entries = vec![wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: all,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        }];
        entries.extend((1..=SCENE_STORAGE_BINDINGS).map(|b| storage(b, true, all)));
        let scene_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("phong scene"),
            entries: &entries,
        });
        let shade_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("phong shade targets"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Uint,
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                storage(1, false, wgpu::ShaderStages::COMPUTE),
                storage(2, true, wgpu::ShaderStages::COMPUTE),
                depth_array(3),
                depth_array(4),
            ],
        });
        let vertex_fragment = wgpu::ShaderStages::VERTEX_FRAGMENT;
        let shadow_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("phong shadow maps"),
            entries: &[
                storage(0, true, vertex_fragment),
                storage(1, true, vertex_fragment),
            ],
        });
        let vis_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("phong visibility"),
            source: wgpu::ShaderSource::Wgsl(visibility_source().into()),
        });
        let shade_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("phong shade"),
            source: wgpu::ShaderSource::Wgsl(shade_source().into()),
        });
        let vis_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("phong visibility"),
            bind_group_layouts: &[Some(&scene_layout)],
            immediate_size: 0,
        });
        let shade_pipeline_layout =
            device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("phong shade"),
                bind_group_layouts: &[Some(&scene_layout), Some(&shade_layout)],
                immediate_size: 0,
            });
        let id_target = [Some(wgpu::ColorTargetState {
            format: ID_FORMAT,
            blend: None,
            write_mask: wgpu::ColorWrites::ALL,
        })];
        let raster = |vs: &str, fs: &str, topology: wgpu::PrimitiveTopology| {
            let stage = Stages {
                module: &vis_module,
                vs,
                fs: Some(fs),
                targets: &id_target,
            };
            nearer_wins_pipeline(device, &vis_layout, stage, topology)
        };
        let triangles = raster(
            "triangle_vs",
            "triangle_fs",
            wgpu::PrimitiveTopology::TriangleList,
        );
        let spheres = raster(
            "sphere_vs",
            "sphere_fs",
            wgpu::PrimitiveTopology::TriangleStrip,
        );
        let planes = raster(
            "plane_vs",
            "plane_fs",
            wgpu::PrimitiveTopology::TriangleList,
        );
        let shade = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some("phong shade"),
            layout: Some(&shade_pipeline_layout),
            module: &shade_module,
            entry_point: Some("shade_main"),
            compilation_options: Default::default(),
            cache: None,
        });
        let (shadow_triangles, shadow_spheres) =
            shadow_pipelines(device, &scene_layout, &shadow_layout);
        Pipelines {
            scene_layout,
            shade_layout,
            shadow_layout,
            triangles,
            spheres,
            planes,
            shade,
            shadow_triangles,
            shadow_spheres,
        }
    }
}

/// The depth-only pipelines of the shadow maps: triangles, and sphere impostors that write
/// their own depth. Nearer (a larger key) wins, as in the CPU rasterizer's maps.
fn shadow_pipelines(
    device: &wgpu::Device,
    scene_layout: &wgpu::BindGroupLayout,
    shadow_layout: &wgpu::BindGroupLayout,
) -> (wgpu::RenderPipeline, wgpu::RenderPipeline) {
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("phong shadow maps"),
        source: wgpu::ShaderSource::Wgsl(shadow_source().into()),
    });
    let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("phong shadow maps"),
        bind_group_layouts: &[Some(scene_layout), Some(shadow_layout)],
        immediate_size: 0,
    });
    let pipeline = |vs: &str, fs: Option<&str>, topology: wgpu::PrimitiveTopology| {
        let stage = Stages {
            module: &module,
            vs,
            fs,
            targets: &[],
        };
        nearer_wins_pipeline(device, &layout, stage, topology)
    };
    (
        pipeline(
            "shadow_triangle_vs",
            None,
            wgpu::PrimitiveTopology::TriangleList,
        ),
        pipeline(
            "shadow_sphere_vs",
            Some("shadow_sphere_fs"),
            wgpu::PrimitiveTopology::TriangleStrip,
        ),
    )
}

/// The shader stages of a [`nearer_wins_pipeline`].
struct Stages<'a> {
    module: &'a wgpu::ShaderModule,
    /// The vertex entry point.
    vs: &'a str,
    /// The fragment entry point, if any (a depth-only triangle pass has none).
    fs: Option<&'a str>,
    /// The colour targets the fragment stage writes.
    targets: &'a [Option<wgpu::ColorTargetState>],
}

/// A pipeline drawing with reversed depth (cleared to 0) where strictly nearer (a larger key)
/// wins, so of two equal keys the first drawn stays, as in the CPU rasterizer (planes, then
/// spheres, then triangles); no face culling (back faces are decided by the shading pass).
/// The visibility pass and the shadow maps both draw this way.
fn nearer_wins_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    stages: Stages,
    topology: wgpu::PrimitiveTopology,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(stages.vs),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: stages.module,
            entry_point: Some(stages.vs),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState {
            topology,
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Greater),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: Default::default(),
        fragment: stages.fs.map(|fs| wgpu::FragmentState {
            module: stages.module,
            entry_point: Some(fs),
            compilation_options: Default::default(),
            targets: stages.targets,
        }),
        multiview_mask: None,
        cache: None,
    })
}
