// The shadow-map passes (after common.wgsl): depth only, one render pass per map. Triangles are
// rasterized by the GPU with the map's projection (the instance index names the map); spheres
// are ray-cast impostors over their texel rectangle writing the same key through frag_depth,
// as phong-raster's shadow/map.rs ray-casts them per texel.

@group(1) @binding(0) var<storage, read> shadow_maps: array<GpuShadowMap>;
@group(1) @binding(1) var<storage, read> shadow_spheres: array<GpuSphereDraw>;

// Vertex `vi` of the non-indexed draw into map `instance`.
@vertex
fn shadow_triangle_vs(@builtin(vertex_index) vi: u32, @builtin(instance_index) instance: u32) -> @builtin(position) vec4<f32> {
    let k = triangles[vi / 3u].indices[vi % 3u];
    return shadow_maps[instance].ndc_from_world * vec4<f32>(vertices[k].position.xyz, 1.0);
}

struct ShadowImpostor {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) draw: u32,
}

// Sphere impostor `instance`: the quad over its inclusive texel rectangle of its map.
@vertex
fn shadow_sphere_vs(@builtin(vertex_index) vi: u32, @builtin(instance_index) instance: u32) -> ShadowImpostor {
    let d = shadow_spheres[instance];
    let size = shadow_maps[d.sphere.y].f.w;
    let c = vec2<f32>(f32(vi & 1u), f32((vi >> 1u) & 1u));
    let lo = vec2<f32>(f32(d.rect.x), f32(d.rect.z));
    let hi = vec2<f32>(f32(d.rect.y + 1), f32(d.rect.w + 1));
    let p = mix(lo, hi, c);
    var out: ShadowImpostor;
    out.clip = vec4<f32>(2.0 * p.x / size - 1.0, 1.0 - 2.0 * p.y / size, 0.5, 1.0);
    out.draw = instance;
    return out;
}

@fragment
fn shadow_sphere_fs(in: ShadowImpostor) -> @builtin(frag_depth) f32 {
    let d = shadow_spheres[in.draw];
    let m = shadow_maps[d.sphere.y];
    let s = spheres[d.sphere.x];
    // The ray through the texel centre (Projection::texel_ray), its parameter the depth.
    let x = floor(in.clip.x) + 0.5;
    let y = floor(in.clip.y) + 0.5;
    var o = m.origin.xyz;
    var dir = m.f.xyz;
    if m.info.x == SHADOW_ORTHO {
        o = m.origin.xyz + (x / m.origin.w) * m.s.xyz - (y / m.origin.w) * m.u.xyz;
    } else {
        let c = 0.5 * m.f.w;
        let k = c / m.origin.w;
        dir = m.f.xyz + ((x - c) / k) * m.s.xyz - ((y - c) / k) * m.u.xyz;
    }
    let r = s.center_radius.w;
    let t = ray_sphere_hit(o - s.center_radius.xyz, dir, r * r);
    if t <= 0.0 {
        discard;
    }
    return map_key(m, map_depth(m, o) + t);
}
