//! The WGSL twin of the model cannot drift from the Rust side silently: naga validates
//! `shade.wgsl`, and the offsets of its structs and the values of its constants must equal those
//! of `gpu_layout.rs`.

use naga::valid::{Capabilities, ValidationFlags, Validator};
use phong_model::gpu_layout::{
    self as layout, GpuLight, GpuMaterial, GpuSurfacePoint, GpuTermMask,
};

mod naga_reflect;
use naga_reflect::{same_layout, u32_constant};

/// The two hooks `shade.wgsl` leaves to the shader that includes it, as simply as they can be
/// written, so the file can be validated on its own.
const HOOKS: &str = "
fn scene_light(j: u32) -> GpuLight { var l: GpuLight; return l; }
fn visibility(j: u32, p: vec3<f32>, n: vec3<f32>, s: LightSample) -> f32 { return 1.0; }
";

fn module() -> naga::Module {
    let src = format!("{}{HOOKS}", layout::SHADE_WGSL);
    naga::front::wgsl::parse_str(&src).unwrap_or_else(|e| panic!("{}", e.emit_to_string(&src)))
}

#[test]
fn shade_wgsl_validates() {
    let m = module();
    Validator::new(ValidationFlags::all(), Capabilities::all())
        .validate(&m)
        .unwrap_or_else(|e| panic!("shade.wgsl: {}", e.emit_to_string(layout::SHADE_WGSL)));
}

#[test]
fn struct_offsets_match() {
    let m = module();
    same_layout!(
        m,
        GpuLight,
        [
            position,
            direction,
            diffuse,
            specular,
            ambient,
            attenuation,
            cone,
            kind
        ]
    );
    same_layout!(
        m,
        GpuMaterial,
        [ambient, diffuse, specular, emission, shininess, maps, maps2]
    );
    same_layout!(m, GpuTermMask, [flags]);
    same_layout!(m, GpuSurfacePoint, [position, normal, view, flags]);
}

#[test]
fn constants_match() {
    let m = module();
    let pairs = [
        ("LIGHT_AMBIENT", layout::LIGHT_AMBIENT),
        ("LIGHT_POINT", layout::LIGHT_POINT),
        ("LIGHT_DIRECTIONAL", layout::LIGHT_DIRECTIONAL),
        ("LIGHT_SPOT", layout::LIGHT_SPOT),
        ("SPECULAR_PHONG", layout::SPECULAR_PHONG),
        ("SPECULAR_BLINN", layout::SPECULAR_BLINN),
        ("MASK_EMISSION", layout::MASK_EMISSION),
        ("MASK_AMBIENT", layout::MASK_AMBIENT),
        ("MASK_DIFFUSE", layout::MASK_DIFFUSE),
        ("MASK_SPECULAR", layout::MASK_SPECULAR),
        ("ALL_LIGHTS", layout::ALL_LIGHTS),
        ("NO_TEXTURE", layout::NO_TEXTURE),
    ];
    for (name, value) in pairs {
        assert_eq!(u32_constant(&m, name), value, "{name}");
    }
}
