//! What a scene holds, counted for `phong check`: lights by type, materials, objects by type,
//! triangles, and the bounds of the bounded objects.
//!
//! ```text
//! lights: 4 (1 ambient, 1 point, 1 directional, 1 spot)
//! materials: 3
//! objects: 3 (1 sphere, 1 plane, 1 mesh)
//! triangles: 36
//! bounds: [-1, 0, -1] to [1, 2, 1]
//! resolution: 800×600, 1 sample per pixel
//! ```

use glam::Vec3;
use phong_model::{Light, Object, Scene};
use std::fmt;

/// Counts of what a scene holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Summary {
    /// Ambient lights.
    pub ambient_lights: usize,
    /// Point lights.
    pub point_lights: usize,
    /// Directional lights.
    pub directional_lights: usize,
    /// Spot lights.
    pub spot_lights: usize,
    /// Materials.
    pub materials: usize,
    /// Spheres.
    pub spheres: usize,
    /// Planes.
    pub planes: usize,
    /// Meshes.
    pub meshes: usize,
    /// Triangles over all meshes.
    pub triangles: usize,
    /// World bounds of spheres and meshes (planes are infinite), if any.
    pub bounds: Option<(Vec3, Vec3)>,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Samples per pixel.
    pub samples: u32,
}

impl Summary {
    /// Every light.
    pub fn lights(&self) -> usize {
        self.ambient_lights + self.point_lights + self.directional_lights + self.spot_lights
    }

    /// Every object.
    pub fn objects(&self) -> usize {
        self.spheres + self.planes + self.meshes
    }
}

/// Counts what `scene` holds.
pub fn summary(scene: &Scene) -> Summary {
    let mut s = Summary {
        materials: scene.materials.len(),
        triangles: scene.triangle_count(),
        bounds: scene.bounds(),
        width: scene.settings.width,
        height: scene.settings.height,
        samples: scene.settings.samples,
        ..Summary::default()
    };
    for l in &scene.lights {
        match l {
            Light::Ambient(_) => s.ambient_lights += 1,
            Light::Point(_) => s.point_lights += 1,
            Light::Directional(_) => s.directional_lights += 1,
            Light::Spot(_) => s.spot_lights += 1,
        }
    }
    for o in &scene.objects {
        match o {
            Object::Sphere(_) => s.spheres += 1,
            Object::Plane(_) => s.planes += 1,
            Object::Mesh(_) => s.meshes += 1,
        }
    }
    s
}

/// `"1 sphere"`, `"2 spheres"`.
fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "lights: {} ({} ambient, {} point, {} directional, {} spot)",
            self.lights(),
            self.ambient_lights,
            self.point_lights,
            self.directional_lights,
            self.spot_lights
        )?;
        writeln!(f, "materials: {}", self.materials)?;
        writeln!(
            f,
            "objects: {} ({}, {}, {})",
            self.objects(),
            count(self.spheres, "sphere", "spheres"),
            count(self.planes, "plane", "planes"),
            count(self.meshes, "mesh", "meshes")
        )?;
        writeln!(f, "triangles: {}", self.triangles)?;
        match self.bounds {
            Some((lo, hi)) => writeln!(f, "bounds: {lo} to {hi}")?,
            None => writeln!(f, "bounds: none (no bounded objects)")?,
        }
        write!(
            f,
            "resolution: {}×{}, {}",
            self.width,
            self.height,
            count(
                self.samples as usize,
                "sample per pixel",
                "samples per pixel"
            )
        )
    }
}
