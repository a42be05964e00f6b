//! phong's Whitted ray tracer: a BVH8 over spheres and triangles, hard shadows, mirrors and
//! glass, shading with the one normative formula (`phong_model::shade`).
//!
//! - Geometry ([`Accel`]): binned-SAH BVH, built in parallel and deterministically, collapsed
//!   to 8-wide nodes; AVX2 node and packet tests where the CPU has them (runtime detection),
//!   portable lanes elsewhere; planes tested beside the tree.
//! - Rendering ([`Tracer`]): 16 × 16 tiles over the rayon pool; inside a tile, 8 × 8 blocks of
//!   primary rays and then each light's shadow rays go through the tree as 64-ray packets;
//!   reflection and refraction rays are traced one by one.
//! - Determinism: a pixel depends only on its own block, sample positions come from a hash of
//!   the pixel and sample index, and hits are the least `(t, id)`, so the bytes do not depend
//!   on the thread count.
//!
//! # Semantics
//!
//! - Primary rays: `camera.rays(w, h).direction(x + 0.5, y + 0.5)` for one sample; for
//!   `n > 1` one jittered sample per cell of an `a × b` grid ([`sampling`]), averaged.
//! - Closest hit with `t > tmin`; triangles by a watertight edge test (no ray slips through
//!   an edge two triangles share), spheres by the stable quadratic, planes analytically. Mesh
//!   normals are interpolated where the mesh has them ([`surface`]).
//! - Local shading is `phong_model::shade`, whose visibility callback answers from shadow rays
//!   (packets cast ahead for the lights it will ask about, else a single ray): origin
//!   `p + eps·n_f` with `eps = 1e-4·max(1, max|p|)` and `n_f` the geometric normal on the
//!   light's side, towards `sample.l`, ending `eps` short of `sample.distance`; any hit blocks.
//! - Whitted recursion to `max_depth` surfaces: `I + kr ⊙ trace(reflect) + kt ⊙ trace(refract)`,
//!   total internal reflection adding `kt` to the reflection; directions from the shading
//!   normal, origins offset along the geometric one to the side the ray goes.
//!
//! # Layers, bottom up
//!
//! | module | what |
//! |---|---|
//! | `lanes`, `avx2` | one arithmetic for 1 or 8 lanes (`f32`, portable, AVX2), so scalar and SIMD results agree bit for bit |
//! | `primitives`, `leaf` | triangle, sphere and plane tests; 8-triangle SoA leaf blocks |
//! | `binning`, `sweep`, `build`, `bvh` | binned and exact SAH, the parallel BVH8 builder, the node layout |
//! | `traverse`, `packet`, `packet_nodes`, `packet_walk` | single-ray and 64-ray packet traversal (interval culling for the packet) |
//! | [`accel`] | the queries, with run-time SIMD dispatch |
//! | `whitted`, `shadow`, `block` | shading, recursion, the shadow packets of a block, the blocks |
//! | [`tracer`], [`embree`] | the `Renderer`, and Embree's benchmark ray set |
//! | [`explain`] | one pixel re-traced with every step recorded (`phong explain`) |
//!
//! Benchmarks: `cargo run --release -p phong-trace --example bench -- SCENE.json` on the scenes
//! of `bench/` (see the example's documentation).
//!
//! # Limits
//!
//! [`Tracer::new`] refuses, as `RenderError::Unsupported`, more than 2²⁷ − 1 spheres and
//! triangles (the BVH's leaf references) and `max_depth` above
//! [`validate::MAX_TRACE_DEPTH`]; resolution, samples and memory are the caller's
//! `phong_model::Limits` to check.
//!
//! ```
//! use phong_model::{Light, Material, Object, Renderer, Scene, Sphere, Vec3, NoProgress};
//! use phong_model::{AmbientLight, DirectionalLight};
//! use std::sync::Arc;
//!
//! let mut scene = Scene::default();
//! scene.settings.width = 32;
//! scene.settings.height = 24;
//! scene.materials.push(Material::default());
//! scene.objects.push(Object::Sphere(Sphere {
//!     center: Vec3::ZERO,
//!     radius: 1.0,
//!     material: 0,
//!     two_sided: true,
//! }));
//! scene.lights.push(Light::Ambient(AmbientLight { color: Vec3::splat(0.1) }));
//! scene.lights.push(Light::Directional(DirectionalLight::new(Vec3::new(0.0, 0.0, -1.0))));
//! let mut tracer = phong_trace::Tracer::new(Arc::new(scene))?;
//! let image = tracer.render(&NoProgress)?;
//! assert_eq!(image.get(0, 0), Vec3::ZERO); // the corner sees the black background
//! assert!(tracer.trace_pixel(16, 12).x > 0.5); // the sphere faces the light
//! # Ok::<(), phong_model::RenderError>(())
//! ```

pub mod accel;
#[cfg(target_arch = "x86_64")]
mod avx2;
mod binning;
mod block;
mod build;
mod bvh;
pub mod embree;
pub mod explain;
mod lanes;
mod leaf;
mod packet;
mod packet_nodes;
mod packet_walk;
mod primitives;
pub mod ray;
pub mod sampling;
mod shadow;
pub mod stats;
pub mod surface;
mod sweep;
pub mod tracer;
mod traverse;
pub mod validate;
mod whitted;

pub use accel::{Accel, SimdLevel};
pub use embree::RayCastReport;
pub use explain::PixelExplanation;
pub use ray::{offset_epsilon, Hit, Ray};
pub use stats::TreeStats;
pub use surface::SurfaceHit;
pub use tracer::Tracer;
