//! Triangle leaves in structure-of-arrays blocks: up to eight triangles, each coordinate of
//! each vertex in one 256-bit row, so one ray meets a whole leaf in a single 8-wide
//! watertight triangle test (and a packet's group reads one triangle per broadcast).
//!
//! The lanes compute exactly the scalar routine of [`crate::primitives::triangle`], so a ray
//! gets the same `(t, u, v)` whether its leaf is tested triangle by triangle or all at once.

use crate::bvh::{block_ref, is_leaf, leaf_range, leaf_ref, Node8, EMPTY};
use crate::lanes::{Lanes8, F8, U8, V3};
use crate::primitives::{triangle, LeafPrim};
use crate::ray::{Hit, NO_HIT};
use rayon::prelude::*;

/// Up to eight triangles (`v0`, `v1`, `v2`) and their ids. Unused lanes
/// are all zeros (a degenerate triangle no ray hits) with id [`NO_HIT`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct TriBlock {
    /// `v0` x, y, z.
    pub v0: [F8; 3],
    /// `v1` x, y, z.
    pub v1: [F8; 3],
    /// `v2` x, y, z.
    pub v2: [F8; 3],
    /// Primitive ids.
    pub id: U8,
}

impl TriBlock {
    /// The block of `tris` (at most eight).
    fn new(tris: impl IntoIterator<Item = LeafPrim>) -> TriBlock {
        let mut b = TriBlock {
            v0: [F8::default(); 3],
            v1: [F8::default(); 3],
            v2: [F8::default(); 3],
            id: U8([NO_HIT; 8]),
        };
        for (lane, t) in tris.into_iter().enumerate() {
            for a in 0..3 {
                b.v0[a].0[lane] = t.v0[a];
                b.v1[a].0[lane] = t.v1[a];
                b.v2[a].0[lane] = t.v2[a];
            }
            b.id.0[lane] = t.id;
        }
        b
    }

    /// Triangle `k` broadcast to every lane: `(v0, v1, v2)`.
    #[inline(always)]
    pub fn splat<V: Lanes8>(&self, k: usize) -> (V3<V>, V3<V>, V3<V>) {
        let s = |r: &[F8; 3]| V3 {
            x: V::splat(r[0].0[k]),
            y: V::splat(r[1].0[k]),
            z: V::splat(r[2].0[k]),
        };
        (s(&self.v0), s(&self.v1), s(&self.v2))
    }

    /// All eight triangles against one ray (its origin and direction in every lane).
    #[inline(always)]
    fn test<V: Lanes8>(&self, o: &V3<V>, d: &V3<V>) -> (V::Mask, V, V, V) {
        let load = |r: &[F8; 3]| V3 {
            x: V::load(&r[0]),
            y: V::load(&r[1]),
            z: V::load(&r[2]),
        };
        triangle(o, d, &load(&self.v0), &load(&self.v1), &load(&self.v2))
    }
}

/// One ray in every lane, for block tests.
pub(crate) struct SplatRay<V> {
    /// Origin.
    pub o: V3<V>,
    /// Direction.
    pub d: V3<V>,
    /// The interval, scalar and in lanes.
    pub tmin: f32,
    /// Upper end of the interval.
    pub tmax: f32,
}

impl<V: Lanes8> SplatRay<V> {
    /// `o`, `d` and the interval of a ray.
    #[inline(always)]
    pub fn new(o: [f32; 3], d: [f32; 3], tmin: f32, tmax: f32) -> Self {
        SplatRay {
            o: V3::splat(o),
            d: V3::splat(d),
            tmin,
            tmax,
        }
    }

    /// Improves `best` with the triangles of `block` (the least `(t, id)` inside the interval).
    #[inline(always)]
    pub fn closest(&self, block: &TriBlock, best: &mut Hit) {
        let (inside, t, u, v) = block.test(&self.o, &self.d);
        let ok = inside & t.gt(V::splat(self.tmin)) & t.lt(V::splat(self.tmax));
        // Only candidates not beyond the best so far (ties are decided below, with the ids).
        let mut bits = V::bits(ok & t.le(V::splat(best.t)));
        if bits == 0 {
            return;
        }
        let (mut ts, mut us, mut vs) = (F8::default(), F8::default(), F8::default());
        t.store(&mut ts);
        u.store(&mut us);
        v.store(&mut vs);
        while bits != 0 {
            let i = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            let id = block.id.0[i];
            if Hit::closer(ts.0[i], id, best.t, best.prim) {
                *best = Hit {
                    t: ts.0[i],
                    prim: id,
                    u: us.0[i],
                    v: vs.0[i],
                };
            }
        }
    }

    /// Whether a triangle of `block` lies inside the interval.
    #[inline(always)]
    pub fn any(&self, block: &TriBlock) -> bool {
        let (inside, t, ..) = block.test(&self.o, &self.d);
        V::bits(inside & t.gt(V::splat(self.tmin)) & t.lt(V::splat(self.tmax))) != 0
    }
}

/// Moves the triangle-only leaves of `nodes` into blocks and keeps the others (those with
/// spheres) as primitive ranges; returns `(blocks, prims)` with every leaf reference rewritten.
/// `ids` are the primitive ids in leaf order and `prim(id)` their leaf form. Leaves are
/// visited in node order, so the result depends only on the tree.
pub(crate) fn pack(
    nodes: &mut [Node8],
    ids: &[u32],
    tri_count: u32,
    prim: impl Fn(u32) -> LeafPrim + Sync,
) -> (Vec<TriBlock>, Vec<LeafPrim>) {
    let mut rest = Vec::new();
    // Only scenes with both kinds need to look at the ids to tell the leaves apart.
    let all_tris = ids.iter().all(|&id| id < tri_count);
    // First pass (sequential, cheap): decide every leaf's new reference.
    let mut jobs = Vec::new();
    for node in nodes.iter_mut() {
        for c in node.child.iter_mut() {
            if *c == EMPTY || !is_leaf(*c) {
                continue;
            }
            let range = leaf_range(*c);
            if all_tris || ids[range.clone()].iter().all(|&id| id < tri_count) {
                *c = block_ref(jobs.len(), range.len());
                jobs.push(range);
            } else {
                *c = leaf_ref(rest.len(), range.len());
                rest.extend(ids[range].iter().map(|&id| prim(id)));
            }
        }
    }
    // Second pass: fill the blocks in parallel, in order.
    let blocks = jobs
        .par_iter()
        .map(|r| TriBlock::new(ids[r.clone()].iter().map(|&id| prim(id))))
        .collect();
    (blocks, rest)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::Soft8;

    /// A block of two triangles: the ray through the second one's interior hits it, with the
    /// barycentrics of the scalar routine; the padded lanes never hit.
    #[test]
    fn block_hits_like_the_scalar_routine() {
        let a = LeafPrim::triangle(4, [0.0, 0.0, -1.0], [1.0, 0.0, -1.0], [0.0, 1.0, -1.0]);
        let b = LeafPrim::triangle(9, [0.0, 0.0, -3.0], [4.0, 0.0, -3.0], [0.0, 4.0, -3.0]);
        let block = TriBlock::new([a, b]);
        // (2, 1) is outside the first triangle (u + v = 3 > 1) and inside the second.
        let ray = SplatRay::<Soft8>::new([2.0, 1.0, 0.0], [0.0, 0.0, -1.0], 0.0, f32::INFINITY);
        let mut best = Hit {
            t: f32::INFINITY,
            prim: NO_HIT,
            u: 0.0,
            v: 0.0,
        };
        ray.closest(&block, &mut best);
        assert_eq!(best.prim, 9);
        assert_eq!((best.t, best.u, best.v), (3.0, 0.5, 0.25));
        assert!(ray.any(&block));
        let short = SplatRay::<Soft8>::new([2.0, 1.0, 0.0], [0.0, 0.0, -1.0], 0.0, 2.5);
        assert!(!short.any(&block), "the hit at t = 3 is past tmax = 2.5");
    }
}
