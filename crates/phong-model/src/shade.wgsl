// The WGSL twin of the normative shading function (`shade.rs`, `light.rs`, `terms.rs`): the
// formula of MODEL.md with the same function names, so a reader can put the two side by side.
//
//   I = ke + Σ_ambient ka ⊙ La
//          + Σ_lights att · spot · ( ka ⊙ La_j + V_j · ( kd ⊙ Ld_j · max(0, n·l) + ks ⊙ Ls_j · S ) )
//   S = max(0, r·v)^α (Phong) or max(0, n·h)^α (Blinn-Phong); S = 0 when n·l ≤ 0; 0^0 = 1
//
// The structs below mirror `gpu_layout.rs` field for field (a test compares the offsets with
// naga). The shader that includes this file defines two hooks:
//   fn scene_light(j: u32) -> GpuLight       the j-th light of the scene
//   fn visibility(j: u32, p: vec3<f32>, n: vec3<f32>, s: LightSample) -> f32   V_j (1: lit)

const LIGHT_AMBIENT: u32 = 0u;
const LIGHT_POINT: u32 = 1u;
const LIGHT_DIRECTIONAL: u32 = 2u;
const LIGHT_SPOT: u32 = 3u;
const SPECULAR_PHONG: u32 = 0u;
const SPECULAR_BLINN: u32 = 1u;
const MASK_EMISSION: u32 = 1u;
const MASK_AMBIENT: u32 = 2u;
const MASK_DIFFUSE: u32 = 4u;
const MASK_SPECULAR: u32 = 8u;
const ALL_LIGHTS: u32 = 0xffffffffu;
const NO_TEXTURE: u32 = 0xffffffffu;

// One light (gpu_layout.rs: GpuLight). kind = [kind, has range, has inner cone, 0].
struct GpuLight {
    position: vec4<f32>,
    direction: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    ambient: vec4<f32>,
    attenuation: vec4<f32>,
    cone: vec4<f32>,
    kind: vec4<u32>,
}

// One material (gpu_layout.rs: GpuMaterial). shininess = [α, normal-map scale, -, -],
// maps = [map_Kd, map_Ks, map_Ka, map_Ns], maps2 = [emission map, normal map, -, -].
struct GpuMaterial {
    ambient: vec4<f32>,
    diffuse: vec4<f32>,
    specular: vec4<f32>,
    emission: vec4<f32>,
    shininess: vec4<f32>,
    maps: vec4<u32>,
    maps2: vec4<u32>,
}

// flags = [MASK_* bits, the only light kept or ALL_LIGHTS, 0, 0].
struct GpuTermMask {
    flags: vec4<u32>,
}

// A shading point of the test-vector kernel. flags = [two-sided, model, first light, count].
struct GpuSurfacePoint {
    position: vec4<f32>,
    normal: vec4<f32>,
    view: vec4<f32>,
    flags: vec4<u32>,
}

// The coefficients at one point, after texture lookup (shade.rs: ShadingMaterial).
struct ShadingMaterial {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
    shininess: f32,
    emission: vec3<f32>,
}

// The geometry at a shaded point (shade.rs: SurfacePoint).
struct SurfacePoint {
    position: vec3<f32>,
    normal: vec3<f32>,
    view: vec3<f32>,
    two_sided: bool,
}

// What a light sends to a point (light.rs: LightSample); distance is -1 for a directional light.
struct LightSample {
    l: vec3<f32>,
    distance: f32,
    factor: f32,
}

// The formula term by term (shade.rs: Terms).
struct Terms {
    emission: vec3<f32>,
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// x^y for x ≥ 0 with 0^0 = 1. WGSL's pow is undefined at x = 0, so 0^y (y > 0) is spelled out.
fn pow0(x: f32, y: f32) -> f32 {
    if y == 0.0 {
        return 1.0;
    }
    if x <= 0.0 {
        return 0.0;
    }
    return pow(x, y);
}

// The material of a GpuMaterial without its maps (material.rs: Material::untextured).
fn untextured(m: GpuMaterial) -> ShadingMaterial {
    return ShadingMaterial(m.ambient.xyz, m.diffuse.xyz, m.specular.xyz, m.shininess.x, m.emission.xyz);
}

// The normal facing the viewer and whether the point is lit as a front face.
fn facing_normal(p: SurfacePoint) -> vec4<f32> {
    if dot(p.normal, p.view) < 0.0 {
        if p.two_sided {
            return vec4<f32>(-p.normal, 1.0);
        }
        return vec4<f32>(p.normal, 0.0);
    }
    return vec4<f32>(p.normal, 1.0);
}

// 1 / (a + b·d + c·d²), times clamp(1 − (d/R)⁴, 0, 1)² with a range R (light.rs: Attenuation::factor).
fn attenuation_factor(light: GpuLight, d: f32) -> f32 {
    let c = light.attenuation;
    var att = 1.0 / (c.x + c.y * d + c.z * d * d);
    if light.kind.y != 0u {
        let ratio = d / c.w;
        let ratio2 = ratio * ratio;
        let window = clamp(1.0 - ratio2 * ratio2, 0.0, 1.0);
        att *= window * window;
    }
    return att;
}

// The spot factor for cos γ = (−l)·axis (light.rs: SpotCone::factor). WGSL's built-in smoothstep
// is GLSL's, the same Hermite step as light.rs's.
fn spot_factor(light: GpuLight, cos_gamma: f32) -> f32 {
    if cos_gamma < light.cone.x {
        return 0.0;
    }
    var f = pow0(max(cos_gamma, 0.0), light.cone.z);
    if light.kind.z != 0u {
        f *= smoothstep(light.cone.x, light.cone.y, cos_gamma);
    }
    return f;
}

// The light as seen from p (light.rs: Light::sample); not called for ambient lights.
fn light_sample(light: GpuLight, p: vec3<f32>) -> LightSample {
    if light.kind.x == LIGHT_DIRECTIONAL {
        return LightSample(-light.direction.xyz, -1.0, 1.0);
    }
    let to = light.position.xyz - p;
    let distance = length(to);
    let l = to / distance;
    var factor = attenuation_factor(light, distance);
    if light.kind.x == LIGHT_SPOT {
        let spot = spot_factor(light, dot(-l, light.direction.xyz));
        if spot > 0.0 {
            factor = spot * factor;
        } else {
            factor = 0.0;
        }
    }
    return LightSample(l, distance, factor);
}

// The specular factor S for unit n, l, v with n·l > 0 (shade.rs: specular_factor).
fn specular_factor(model: u32, n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, n_dot_l: f32, alpha: f32) -> f32 {
    var c: f32;
    if model == SPECULAR_BLINN {
        c = dot(n, normalize(l + v));
    } else {
        let r = 2.0 * n_dot_l * n - l;
        c = dot(r, v);
    }
    // The clamp comes before the power: max(0, x)^α, 0^0 = 1.
    return pow0(max(c, 0.0), alpha);
}

// The terms of one light j at the point (one iteration of shade.rs's loop) added to `terms`.
fn add_light(terms: ptr<function, Terms>, j: u32, point: SurfacePoint, n: vec3<f32>, front: bool, m: ShadingMaterial, model: u32) {
    let light = scene_light(j);
    if light.kind.x == LIGHT_AMBIENT {
        (*terms).ambient += m.ambient * light.ambient.xyz;
        return;
    }
    let s = light_sample(light, point.position);
    // `!(x > 0)` also skips a NaN factor (a spot light exactly at p), as shade.rs does.
    if !(s.factor > 0.0) {
        return;
    }
    (*terms).ambient += s.factor * m.ambient * light.ambient.xyz;
    if !front {
        return;
    }
    let n_dot_l = dot(n, s.l);
    if !(n_dot_l > 0.0) {
        return;
    }
    let vis = visibility(j, point.position, n, s);
    if vis <= 0.0 {
        return;
    }
    (*terms).diffuse += (vis * s.factor * n_dot_l) * m.diffuse * light.diffuse.xyz;
    if any(m.specular != vec3<f32>(0.0)) {
        let sf = specular_factor(model, n, s.l, point.view, n_dot_l, m.shininess);
        (*terms).specular += (vis * s.factor * sf) * m.specular * light.specular.xyz;
    }
}

// The formula at `point` term by term, over lights first .. first + count (shade.rs: shade_terms).
fn shade_terms(point: SurfacePoint, m: ShadingMaterial, first: u32, count: u32, model: u32) -> Terms {
    let facing = facing_normal(point);
    let n = facing.xyz;
    let front = facing.w > 0.5;
    var terms = Terms(m.emission, vec3<f32>(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
    for (var j = first; j < first + count; j++) {
        add_light(&terms, j, point, n, front, m, model);
    }
    return terms;
}

// The shaded colour (shade.rs: shade).
fn shade(point: SurfacePoint, m: ShadingMaterial, first: u32, count: u32, model: u32) -> vec3<f32> {
    let t = shade_terms(point, m, first, count, model);
    return t.emission + t.ambient + t.diffuse + t.specular;
}

// The kept terms under a mask (terms.rs: shade_masked): only the kept light is evaluated, only
// the kept channels are summed.
fn shade_masked(point: SurfacePoint, m: ShadingMaterial, first: u32, count: u32, model: u32, mask: GpuTermMask) -> vec3<f32> {
    // One call of shade_terms over the kept range (none: emission only): software Vulkan runs
    // every branch, so a second inlined copy of the light loop would cost every invocation.
    let only = mask.flags.y;
    var start = first;
    var n = count;
    if only != ALL_LIGHTS {
        start = first + only;
        n = select(0u, 1u, only < count);
    }
    let t = shade_terms(point, m, start, n, model);
    let bits = mask.flags.x;
    var c = vec3<f32>(0.0);
    if (bits & MASK_EMISSION) != 0u {
        c += t.emission;
    }
    if (bits & MASK_AMBIENT) != 0u {
        c += t.ambient;
    }
    if (bits & MASK_DIFFUSE) != 0u {
        c += t.diffuse;
    }
    if (bits & MASK_SPECULAR) != 0u {
        c += t.specular;
    }
    return c;
}

// The normal-mapped shading normal (normal_map.rs: perturb_normal): the texel s encodes
// t = 2s − 1, x and y scaled by `scale`; the result is normalize(t.x·T + t.y·B + t.z·N) with T
// the tangent made orthogonal to n and B = w·(n × T). A degenerate frame or result keeps n.
fn perturb_normal(n: vec3<f32>, tangent: vec4<f32>, s: vec3<f32>, scale: f32) -> vec3<f32> {
    let g = tangent.xyz - n * dot(n, tangent.xyz);
    let gl = length(g);
    if !(gl > 0.0) || gl != gl || gl > 3.4e38 {
        return n;
    }
    let t = g / gl;
    var handedness = 1.0;
    if tangent.w < 0.0 {
        handedness = -1.0;
    }
    let b = cross(n, t) * handedness;
    let m = s * 2.0 - vec3<f32>(1.0);
    let r = t * (m.x * scale) + b * (m.y * scale) + n * m.z;
    let rl = length(r);
    if !(rl > 0.0) || rl != rl || rl > 3.4e38 {
        return n;
    }
    return r / rl;
}
