//! What a hit means for shading: the point, the shading and geometric normals, the material,
//! the texture coordinate, and whether the surface is two-sided.
//!
//! Meshes interpolate their vertex normals with the hit's barycentrics and renormalize (the
//! face normal where the mesh has none), and their texture coordinates likewise; where the
//! mesh has tangents and the triangle's material a normal map, the interpolated normal is then
//! perturbed by [`phong_model::perturb_normal`] (the geometric normal is not). Spheres have the
//! outward normal; planes the normal as given.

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
            let material = mesh.triangle_materials[t];
            let normal_map = self
                .normal_maps
                .get(material as usize)
                .and_then(Option::as_ref);
            let shading = match (normal_map, uv) {
                (Some(map), Some(uv)) if mesh.has_tangents() => {
                    let tangent =
                        mesh.tangents[a] * w + mesh.tangents[b] * hit.u + mesh.tangents[c] * hit.v;
                    // The handedness is per vertex; the first corner's stands for the triangle.
                    map.apply(shading, tangent.truncate().extend(mesh.tangents[a].w), uv)
                }
                _ => shading,
            };
            SurfaceHit {
                position,
                shading_normal: shading,
                geometric_normal: geometric,
                material,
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

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::{Material, Mesh, Object, Scene, Sphere};
    use std::sync::Arc;

    fn accel(objects: Vec<Object>) -> Accel {
        let scene = Scene {
            materials: vec![Material::default(), Material::default()],
            objects,
            ..Scene::default()
        };
        Accel::new(&scene).expect("a valid scene")
    }

    /// The unit right triangle in z = 0 (counter-clockwise seen from +z), material 1.
    fn triangle(normals: Vec<Vec3>, uvs: Vec<Vec2>) -> Object {
        Object::Mesh(Arc::new(Mesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            normals,
            uvs,
            triangles: vec![[0, 1, 2]],
            triangle_materials: vec![1],
            two_sided: false,
            ..Mesh::default()
        }))
    }

    fn hit(a: &Accel, ray: &Ray) -> SurfaceHit {
        a.surface(ray, &a.intersect(ray).expect("a hit"))
    }

    /// A normal map whose one texel is (1, 0.5, 0.5), i.e. tangent-space (1, 0, 0): with
    /// tangent +x the shading normal becomes +x, the geometric normal stays +z.
    #[test]
    fn normal_map_tilts_the_shading_normal() {
        use phong_model::{NormalMap, Texture, Vec4};
        let mesh = Mesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            normals: vec![Vec3::Z; 3],
            uvs: vec![Vec2::ZERO, Vec2::X, Vec2::Y],
            tangents: vec![Vec4::new(1.0, 0.0, 0.0, 1.0); 3],
            triangles: vec![[0, 1, 2]],
            triangle_materials: vec![0],
            ..Mesh::default()
        };
        let texel = Vec3::new(1.0, 0.5, 0.5);
        let material = Material {
            normal_map: Some(NormalMap {
                texture: Arc::new(Texture::new(1, 1, vec![texel])),
                scale: 1.0,
            }),
            ..Material::default()
        };
        let scene = Scene {
            materials: vec![material],
            objects: vec![Object::Mesh(Arc::new(mesh))],
            ..Scene::default()
        };
        let a = Accel::new(&scene).expect("a valid scene");
        let s = hit(&a, &Ray::new(Vec3::new(0.25, 0.25, 2.0), Vec3::NEG_Z));
        assert!(
            (s.shading_normal - Vec3::X).length() < 1e-6,
            "{}",
            s.shading_normal
        );
        assert_eq!(s.geometric_normal, Vec3::Z);
    }

    /// A sphere seen head-on from (0, 0, 5): hit at (0, 0, 1), outward normal +z.
    #[test]
    fn sphere_normal_points_outward() {
        let a = accel(vec![Object::Sphere(Sphere {
            center: Vec3::ZERO,
            radius: 1.0,
            material: 0,
            two_sided: true,
        })]);
        let s = hit(&a, &Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::NEG_Z));
        assert_eq!(s.position, Vec3::Z);
        assert_eq!((s.shading_normal, s.geometric_normal), (Vec3::Z, Vec3::Z));
        assert!(s.two_sided && s.uv.is_none());
    }

    /// Without vertex normals both normals are the face normal (e1 × e2 = +z), and the mesh's
    /// material and one-sidedness come through.
    #[test]
    fn flat_triangle_uses_the_face_normal() {
        let a = accel(vec![triangle(vec![], vec![])]);
        let s = hit(&a, &Ray::new(Vec3::new(0.25, 0.25, 2.0), Vec3::NEG_Z));
        assert_eq!((s.shading_normal, s.geometric_normal), (Vec3::Z, Vec3::Z));
        assert_eq!((s.material, s.two_sided), (1, false));
    }

    /// At barycentrics (u, v) = (0.25, 0.5) the normal is normalize(0.25·n0 + 0.25·n1 +
    /// 0.5·n2) and the texture coordinate 0.25·uv0 + 0.25·uv1 + 0.5·uv2.
    #[test]
    fn vertex_normals_and_uvs_are_interpolated() {
        let (n0, n1, n2) = (Vec3::Z, Vec3::new(1.0, 0.0, 1.0).normalize(), Vec3::Y);
        let (t0, t1, t2) = (Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0));
        let a = accel(vec![triangle(vec![n0, n1, n2], vec![t0, t1, t2])]);
        let s = hit(&a, &Ray::new(Vec3::new(0.25, 0.5, 2.0), Vec3::NEG_Z));
        let want = (n0 * 0.25 + n1 * 0.25 + n2 * 0.5).normalize();
        assert!(
            (s.shading_normal - want).length() < 1e-6,
            "{}",
            s.shading_normal
        );
        assert_eq!(s.geometric_normal, Vec3::Z);
        let uv = s.uv.expect("the mesh has texture coordinates");
        assert!((uv - Vec2::new(0.25, 0.5)).length() < 1e-6, "{uv}");
    }
}
