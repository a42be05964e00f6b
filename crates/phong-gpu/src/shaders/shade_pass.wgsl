// The shading pass (after common.wgsl and the model's shade.wgsl): one invocation per output
// pixel rebuilds the surface behind each of its samples from the primitive id the visibility
// pass left there — the sample's unit primary ray intersected exactly with that primitive, as
// phong-raster's surface.rs does — lights it with the model's `shade_masked`, and writes the
// mean of the samples (in the CPU raster's order) as linear RGB.

@group(0) @binding(6) var<storage, read> materials: array<GpuMaterial>;
@group(0) @binding(7) var<storage, read> lights: array<GpuLight>;
@group(0) @binding(8) var<storage, read> textures: array<GpuTexture>;
@group(0) @binding(9) var<storage, read> texels: array<vec4<f32>>;
// The normal-mapped meshes' tangents (xyz, handedness in w), by global vertex index.
@group(0) @binding(10) var<storage, read> tangents: array<vec4<f32>>;
@group(1) @binding(0) var ids: texture_2d<u32>;
@group(1) @binding(1) var<storage, read_write> out_pixels: array<f32>;

const WORKGROUP: u32 = 8u;

// shade.wgsl's hook: the scene's lights.
fn scene_light(j: u32) -> GpuLight {
    return lights[j];
}

// Set while a Gouraud vertex is lit: the CPU raster's vertex colours take a light as visible
// or not (V_j ≥ ½), where a pixel's lookup is filtered. (Per invocation, so it cannot race.)
var<private> binary_shadows: bool = false;

// shade.wgsl's hook: V_j, from the shadow maps when shadows are on (shadow_lookup.wgsl).
fn visibility(j: u32, p: vec3<f32>, n: vec3<f32>, s: LightSample) -> f32 {
    if frame.settings.y == 0u {
        return 1.0;
    }
    let v = shadow_visibility(j, p, n);
    if binary_shadows {
        return select(0.0, 1.0, v >= 0.5);
    }
    return v;
}

// The texel at integer coordinates, wrapped into range (texture.rs: Texture::texel).
fn texel(t: GpuTexture, x: i32, y: i32) -> vec3<f32> {
    let w = i32(t.info.y);
    let h = i32(t.info.z);
    let xi = ((x % w) + w) % w;
    let yi = ((y % h) + h) % h;
    return texels[t.info.x + u32(yi * w + xi)].xyz;
}

// Bilinear, repeating, v up, texel centres at half-integers (texture.rs: Texture::sample).
fn sample_texture(index: u32, uv: vec2<f32>) -> vec3<f32> {
    let t = textures[index];
    let x = uv.x * f32(t.info.y) - 0.5;
    let y = (1.0 - uv.y) * f32(t.info.z) - 0.5;
    let x0 = floor(x);
    let y0 = floor(y);
    let fx = x - x0;
    let fy = y - y0;
    let xi = i32(x0);
    let yi = i32(y0);
    let top = mix(texel(t, xi, yi), texel(t, xi + 1, yi), fx);
    let bottom = mix(texel(t, xi, yi + 1), texel(t, xi + 1, yi + 1), fx);
    return mix(top, bottom, fy);
}

// The coefficients of material `index` at `uv` (material.rs: Material::at).
fn material_at(index: u32, uv: vec2<f32>) -> ShadingMaterial {
    let g = materials[index];
    var m = untextured(g);
    if g.maps.x != NO_TEXTURE {
        m.diffuse *= sample_texture(g.maps.x, uv);
    }
    if g.maps.y != NO_TEXTURE {
        m.specular *= sample_texture(g.maps.y, uv);
    }
    if g.maps.z != NO_TEXTURE {
        m.ambient *= sample_texture(g.maps.z, uv);
    }
    if g.maps.w != NO_TEXTURE {
        m.shininess *= sample_texture(g.maps.w, uv).x;
    }
    if g.maps2.x != NO_TEXTURE {
        m.emission *= sample_texture(g.maps2.x, uv);
    }
    return m;
}

fn material_of(info: u32, uv: vec2<f32>) -> ShadingMaterial {
    let index = info & TRI_MATERIAL_MASK;
    if (info & TRI_TEXTURED) != 0u {
        return material_at(index, uv);
    }
    return untextured(materials[index]);
}

// The normal n of a normal-mapped triangle (corners c, barycentric weights [w, u, v]) perturbed
// by its material's map at uv, as phong-raster's surface.rs `normal_mapped`: the tangent is
// interpolated like the normal, the first corner's handedness stands for the triangle, and a
// degenerate tangent frame keeps n (perturb_normal).
fn normal_mapped(info: u32, c: vec3<u32>, n: vec3<f32>, weights: vec3<f32>, uv: vec2<f32>) -> vec3<f32> {
    let g = materials[info & TRI_MATERIAL_MASK];
    let a = tangents[c.x];
    let t = a * weights.x + tangents[c.y] * weights.y + tangents[c.z] * weights.z;
    return perturb_normal(n, vec4<f32>(t.xyz, a.w), sample_texture(g.maps2.y, uv), g.shininess.y);
}

fn normalize_or(v: vec3<f32>, fallback: vec3<f32>) -> vec3<f32> {
    let len2 = dot(v, v);
    if len2 > 0.0 && len2 < 3.4e38 {
        return v * inverseSqrt(len2);
    }
    return fallback;
}

fn lit(p: SurfacePoint, m: ShadingMaterial) -> vec3<f32> {
    let mask = GpuTermMask(frame.mask);
    return shade_masked(p, m, 0u, frame.counts.w, frame.settings.x, mask);
}

// Möller–Trumbore as surface.rs's ray_triangle: (t, u, v), or w = 0 for a parallel ray.
fn ray_triangle(o: vec3<f32>, d: vec3<f32>, p0: vec3<f32>, p1: vec3<f32>, p2: vec3<f32>) -> vec4<f32> {
    let e1 = p1 - p0;
    let e2 = p2 - p0;
    let pvec = cross(d, e2);
    let det = dot(e1, pvec);
    if det == 0.0 || !(abs(det) < 3.4e38) {
        return vec4<f32>(0.0);
    }
    let inv = 1.0 / det;
    let tvec = o - p0;
    let u = dot(tvec, pvec) * inv;
    let qvec = cross(tvec, e1);
    let v = dot(d, qvec) * inv;
    let t = dot(e2, qvec) * inv;
    return vec4<f32>(t, u, v, 1.0);
}

// What a sample shows, before lighting: the point, the material's info word and uv, and for
// a Gouraud triangle its corners and barycentric weights (the model is then evaluated at the
// three vertices instead of at the point).
struct Surface {
    point: SurfacePoint,
    info: u32,
    uv: vec2<f32>,
    gouraud: bool,
    corners: vec3<u32>,
    weights: vec3<f32>,
}

// The surface of triangle t on the ray from eye along d (surface.rs).
fn triangle_surface(t: u32, eye: vec3<f32>, d: vec3<f32>) -> Surface {
    let tri = triangles[t].indices;
    let v0 = vertices[tri.x];
    let v1 = vertices[tri.y];
    let v2 = vertices[tri.z];
    let p0 = v0.position.xyz;
    let p1 = v1.position.xyz;
    let p2 = v2.position.xyz;
    let hit = ray_triangle(eye, d, p0, p1, p2);
    var position = (p0 + p1 + p2) / 3.0;
    var u = 1.0 / 3.0;
    var v = 1.0 / 3.0;
    if hit.w != 0.0 {
        position = eye + hit.x * d;
        u = hit.y;
        v = hit.z;
    }
    let w = 1.0 - u - v;
    let info = tri.w;
    let mode = (info >> TRI_MODE_SHIFT) & TRI_MODE_MASK;
    let face = normalize_or(cross(p1 - p0, p2 - p0), -d);
    var normal = face;
    if mode == MODE_PHONG {
        normal = normalize_or(v0.normal.xyz * w + v1.normal.xyz * u + v2.normal.xyz * v, face);
    }
    let uv0 = vec2<f32>(v0.position.w, v0.normal.w);
    let uv1 = vec2<f32>(v1.position.w, v1.normal.w);
    let uv2 = vec2<f32>(v2.position.w, v2.normal.w);
    let uv = uv0 * w + uv1 * u + uv2 * v;
    if (info & TRI_NORMAL_MAPPED) != 0u {
        normal = normal_mapped(info, tri.xyz, normal, vec3<f32>(w, u, v), uv);
    }
    let point = SurfacePoint(position, normal, -d, (info & TRI_TWO_SIDED) != 0u);
    return Surface(point, info, uv, mode == MODE_GOURAUD, tri.xyz, vec3<f32>(w, u, v));
}

// The surface of primitive id − 1 = k (not a triangle: a sphere or a plane).
fn shape_surface(k: u32, eye: vec3<f32>, d: vec3<f32>) -> Surface {
    let n_tri = frame.counts.x;
    let n_sph = frame.counts.y;
    var point: SurfacePoint;
    var material: u32;
    if k < n_tri + n_sph {
        let s = spheres[k - n_tri];
        let c = s.center_radius.xyz;
        let r = s.center_radius.w;
        let t = ray_sphere(eye, d, c, r * r);
        let p = eye + t * d;
        point = SurfacePoint(p, normalize_or(p - c, -d), -d, s.info.y != 0u);
        material = s.info.x;
    } else {
        let pl = planes[k - n_tri - n_sph];
        let n = pl.normal.xyz;
        let t = dot(pl.point.xyz - eye, n) / dot(d, n);
        point = SurfacePoint(eye + t * d, n, -d, pl.info.y != 0u);
        material = pl.info.x;
    }
    // An untextured info word: only the material index.
    return Surface(point, material & TRI_MATERIAL_MASK, vec2<f32>(0.0), false, vec3<u32>(0u), vec3<f32>(1.0, 0.0, 0.0));
}

// The colour of sample (i, j) showing primitive `id`. The model is written out once, in a loop
// of one evaluation (the point) or three (a Gouraud triangle's vertices, each with its own view
// vector, as phong-raster's gouraud.rs): software Vulkan (lavapipe) runs every branch of a
// shader for every invocation, so each extra inlined copy of the model costs every pixel.
fn sample_color(id: u32, i: u32, j: u32) -> vec3<f32> {
    if id == NO_PRIMITIVE {
        if (frame.mask.x & MASK_EMISSION) != 0u {
            return frame.background.xyz;
        }
        return vec3<f32>(0.0);
    }
    let eye = frame.eye.xyz;
    let d = sample_ray(i, j);
    let k = id - 1u;
    var s: Surface;
    if k < frame.counts.x {
        s = triangle_surface(k, eye, d);
    } else {
        s = shape_surface(k, eye, d);
    }
    let evaluations = select(1u, 3u, s.gouraud);
    var c = vec3<f32>(0.0);
    for (var e = 0u; e < evaluations; e++) {
        var point = s.point;
        var uv = s.uv;
        var weight = 1.0;
        if s.gouraud {
            let vx = vertices[s.corners[e]];
            let p = vx.position.xyz;
            let view = normalize_or(eye - p, vec3<f32>(0.0, 0.0, 1.0));
            point = SurfacePoint(p, normalize_or(vx.normal.xyz, view), view, s.point.two_sided);
            uv = vec2<f32>(vx.position.w, vx.normal.w);
            weight = s.weights[e];
        }
        binary_shadows = s.gouraud;
        let color = lit(point, material_of(s.info, uv));
        if s.gouraud {
            c += color * weight;
        } else {
            c = color;
        }
    }
    return c;
}

@compute @workgroup_size(WORKGROUP, WORKGROUP, 1)
fn shade_main(@builtin(global_invocation_id) gid: vec3<u32>) {
    let width = u32(frame.camera.z);
    let height = u32(frame.camera.w);
    if gid.x >= width || gid.y >= height {
        return;
    }
    let a = frame.grid.x;
    let b = frame.grid.y;
    var sum = vec3<f32>(0.0);
    for (var sy = 0u; sy < b; sy++) {
        for (var sx = 0u; sx < a; sx++) {
            let i = gid.x * a + sx;
            let j = gid.y * b + sy;
            let id = textureLoad(ids, vec2<u32>(i, j), 0).x;
            sum += sample_color(id, i, j);
        }
    }
    var c = sum;
    if a * b > 1u {
        c = sum * (1.0 / f32(a * b));
    }
    let base = 3u * (gid.y * width + gid.x);
    out_pixels[base] = c.x;
    out_pixels[base + 1u] = c.y;
    out_pixels[base + 2u] = c.z;
}
