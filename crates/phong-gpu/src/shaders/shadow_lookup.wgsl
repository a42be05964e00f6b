// The shading pass's shadow test (after common.wgsl and shade.wgsl): V_j at a point as
// phong-raster's shadow/mod.rs and shadow/map.rs compute it — planes decided exactly, then the
// light's map (or the cube face the point lies in) with a normal offset, a depth bias and
// bilinear percentage-closer filtering of the four texels around the point.

@group(1) @binding(2) var<storage, read> shadow_maps: array<GpuShadowMap>;
@group(1) @binding(3) var single_maps: texture_depth_2d_array;
@group(1) @binding(4) var face_maps: texture_depth_2d_array;

// Texels along the normal the receiver moves before the lookup (map.rs: NORMAL_OFFSET_TEXELS).
const NORMAL_OFFSET_TEXELS: f32 = 1.5;
// Texels the occluder must be nearer the light than the receiver (DEPTH_BIAS_TEXELS).
const DEPTH_BIAS_TEXELS: f32 = 1.0;
// The plane test's offset scale (mod.rs: OFFSET_SCALE), as the tracer offsets shadow rays.
const OFFSET_SCALE: f32 = 1e-4;
// "Nothing drawn here": farther than any receiver.
const FAR_DEPTH: f32 = 3.0e38;

// World size of one texel at depth z (Projection::texel_size).
fn texel_size(m: GpuShadowMap, z: f32) -> f32 {
    if m.info.x == SHADOW_ORTHO {
        return 1.0 / m.origin.w;
    }
    return 2.0 * max(z, 0.0) * m.origin.w / m.f.w;
}

// (x, y, w) of Projection::clip: x/w, y/w are texel coordinates (centres at +0.5, y down).
fn map_clip(m: GpuShadowMap, p: vec3<f32>) -> vec3<f32> {
    let r = p - m.origin.xyz;
    let x = dot(r, m.s.xyz);
    let y = dot(r, m.u.xyz);
    if m.info.x == SHADOW_ORTHO {
        return vec3<f32>(x * m.origin.w, -y * m.origin.w, 1.0);
    }
    let z = dot(r, m.f.xyz);
    let c = 0.5 * m.f.w;
    let k = c / m.origin.w;
    return vec3<f32>(c * z + k * x, c * z - k * y, z);
}

// The depth of the nearest occluder at texel (i, j), inside the map.
fn occluder_depth(m: GpuShadowMap, i: i32, j: i32) -> f32 {
    var key: f32;
    if m.info.w == SHADOW_IN_FACES {
        key = textureLoad(face_maps, vec2<i32>(i, j), i32(m.info.y), 0);
    } else {
        key = textureLoad(single_maps, vec2<i32>(i, j), i32(m.info.y), 0);
    }
    if !(key > 0.0) {
        return FAR_DEPTH;
    }
    if m.info.x == SHADOW_ORTHO {
        return (1.0 - key) * m.u.w;
    }
    return m.s.w / key;
}

// 1 where texel (i, j) lets light reach depth z (outside the map nothing bounded blocks it).
fn texel_lit(m: GpuShadowMap, i: i32, j: i32, z: f32, bias: f32) -> f32 {
    let n = i32(m.f.w);
    if i < 0 || j < 0 || i >= n || j >= n {
        return 1.0;
    }
    return select(0.0, 1.0, z <= occluder_depth(m, i, j) + bias);
}

// The light reaching p (normal n facing the viewer) through map m (map.rs: Map::visibility).
fn map_visibility(m: GpuShadowMap, p: vec3<f32>, n: vec3<f32>) -> f32 {
    let ws = texel_size(m, map_depth(m, p));
    let q = p + n * (NORMAL_OFFSET_TEXELS * ws);
    let c = map_clip(m, q);
    if !(c.z > 0.0) {
        return 1.0;
    }
    if m.info.x != SHADOW_ORTHO && c.z <= m.s.w {
        return 1.0;
    }
    let z = map_depth(m, q);
    let bias = DEPTH_BIAS_TEXELS * texel_size(m, z);
    let x = c.x / c.z - 0.5;
    let y = c.y / c.z - 0.5;
    // Also false for NaN.
    if !(abs(x) < 2.0e9 && abs(y) < 2.0e9) {
        return 1.0;
    }
    let x0 = floor(x);
    let y0 = floor(y);
    let fx = x - x0;
    let fy = y - y0;
    let i = i32(x0);
    let j = i32(y0);
    let top = texel_lit(m, i, j, z, bias) * (1.0 - fx) + texel_lit(m, i + 1, j, z, bias) * fx;
    let bottom = texel_lit(m, i, j + 1, z, bias) * (1.0 - fx) + texel_lit(m, i + 1, j + 1, z, bias) * fx;
    return top * (1.0 - fy) + bottom * fy;
}

// Whether a plane lies between p (offset along n) and light j (ShadowMaps::visibility).
fn plane_blocks(j: u32, p: vec3<f32>, n: vec3<f32>) -> bool {
    let light = scene_light(j);
    let scale = max(max(abs(p.x), abs(p.y)), max(abs(p.z), 1.0));
    let q = p + n * (OFFSET_SCALE * scale);
    for (var k = 0u; k < frame.counts.z; k++) {
        let pl = planes[k];
        let sq = dot(q - pl.point.xyz, pl.normal.xyz);
        var other: f32;
        if light.kind.x == LIGHT_DIRECTIONAL {
            other = dot(-light.direction.xyz, pl.normal.xyz);
        } else {
            other = dot(light.position.xyz - pl.point.xyz, pl.normal.xyz);
        }
        if sq * other < 0.0 {
            return true;
        }
    }
    return false;
}

// V_j of light j at p with the normal n turned towards the viewer, in [0, 1].
fn shadow_visibility(j: u32, p: vec3<f32>, n: vec3<f32>) -> f32 {
    if scene_light(j).kind.x == LIGHT_AMBIENT {
        return 1.0;
    }
    if plane_blocks(j, p, n) {
        return 0.0;
    }
    let head = shadow_maps[j];
    if head.info.x == SHADOW_NONE {
        return 1.0;
    }
    if head.info.x != SHADOW_CUBE {
        return map_visibility(head, p, n);
    }
    // The face the direction from the light lies in: +x, −x, +y, −y, +z, −z.
    let d = p - head.origin.xyz;
    let a = abs(d);
    var face: u32;
    if a.x >= a.y && a.x >= a.z {
        face = select(1u, 0u, d.x >= 0.0);
    } else if a.y >= a.z {
        face = select(3u, 2u, d.y >= 0.0);
    } else {
        face = select(5u, 4u, d.z >= 0.0);
    }
    return map_visibility(shadow_maps[head.info.z + face], p, n);
}
