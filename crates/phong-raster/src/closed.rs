//! Closed surfaces, found once per scene so their back faces can be culled although the scene
//! calls them two-sided: a connected part of a mesh in which every directed edge `a→b` is
//! matched by exactly one `b→a` is a closed, consistently oriented surface. Wound
//! counter-clockwise seen from outside (its signed volume is positive), every ray from outside
//! that meets it enters through a front face before it can reach a back face. So while the eye
//! is outside the part's bounding box (and the near plane cuts nothing of it), its back faces
//! can never be the nearest surface: drawing them only costs time. A part wound the other way
//! (an exporter's clockwise convention: negative volume) or flat (volume about 0) shows its
//! back faces from outside, and is not culled.
//!
//! Vertices are matched by index, so a surface whose loader split vertices along seams counts
//! as open and keeps its back faces (conservative, never wrong). A closed part that passes
//! through itself, or two shells of opposite windings joined at a vertex, could still show a
//! back face first; the signed volume does not see that (no loader here makes such a mesh).

use glam::Vec3;

/// A connected part of a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Component {
    /// Whether it is a closed, consistently oriented surface.
    pub closed: bool,
    /// Bounding box minimum.
    pub lo: Vec3,
    /// Bounding box maximum.
    pub hi: Vec3,
}

/// Union-find root with path halving.
fn find(parent: &mut [u32], mut x: u32) -> u32 {
    while parent[x as usize] != x {
        let p = parent[parent[x as usize] as usize];
        parent[x as usize] = p;
        x = p;
    }
    x
}

/// The components of one mesh (`triangles` index `positions`, both local to the mesh): the
/// component of each triangle, and the components.
pub fn components(positions: &[Vec3], triangles: &[[u32; 3]]) -> (Vec<u32>, Vec<Component>) {
    let mut parent: Vec<u32> = (0..positions.len() as u32).collect();
    for t in triangles {
        let a = find(&mut parent, t[0]);
        for &v in &t[1..] {
            let b = find(&mut parent, v);
            if a != b {
                parent[b as usize] = a;
            }
        }
    }
    // Number the roots in order of first appearance (deterministic).
    let mut index = vec![u32::MAX; positions.len()];
    let mut comps = Vec::new();
    let mut tri_comp = Vec::with_capacity(triangles.len());
    for t in triangles {
        let root = find(&mut parent, t[0]) as usize;
        if index[root] == u32::MAX {
            index[root] = comps.len() as u32;
            comps.push(Component {
                closed: true,
                lo: Vec3::splat(f32::INFINITY),
                hi: Vec3::splat(f32::NEG_INFINITY),
            });
        }
        let c = index[root];
        tri_comp.push(c);
        let comp = &mut comps[c as usize];
        for &v in t {
            comp.lo = comp.lo.min(positions[v as usize]);
            comp.hi = comp.hi.max(positions[v as usize]);
        }
        if t[0] == t[1] || t[1] == t[2] || t[2] == t[0] {
            comp.closed = false;
        }
    }
    let mut edges: Vec<u64> = Vec::with_capacity(triangles.len() * 3);
    for t in triangles {
        for k in 0..3 {
            edges.push(((t[k] as u64) << 32) | t[(k + 1) % 3] as u64);
        }
    }
    edges.sort_unstable();
    for (k, &e) in edges.iter().enumerate() {
        let (a, b) = ((e >> 32) as u32, e as u32);
        let duplicate = k > 0 && edges[k - 1] == e;
        let twin = ((b as u64) << 32) | a as u64;
        let matched = edges.binary_search(&twin).is_ok();
        if duplicate || !matched {
            let root = find(&mut parent, a) as usize;
            comps[index[root] as usize].closed = false;
        }
    }
    // Six times the signed volume of each part, `Σ a·(b × c)` over its triangles, taken about
    // its box's centre (small terms, little cancellation), in `f64`.
    let mut volume = vec![0f64; comps.len()];
    for (t, &c) in triangles.iter().zip(&tri_comp) {
        let comp = &comps[c as usize];
        if !comp.closed {
            continue;
        }
        let centre = (comp.lo + comp.hi) * 0.5;
        let [a, b, c3] = t.map(|v| (positions[v as usize] - centre).as_dvec3());
        volume[c as usize] += a.dot(b.cross(c3));
    }
    for (comp, v) in comps.iter_mut().zip(volume) {
        // Outward winding encloses a positive volume; a flat part (a quad and its reverse)
        // encloses none, up to rounding.
        let side = (comp.hi - comp.lo).max_element() as f64;
        comp.closed &= v > FLAT * side * side * side;
    }
    (tri_comp, comps)
}

/// Six times the volume, over the cube of the box's longest side, below which a closed part
/// counts as flat (and is not culled): far above the rounding of a flat part's sum, far below
/// any solid's (a unit cube in its box gives 6).
const FLAT: f64 = 1e-6;

#[cfg(test)]
mod tests {
    use super::*;

    /// A tetrahedron is closed; remove one face and it is open.
    #[test]
    fn tetrahedron_closed_then_open() {
        let p = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        let tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let (tc, comps) = components(&p, &tris);
        assert_eq!(tc, vec![0, 0, 0, 0]);
        assert!(comps[0].closed);
        let (_, comps) = components(&p, &tris[..3]);
        assert!(!comps[0].closed);
    }

    /// A face with its winding reversed breaks the orientation: open.
    #[test]
    fn inconsistent_winding_is_open() {
        let p = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        let tris = [[0, 1, 2], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        let (_, comps) = components(&p, &tris);
        assert!(!comps[0].closed);
    }

    /// The tetrahedron wound clockwise seen from outside (every face reversed) is closed and
    /// consistent, but from outside its front faces are the far ones: it is not culled.
    #[test]
    fn inward_winding_is_not_culled() {
        let p = [Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        let tris = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
        let (_, comps) = components(&p, &tris);
        assert!(!comps[0].closed);
    }

    /// A triangle and the same triangle reversed match every edge but enclose nothing: not
    /// culled.
    #[test]
    fn flat_double_sided_triangle_is_not_culled() {
        let p = [Vec3::ZERO, Vec3::X, Vec3::Y];
        let (_, comps) = components(&p, &[[0, 1, 2], [0, 2, 1]]);
        assert!(!comps[0].closed);
    }

    /// Two separate tetrahedra are two components, each closed.
    #[test]
    fn two_parts() {
        let mut p = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z];
        p.extend(p.clone().iter().map(|v| *v + Vec3::splat(5.0)));
        let mut tris = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        tris.extend(tris.clone().iter().map(|t| t.map(|i| i + 4)));
        let (tc, comps) = components(&p, &tris);
        assert_eq!(comps.len(), 2);
        assert_eq!(tc[4], 1);
        assert!(comps.iter().all(|c| c.closed));
        assert_eq!(comps[1].lo, Vec3::splat(5.0));
    }
}
