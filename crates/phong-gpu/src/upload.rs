//! The scene packed for the GPU, once per scene: every mesh's vertices and triangles in flat
//! world-space arrays (one index names a triangle of any mesh, as in the CPU rasterizer), the
//! spheres and planes, the materials with a table of their texture maps (normal maps included),
//! and the lights. Tangents are uploaded only for the meshes that use them (a normal map, with
//! texture coordinates, not Gouraud-shaded): their vertices come first in the vertex array, so
//! the tangent buffer is indexed by the same global vertex index and holds no other vertices.

use crate::context::GpuError;
use crate::layout::{
    GpuPlane, GpuSphere, GpuTexture, GpuTriangle, GpuVertex, MODE_FLAT, MODE_GOURAUD, MODE_PHONG,
    TRI_MATERIAL_MASK, TRI_MODE_SHIFT, TRI_NORMAL_MAPPED, TRI_TEXTURED, TRI_TWO_SIDED,
};
use phong_model::gpu_layout::{vec4, GpuLight, GpuMaterial, NO_TEXTURE};
use phong_model::{Mesh, Object, Scene, ShadingMode, Texture};
use std::sync::Arc;

/// The scene as GPU arrays.
#[derive(Clone, Debug, Default)]
pub struct SceneArrays {
    /// All mesh vertices.
    pub vertices: Vec<GpuVertex>,
    /// All triangles, as global vertex indices and info words.
    pub triangles: Vec<GpuTriangle>,
    /// The spheres, in scene order.
    pub spheres: Vec<GpuSphere>,
    /// The planes, in scene order.
    pub planes: Vec<GpuPlane>,
    /// One per scene material.
    pub materials: Vec<GpuMaterial>,
    /// One per scene light.
    pub lights: Vec<GpuLight>,
    /// The texture table.
    pub textures: Vec<GpuTexture>,
    /// Every texture's texels, one after the other (`w` unused).
    pub texels: Vec<[f32; 4]>,
    /// The tangents (xyz, handedness in `w`) of the normal-mapped meshes' vertices, which are
    /// the first vertices of [`SceneArrays::vertices`].
    pub tangents: Vec<[f32; 4]>,
}

fn invalid(what: String) -> GpuError {
    GpuError::InvalidScene(what)
}

fn index_u32(n: usize, what: &str) -> Result<u32, GpuError> {
    u32::try_from(n).map_err(|_| GpuError::TooLarge(format!("{n} {what}")))
}

/// The mode a mesh is shaded in: flat where it has no normals (as in the CPU rasterizer).
fn mode_of(m: &Mesh) -> u32 {
    match (m.shading, m.has_normals()) {
        (_, false) | (ShadingMode::Flat, _) => MODE_FLAT,
        (ShadingMode::Gouraud, true) => MODE_GOURAUD,
        (ShadingMode::Phong, true) => MODE_PHONG,
    }
}

/// Whether mesh `m` is normal-mapped somewhere: it has tangents and texture coordinates, is not
/// Gouraud-shaded (lit at its vertices, where a per-pixel map has no meaning) and some triangle's
/// material has a normal map — phong-raster's `normal_mapped` rule.
fn uses_tangents(scene: &Scene, m: &Mesh) -> bool {
    let n = m.positions.len();
    m.has_tangents()
        && m.uvs.len() == n
        && mode_of(m) != MODE_GOURAUD
        && m.triangle_materials.iter().any(|&t| {
            scene
                .materials
                .get(t as usize)
                .is_some_and(|mat| mat.normal_map.is_some())
        })
}

/// The first global vertex of every object (0 for spheres and planes): the normal-mapped
/// meshes' vertices first, then the other meshes', each group in scene order.
fn vertex_bases(scene: &Scene) -> Result<Vec<usize>, GpuError> {
    let mut bases = vec![0; scene.objects.len()];
    let mut next = 0usize;
    for first in [true, false] {
        for (k, object) in scene.objects.iter().enumerate() {
            if let Object::Mesh(m) = object {
                if uses_tangents(scene, m) == first {
                    bases[k] = next;
                    next += m.positions.len();
                }
            }
        }
    }
    index_u32(next, "vertices")?;
    Ok(bases)
}

impl SceneArrays {
    /// Packs `scene`, checking every index it holds.
    pub fn new(scene: &Scene) -> Result<SceneArrays, GpuError> {
        let mut a = SceneArrays::default();
        a.pack_materials(scene)?;
        a.lights = scene.lights.iter().map(GpuLight::new).collect();
        let bases = vertex_bases(scene)?;
        let total: usize = scene
            .objects
            .iter()
            .map(|o| match o {
                Object::Mesh(m) => m.positions.len(),
                _ => 0,
            })
            .sum();
        a.vertices = vec![GpuVertex::default(); total];
        let n_materials = scene.materials.len();
        let check = |m: u32, whose: &str| {
            if (m as usize) < n_materials && m <= TRI_MATERIAL_MASK {
                Ok(m)
            } else {
                Err(invalid(format!("{whose}: material {m} of {n_materials}")))
            }
        };
        for (k, object) in scene.objects.iter().enumerate() {
            match object {
                Object::Sphere(s) => a.spheres.push(GpuSphere {
                    center_radius: vec4(s.center, s.radius),
                    info: [
                        check(s.material, &format!("object {k}"))?,
                        u32::from(s.two_sided),
                        0,
                        0,
                    ],
                }),
                Object::Plane(p) => a.planes.push(GpuPlane {
                    point: vec4(p.point, 1.0),
                    normal: vec4(p.normal, 0.0),
                    info: [
                        check(p.material, &format!("object {k}"))?,
                        u32::from(p.two_sided),
                        0,
                        0,
                    ],
                }),
                Object::Mesh(m) => {
                    let base = index_u32(bases[k], "vertices")?;
                    let n = m.positions.len();
                    let has_normals = m.has_normals();
                    if has_normals && m.normals.len() != n {
                        return Err(invalid(format!(
                            "mesh {}: {} normals for {n} vertices",
                            m.name,
                            m.normals.len()
                        )));
                    }
                    if m.has_tangents() && m.tangents.len() != n {
                        return Err(invalid(format!(
                            "mesh {}: {} tangents for {n} vertices",
                            m.name,
                            m.tangents.len()
                        )));
                    }
                    let has_uvs = m.has_uvs() && m.uvs.len() == n;
                    let mapped = uses_tangents(scene, m);
                    if mapped {
                        // The normal-mapped meshes' vertices are the first ones, in this order.
                        debug_assert_eq!(a.tangents.len(), bases[k]);
                        a.tangents.extend(m.tangents.iter().map(|t| t.to_array()));
                    }
                    for v in 0..n {
                        let uv = if has_uvs { m.uvs[v] } else { glam::Vec2::ZERO };
                        let normal = if has_normals {
                            m.normals[v]
                        } else {
                            glam::Vec3::ZERO
                        };
                        a.vertices[bases[k] + v] = GpuVertex {
                            position: vec4(m.positions[v], uv.x),
                            normal: vec4(normal, uv.y),
                        };
                    }
                    if m.triangle_materials.len() != m.triangles.len() {
                        return Err(invalid(format!(
                            "mesh {}: materials for {} of {} triangles",
                            m.name,
                            m.triangle_materials.len(),
                            m.triangles.len()
                        )));
                    }
                    let mode = mode_of(m);
                    for (t, tri) in m.triangles.iter().enumerate() {
                        if tri.iter().any(|&i| i as usize >= n) {
                            return Err(invalid(format!(
                                "mesh {}: triangle {t} indexes past {n} vertices",
                                m.name
                            )));
                        }
                        let mat = check(
                            m.triangle_materials[t],
                            &format!("mesh {} triangle {t}", m.name),
                        )?;
                        let material = &scene.materials[mat as usize];
                        let textured = has_uvs && material.has_maps();
                        let normal_mapped = mapped && material.normal_map.is_some();
                        let info = mat
                            | if m.two_sided { TRI_TWO_SIDED } else { 0 }
                            | if textured { TRI_TEXTURED } else { 0 }
                            | if normal_mapped { TRI_NORMAL_MAPPED } else { 0 }
                            | (mode << TRI_MODE_SHIFT);
                        a.triangles.push(GpuTriangle {
                            indices: [base + tri[0], base + tri[1], base + tri[2], info],
                        });
                    }
                }
            }
        }
        index_u32(
            a.triangles.len() + a.spheres.len() + a.planes.len() + 1,
            "primitives",
        )?;
        Ok(a)
    }

    /// Packs the materials, giving each distinct texture (by pointer) one table entry.
    fn pack_materials(&mut self, scene: &Scene) -> Result<(), GpuError> {
        let mut seen: Vec<(*const Texture, u32)> = Vec::new();
        for m in &scene.materials {
            let mut maps = [NO_TEXTURE; 6];
            let normal = m.normal_map.as_ref().map(|n| n.texture.clone());
            let slots = [
                &m.diffuse_map,
                &m.specular_map,
                &m.ambient_map,
                &m.shininess_map,
                &m.emission_map,
                &normal,
            ];
            for (slot, map) in maps.iter_mut().zip(slots) {
                let Some(tex) = map else { continue };
                let key = Arc::as_ptr(tex);
                *slot = match seen.iter().find(|(p, _)| *p == key) {
                    Some(&(_, index)) => index,
                    None => {
                        let index = index_u32(self.textures.len(), "textures")?;
                        let first = index_u32(self.texels.len(), "texels")?;
                        self.textures.push(GpuTexture {
                            info: [first, tex.width, tex.height, 0],
                        });
                        self.texels.extend(tex.texels.iter().map(|c| vec4(*c, 1.0)));
                        seen.push((key, index));
                        index
                    }
                };
            }
            self.materials.push(GpuMaterial::from_material(
                m,
                [maps[0], maps[1], maps[2], maps[3]],
                maps[4],
                maps[5],
            ));
        }
        if self.materials.is_empty() {
            return Err(invalid("the scene has no materials".into()));
        }
        Ok(())
    }
}
