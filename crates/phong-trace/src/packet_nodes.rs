//! Node tests of the packet traversal: which children of a BVH8 node the rays of a packet
//! enter, first culled for the whole packet by interval arithmetic, then per group of eight.

use crate::bvh::{Node8, EMPTY, WIDTH};
use crate::lanes::{Lanes8, Real, F8};
use crate::packet::{groups, Mask, RayGroup, RayPacket, LANES};
use crate::traverse::FAR_PAD;

/// Interval bounds over a packet's rays: origins, reciprocal directions and `tmin`. A child
/// box that the interval arithmetic says no ray can enter is skipped with one test for the
/// whole packet (Wald et al. 2007's interval culling). Every per-ray slab value lies inside
/// the interval computed with the same rounding (subtraction and product are monotone), so
/// this culls only boxes the per-ray test would reject too: the hits are unchanged.
pub(crate) struct Hull {
    o_lo: [f32; 3],
    o_hi: [f32; 3],
    inv_lo: [f32; 3],
    inv_hi: [f32; 3],
    tmin_lo: f32,
    /// The largest `tmax` of the rays.
    pub tmax_hi: f32,
}

/// The smallest and largest of the eight lanes.
#[inline(always)]
fn lane_min_max<V: Lanes8>(lo: V, hi: V) -> (f32, f32) {
    let (mut a, mut b) = (F8::default(), F8::default());
    lo.store(&mut a);
    hi.store(&mut b);
    // `Real::min`/`max` (one instruction each): the lanes are never NaN here.
    (
        a.0.iter().fold(f32::INFINITY, |m, &x| Real::min(m, x)),
        b.0.iter().fold(f32::NEG_INFINITY, |m, &x| Real::max(m, x)),
    )
}

impl Hull {
    /// The hull of the rays of `pk` in `mask`.
    #[inline(always)]
    pub(crate) fn of<V: Lanes8>(pk: &RayPacket, mask: Mask) -> Hull {
        let inf = V::splat(f32::INFINITY);
        let neg = V::splat(f32::NEG_INFINITY);
        let mut lo = [inf; 7];
        let mut hi = [neg; 8];
        for (g, gb) in groups(mask) {
            let m = V::mask_from_bits(gb);
            let grp = &pk.groups[g];
            let vals = [
                &grp.o[0],
                &grp.o[1],
                &grp.o[2],
                &grp.inv[0],
                &grp.inv[1],
                &grp.inv[2],
                &grp.tmin,
            ];
            for (k, v) in vals.iter().enumerate() {
                let x = V::load(v);
                lo[k] = V::select(m, x, inf).min(lo[k]);
                hi[k] = V::select(m, x, neg).max(hi[k]);
            }
            hi[7] = V::select(m, V::load(&grp.tmax), neg).max(hi[7]);
        }
        let r: [(f32, f32); 8] = std::array::from_fn(|k| lane_min_max(lo[k.min(6)], hi[k]));
        Hull {
            o_lo: [r[0].0, r[1].0, r[2].0],
            o_hi: [r[0].1, r[1].1, r[2].1],
            inv_lo: [r[3].0, r[4].0, r[5].0],
            inv_hi: [r[3].1, r[4].1, r[5].1],
            tmin_lo: r[6].0,
            tmax_hi: r[7].1,
        }
    }

    /// Bit `c` set for each child of `node` that no ray of the hull can enter before `tfar`.
    #[inline(always)]
    pub(crate) fn culled<V: Lanes8>(&self, node: &Node8, tfar: f32) -> u32 {
        let mut near = V::splat(self.tmin_lo);
        let mut far = V::splat(tfar);
        for a in 0..3 {
            let (o_lo, o_hi) = (V::splat(self.o_lo[a]), V::splat(self.o_hi[a]));
            let (i_lo, i_hi) = (V::splat(self.inv_lo[a]), V::splat(self.inv_hi[a]));
            let b_lo = V::load(&node.bounds[2 * a]);
            let b_hi = V::load(&node.bounds[2 * a + 1]);
            let d = [b_lo - o_hi, b_lo - o_lo, b_hi - o_hi, b_hi - o_lo];
            let mut lo = V::splat(f32::INFINITY);
            let mut hi = V::splat(f32::NEG_INFINITY);
            for x in d {
                for i in [i_lo, i_hi] {
                    let t = x * i;
                    lo = t.min(lo);
                    hi = t.max(hi);
                }
            }
            near = lo.max(near);
            far = hi.min(far);
        }
        V::bits(near.gt(far * V::splat(FAR_PAD)))
    }
}

/// The children of `node` entered by the rays in `mask` (before `far(g)`), as
/// `(entry distance of one such ray, child, rays)`, in slot order; returns how many.
#[inline(always)]
pub(crate) fn enter_children<V: Lanes8, const ORDER: bool>(
    pk: &RayPacket,
    node: &Node8,
    mask: Mask,
    culled: u32,
    far: impl Fn(&RayGroup) -> V,
    out: &mut [(f32, u32, Mask); WIDTH],
) -> usize {
    let mut n = 0;
    for c in 0..WIDTH {
        if node.child[c] == EMPTY {
            break;
        }
        if culled >> c & 1 == 1 {
            continue;
        }
        let b = |s: usize| V::splat(node.bounds[s].0[c]);
        let bounds = [b(0), b(1), b(2), b(3), b(4), b(5)];
        let mut cm: Mask = 0;
        let inf = V::splat(f32::INFINITY);
        let mut keys = inf;
        for (g, gb) in groups(mask) {
            let grp = &pk.groups[g];
            let mut tn = V::splat(f32::NEG_INFINITY);
            let mut tf = far(grp);
            for a in 0..3 {
                let o = V::load(&grp.o[a]);
                let inv = V::load(&grp.inv[a]);
                let t0 = (bounds[2 * a] - o) * inv;
                let t1 = (bounds[2 * a + 1] - o) * inv;
                tn = t0.min(t1).max(tn);
                tf = t0.max(t1).min(tf);
            }
            tn = tn.max(V::load(&grp.tmin));
            let enters = tn.le(tf * V::splat(FAR_PAD)) & V::mask_from_bits(gb);
            if ORDER {
                // The nearest entry of any ray: no branch on which group hit first.
                keys = V::select(enters, tn, inf).min(keys);
            }
            cm |= Mask::from(V::bits(enters)) << (LANES * g);
        }
        if cm != 0 {
            let key = if ORDER {
                lane_min_max(keys, keys).0
            } else {
                0.0
            };
            out[n] = (key, node.child[c], cm);
            n += 1;
        }
    }
    n
}

/// The largest current best `t` of the rays in `mask` (an upper bound: whole groups count).
#[inline(always)]
pub(crate) fn max_best_t<V: Lanes8>(pk: &RayPacket, mask: Mask) -> f32 {
    let mut m = V::splat(f32::NEG_INFINITY);
    for (g, _) in groups(mask) {
        m = V::load(&pk.groups[g].t).max(m);
    }
    lane_min_max(m, m).1
}
