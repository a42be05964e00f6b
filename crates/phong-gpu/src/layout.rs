//! The GPU back end's own buffer layouts (the model's lights and materials are
//! `phong_model::gpu_layout`): the frame uniform, mesh vertices and triangles, spheres, planes,
//! the sphere impostors' screen rectangles, and a triangle's info bits. `#[repr(C)]`, 16-byte
//! fields, sizes checked at compile time; `shaders/common.wgsl` declares the same structs (a naga test compares them).

use bytemuck::{Pod, Zeroable};

/// Bit of [`GpuTriangle::indices`]`[3]` set for a triangle of a two-sided mesh.
pub const TRI_TWO_SIDED: u32 = 1 << 27;
/// Bit set where the material has maps and the mesh texture coordinates.
pub const TRI_TEXTURED: u32 = 1 << 28;
/// Where the shading mode sits in the info word (bits 29–30): 0 Phong, 1 flat, 2 Gouraud.
pub const TRI_MODE_SHIFT: u32 = 29;
/// The mode's bits once shifted down.
pub const TRI_MODE_MASK: u32 = 3;
/// Bit set where the material has a normal map and the mesh tangents and texture coordinates
/// and is not Gouraud-shaded: the shading pass then perturbs the normal (the rasterizer's
/// rule). The mesh's tangents are in the tangent buffer at the triangle's vertex indices.
pub const TRI_NORMAL_MAPPED: u32 = 1 << 31;
/// The material index bits of the info word.
pub const TRI_MATERIAL_MASK: u32 = (1 << 27) - 1;
/// Mode value of Phong shading (interpolated normals).
pub const MODE_PHONG: u32 = 0;
/// Mode value of flat shading (the face normal).
pub const MODE_FLAT: u32 = 1;
/// Mode value of Gouraud shading (the model at the vertices).
pub const MODE_GOURAUD: u32 = 2;

/// Everything one frame's passes read.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuFrame {
    /// World to normalized device coordinates, column-major; `w` is the view depth and
    /// `z/w = znear / z_view` (reversed depth, larger is nearer, as the CPU raster's `1/z`).
    pub ndc_from_world: [[f32; 4]; 4],
    /// The eye (`w` unused).
    pub eye: [f32; 4],
    /// `f`, the unit forward vector.
    pub forward: [f32; 4],
    /// `s`, the unit right vector.
    pub right: [f32; 4],
    /// `u`, the unit up vector of the image.
    pub up: [f32; 4],
    /// `[tan(fov/2), width/height, width, height]` of the output image.
    pub camera: [f32; 4],
    /// `D` with `D·f = 1` through sample (0, 0) (`w`: the near distance).
    pub d0: [f32; 4],
    /// Change of that `D` per sample to the right.
    pub dx: [f32; 4],
    /// Change of that `D` per sample down.
    pub dy: [f32; 4],
    /// `[a, b, grid width, grid height]`: the sample grid of a pixel and of the frame.
    pub grid: [u32; 4],
    /// `[triangles, spheres, planes, lights]`: primitive ids are 1 + triangle, then spheres,
    /// then planes (0 is nothing).
    pub counts: [u32; 4],
    /// `[specular model, shadows on, 0, 0]`.
    pub settings: [u32; 4],
    /// The background colour (`w` unused).
    pub background: [f32; 4],
    /// The term mask (`phong_model::gpu_layout::GpuTermMask::flags`).
    pub mask: [u32; 4],
}

/// One mesh vertex in world space.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuVertex {
    /// Position, and the texture coordinate's `u` in `w`.
    pub position: [f32; 4],
    /// Unit normal (zero where the mesh has none), and `v` in `w`.
    pub normal: [f32; 4],
}

/// One triangle: three global vertex indices and the info word (material, flags, mode).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuTriangle {
    /// `[i0, i1, i2, info]`.
    pub indices: [u32; 4],
}

/// A sphere.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuSphere {
    /// `[centre, radius]`.
    pub center_radius: [f32; 4],
    /// `[material, two-sided, 0, 0]`.
    pub info: [u32; 4],
}

/// A plane.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuPlane {
    /// A point on it.
    pub point: [f32; 4],
    /// Its unit normal.
    pub normal: [f32; 4],
    /// `[material, two-sided, 0, 0]`.
    pub info: [u32; 4],
}

/// A sphere impostor of one frame: which sphere, and the inclusive sample rectangle that
/// bounds its projection.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuSphereDraw {
    /// `[i0, i1, j0, j1]`.
    pub rect: [i32; 4],
    /// `[sphere index, 0, 0, 0]`.
    pub sphere: [u32; 4],
}

/// A texture of the texture table: where its texels start in the texel buffer, and its size.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuTexture {
    /// `[first texel, width, height, 0]`.
    pub info: [u32; 4],
}

/// [`GpuShadowMap::info`] kind: the light has no map (only planes can block it).
pub const SHADOW_NONE: u32 = 0;
/// An orthographic map (a directional light).
pub const SHADOW_ORTHO: u32 = 1;
/// A perspective map (a narrow spot light, or one cube face).
pub const SHADOW_PERSP: u32 = 2;
/// A cube of six perspective faces (a point light, a wide spot light).
pub const SHADOW_CUBE: u32 = 3;
/// [`GpuShadowMap::info`]`[3]` of a map whose layer is in the single-map array.
pub const SHADOW_IN_SINGLES: u32 = 0;
/// … in the cube-face array.
pub const SHADOW_IN_FACES: u32 = 1;

/// One shadow map (entry `j < lights` is light `j`'s map, or its cube's header; the cube
/// faces follow): how it projects (phong-raster's `Projection`) and where its depth is.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub struct GpuShadowMap {
    /// World to the map's clip space (depth `znear / z` or `1 − z / range`, nearer larger).
    pub ndc_from_world: [[f32; 4]; 4],
    /// The map's corner (orthographic) or the light's position; `w`: texels per world unit
    /// (orthographic) or `tan` of half the field (perspective).
    pub origin: [f32; 4],
    /// Right (`w`: the near distance).
    pub s: [f32; 4],
    /// Up (`w`: the orthographic depth range).
    pub u: [f32; 4],
    /// The axis (`w`: texels per side).
    pub f: [f32; 4],
    /// `[SHADOW_* kind, layer, first face (cube), SHADOW_IN_*]`.
    pub info: [u32; 4],
}

const _: () = assert!(std::mem::size_of::<GpuShadowMap>() == 144);
const _: () = assert!(std::mem::size_of::<GpuFrame>() == 272);
const _: () = assert!(std::mem::size_of::<GpuVertex>() == 32);
const _: () = assert!(std::mem::size_of::<GpuTriangle>() == 16);
const _: () = assert!(std::mem::size_of::<GpuSphere>() == 32);
const _: () = assert!(std::mem::size_of::<GpuPlane>() == 48);
const _: () = assert!(std::mem::size_of::<GpuSphereDraw>() == 32);
const _: () = assert!(std::mem::size_of::<GpuTexture>() == 16);
// The mode bits (values up to MODE_GOURAUD) stay clear of the normal-map bit.
const _: () = assert!(MODE_GOURAUD & TRI_MODE_MASK == MODE_GOURAUD);
const _: () = assert!((TRI_MODE_MASK << TRI_MODE_SHIFT) & TRI_NORMAL_MAPPED == 0);
