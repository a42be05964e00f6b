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
mod lanes;
mod leaf;
mod packet;
mod packet_nodes;
mod packet_walk;
mod primitives;
pub mod ray;
pub mod sampling;
mod shadow;
pub mod surface;
mod sweep;
pub mod tracer;
mod traverse;
pub mod validate;
mod whitted;

pub use accel::{Accel, SimdLevel};
pub use embree::RayCastReport;
pub use ray::{offset_epsilon, Hit, Ray};
pub use surface::SurfaceHit;
pub use tracer::Tracer;
