//! One pixel re-traced with every step recorded, for `phong explain`: the primary ray of each
//! sample, what it hit, each light's `l`, distance, attenuation, spot factor, visibility and
//! terms, then the mirror and refracted rays, recursively.
//!
//! The arithmetic is the renderer's, call for call: the same camera rays ([`Strata`] offsets,
//! `CameraRays::direction`), the same `shade_terms_masked` / `TermMask::total` as
//! `Shader::shade_hit`, the same shadow and secondary rays (`shadow_ray`, `secondary_ray`,
//! `offset_epsilon`), the same sum and mean. So [`PixelExplanation::color`] is bit for bit the
//! colour [`crate::Tracer`] writes (the packet path is bit for bit the single-ray path: see
//! `block` and `shadow`), which `crates/phong-cli/tests/explain.rs` checks.

mod lights;

use crate::ray::{offset_epsilon, Hit, Ray};
use crate::sampling::Strata;
use crate::surface::SurfaceHit;
use crate::whitted::{reflect, secondary_ray, shadow_ray, Shader};
use crate::Tracer;
use glam::Vec3;
use lights::explain_light;
use phong_model::{
    shade_terms_masked, Color, LightSample, Object, Scene, ShadingMaterial, TermMask, Terms,
};

/// Everything that went into one pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelExplanation {
    /// Column.
    pub x: u32,
    /// Row.
    pub y: u32,
    /// One path per sample, in sample order.
    pub samples: Vec<SampleExplanation>,
    /// The pixel's colour as the renderer writes it: the sum of the samples' radiance, divided
    /// by their number where there is more than one.
    pub color: Color,
}

/// One sample of a pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct SampleExplanation {
    /// Where in the pixel the ray goes through (from its top-left corner, in `[0, 1)²`).
    pub offset: (f32, f32),
    /// The camera ray and everything it led to.
    pub path: PathStep,
}

/// One ray of a path and what arrives along it.
#[derive(Clone, Debug, PartialEq)]
pub struct PathStep {
    /// The ray.
    pub ray: Ray,
    /// Which surface of the path its hit would be (1 for the camera ray).
    pub depth: u32,
    /// What it hit; `None`: it left the scene and sees the background.
    pub hit: Option<HitExplanation>,
    /// The radiance arriving along the ray (the hit's total, or the background).
    pub radiance: Color,
}

/// The shading of one hit.
#[derive(Clone, Debug, PartialEq)]
pub struct HitExplanation {
    /// The ray parameter (the distance, rays being unit length).
    pub t: f32,
    /// The primitive id ([`crate::Accel`] order: triangles, spheres, planes).
    pub primitive: u32,
    /// The index of the object in `Scene::objects`.
    pub object: usize,
    /// The triangle of the mesh, for a mesh.
    pub triangle: Option<usize>,
    /// Point, normals, material index, texture coordinate, sidedness.
    pub surface: SurfaceHit,
    /// The shading normal `shade` used (flipped towards the viewer on a two-sided back face).
    pub normal: Vec3,
    /// Whether the point was lit as a front face (a one-sided back face gets emission and
    /// ambient only).
    pub front: bool,
    /// `v`, towards the viewer.
    pub view: Vec3,
    /// The coefficients at the point (texture maps applied).
    pub material: ShadingMaterial,
    /// The mask in force here (`None`: the whole model, as at every bounce).
    pub mask: Option<TermMask>,
    /// Every light, in scene order.
    pub lights: Vec<LightExplanation>,
    /// The terms of the kept lights (the mask's channel flags not yet applied).
    pub terms: Terms,
    /// The local colour the renderer adds: `terms` summed under the mask.
    pub local: Color,
    /// The mirror ray, where it was traced.
    pub reflection: Option<Bounce>,
    /// The refracted ray, where it was traced.
    pub refraction: Option<Bounce>,
    /// Whether `kt` went into the mirror ray (total internal reflection).
    pub total_internal_reflection: bool,
    /// Whether `max_depth` stopped a mirror or refracted ray this material would have cast.
    pub depth_limited: bool,
    /// `local + reflection + refraction`: what arrives along the ray.
    pub total: Color,
}

/// A secondary ray and its share.
#[derive(Clone, Debug, PartialEq)]
pub struct Bounce {
    /// `kr` (plus `kt` under total internal reflection) or `kt`.
    pub weight: Color,
    /// The ray and what it saw.
    pub path: Box<PathStep>,
    /// `weight ⊙ path.radiance`.
    pub contribution: Color,
}

/// What one light did at a hit.
#[derive(Clone, Debug, PartialEq)]
pub struct LightExplanation {
    /// Index into `Scene::lights`.
    pub index: usize,
    /// `ambient`, `point`, `directional` or `spot`.
    pub kind: &'static str,
    /// Whether the mask keeps this light.
    pub kept: bool,
    /// `l`, the distance and `att·spot` (`None` for an ambient light).
    pub sample: Option<LightSample>,
    /// `att` (1 for directional and ambient lights).
    pub attenuation: f32,
    /// The spot factor (1 for other lights).
    pub spot: f32,
    /// `n·l` with the normal `shade` used.
    pub n_dot_l: f32,
    /// `r = 2n(n·l) − l` (Phong) or `h = normalize(l + v)` (Blinn).
    pub r_or_h: Vec3,
    /// `r·v` (Phong) or `n·h` (Blinn), before the clamp and the gate.
    pub cos_specular: f32,
    /// Whether the light could be seen.
    pub visibility: Visibility,
    /// This light's ambient, diffuse and specular terms (emission left out), as `shade` adds them.
    pub terms: Terms,
}

/// A light's `V_j` at a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Visibility {
    /// `shade` did not ask: an ambient light, a back face, `n·l ≤ 0` or `att·spot = 0`.
    NotAsked,
    /// Shadows are off, so every light is visible.
    ShadowsOff,
    /// The shadow ray reached the light.
    Visible,
    /// The shadow ray was blocked by this object (index into `Scene::objects`).
    Blocked(Option<usize>),
}

/// The object and (for a mesh) triangle of primitive `prim`, in [`crate::Accel`]'s id order.
pub fn object_of(scene: &Scene, prim: u32) -> (usize, Option<usize>) {
    let mut id = prim as usize;
    // How many ids an object takes in each of the three runs: triangles, spheres, planes.
    let runs: [fn(&Object) -> usize; 3] = [
        |o| match o {
            Object::Mesh(m) => m.triangles.len(),
            _ => 0,
        },
        |o| usize::from(matches!(o, Object::Sphere(_))),
        |o| usize::from(matches!(o, Object::Plane(_))),
    ];
    for (run, count) in runs.iter().enumerate() {
        for (k, o) in scene.objects.iter().enumerate() {
            let n = count(o);
            if id < n {
                return (k, (run == 0).then_some(id));
            }
            id -= n;
        }
    }
    // Only an id from another scene's structure gets here: a bug, reported as object 0.
    debug_assert!(false, "primitive {prim} is not in the scene");
    (0, None)
}

impl Tracer {
    /// Re-traces pixel `(x, y)` recording every step (see the module docs); `None` for a
    /// pixel outside the image.
    pub fn explain_pixel(&self, x: u32, y: u32) -> Option<PixelExplanation> {
        let s = &self.scene().settings;
        if x >= s.width || y >= s.height {
            return None;
        }
        let cam = self.scene().camera.rays(s.width, s.height);
        let strata = Strata::new(s.samples);
        let shader = self.shader();
        let mut sum = Vec3::ZERO;
        let mut samples = Vec::with_capacity(strata.samples as usize);
        for k in 0..strata.samples {
            let offset = strata.offset(x, y, k);
            let dir = cam.direction(x as f32 + offset.0, y as f32 + offset.1);
            let path = step(&shader, Ray::new(cam.eye, dir), 1);
            sum += path.radiance;
            samples.push(SampleExplanation { offset, path });
        }
        // As `render_block`: the mean only where there are several samples.
        if strata.samples > 1 {
            sum /= strata.samples as f32;
        }
        Some(PixelExplanation {
            x,
            y,
            samples,
            color: sum,
        })
    }
}

/// `Shader::trace` with the steps kept.
fn step(shader: &Shader<'_>, ray: Ray, depth: u32) -> PathStep {
    match shader.accel.intersect(&ray) {
        None => PathStep {
            ray,
            depth,
            hit: None,
            radiance: if depth == 1 {
                shader.primary_background()
            } else {
                shader.scene.settings.background
            },
        },
        Some(hit) => {
            let s = shader.accel.surface(&ray, &hit);
            let h = shade_hit(shader, &ray, &hit, &s, depth);
            PathStep {
                ray,
                depth,
                radiance: h.total,
                hit: Some(h),
            }
        }
    }
}

/// `Shader::shade_hit` with the steps kept.
fn shade_hit(
    shader: &Shader<'_>,
    ray: &Ray,
    hit: &Hit,
    s: &SurfaceHit,
    depth: u32,
) -> HitExplanation {
    let scene = shader.scene;
    let settings = &scene.settings;
    let point = Shader::surface_point(ray, s);
    let material = shader.material(s);
    let mask = shader.mask_at(depth);
    let mut asked = vec![Visibility::NotAsked; scene.lights.len()];
    let mut visible = |j: usize, sample: &LightSample| {
        if !shader.shadows {
            asked[j] = Visibility::ShadowsOff;
            return true;
        }
        let shadow = shadow_ray(s, sample);
        let blocked = shader.accel.occluded(&shadow);
        asked[j] = if blocked {
            let by = shader.accel.intersect(&shadow);
            Visibility::Blocked(by.map(|h| object_of(scene, h.prim).0))
        } else {
            Visibility::Visible
        };
        !blocked
    };
    let model = settings.specular;
    let terms = shade_terms_masked(
        &point,
        &material,
        &scene.lights,
        model,
        mask.unwrap_or(&TermMask::ALL),
        &mut visible,
    );
    // The same sum `shade` (`Terms::total`) or `shade_masked` (`TermMask::total`) returns.
    let local = match mask {
        None => terms.total(),
        Some(m) => m.total(&terms),
    };
    let (normal, front) = point.facing_normal();
    let lights = scene
        .lights
        .iter()
        .enumerate()
        .map(|(j, light)| {
            let kept = mask.is_none_or(|m| m.keeps_light(j));
            explain_light(j, light, &point, &material, model, kept, asked[j])
        })
        .collect();
    let (object, triangle) = object_of(scene, hit.prim);
    let m = &scene.materials[s.material as usize];
    let mut out = HitExplanation {
        t: hit.t,
        primitive: hit.prim,
        object,
        triangle,
        surface: *s,
        normal,
        front,
        view: point.view,
        material,
        mask: mask.copied(),
        lights,
        terms,
        local,
        reflection: None,
        refraction: None,
        total_internal_reflection: false,
        depth_limited: false,
        total: local,
    };
    if depth >= settings.max_depth {
        out.depth_limited = m.reflect != Vec3::ZERO || m.transmit != Vec3::ZERO;
        return out;
    }
    let (reflect_weight, refracted) = Shader::secondary_weights(m, ray.dir, s.shading_normal, mask);
    out.total_internal_reflection =
        m.transmit != Vec3::ZERO && mask.is_none_or(|m| m.transmission) && refracted.is_none();
    let eps = offset_epsilon(s.position);
    if reflect_weight != Vec3::ZERO {
        let r = reflect(ray.dir, s.shading_normal);
        let sub = step(
            shader,
            secondary_ray(s.position, r, s.geometric_normal, eps),
            depth + 1,
        );
        let contribution = reflect_weight * sub.radiance;
        out.total += contribution;
        out.reflection = Some(Bounce {
            weight: reflect_weight,
            path: Box::new(sub),
            contribution,
        });
    }
    if let Some((kt, t)) = refracted {
        let sub = step(
            shader,
            secondary_ray(s.position, t, s.geometric_normal, eps),
            depth + 1,
        );
        let contribution = kt * sub.radiance;
        out.total += contribution;
        out.refraction = Some(Bounce {
            weight: kt,
            path: Box::new(sub),
            contribution,
        });
    }
    out
}
