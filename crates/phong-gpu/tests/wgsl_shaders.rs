//! Every WGSL module of the GPU back end validates with naga (no adapter needed), and the structs
//! of `shaders/common.wgsl` have the field offsets and sizes of `layout.rs`, and its triangle
//! info constants the values of `layout.rs`.

use naga::valid::{Capabilities, ValidationFlags, Validator};
use phong_gpu::layout::{
    self, GpuFrame, GpuPlane, GpuShadowMap, GpuSphere, GpuSphereDraw, GpuTexture, GpuTriangle,
    GpuVertex,
};
use phong_gpu::pipelines::{shade_source, shadow_source, visibility_source};
use phong_gpu::vectors::kernel_source;

#[path = "../../phong-model/tests/naga_reflect/mod.rs"]
mod naga_reflect;
use naga_reflect::{same_layout, u32_constant};

fn parse(name: &str, src: &str) -> naga::Module {
    let m = naga::front::wgsl::parse_str(src)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(src)));
    Validator::new(ValidationFlags::all(), Capabilities::all())
        .validate(&m)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(src)));
    m
}

#[test]
fn visibility_pass_validates() {
    parse("visibility", &visibility_source());
}

#[test]
fn shade_pass_validates() {
    parse("shade pass", &shade_source());
}

#[test]
fn shadow_pass_validates() {
    parse("shadow pass", &shadow_source());
}

#[test]
fn vector_kernel_validates() {
    parse("vector kernel", &kernel_source());
}

#[test]
fn common_struct_offsets_match() {
    let m = parse("shade pass", &shade_source());
    same_layout!(
        m,
        GpuFrame,
        [
            ndc_from_world,
            eye,
            forward,
            right,
            up,
            camera,
            d0,
            dx,
            dy,
            grid,
            counts,
            settings,
            background,
            mask
        ]
    );
    same_layout!(m, GpuVertex, [position, normal]);
    same_layout!(m, GpuTriangle, [indices]);
    same_layout!(m, GpuSphere, [center_radius, info]);
    same_layout!(m, GpuPlane, [point, normal, info]);
    same_layout!(m, GpuSphereDraw, [rect, sphere]);
    same_layout!(m, GpuTexture, [info]);
    same_layout!(m, GpuShadowMap, [ndc_from_world, origin, s, u, f, info]);
}

/// The triangle info word means the same on both sides (the shading pass reads its material,
/// flags and mode with these).
#[test]
fn triangle_info_constants_match() {
    let m = parse("shade pass", &shade_source());
    let pairs = [
        ("TRI_TWO_SIDED", layout::TRI_TWO_SIDED),
        ("TRI_TEXTURED", layout::TRI_TEXTURED),
        ("TRI_NORMAL_MAPPED", layout::TRI_NORMAL_MAPPED),
        ("TRI_MODE_SHIFT", layout::TRI_MODE_SHIFT),
        ("TRI_MODE_MASK", layout::TRI_MODE_MASK),
        ("TRI_MATERIAL_MASK", layout::TRI_MATERIAL_MASK),
        ("MODE_PHONG", layout::MODE_PHONG),
        ("MODE_FLAT", layout::MODE_FLAT),
        ("MODE_GOURAUD", layout::MODE_GOURAUD),
    ];
    for (name, value) in pairs {
        assert_eq!(u32_constant(&m, name), value, "{name}");
    }
}
