//! Statistics of a built tree — node and leaf counts, depth, SAH cost — for benchmarks and for
//! tests of the builder's shape.

use crate::accel::Accel;
use crate::bvh::{block_of, is_block, is_leaf, leaf_range, Node8, EMPTY, WIDTH};

/// The shape of an [`Accel`]'s BVH.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TreeStats {
    /// BVH8 nodes.
    pub nodes: usize,
    /// Leaves.
    pub leaves: usize,
    /// Primitives over all leaves (each bounded primitive is in exactly one).
    pub leaf_primitives: usize,
    /// The most nodes on a path from the root to a leaf.
    pub max_depth: usize,
    /// The SAH cost of the tree relative to the root box: Σ over children of
    /// `area(child) / area(root) · (1 for a node, its primitive count for a leaf)`.
    pub sah_cost: f64,
}

/// Half the surface area of child `i` of `node`.
fn half_area(node: &Node8, i: usize) -> f64 {
    let e = |a: usize| f64::from(node.bounds[2 * a + 1].0[i] - node.bounds[2 * a].0[i]);
    let (x, y, z) = (e(0), e(1), e(2));
    x * y + y * z + z * x
}

impl Accel {
    /// Counts the nodes and leaves of the BVH and measures its depth and SAH cost.
    pub fn tree_stats(&self) -> TreeStats {
        let mut st = TreeStats {
            nodes: self.nodes.len(),
            ..TreeStats::default()
        };
        let Some(root) = self.nodes.first() else {
            return st;
        };
        let root_area = (0..WIDTH)
            .filter(|&i| root.child[i] != EMPTY)
            .map(|i| half_area(root, i))
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let mut stack = vec![(0u32, 1usize)];
        while let Some((r, depth)) = stack.pop() {
            st.max_depth = st.max_depth.max(depth);
            let node = &self.nodes[r as usize];
            for (i, &c) in node.child.iter().enumerate() {
                if c == EMPTY {
                    continue;
                }
                let ratio = half_area(node, i) / root_area;
                if is_leaf(c) {
                    let n = if is_block(c) {
                        block_of(c).1
                    } else {
                        leaf_range(c).len()
                    };
                    st.leaves += 1;
                    st.leaf_primitives += n;
                    st.sah_cost += ratio * n as f64;
                } else {
                    st.sah_cost += ratio;
                    stack.push((c, depth + 1));
                }
            }
        }
        st
    }
}

#[cfg(test)]
mod tests {
    use phong_model::{Material, Mesh, Object, Scene, Sphere, Vec3};
    use std::sync::Arc;

    fn scene(objects: Vec<Object>) -> Scene {
        Scene {
            materials: vec![Material::default()],
            objects,
            ..Scene::default()
        }
    }

    /// One sphere: a root node holding one leaf of one primitive, SAH cost 1 (the leaf's box
    /// is the root box).
    #[test]
    fn one_sphere_is_one_leaf() {
        let s = scene(vec![Object::Sphere(Sphere {
            center: Vec3::ZERO,
            radius: 1.0,
            material: 0,
            two_sided: true,
        })]);
        let st = crate::Accel::new(&s).expect("valid").tree_stats();
        assert_eq!(
            (st.nodes, st.leaves, st.leaf_primitives, st.max_depth),
            (1, 1, 1, 1)
        );
        assert!((st.sah_cost - 1.0).abs() < 1e-9, "{}", st.sah_cost);
    }

    /// A 40 × 40 grid of small triangles: every triangle is in one leaf, leaves stay within
    /// their size limit, and the tree is shallow (8-wide: about log8(1600 / leaf size) + 1).
    #[test]
    fn grid_tree_holds_every_triangle() {
        let mut positions = Vec::new();
        for j in 0..40 {
            for i in 0..40 {
                let p = Vec3::new(i as f32, 0.0, j as f32);
                positions.extend([p, p + Vec3::X * 0.9, p + Vec3::Z * 0.9]);
            }
        }
        let n = positions.len() as u32 / 3;
        let mesh = Mesh {
            positions,
            triangles: (0..n).map(|i| [3 * i, 3 * i + 1, 3 * i + 2]).collect(),
            triangle_materials: vec![0; n as usize],
            two_sided: true,
            ..Mesh::default()
        };
        let st = crate::Accel::new(&scene(vec![Object::Mesh(Arc::new(mesh))]))
            .expect("valid")
            .tree_stats();
        assert_eq!(st.leaf_primitives, 1600);
        assert!(st.leaf_primitives <= st.leaves * crate::bvh::MAX_LEAF);
        assert!(st.max_depth <= 6, "{st:?}");
    }
}
