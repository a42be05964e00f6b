//! The lighting model of phong, exactly as `MODEL.md` states it.
//!
//! This crate is the contract every back end computes: lights ([`Light`]), materials
//! ([`Material`]), the pinhole [`Camera`], the resolved world-space [`Scene`], the one normative
//! [`shade`] function, the output transform ([`OutputTransform`]) and the [`Renderer`] trait that
//! every back end implements. It does no I/O and starts no threads: loaders live in
//! `phong-scene`, encoders in `phong-output`, back ends in their own crates.
//!
//! ```
//! use phong_model::{shade, Light, PointLight, ShadingMaterial, SpecularModel, SurfacePoint, Vec3};
//!
//! // A white point light 2 units above a matte white surface, seen from straight above:
//! // att = 1, n·l = 1, so I = kd = 0.8 in every channel.
//! let lights = [Light::Point(PointLight::new(Vec3::new(0.0, 2.0, 0.0)))];
//! let point = SurfacePoint::new(Vec3::ZERO, Vec3::Y, Vec3::Y);
//! let material = ShadingMaterial::default();
//! let i = shade(&point, &material, &lights, SpecularModel::Phong, &mut |_, _| true);
//! assert!((i - Vec3::splat(0.8)).abs().max_element() < 1e-6);
//! ```

pub mod camera;
pub mod gpu_layout;
pub mod image;
pub mod light;
pub mod limits;
pub mod material;
pub mod normal_map;
pub mod output;
pub mod raster_plan;
pub mod renderer;
pub mod scene;
pub mod shade;
pub mod shade_vectors;
pub mod terms;
pub mod texture;

pub use camera::Camera;
pub use glam::{Vec2, Vec3, Vec4};
pub use image::Image;
pub use light::{
    AmbientLight, Attenuation, DirectionalLight, Light, LightSample, PointLight, SpotCone,
    SpotLight,
};
pub use limits::{LimitError, Limits};
pub use material::{Material, ShadingMaterial};
pub use normal_map::{perturb_normal, NormalMap, DEFAULT_NORMAL_SCALE};
pub use output::OutputTransform;
pub use renderer::{NoProgress, Progress, RenderError, RenderStats, Renderer};
pub use scene::{Mesh, Object, Plane, RenderSettings, Scene, ShadingMode, Sphere};
pub use shade::{shade, shade_terms, SpecularModel, SurfacePoint, Terms};
pub use terms::{shade_masked, shade_terms_masked, TermMask};
pub use texture::Texture;

/// An RGB colour in linear light, one `f32` per channel, unbounded above (HDR).
pub type Color = Vec3;
