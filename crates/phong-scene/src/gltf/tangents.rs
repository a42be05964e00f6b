//! MikkTSpace tangents (the `mikktspace` crate) for primitives that have a normal map and no
//! `TANGENT`, as glTF 2.0 asks; OBJ meshes with `bump`/`norm` maps use it too.
//!
//! The texture coordinates are phong's (`v` up), so the bitangent `w·(N × T)` points up the
//! image, where a normal map's green channel points (glTF and OpenGL convention alike; three.js
//! negates `w` for the same reason when it feeds glTF's `v`-down coordinates instead).
//!
//! MikkTSpace gives a tangent per triangle corner. Corners that share a vertex and agree keep
//! it; where they differ (a UV seam, a mirrored island) the vertex is split so each keeps its
//! own, which is what an unindexed mesh would have got.

pub(crate) use super::geometry::Part;
use glam::{Vec2, Vec3, Vec4};
use std::collections::HashMap;

/// Two corner tangents closer than this (cosine) are the same tangent.
const SAME_TANGENT: f32 = 0.9999;

/// The mesh as `mikktspace` reads it, and the tangent it writes for each corner.
struct Corners<'a> {
    positions: &'a [Vec3],
    normals: &'a [Vec3],
    uvs: &'a [Vec2],
    triangles: &'a [[u32; 3]],
    out: Vec<Vec4>,
}

impl mikktspace::Geometry for Corners<'_> {
    fn num_faces(&self) -> usize {
        self.triangles.len()
    }
    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }
    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.positions[self.triangles[face][vert] as usize].to_array()
    }
    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.normals[self.triangles[face][vert] as usize].to_array()
    }
    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        self.uvs[self.triangles[face][vert] as usize].to_array()
    }
    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        self.out[3 * face + vert] = Vec4::from_array(tangent);
    }
}

/// Whether two corner tangents are the same.
fn same(a: Vec4, b: Vec4) -> bool {
    a.w.signum() == b.w.signum() && a.truncate().dot(b.truncate()) >= SAME_TANGENT
}

/// Fills `part.tangents` (splitting vertices where corners disagree). The part must have
/// normals and texture coordinates; without texture coordinates it is left alone.
pub(crate) fn generate(part: &mut Part) {
    let Some(uvs) = part.uvs.as_ref() else {
        return;
    };
    let mut corners = Corners {
        positions: &part.positions,
        normals: &part.normals,
        uvs,
        triangles: &part.triangles,
        out: vec![Vec4::ZERO; part.triangles.len() * 3],
    };
    // `false` means some faces were degenerate; their corners keep a zero tangent, which
    // `perturb_normal` treats as "no frame" and leaves the normal alone.
    let _ = mikktspace::generate_tangents(&mut corners);
    let out = corners.out;
    let mut tangents: Vec<Option<Vec4>> = vec![None; part.positions.len()];
    let mut split: HashMap<(u32, [u32; 4]), u32> = HashMap::new();
    for (k, t) in part.triangles.iter_mut().enumerate() {
        for (c, v) in t.iter_mut().enumerate() {
            let tangent = out[3 * k + c];
            let tangent = if tangent.is_finite() {
                tangent
            } else {
                Vec4::ZERO
            };
            match tangents[*v as usize] {
                None => tangents[*v as usize] = Some(tangent),
                Some(have) if same(have, tangent) => {}
                Some(_) => {
                    let key = (*v, tangent.to_array().map(f32::to_bits));
                    let i = *v as usize;
                    let new = *split.entry(key).or_insert_with(|| {
                        part.positions.push(part.positions[i]);
                        part.normals.push(part.normals[i]);
                        if let Some(u) = part.uvs.as_mut() {
                            u.push(u[i]);
                        }
                        tangents.push(Some(tangent));
                        (part.positions.len() - 1) as u32
                    });
                    *v = new;
                }
            }
        }
    }
    part.tangents = Some(
        tangents
            .into_iter()
            .map(|t| t.unwrap_or(Vec4::ZERO))
            .collect(),
    );
}
