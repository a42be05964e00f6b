// What both passes of the GPU back end read (layout.rs declares the same structs): the frame,
// the scene's buffers, primitive ids, the camera's primary rays and the exact ray/shape
// intersections of the CPU back ends (phong-raster's surface.rs), so every back end looks at
// the same point of the same surface.

struct GpuFrame {
    ndc_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    forward: vec4<f32>,
    right: vec4<f32>,
    up: vec4<f32>,
    camera: vec4<f32>,
    d0: vec4<f32>,
    dx: vec4<f32>,
    dy: vec4<f32>,
    grid: vec4<u32>,
    counts: vec4<u32>,
    settings: vec4<u32>,
    background: vec4<f32>,
    mask: vec4<u32>,
}

struct GpuVertex {
    position: vec4<f32>,
    normal: vec4<f32>,
}

struct GpuTriangle {
    indices: vec4<u32>,
}

struct GpuSphere {
    center_radius: vec4<f32>,
    info: vec4<u32>,
}

struct GpuPlane {
    point: vec4<f32>,
    normal: vec4<f32>,
    info: vec4<u32>,
}

struct GpuSphereDraw {
    rect: vec4<i32>,
    sphere: vec4<u32>,
}

struct GpuTexture {
    info: vec4<u32>,
}

const TRI_TWO_SIDED: u32 = 0x08000000u;
const TRI_TEXTURED: u32 = 0x10000000u;
const TRI_MODE_SHIFT: u32 = 29u;
const TRI_MODE_MASK: u32 = 3u;
const TRI_NORMAL_MAPPED: u32 = 0x80000000u;
const TRI_MATERIAL_MASK: u32 = 0x07ffffffu;
const MODE_PHONG: u32 = 0u;
const MODE_FLAT: u32 = 1u;
const MODE_GOURAUD: u32 = 2u;
const NO_PRIMITIVE: u32 = 0u;

@group(0) @binding(0) var<uniform> frame: GpuFrame;
@group(0) @binding(1) var<storage, read> vertices: array<GpuVertex>;
@group(0) @binding(2) var<storage, read> triangles: array<GpuTriangle>;
@group(0) @binding(3) var<storage, read> spheres: array<GpuSphere>;
@group(0) @binding(4) var<storage, read> planes: array<GpuPlane>;
@group(0) @binding(5) var<storage, read> sphere_draws: array<GpuSphereDraw>;

// The unit primary ray through image point (x, y) in pixels (camera.rs: CameraRays::direction):
// normalize(f + (2x/W − 1)·t·A·s + (1 − 2y/H)·t·u).
fn camera_direction(x: f32, y: f32) -> vec3<f32> {
    let c = frame.camera;
    let sx = (2.0 * x / c.z - 1.0) * c.x * c.y;
    let sy = (1.0 - 2.0 * y / c.w) * c.x;
    return normalize(frame.forward.xyz + sx * frame.right.xyz + sy * frame.up.xyz);
}

// The unit ray of sample (i, j) of the grid: its centre as an image point, ((i + ½)/a, (j + ½)/b).
fn sample_ray(i: u32, j: u32) -> vec3<f32> {
    let x = (f32(i) + 0.5) / f32(frame.grid.x);
    let y = (f32(j) + 0.5) / f32(frame.grid.y);
    return camera_direction(x, y);
}

// The ray with D·f = 1 through sample (i, j): its parameter at a hit is the view depth.
fn depth_ray(i: u32, j: u32) -> vec3<f32> {
    return frame.d0.xyz + f32(i) * frame.dx.xyz + f32(j) * frame.dy.xyz;
}

// The depth-buffer value of view depth z: znear / z (reversed, 1 at the near plane).
fn depth_key(z: f32) -> f32 {
    return min(frame.d0.w / z, 1.0);
}

// The sphere hit of o + t·d (the nearer root in front of o, else the farther), or −1 for a miss;
// the stable form of surface.rs's ray_sphere_hit.
fn ray_sphere_hit(oc: vec3<f32>, d: vec3<f32>, r2: f32) -> f32 {
    let a = dot(d, d);
    let b = -dot(oc, d);
    let g = oc + d * (b / a);
    let disc = r2 - dot(g, g);
    if !(disc >= 0.0) {
        return -1.0;
    }
    let root = sqrt(a * disc);
    let q = b + select(-root, root, b >= 0.0);
    let c0 = dot(oc, oc) - r2;
    let t0 = c0 / q;
    let t1 = q / a;
    let near = min(t0, t1);
    let far = max(t0, t1);
    if near > 0.0 {
        return near;
    }
    if far > 0.0 {
        return far;
    }
    return -1.0;
}

// surface.rs's ray_sphere: as ray_sphere_hit, but a grazing ray gets the tangent point.
fn ray_sphere(o: vec3<f32>, d: vec3<f32>, center: vec3<f32>, r2: f32) -> f32 {
    let f = o - center;
    let a = dot(d, d);
    let b = -dot(f, d);
    let g = f + d * (b / a);
    let disc = max(r2 - dot(g, g), 0.0);
    let root = sqrt(a * disc);
    let q = b + select(-root, root, b >= 0.0);
    let c0 = dot(f, f) - r2;
    let t0 = c0 / q;
    let t1 = q / a;
    return select(max(t0, t1), min(t0, t1), min(t0, t1) > 0.0);
}

// One shadow map (layout.rs: GpuShadowMap). origin.w: texels per unit (ortho) or tan(half
// field) (persp); s.w: znear; u.w: ortho depth range; f.w: side; info = [kind, layer, first
// face, array].
struct GpuShadowMap {
    ndc_from_world: mat4x4<f32>,
    origin: vec4<f32>,
    s: vec4<f32>,
    u: vec4<f32>,
    f: vec4<f32>,
    info: vec4<u32>,
}

const SHADOW_NONE: u32 = 0u;
const SHADOW_ORTHO: u32 = 1u;
const SHADOW_PERSP: u32 = 2u;
const SHADOW_CUBE: u32 = 3u;
const SHADOW_IN_SINGLES: u32 = 0u;
const SHADOW_IN_FACES: u32 = 1u;

// The depth of p along a map's axis (shadow/projection.rs: Projection::depth).
fn map_depth(m: GpuShadowMap, p: vec3<f32>) -> f32 {
    return dot(p - m.origin.xyz, m.f.xyz);
}

// The key a map stores for depth z: znear / z (perspective) or 1 − z / range (orthographic);
// 0, the cleared value, means nothing there.
fn map_key(m: GpuShadowMap, z: f32) -> f32 {
    if m.info.x == SHADOW_ORTHO {
        return 1.0 - z / m.u.w;
    }
    return min(m.s.w / z, 1.0);
}
