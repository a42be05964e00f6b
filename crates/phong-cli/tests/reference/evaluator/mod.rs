//! An independent `f64` evaluator of MODEL.md for scenes of spheres and planes.
//!
//! It shares no code with the phong crates (only std, `toml` to read the scene): its images are
//! what MODEL.md says a one-sample ray-traced render must be, so the tracer's EXR is checked
//! against it pixel by pixel. Layout: `vec3` (maths), `scene` (types), `fields` + `parse` (the
//! TOML file with its defaults), `shade` (the local formula), `trace` (camera, rays, recursion).

pub mod fields;
pub mod parse;
pub mod scene;
pub mod shade;
pub mod trace;
pub mod vec3;

#[cfg(test)]
mod tests;

pub use parse::parse_scene;
pub use trace::render;
pub use vec3::V3;
