//! phong's real-time CPU rasterizer: the same Phong model as the ray tracer, drawn the way a
//! GPU would — transform, clip, bin into 128×64 tiles, then per tile a visibility pass and a
//! deferred shading pass that lights each visible sample once, sixteen at a time with SIMD.
//!
//! - Meshes are rasterized with the top-left fill rule and perspective-correct interpolation;
//!   `Mesh::shading` picks flat, Gouraud or Phong (default) shading.
//! - Spheres and planes are not tessellated: each sample intersects its primary ray with the
//!   true shape ([`analytic`]), so they match the ray tracer pixel for pixel.
//! - Pixel centres, primary rays, and the shading point, normal and view vector are the
//!   tracer's (`MODEL.md`), so with shadows off and `max_depth = 1` the two back ends agree to
//!   `f32` rounding except at silhouettes.
//! - Shadows (off by default here) come from shadow maps ([`shadow`]); anti-aliasing is
//!   ordered-grid supersampling ([`aa`]).
//! - Output is the same bytes for any thread count: work is split into fixed chunks and tiles
//!   whose results never depend on which thread ran them.
//! - The visibility pass keeps, per sample, the primitive id, the depth key and (for
//!   triangles) the perspective-correct barycentric weights, so shading rebuilds a triangle's
//!   point from them without intersecting the primary ray again.
//! - The geometry stage (transform, clip, bin) is reused by the next frame while the objects
//!   and the camera stay the same (a benchmark; a viewer changing lights or materials).
//! - `scene.settings.terms` ([`phong_model::TermMask`]) is honoured at every pixel: only the
//!   kept terms and lights are summed, and the background belongs to the emission term.
//!   Reflection and transmission do not exist here, so those passes are black.
//! - Only the first surface is shaded (local illumination): mirrors and glass (`reflect`,
//!   `transmit`) are the tracer's, so the two agree with the tracer's `max_depth = 1`.
//! - One-sided meshes are not culled: their back faces are drawn with emission and ambient
//!   only, as MODEL.md says and the tracer does. Only back faces that can never show are
//!   skipped: those of closed meshes ([`closed`]) while the eye is outside them.
//!
//! ```
//! use phong_model::{Light, Material, Object, PointLight, Renderer, Scene, Sphere, Vec3};
//! use std::sync::Arc;
//!
//! let mut scene = Scene::default();
//! scene.settings.width = 32;
//! scene.settings.height = 24;
//! scene.materials.push(Material::default());
//! scene.lights.push(Light::Point(PointLight::new(Vec3::new(0.0, 3.0, 3.0))));
//! scene.objects.push(Object::Sphere(Sphere {
//!     center: Vec3::ZERO,
//!     radius: 1.0,
//!     material: 0,
//!     two_sided: true,
//! }));
//! let mut r = phong_raster::Rasterizer::new(Arc::new(scene)).unwrap();
//! let image = r.render(&phong_model::NoProgress).unwrap();
//! // The sphere covers the centre of the image and the light reaches it.
//! assert!(image.get(16, 12).x > 0.1);
//! // The corner sees the black background.
//! assert_eq!(image.get(0, 0), Vec3::ZERO);
//! ```

pub mod aa;
pub mod analytic;
pub mod clip;
pub mod closed;
pub mod geometry;
#[cfg(target_arch = "x86_64")]
pub(crate) mod geometry8;
pub mod gouraud;
pub mod material_lights;
pub mod raster;
#[cfg(target_arch = "x86_64")]
pub(crate) mod raster8;
pub mod renderer;
pub mod scene_data;
pub mod shade8;
pub mod shading;
pub mod shadow;
pub mod simd;
pub mod spec_floor;
pub mod spot_cull;
pub mod surface;
pub mod surface8;
#[cfg(test)]
mod test_mesh;
#[cfg(test)]
mod test_rng;
pub mod tiles;
pub mod view;

pub use renderer::Rasterizer;
