//! The plan both rasterizing back ends share (phong-raster on the CPU, phong-gpu through wgpu):
//! the pure math that decides what they draw before they draw it — the camera's near and far
//! distances from the scene bounds ([`view`]), the pixel's sample grid and the rectangle a
//! sphere impostor covers ([`screen`]), which shadow maps a scene gets, their sizes and
//! how each looks at the scene ([`shadows`], [`projection`]). Both back ends call these same
//! functions, so their depth ranges and shadow maps agree bit for bit and the GPU-vs-raster
//! agreement tests compare only how each rasterizes and shades, never two copies of a plan.

pub mod projection;
pub mod screen;
pub mod shadows;
pub mod view;

pub use projection::{basis, Projection};
pub use screen::{sample_grid, ScreenCamera};
pub use shadows::{LightPlan, ShadowPlan, CUBE_AXES, CUBE_FACE_SIZE, MAP_SIZE, MAX_TEXELS};
pub use view::{box_corners, near_far, view_from_world};
