//! The meshes' triangles in small clusters for the shadow maps: runs of consecutive triangles
//! with at most [`MAX_VERTICES`] distinct vertices, each with its own vertex list, local
//! indices and world bounding box. A map skips every cluster whose box lies wholly beyond one
//! of its frustum's planes and transforms only the vertices of the others — most of a scene
//! lies off any one face of a point light's cube, and drawing a map no longer transforms and
//! tests the whole scene once per face.

use crate::scene_data::SceneData;
use glam::Vec3;

/// The most distinct vertices of a cluster (eight lanes a step).
pub const MAX_VERTICES: usize = 64;
/// The most triangles of a cluster.
pub const MAX_TRIANGLES: usize = 128;

// Local indices and counts are bytes, and vertices are transformed eight at a time.
const _: () =
    assert!(MAX_VERTICES <= 255 && MAX_TRIANGLES <= 255 && MAX_VERTICES.is_multiple_of(8));

/// One cluster: ranges of [`Clusters::vertices`] and [`Clusters::triangles`], and its box.
#[derive(Clone, Copy, Debug)]
pub struct Cluster {
    /// The smallest corner of its vertices' box.
    pub lo: Vec3,
    /// The largest corner.
    pub hi: Vec3,
    /// Its first vertex in [`Clusters::vertices`].
    pub first_vertex: u32,
    /// Its first triangle in [`Clusters::triangles`].
    pub first_triangle: u32,
    /// How many vertices it has (1 to [`MAX_VERTICES`]).
    pub vertices: u8,
    /// How many triangles (1 to [`MAX_TRIANGLES`]).
    pub triangles: u8,
}

/// Every triangle of a scene's meshes, in scene order, cut into clusters.
#[derive(Clone, Debug, Default)]
pub struct Clusters {
    /// The clusters.
    pub list: Vec<Cluster>,
    /// The clusters' vertices: global vertex indices ([`SceneData::positions`]).
    pub vertices: Vec<u32>,
    /// The clusters' triangles as indices into their cluster's vertices.
    pub triangles: Vec<[u8; 3]>,
}

impl Clusters {
    /// Cuts `data`'s triangles into clusters, greedily in order: a triangle starts a new
    /// cluster where it would take the current one past [`MAX_VERTICES`] or [`MAX_TRIANGLES`].
    pub fn new(data: &SceneData) -> Clusters {
        let mut c = Clusters::default();
        // Which cluster (plus one) last gave each vertex a slot, and the slot.
        let mut owner = vec![0u32; data.positions.len()];
        let mut slot = vec![0u8; data.positions.len()];
        let mut current: Option<Cluster> = None;
        for tri in &data.triangles {
            let id = c.list.len() as u32 + 1;
            let new = tri
                .iter()
                .enumerate()
                .filter(|&(k, &v)| owner[v as usize] != id && !tri[..k].contains(&v))
                .count();
            if let Some(cl) = current {
                if cl.vertices as usize + new > MAX_VERTICES
                    || cl.triangles as usize == MAX_TRIANGLES
                {
                    c.list.push(cl);
                    current = None;
                }
            }
            let id = c.list.len() as u32 + 1;
            let cl = current.get_or_insert(Cluster {
                lo: Vec3::INFINITY,
                hi: Vec3::NEG_INFINITY,
                first_vertex: c.vertices.len() as u32,
                first_triangle: c.triangles.len() as u32,
                vertices: 0,
                triangles: 0,
            });
            let local = tri.map(|v| {
                let v = v as usize;
                if owner[v] != id {
                    owner[v] = id;
                    slot[v] = cl.vertices;
                    cl.vertices += 1;
                    c.vertices.push(v as u32);
                    let p = data.positions[v];
                    cl.lo = cl.lo.min(p);
                    cl.hi = cl.hi.max(p);
                }
                slot[v]
            });
            c.triangles.push(local);
            cl.triangles += 1;
        }
        c.list.extend(current);
        c
    }

    /// Cluster `k`'s global vertex indices and local triangles.
    #[inline]
    pub fn parts(&self, k: &Cluster) -> (&[u32], &[[u8; 3]]) {
        let v = k.first_vertex as usize;
        let t = k.first_triangle as usize;
        (
            &self.vertices[v..v + k.vertices as usize],
            &self.triangles[t..t + k.triangles as usize],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use phong_model::{Material, Mesh, Object, Scene};
    use std::sync::Arc;

    /// A grid mesh's clusters hold every triangle once, in order, with the same three
    /// vertices, within the limits, and each box holds its vertices.
    #[test]
    fn clusters_hold_every_triangle_in_order() {
        let mut s = Scene::default();
        s.materials.push(Material::default());
        let mut m = Mesh {
            name: "grid".into(),
            ..Mesh::default()
        };
        let n = 50u32;
        for j in 0..=n {
            for i in 0..=n {
                m.positions
                    .push(Vec3::new(i as f32, ((i * j) % 7) as f32, j as f32));
            }
        }
        for j in 0..n {
            for i in 0..n {
                let a = j * (n + 1) + i;
                m.triangles.push([a, a + 1, a + n + 2]);
                m.triangles.push([a, a + n + 2, a + n + 1]);
            }
        }
        // A triangle repeating a vertex, and one far apart.
        m.triangles.push([0, 0, 5]);
        m.triangles.push([0, 2600, 1300]);
        m.normals = vec![Vec3::Y; m.positions.len()];
        m.triangle_materials = vec![0; m.triangles.len()];
        s.objects.push(Object::Mesh(Arc::new(m)));
        let data = SceneData::new(Arc::new(s)).expect("valid");
        let c = Clusters::new(&data);
        let mut all = Vec::new();
        for k in &c.list {
            let (verts, tris) = c.parts(k);
            assert!(!verts.is_empty() && verts.len() <= MAX_VERTICES);
            assert!(!tris.is_empty() && tris.len() <= MAX_TRIANGLES);
            for &v in verts {
                let p = data.positions[v as usize];
                assert!(p.cmpge(k.lo).all() && p.cmple(k.hi).all());
            }
            all.extend(tris.iter().map(|t| t.map(|l| verts[l as usize])));
        }
        assert_eq!(all, data.triangles);
        // Runs of a grid row fill clusters: far fewer than one a triangle.
        assert!(c.list.len() < data.triangles.len() / 40, "{}", c.list.len());
    }
}
