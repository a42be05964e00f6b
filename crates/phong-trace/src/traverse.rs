//! Single-ray BVH8 traversal: the closest hit (`intersect`) and any hit (`occluded`), with the
//! eight child boxes of a node tested at once ([`Lanes8`]), a triangle leaf's block of up to
//! eight triangles at once, and spheres one by one (`f32`); every lane computes exactly the
//! scalar routine, so the packet traversal finds the same `t`.
//!
//! Box tests are robust in the sense of PBRT's `Bounds3::IntersectP`: slabs are `(b − o)·(1/d)`
//! (two exactly rounded operations), and the far distance is padded by [`FAR_PAD`] so rounding
//! never culls a box that holds the winning primitive; the winner is the least `(t, id)` over
//! all primitives, whatever order the boxes are visited in.

use crate::accel::Accel;
use crate::bvh::{block_of, is_block, is_leaf, leaf_range, Node8, Stack, MIN_X, WIDTH};
use crate::lanes::{Lanes8, F8, V3};
use crate::leaf::SplatRay;
use crate::primitives::{plane, sphere, triangle, LeafPrim};
use crate::ray::{safe_recip, Hit, Ray, NO_HIT};

/// The relative padding of a box's far distance (and of the best hit so far when culling):
/// far above the ~3.6e-7 the slab arithmetic needs, so near-ties between primitives in
/// different boxes are still decided by `(t, id)` and not by traversal order.
pub(crate) const FAR_PAD: f32 = 1.0 + 1.0 / 65536.0;

/// One ray prepared for 8-wide node tests: origin, safe reciprocal direction, and which slab
/// (min or max) is the near one per axis.
pub(crate) struct NodeRay<V> {
    o: [V; 3],
    inv: [V; 3],
    near: [usize; 3],
    tmin: V,
}

impl<V: Lanes8> NodeRay<V> {
    /// The ray in every lane, with its near slabs picked by the signs of its direction.
    #[inline(always)]
    pub(crate) fn new(ray: &Ray) -> Self {
        let d = ray.dir.to_array();
        let inv = d.map(safe_recip);
        let near = [0, 1, 2].map(|a| MIN_X + 2 * a + usize::from(inv[a] < 0.0));
        NodeRay {
            o: ray.origin.to_array().map(V::splat),
            inv: inv.map(V::splat),
            near,
            tmin: V::splat(ray.tmin),
        }
    }

    /// The children of `node` the ray enters before `tfar` (bit `i` for child `i`), and their
    /// entry distances.
    #[inline(always)]
    pub(crate) fn test(&self, node: &Node8, tfar: f32) -> (u32, V) {
        let b = &node.bounds;
        let slab = |a: usize, s: usize| (V::load(&b[s]) - self.o[a]) * self.inv[a];
        let nx = slab(0, self.near[0]);
        let ny = slab(1, self.near[1]);
        let nz = slab(2, self.near[2]);
        let fx = slab(0, self.near[0] ^ 1);
        let fy = slab(1, self.near[1] ^ 1);
        let fz = slab(2, self.near[2] ^ 1);
        let tnear = nx.max(ny).max(nz.max(self.tmin));
        let far = fx.min(fy).min(fz.min(V::splat(tfar))) * V::splat(FAR_PAD);
        (V::bits(tnear.le(far)), tnear)
    }
}

#[inline(always)]
fn o_arr(r: &Ray) -> [f32; 3] {
    r.origin.to_array()
}

#[inline(always)]
fn d_arr(r: &Ray) -> [f32; 3] {
    r.dir.to_array()
}

#[inline(always)]
fn v3(a: [f32; 3]) -> V3<f32> {
    V3 {
        x: a[0],
        y: a[1],
        z: a[2],
    }
}

/// The closest hit of `ray` with the planes and the BVH primitives.
#[inline(always)]
pub(crate) fn closest<V: Lanes8>(accel: &Accel, ray: &Ray) -> Option<Hit> {
    let o = v3(ray.origin.to_array());
    let d = v3(ray.dir.to_array());
    let mut best = Hit {
        t: ray.tmax,
        prim: NO_HIT,
        u: 0.0,
        v: 0.0,
    };
    for pl in &accel.planes {
        let t = plane(&o, &d, &v3(pl.point), &v3(pl.normal));
        if t > ray.tmin && t < ray.tmax && Hit::closer(t, pl.id, best.t, best.prim) {
            best = Hit {
                t,
                prim: pl.id,
                u: 0.0,
                v: 0.0,
            };
        }
    }
    if !accel.nodes.is_empty() {
        closest_from::<V>(accel, ray, 0, &mut best);
    }
    (best.prim != NO_HIT).then_some(best)
}

/// Improves `best` with the primitives under the node or leaf reference `start` (the packet
/// traversal hands its last few rays over here).
#[inline(always)]
pub(crate) fn closest_from<V: Lanes8>(accel: &Accel, ray: &Ray, start: u32, best: &mut Hit) {
    let o = v3(ray.origin.to_array());
    let d = v3(ray.dir.to_array());
    let accept = |t: f32, id: u32, best: &Hit| {
        t > ray.tmin && t < ray.tmax && Hit::closer(t, id, best.t, best.prim)
    };
    let nr = NodeRay::<V>::new(ray);
    let sr = SplatRay::<V>::new(o_arr(ray), d_arr(ray), ray.tmin, ray.tmax);
    let mut stack = Stack::<(f32, u32)>::new();
    let mut cur = start;
    'walk: loop {
        if is_leaf(cur) && is_block(cur) {
            sr.closest(&accel.blocks[block_of(cur).0], best);
        } else if is_leaf(cur) {
            for p in &accel.prims[leaf_range(cur)] {
                if let Some((t, u, v)) = prim_hit(accel, p, &o, &d, ray.tmin) {
                    if accept(t, p.id, best) {
                        *best = Hit {
                            t,
                            prim: p.id,
                            u,
                            v,
                        };
                    }
                }
            }
        } else {
            let node = &accel.nodes[cur as usize];
            let (mut mask, tnear) = nr.test(node, best.t);
            if mask != 0 {
                let mut tn = F8::default();
                tnear.store(&mut tn);
                // Children nearest first: push the others farthest first, go on with the
                // nearest without a push.
                let mut hits = [(0f32, 0u32); WIDTH];
                let mut n = 0;
                while mask != 0 {
                    let i = mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    let entry = (tn.0[i], node.child[i]);
                    let mut k = n;
                    while k > 0 && hits[k - 1].0 < entry.0 {
                        hits[k] = hits[k - 1];
                        k -= 1;
                    }
                    hits[k] = entry;
                    n += 1;
                }
                hits[..n - 1].iter().for_each(|&h| stack.push(h));
                cur = hits[n - 1].1;
                continue 'walk;
            }
        }
        loop {
            let Some((tn, r)) = stack.pop() else {
                break 'walk;
            };
            if tn <= best.t * FAR_PAD {
                cur = r;
                continue 'walk;
            }
        }
    }
}

/// Whether anything lies on `ray` strictly between `tmin` and `tmax`.
#[inline(always)]
pub(crate) fn any<V: Lanes8>(accel: &Accel, ray: &Ray) -> bool {
    let o = v3(ray.origin.to_array());
    let d = v3(ray.dir.to_array());
    let inside = |t: f32| t > ray.tmin && t < ray.tmax;
    if accel
        .planes
        .iter()
        .any(|pl| inside(plane(&o, &d, &v3(pl.point), &v3(pl.normal))))
    {
        return true;
    }
    !accel.nodes.is_empty() && any_from::<V>(accel, ray, 0)
}

/// Whether a primitive under the node or leaf reference `start` lies on `ray` inside its
/// interval.
#[inline(always)]
pub(crate) fn any_from<V: Lanes8>(accel: &Accel, ray: &Ray, start: u32) -> bool {
    let o = v3(ray.origin.to_array());
    let d = v3(ray.dir.to_array());
    let inside = |t: f32| t > ray.tmin && t < ray.tmax;
    let nr = NodeRay::<V>::new(ray);
    let sr = SplatRay::<V>::new(o_arr(ray), d_arr(ray), ray.tmin, ray.tmax);
    let mut stack = Stack::<u32>::new();
    stack.push(start);
    while let Some(cur) = stack.pop() {
        if is_leaf(cur) && is_block(cur) {
            if sr.any(&accel.blocks[block_of(cur).0]) {
                return true;
            }
            continue;
        }
        if is_leaf(cur) {
            for p in &accel.prims[leaf_range(cur)] {
                if let Some((t, ..)) = prim_hit(accel, p, &o, &d, ray.tmin) {
                    if inside(t) {
                        return true;
                    }
                }
            }
            continue;
        }
        let node = &accel.nodes[cur as usize];
        let (mut mask, _) = nr.test(node, ray.tmax);
        while mask != 0 {
            let i = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            stack.push(node.child[i]);
        }
    }
    false
}

/// The hit of one leaf primitive as `(t, u, v)` (the caller checks `t`), or `None` where the
/// line misses it.
#[inline(always)]
pub(crate) fn prim_hit(
    accel: &Accel,
    p: &LeafPrim,
    o: &V3<f32>,
    d: &V3<f32>,
    tmin: f32,
) -> Option<(f32, f32, f32)> {
    if p.id < accel.tri_count {
        let (inside, t, u, v) = triangle(o, d, &v3(p.v0), &v3(p.v1), &v3(p.v2));
        inside.then_some((t, u, v))
    } else {
        let (real, t) = sphere(o, d, &v3(p.v0), p.v1[0], tmin);
        real.then_some((t, 0.0, 0.0))
    }
}
