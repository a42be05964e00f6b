//! The resolved scene every back end renders: camera, render settings, lights, materials and
//! objects, all in world space with angles in radians. Loaders (`phong-scene`) build it; back
//! ends only read it.

use crate::{Camera, Color, Light, Material, OutputTransform, SpecularModel, TermMask};
use glam::{Vec2, Vec3, Vec4};
use std::sync::Arc;

/// The `[render]` settings of a scene, with the defaults of `MODEL.md`.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderSettings {
    /// Image width in pixels (default 800).
    pub width: u32,
    /// Image height in pixels (default 600).
    pub height: u32,
    /// What rays that leave the scene see (default black).
    pub background: Color,
    /// The output transform for 8-bit images (default sRGB).
    pub output: OutputTransform,
    /// Phong or Blinn-Phong (default Phong).
    pub specular: SpecularModel,
    /// Samples per pixel (default 1: the pixel centre).
    pub samples: u32,
    /// Hard shadows; `None` means the back end's default (on in the ray tracer, off elsewhere).
    pub shadows: Option<bool>,
    /// The most surfaces one path may hit (default 5; 1 shades the first hit alone).
    pub max_depth: u32,
    /// The terms kept at each camera ray's first hit (default: all; passes and the viewer
    /// narrow it). Not part of the scene file.
    pub terms: TermMask,
}

impl Default for RenderSettings {
    fn default() -> Self {
        RenderSettings {
            width: 800,
            height: 600,
            background: Vec3::ZERO,
            output: OutputTransform::Srgb,
            specular: SpecularModel::Phong,
            samples: 1,
            shadows: None,
            max_depth: 5,
            terms: TermMask::ALL,
        }
    }
}

/// How the rasterizer interpolates a mesh (the ray tracer always shades per pixel with the
/// interpolated normal, or the face normal where the mesh has none).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ShadingMode {
    /// One normal per face.
    Flat,
    /// The model at the vertices, colours interpolated.
    Gouraud,
    /// Normals interpolated and renormalized, the model per pixel (the default).
    #[default]
    Phong,
}

impl ShadingMode {
    /// The name as the scene file spells it.
    pub fn name(self) -> &'static str {
        match self {
            ShadingMode::Flat => "flat",
            ShadingMode::Gouraud => "gouraud",
            ShadingMode::Phong => "phong",
        }
    }
}

/// A sphere.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    /// Centre in world space.
    pub center: Vec3,
    /// Radius, > 0.
    pub radius: f32,
    /// Index into [`Scene::materials`].
    pub material: u32,
    /// Two-sided lighting (default true).
    pub two_sided: bool,
}

/// An infinite plane through `point` with unit `normal`.
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    /// A point on the plane.
    pub point: Vec3,
    /// The unit normal (the front side).
    pub normal: Vec3,
    /// Index into [`Scene::materials`].
    pub material: u32,
    /// Two-sided lighting (default true).
    pub two_sided: bool,
}

/// A triangle mesh in world space (the object transform already applied).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Where it came from (file name), for messages.
    pub name: String,
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Unit vertex normals, one per position, or empty (then faces are flat).
    pub normals: Vec<Vec3>,
    /// Texture coordinates, one per position, or empty.
    pub uvs: Vec<Vec2>,
    /// Unit tangents (xyz, along increasing u) with the bitangent's handedness ±1 in w, one
    /// per position, or empty; normal maps need them (see [`crate::perturb_normal`]).
    pub tangents: Vec<Vec4>,
    /// Triangles as indices into the vertex arrays, counter-clockwise seen from the front.
    pub triangles: Vec<[u32; 3]>,
    /// The material of each triangle (index into [`Scene::materials`]).
    pub triangle_materials: Vec<u32>,
    /// Rasterizer interpolation mode.
    pub shading: ShadingMode,
    /// Two-sided lighting (default true).
    pub two_sided: bool,
}

impl Mesh {
    /// Whether the mesh has one normal per vertex.
    pub fn has_normals(&self) -> bool {
        !self.normals.is_empty()
    }

    /// Whether the mesh has one tangent per vertex.
    pub fn has_tangents(&self) -> bool {
        !self.tangents.is_empty()
    }

    /// Whether the mesh has one texture coordinate per vertex.
    pub fn has_uvs(&self) -> bool {
        !self.uvs.is_empty()
    }

    /// The unit geometric normal of triangle `t` (counter-clockwise winding is the front).
    pub fn face_normal(&self, t: usize) -> Vec3 {
        let [a, b, c] = self.triangles[t];
        let (a, b, c) = (
            self.positions[a as usize],
            self.positions[b as usize],
            self.positions[c as usize],
        );
        (b - a).cross(c - a).normalize_or_zero()
    }
}

/// An object of the scene.
#[derive(Clone, Debug, PartialEq)]
pub enum Object {
    /// A true sphere.
    Sphere(Sphere),
    /// An infinite plane.
    Plane(Plane),
    /// A triangle mesh, shared so back ends can hold it without copying.
    Mesh(Arc<Mesh>),
}

impl Object {
    /// The name of the object's type as the scene file spells it.
    pub fn type_name(&self) -> &'static str {
        match self {
            Object::Sphere(_) => "sphere",
            Object::Plane(_) => "plane",
            Object::Mesh(_) => "mesh",
        }
    }
}

/// A whole scene, resolved: what every back end renders.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// The camera.
    pub camera: Camera,
    /// Resolution, background, output transform and the other `[render]` values.
    pub settings: RenderSettings,
    /// Every light, ambient ones included.
    pub lights: Vec<Light>,
    /// Every material; objects refer to them by index. Never empty once loaded.
    pub materials: Vec<Material>,
    /// Every object.
    pub objects: Vec<Object>,
}

impl Scene {
    /// Total number of triangles over all meshes.
    pub fn triangle_count(&self) -> usize {
        self.objects
            .iter()
            .map(|o| match o {
                Object::Mesh(m) => m.triangles.len(),
                _ => 0,
            })
            .sum()
    }

    /// The world-space bounds `(min, max)` of the bounded objects (spheres and meshes; planes
    /// are infinite and left out), or `None` if there are none.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for o in &self.objects {
            match o {
                Object::Sphere(s) => {
                    lo = lo.min(s.center - Vec3::splat(s.radius));
                    hi = hi.max(s.center + Vec3::splat(s.radius));
                }
                Object::Mesh(m) => {
                    for p in &m.positions {
                        lo = lo.min(*p);
                        hi = hi.max(*p);
                    }
                }
                Object::Plane(_) => {}
            }
        }
        (lo.x <= hi.x).then_some((lo, hi))
    }

    /// Whether shadows are on for a back end whose default is `backend_default`.
    pub fn shadows(&self, backend_default: bool) -> bool {
        self.settings.shadows.unwrap_or(backend_default)
    }
}
