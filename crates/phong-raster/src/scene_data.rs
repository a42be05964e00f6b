//! The scene as the rasterizer reads it, prepared once per scene: every mesh's vertices and
//! triangles in flat world-space arrays (so one index names a triangle of any mesh), the
//! analytic shapes, per-material flags and the Gouraud vertex slots.
//!
//! Primitive ids, written by the visibility pass and read by the shading pass, number
//! triangles first, then spheres, then planes; 0 is "nothing here".

use crate::closed::{components, Component};
use glam::{Vec2, Vec3, Vec4};
use phong_model::{
    Material, Object, Plane, RenderError, Scene, ShadingMaterial, ShadingMode, Sphere,
};
use std::collections::HashMap;
use std::sync::Arc;

/// The most primitives a scene may have (ids and bin entries must fit in 31 bits).
pub const MAX_PRIMITIVES: usize = (1 << 31) - 1;

/// The id of a sample that no primitive covers.
pub const NO_PRIMITIVE: u32 = 0;

/// What the rasterizer keeps of one mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshInfo {
    /// The interpolation actually used: [`ShadingMode::Flat`] where the mesh has no normals.
    pub shading: ShadingMode,
    /// Two-sided lighting; one-sided meshes also have their back faces culled.
    pub two_sided: bool,
    /// Whether the mesh has texture coordinates.
    pub has_uvs: bool,
    /// Whether the mesh has tangents (a normal map needs them, and texture coordinates).
    pub has_tangents: bool,
    /// The first global triangle index of the mesh.
    pub first_triangle: u32,
    /// For Gouraud meshes: the vertex-colour slot of each corner of each triangle (local index).
    pub gouraud_corners: Vec<[u32; 3]>,
}

/// Bits of [`SceneData::triangle_info`] that hold the material index.
pub const INFO_MATERIAL_MASK: u32 = (1 << 27) - 1;
/// Set for a triangle of a two-sided mesh.
pub const INFO_TWO_SIDED: u32 = 1 << 27;
/// Set where the material has maps (colour maps or a normal map) and the mesh texture
/// coordinates: the lane needs a per-sample lookup.
pub const INFO_TEXTURED: u32 = 1 << 28;
/// Where the shading mode sits: 0 Phong, 1 flat, 2 Gouraud.
pub const INFO_MODE_SHIFT: u32 = 29;
/// [`INFO_MODE_SHIFT`] value of a Phong (interpolated normals) triangle.
pub const MODE_PHONG: u32 = 0;
/// … of a flat (face normal) triangle.
pub const MODE_FLAT: u32 = 1;
/// … of a Gouraud (vertex colours) triangle.
pub const MODE_GOURAUD: u32 = 2;

/// What the shading pass reads of one triangle, in one place (one cache line at most, where
/// the index, position and normal arrays would be five scattered loads).
///
/// `repr(C)`, ten 32-bit words: the shading pass loads sixteen records as lanes
/// ([`crate::simd::Lanes::transpose10`], through [`TriShade::words`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct TriShade {
    /// Vertex normals 0, 1, 2; for a flat triangle `normals[0]` is its face normal
    /// `(p1 − p0) × (p2 − p0)` (unnormalized, the formula the per-sample code used).
    pub normals: [Vec3; 3],
    /// [`SceneData::triangle_info`] of the triangle.
    pub info: u32,
}

// SAFETY: `repr(C)` of nine `f32` (three `repr(C)` `Vec3`s) and a `u32`: 40 bytes, no padding
// (asserted), every bit pattern valid.
unsafe impl bytemuck::Zeroable for TriShade {}
// SAFETY: as above.
unsafe impl bytemuck::Pod for TriShade {}
const _: () = assert!(std::mem::size_of::<TriShade>() == 40);

impl TriShade {
    /// The record as its ten words: the normals' nine coordinates' bits, then `info`.
    #[inline(always)]
    pub fn words(&self) -> &[u32; 10] {
        bytemuck::cast_ref(self)
    }
}

/// A vertex of a Gouraud mesh lit with one material: one colour per frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GouraudSlot {
    /// Global vertex index.
    pub vertex: u32,
    /// Material index.
    pub material: u32,
    /// The mesh's two-sidedness.
    pub two_sided: bool,
    /// Whether the mesh has texture coordinates.
    pub has_uvs: bool,
}

/// A decoded primitive id.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primitive {
    /// Global triangle index.
    Triangle(u32),
    /// Index into [`SceneData::spheres`].
    Sphere(u32),
    /// Index into [`SceneData::planes`].
    Plane(u32),
}

/// The prepared scene.
#[derive(Clone, Debug, Default)]
pub struct SceneData {
    /// The scene itself (lights, materials, camera, settings).
    pub scene: Arc<Scene>,
    /// All mesh vertex positions, world space.
    pub positions: Vec<Vec3>,
    /// Vertex normals aligned with `positions` (zero for meshes without normals).
    pub normals: Vec<Vec3>,
    /// Texture coordinates aligned with `positions` (zero for meshes without them).
    pub uvs: Vec<Vec2>,
    /// Tangents (xyz, handedness in w) aligned with `positions` (zero for meshes without).
    pub tangents: Vec<Vec4>,
    /// Every triangle, as global vertex indices.
    pub triangles: Vec<[u32; 3]>,
    /// The material of each triangle.
    pub triangle_materials: Vec<u32>,
    /// Per triangle, everything the shading pass needs in one word: material index
    /// ([`INFO_MATERIAL_MASK`]), [`INFO_TWO_SIDED`], [`INFO_TEXTURED`] and the mode.
    pub triangle_info: Vec<u32>,
    /// Per triangle, its normals and info together ([`TriShade`]).
    pub tri_shade: Vec<TriShade>,
    /// The mesh of each triangle (index into `meshes`).
    pub triangle_meshes: Vec<u32>,
    /// Per mesh.
    pub meshes: Vec<MeshInfo>,
    /// The spheres, in scene order.
    pub spheres: Vec<Sphere>,
    /// The planes, in scene order.
    pub planes: Vec<Plane>,
    /// Whether each material needs a per-sample lookup: colour maps or a normal map
    /// ([`needs_lookup`]).
    pub textured: Vec<bool>,
    /// Each material's coefficients without its maps.
    pub shading_materials: Vec<ShadingMaterial>,
    /// The vertices (with their material) that Gouraud meshes light, one colour each.
    pub gouraud_slots: Vec<GouraudSlot>,
    /// World bounds of the bounded objects (spheres and meshes).
    pub bounds: Option<(Vec3, Vec3)>,
    /// The connected part (index into `components`) of each triangle.
    pub triangle_components: Vec<u32>,
    /// The connected parts of all meshes ([`crate::closed`]).
    pub components: Vec<Component>,
}

fn invalid(what: String) -> RenderError {
    RenderError::InvalidScene(what)
}

fn check_material(scene: &Scene, m: u32, whose: &str) -> Result<(), RenderError> {
    if (m as usize) < scene.materials.len() {
        Ok(())
    } else {
        Err(invalid(format!(
            "{whose} uses material {m}, but the scene has {} materials",
            scene.materials.len()
        )))
    }
}

impl SceneData {
    /// Prepares `scene`, checking every index so that rendering never reads out of bounds.
    pub fn new(scene: Arc<Scene>) -> Result<SceneData, RenderError> {
        let mut d = SceneData {
            textured: scene.materials.iter().map(needs_lookup).collect(),
            shading_materials: scene.materials.iter().map(Material::untextured).collect(),
            ..SceneData::default()
        };
        let mut slots: HashMap<(u32, u32), u32> = HashMap::new();
        for object in &scene.objects {
            match object {
                Object::Sphere(s) => {
                    check_material(&scene, s.material, "a sphere")?;
                    if !(s.radius > 0.0 && s.radius.is_finite() && s.center.is_finite()) {
                        return Err(invalid(format!("a sphere has radius {}", s.radius)));
                    }
                    d.spheres.push(s.clone());
                }
                Object::Plane(p) => {
                    check_material(&scene, p.material, "a plane")?;
                    if !p.normal.is_normalized() || !p.point.is_finite() {
                        return Err(invalid("a plane's normal is not unit length".into()));
                    }
                    d.planes.push(p.clone());
                }
                Object::Mesh(m) => d.add_mesh(&scene, m, &mut slots)?,
            }
        }
        // Bin entries keep the top bit for clipped pieces, so triangle indices need 31 bits.
        if d.triangles.len() + d.spheres.len() + d.planes.len() >= MAX_PRIMITIVES {
            return Err(invalid(format!("more than {MAX_PRIMITIVES} primitives")));
        }
        d.bounds = scene.bounds();
        d.scene = scene;
        Ok(d)
    }

    fn add_mesh(
        &mut self,
        scene: &Scene,
        m: &phong_model::Mesh,
        slots: &mut HashMap<(u32, u32), u32>,
    ) -> Result<(), RenderError> {
        let n = m.positions.len();
        let name = &m.name;
        if m.has_normals() && m.normals.len() != n {
            return Err(invalid(format!(
                "mesh {name}: {} normals for {n} vertices",
                m.normals.len()
            )));
        }
        if m.has_uvs() && m.uvs.len() != n {
            return Err(invalid(format!(
                "mesh {name}: {} uvs for {n} vertices",
                m.uvs.len()
            )));
        }
        if m.has_tangents() && m.tangents.len() != n {
            return Err(invalid(format!(
                "mesh {name}: {} tangents for {n} vertices",
                m.tangents.len()
            )));
        }
        if m.triangle_materials.len() != m.triangles.len() {
            return Err(invalid(format!(
                "mesh {name}: materials do not match its triangles"
            )));
        }
        let base = self.positions.len();
        let base32 = u32::try_from(base + n).map_err(|_| invalid("too many vertices".into()))?;
        let base32 = base32 - n as u32;
        let shading = if m.has_normals() {
            m.shading
        } else {
            ShadingMode::Flat
        };
        let mut info = MeshInfo {
            shading,
            two_sided: m.two_sided,
            has_uvs: m.has_uvs(),
            has_tangents: m.has_tangents(),
            first_triangle: self.triangles.len() as u32,
            gouraud_corners: Vec::new(),
        };
        let mesh_index = self.meshes.len() as u32;
        for (t, (tri, &mat)) in m.triangles.iter().zip(&m.triangle_materials).enumerate() {
            if tri.iter().any(|&i| i as usize >= n) {
                return Err(invalid(format!(
                    "mesh {name}: triangle {t} indexes past its vertices"
                )));
            }
            check_material(scene, mat, &format!("mesh {name}"))?;
            if mat > INFO_MATERIAL_MASK {
                return Err(invalid(format!("mesh {name}: more than 2^27 materials")));
            }
            let mode = match shading {
                ShadingMode::Phong => MODE_PHONG,
                ShadingMode::Flat => MODE_FLAT,
                ShadingMode::Gouraud => MODE_GOURAUD,
            };
            let textured = m.has_uvs() && needs_lookup(&scene.materials[mat as usize]);
            let tri_info = mat
                | (mode << INFO_MODE_SHIFT)
                | if m.two_sided { INFO_TWO_SIDED } else { 0 }
                | if textured { INFO_TEXTURED } else { 0 };
            self.triangle_info.push(tri_info);
            self.tri_shade.push(tri_shade(m, *tri, mode, tri_info));
            self.triangles.push(tri.map(|i| i + base32));
            self.triangle_materials.push(mat);
            self.triangle_meshes.push(mesh_index);
            if shading == ShadingMode::Gouraud {
                let corners = tri.map(|i| {
                    let key = (i + base32, mat);
                    let next = self.gouraud_slots.len() as u32;
                    *slots.entry(key).or_insert_with(|| {
                        self.gouraud_slots.push(GouraudSlot {
                            vertex: key.0,
                            material: key.1,
                            two_sided: m.two_sided,
                            has_uvs: m.has_uvs(),
                        });
                        next
                    })
                });
                info.gouraud_corners.push(corners);
            }
        }
        let (tc, comps) = components(&m.positions, &m.triangles);
        let offset = self.components.len() as u32;
        self.triangle_components
            .extend(tc.iter().map(|c| c + offset));
        self.components.extend(comps);
        self.positions.extend_from_slice(&m.positions);
        if m.has_normals() {
            self.normals.extend_from_slice(&m.normals);
        } else {
            self.normals.resize(base + n, Vec3::ZERO);
        }
        if m.has_uvs() {
            self.uvs.extend_from_slice(&m.uvs);
        } else {
            self.uvs.resize(base + n, Vec2::ZERO);
        }
        if m.has_tangents() {
            self.tangents.extend_from_slice(&m.tangents);
        } else {
            self.tangents.resize(base + n, Vec4::ZERO);
        }
        self.meshes.push(info);
        Ok(())
    }

    /// Takes `scene` in place of the current one where its objects are the same (only lights,
    /// materials, camera or settings differ) and no material gains or loses texture maps: the
    /// per-triangle data stays valid, only the material tables are rebuilt. False (nothing
    /// changed) otherwise.
    pub fn update_materials(&mut self, scene: &Arc<Scene>) -> bool {
        let old = &self.scene;
        let same_maps = scene.materials.len() == old.materials.len()
            && scene
                .materials
                .iter()
                .zip(&self.textured)
                .all(|(m, &t)| needs_lookup(m) == t);
        if !same_maps || scene.objects != old.objects {
            return false;
        }
        self.shading_materials = scene.materials.iter().map(Material::untextured).collect();
        self.scene = scene.clone();
        true
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> u32 {
        self.triangles.len() as u32
    }

    /// The id the visibility pass writes for a primitive.
    #[inline]
    pub fn id_of(&self, p: Primitive) -> u32 {
        let t = self.triangles.len() as u32;
        let s = self.spheres.len() as u32;
        match p {
            Primitive::Triangle(i) => 1 + i,
            Primitive::Sphere(i) => 1 + t + i,
            Primitive::Plane(i) => 1 + t + s + i,
        }
    }

    /// The primitive an id names, or `None` for [`NO_PRIMITIVE`].
    #[inline]
    pub fn primitive(&self, id: u32) -> Option<Primitive> {
        let t = self.triangles.len() as u32;
        let s = self.spheres.len() as u32;
        match id {
            NO_PRIMITIVE => None,
            i if i <= t => Some(Primitive::Triangle(i - 1)),
            i if i <= t + s => Some(Primitive::Sphere(i - 1 - t)),
            i => Some(Primitive::Plane(i - 1 - t - s)),
        }
    }
}

/// Whether a material needs a per-sample lookup at the texture coordinate: it has colour maps
/// or a normal map.
pub fn needs_lookup(m: &Material) -> bool {
    m.has_maps() || m.normal_map.is_some()
}

/// The shading record of triangle `tri` (local vertex indices, checked) of mesh `m`.
fn tri_shade(m: &phong_model::Mesh, tri: [u32; 3], mode: u32, info: u32) -> TriShade {
    let normals = if mode == MODE_FLAT {
        let [p0, p1, p2] = tri.map(|i| m.positions[i as usize]);
        [(p1 - p0).cross(p2 - p0), Vec3::ZERO, Vec3::ZERO]
    } else if m.has_normals() {
        tri.map(|i| m.normals[i as usize])
    } else {
        [Vec3::ZERO; 3]
    };
    TriShade { normals, info }
}
