//! The side panel's editors: the view settings and file actions, the lights, the materials.

pub mod lights;
pub mod materials;
pub mod view;
