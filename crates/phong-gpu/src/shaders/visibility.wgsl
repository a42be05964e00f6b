// The visibility pass (after common.wgsl): every primitive writes its id into the sample grid's
// id target, nearest wins. Triangles are rasterized by the GPU with w = view depth and
// z/w = znear / z_view, so the depth test is perspective-correct; spheres and planes are
// ray-cast impostors that write the same depth key through frag_depth, so all three are tested
// on one scale, exactly as the CPU rasterizer's 1/z keys (phong-raster's view.rs, analytic.rs).

struct TriangleOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) id: u32,
}

// Vertex `vi` of the non-indexed draw: corner vi % 3 of triangle vi / 3.
@vertex
fn triangle_vs(@builtin(vertex_index) vi: u32) -> TriangleOut {
    let t = vi / 3u;
    let k = triangles[t].indices[vi % 3u];
    var out: TriangleOut;
    out.clip = frame.ndc_from_world * vec4<f32>(vertices[k].position.xyz, 1.0);
    out.id = 1u + t;
    return out;
}

@fragment
fn triangle_fs(in: TriangleOut) -> @location(0) u32 {
    return in.id;
}

struct ImpostorOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) index: u32,
}

// The four corners of a quad as a triangle strip.
fn quad_corner(vi: u32) -> vec2<f32> {
    return vec2<f32>(f32(vi & 1u), f32((vi >> 1u) & 1u));
}

// Sample-grid position (pixels, y down) to a clip position at an arbitrary depth (the fragment
// writes the real one).
fn grid_to_clip(p: vec2<f32>) -> vec4<f32> {
    let g = vec2<f32>(f32(frame.grid.z), f32(frame.grid.w));
    return vec4<f32>(2.0 * p.x / g.x - 1.0, 1.0 - 2.0 * p.y / g.y, 0.5, 1.0);
}

// Sphere impostor `instance`: the quad over its sample rectangle [i0, i1] × [j0, j1] (inclusive
// sample indices, so the quad runs from i0 to i1 + 1 in pixel edges).
@vertex
fn sphere_vs(@builtin(vertex_index) vi: u32, @builtin(instance_index) instance: u32) -> ImpostorOut {
    let d = sphere_draws[instance];
    let c = quad_corner(vi);
    let lo = vec2<f32>(f32(d.rect.x), f32(d.rect.z));
    let hi = vec2<f32>(f32(d.rect.y + 1), f32(d.rect.w + 1));
    var out: ImpostorOut;
    out.clip = grid_to_clip(mix(lo, hi, c));
    out.index = d.sphere.x;
    return out;
}

struct ImpostorFragment {
    @location(0) id: u32,
    @builtin(frag_depth) depth: f32,
}

@fragment
fn sphere_fs(in: ImpostorOut) -> ImpostorFragment {
    let i = u32(in.clip.x);
    let j = u32(in.clip.y);
    let s = spheres[in.index];
    let oc = frame.eye.xyz - s.center_radius.xyz;
    let r = s.center_radius.w;
    let tau = ray_sphere_hit(oc, depth_ray(i, j), r * r);
    if tau <= 0.0 {
        discard;
    }
    return ImpostorFragment(1u + frame.counts.x + in.index, depth_key(tau));
}

// A plane covers the whole grid: one full-screen triangle per plane.
@vertex
fn plane_vs(@builtin(vertex_index) vi: u32, @builtin(instance_index) instance: u32) -> ImpostorOut {
    let c = vec2<f32>(f32((vi << 1u) & 2u), f32(vi & 2u));
    var out: ImpostorOut;
    out.clip = vec4<f32>(c.x * 2.0 - 1.0, 1.0 - c.y * 2.0, 0.5, 1.0);
    out.index = instance;
    return out;
}

@fragment
fn plane_fs(in: ImpostorOut) -> ImpostorFragment {
    let i = u32(in.clip.x);
    let j = u32(in.clip.y);
    let p = planes[in.index];
    let n = p.normal.xyz;
    // t = (p₀ − eye)·n / (D·n) with D·f = 1: the view depth of the hit.
    let tau = dot(p.point.xyz - frame.eye.xyz, n) / dot(depth_ray(i, j), n);
    if !(tau > 0.0) || tau > 3.4e38 {
        discard;
    }
    let id = 1u + frame.counts.x + frame.counts.y + in.index;
    return ImpostorFragment(id, depth_key(tau));
}
