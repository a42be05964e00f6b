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
use std::mem::{offset_of, size_of};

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

fn wgsl_struct(module: &naga::Module, name: &str) -> (Vec<(String, u32)>, u32) {
    for (_, ty) in module.types.iter() {
        if let (Some(n), naga::TypeInner::Struct { members, span }) = (&ty.name, &ty.inner) {
            if n == name {
                let fields = members
                    .iter()
                    .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                    .collect();
                return (fields, *span);
            }
        }
    }
    panic!("no WGSL struct {name}");
}

macro_rules! same_layout {
    ($m:expr, $ty:ident, [$($field:ident),* $(,)?]) => {{
        let (wgsl, span) = wgsl_struct(&$m, stringify!($ty));
        let rust: Vec<(String, u32)> =
            vec![$((stringify!($field).to_string(), offset_of!($ty, $field) as u32)),*];
        assert_eq!(wgsl, rust, "field offsets of {}", stringify!($ty));
        assert_eq!(span as usize, size_of::<$ty>(), "size of {}", stringify!($ty));
    }};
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

fn u32_constant(module: &naga::Module, name: &str) -> u32 {
    let (_, c) = module
        .constants
        .iter()
        .find(|(_, c)| c.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("common.wgsl has no constant {name}"));
    match module.global_expressions[c.init] {
        naga::Expression::Literal(naga::Literal::U32(v)) => v,
        ref other => panic!("{name} is not a u32 literal: {other:?}"),
    }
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
