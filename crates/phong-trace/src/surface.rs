//! What a hit means for shading: the point, the shading and geometric normals, the material,
//! the texture coordinate, and whether the surface is two-sided.
//!
//! Meshes interpolate their vertex normals with the hit's barycentrics and renormalize (the
//! face normal where the mesh has none), and their texture coordinates likewise; spheres have
//! the outward normal; planes the normal as given.

use crate::accel::Accel;
use crate::ray::{Hit, Ray};
use glam::{Vec2, Vec3};

/// The surface at a hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceHit {
    /// The hit point, `origin + t·dir`.
    pub position: Vec3,
    /// The unit shading normal as the surface defines it (not flipped towards the viewer).
    pub shading_normal: Vec3,
    /// The unit geometric normal (face winding for triangles); used to offset new rays.
    pub geometric_normal: Vec3,
    /// Index into the scene's materials.
    pub material: u32,
    /// The texture coordinate, where the mesh has them.
    pub uv: Option<Vec2>,
    /// Whether the object is lit from both sides.
    pub two_sided: bool,
}

impl Accel {
    /// The surface at `hit`, which must come from a query with `ray` on this structure.
    pub fn surface(&self, ray: &Ray, hit: &Hit) -> SurfaceHit {
        let position = ray.at(hit.t);
        // A degenerate normal (zero-area triangle, a hit at a sphere's centre) falls back to
        // facing the ray, which keeps every later normalization finite.
        let facing = -ray.dir.normalize_or(Vec3::Z);
        let spheres = self.tri_count + self.spheres.len() as u32;
        if hit.prim < self.tri_count {
            let (m, t) = self.triangle_of(hit.prim);
            let mesh = &self.meshes[m];
            let geometric = mesh.face_normal(t).normalize_or(facing);
            let [a, b, c] = mesh.triangles[t].map(|v| v as usize);
            let w = 1.0 - hit.u - hit.v;
            let shading = if mesh.has_normals() {
                let n = mesh.normals[a] * w + mesh.normals[b] * hit.u + mesh.normals[c] * hit.v;
                n.normalize_or(geometric)
            } else {
                geometric
            };
            let uv = mesh
                .has_uvs()
                .then(|| mesh.uvs[a] * w + mesh.uvs[b] * hit.u + mesh.uvs[c] * hit.v);
            SurfaceHit {
                position,
                shading_normal: shading,
                geometric_normal: geometric,
                material: mesh.triangle_materials[t],
                uv,
                two_sided: mesh.two_sided,
            }
        } else if hit.prim < spheres {
            let s = &self.spheres[(hit.prim - self.tri_count) as usize];
            let n = (position - s.center).normalize_or(facing);
            SurfaceHit {
                position,
                shading_normal: n,
                geometric_normal: n,
                material: s.material,
                uv: None,
                two_sided: s.two_sided,
            }
        } else {
            let p = &self.plane_objects[(hit.prim - spheres) as usize];
            SurfaceHit {
                position,
                shading_normal: p.normal,
                geometric_normal: p.normal,
                material: p.material,
                uv: None,
                two_sided: p.two_sided,
            }
        }
    }
}
