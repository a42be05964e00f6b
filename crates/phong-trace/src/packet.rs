//! Packet traversal: up to 64 rays (eight groups of eight lanes) walk the BVH8 together, each
//! stack entry carrying the 64-bit mask of the rays that entered it (masked packet traversal,
//! Wald et al. 2001, with one bit per ray instead of one flag per packet).
//!
//! A node costs one box test per (child, group with live rays); a leaf one primitive test per
//! (primitive, live group). The primitive tests are [`crate::primitives`]' routines on eight
//! lanes, so each ray gets exactly the `(t, id, u, v)` the single-ray traversal computes (the
//! winner is the least `(t, id)`, independent of visiting order; box tests only cull).

use crate::accel::Accel;
use crate::bvh::{is_leaf, leaf_range, Stack, EMPTY, WIDTH};
use crate::lanes::{Lanes8, F8, U8, V3};
use crate::primitives::{plane, sphere, triangle, LeafPrim};
use crate::ray::{safe_recip, Hit, Ray, NO_HIT};
use crate::traverse::FAR_PAD;

/// Lanes per group.
pub(crate) const LANES: usize = 8;
/// Groups per packet.
pub(crate) const GROUPS: usize = 8;
/// Rays per packet.
pub(crate) const PACKET_SIZE: usize = LANES * GROUPS;

/// Eight rays in structure-of-arrays form, with their closest-hit results.
#[derive(Clone, Copy, Debug, Default)]
#[repr(C, align(32))]
pub(crate) struct RayGroup {
    o: [F8; 3],
    d: [F8; 3],
    inv: [F8; 3],
    tmin: F8,
    tmax: F8,
    t: F8,
    u: F8,
    v: F8,
    id: U8,
}

/// Up to [`PACKET_SIZE`] rays; ray `i` is lane `i % 8` of group `i / 8`.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct RayPacket {
    groups: [RayGroup; GROUPS],
    /// Bit `i` set where ray `i` is present.
    pub active: u64,
}

impl RayPacket {
    /// Sets ray `i`.
    #[inline]
    pub fn set(&mut self, i: usize, ray: &Ray) {
        let (g, l) = (i / LANES, i % LANES);
        let grp = &mut self.groups[g];
        let (o, d) = (ray.origin.to_array(), ray.dir.to_array());
        for a in 0..3 {
            grp.o[a].0[l] = o[a];
            grp.d[a].0[l] = d[a];
            grp.inv[a].0[l] = safe_recip(d[a]);
        }
        grp.tmin.0[l] = ray.tmin;
        grp.tmax.0[l] = ray.tmax;
        self.active |= 1 << i;
    }

    /// The closest hit of ray `i` after [`closest`].
    #[inline]
    pub fn hit(&self, i: usize) -> Option<Hit> {
        let (g, l) = (&self.groups[i / LANES], i % LANES);
        (g.id.0[l] != NO_HIT).then(|| Hit {
            t: g.t.0[l],
            prim: g.id.0[l],
            u: g.u.0[l],
            v: g.v.0[l],
        })
    }
}

/// The rays of group `g` that are in `mask`, as 8 bits.
#[inline(always)]
fn group_bits(mask: u64, g: usize) -> u32 {
    ((mask >> (LANES * g)) & 0xFF) as u32
}

/// The groups with rays in `mask`, with their 8 bits, in order.
#[inline(always)]
fn groups(mask: u64) -> impl Iterator<Item = (usize, u32)> {
    let mut gm = 0u32;
    for g in 0..GROUPS {
        gm |= u32::from(group_bits(mask, g) != 0) << g;
    }
    std::iter::from_fn(move || {
        (gm != 0).then(|| {
            let g = gm.trailing_zeros() as usize;
            gm &= gm - 1;
            (g, group_bits(mask, g))
        })
    })
}

/// One group loaded into lanes.
struct Lanes<V> {
    o: V3<V>,
    d: V3<V>,
    tmin: V,
    tmax: V,
}

#[inline(always)]
fn load3<V: Lanes8>(a: &[F8; 3]) -> V3<V> {
    V3 {
        x: V::load(&a[0]),
        y: V::load(&a[1]),
        z: V::load(&a[2]),
    }
}

#[inline(always)]
fn lanes<V: Lanes8>(g: &RayGroup) -> Lanes<V> {
    Lanes {
        o: load3(&g.o),
        d: load3(&g.d),
        tmin: V::load(&g.tmin),
        tmax: V::load(&g.tmax),
    }
}

/// The `(mask, t, u, v)` of a leaf primitive for one group (before the interval test).
#[inline(always)]
fn prim_lanes<V: Lanes8>(
    accel: &Accel,
    p: &LeafPrim,
    l: &Lanes<V>,
) -> (V::Mask, V, V, V) {
    let zero = V::splat(0.0);
    if p.id < accel.tri_count {
        let (v0, e1, e2) = (V3::splat(p.v0), V3::splat(p.e1), V3::splat(p.e2));
        triangle(&l.o, &l.d, &v0, &e1, &e2)
    } else {
        let (real, t) = sphere(&l.o, &l.d, &V3::splat(p.v0), V::splat(p.e1[0]), l.tmin);
        (real, t, zero, zero)
    }
}

/// Interval bounds over a packet's rays: origins, reciprocal directions and `tmin`. A child
/// box that the interval arithmetic says no ray can enter is skipped with one test for the
/// whole packet (Wald et al. 2007's interval culling). Every per-ray slab value lies inside
/// the interval computed with the same rounding (subtraction and product are monotone), so
/// this culls only boxes the per-ray test would reject too: the hits are unchanged.
struct Hull {
    o_lo: [f32; 3],
    o_hi: [f32; 3],
    inv_lo: [f32; 3],
    inv_hi: [f32; 3],
    tmin_lo: f32,
    tmax_hi: f32,
}

/// The smallest and largest of the eight lanes.
#[inline(always)]
fn lane_min_max<V: Lanes8>(lo: V, hi: V) -> (f32, f32) {
    let (mut a, mut b) = (F8::default(), F8::default());
    lo.store(&mut a);
    hi.store(&mut b);
    (
        a.0.iter().fold(f32::INFINITY, |m, &x| m.min(x)),
        b.0.iter().fold(f32::NEG_INFINITY, |m, &x| m.max(x)),
    )
}

impl Hull {
    /// The hull of the rays of `pk` in `mask`.
    #[inline(always)]
    fn of<V: Lanes8>(pk: &RayPacket, mask: u64) -> Hull {
        let inf = V::splat(f32::INFINITY);
        let neg = V::splat(f32::NEG_INFINITY);
        let mut lo = [inf; 7];
        let mut hi = [neg; 8];
        for (g, gb) in groups(mask) {
            let m = V::mask_from_bits(gb);
            let grp = &pk.groups[g];
            let vals = [
                &grp.o[0], &grp.o[1], &grp.o[2], &grp.inv[0], &grp.inv[1], &grp.inv[2], &grp.tmin,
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
    fn culled<V: Lanes8>(&self, node: &crate::bvh::Node8, tfar: f32) -> u32 {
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
fn enter_children<V: Lanes8, const ORDER: bool>(
    pk: &RayPacket,
    node: &crate::bvh::Node8,
    mask: u64,
    culled: u32,
    far: impl Fn(&RayGroup) -> V,
    out: &mut [(f32, u32, u64); WIDTH],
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
        let mut cm = 0u64;
        let mut key = f32::INFINITY;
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
            let hit = V::bits(tn.le(tf * V::splat(FAR_PAD))) & gb;
            if hit != 0 {
                if ORDER && cm == 0 {
                    let mut tmp = F8::default();
                    tn.store(&mut tmp);
                    key = tmp.0[hit.trailing_zeros() as usize];
                }
                cm |= u64::from(hit) << (LANES * g);
            }
        }
        if cm != 0 {
            out[n] = (key, node.child[c], cm);
            n += 1;
        }
    }
    n
}

/// The largest current best `t` of the rays in `mask` (an upper bound: whole groups count).
#[inline(always)]
fn max_best_t<V: Lanes8>(pk: &RayPacket, mask: u64) -> f32 {
    let mut m = V::splat(f32::NEG_INFINITY);
    for (g, _) in groups(mask) {
        m = V::load(&pk.groups[g].t).max(m);
    }
    lane_min_max(m, m).1
}

/// Closest hits of every active ray of `pk` (results read with [`RayPacket::hit`]).
#[inline(always)]
pub(crate) fn closest<V: Lanes8>(accel: &Accel, pk: &mut RayPacket) {
    for g in pk.groups.iter_mut() {
        g.t = g.tmax;
        g.id = U8([NO_HIT; LANES]);
        g.u = F8::default();
        g.v = F8::default();
    }
    let active = pk.active;
    for pl in &accel.planes {
        let (point, normal) = (V3::splat(pl.point), V3::splat(pl.normal));
        for (g, gb) in groups(active) {
            let l = lanes::<V>(&pk.groups[g]);
            let t = plane(&l.o, &l.d, &point, &normal);
            let m = V::mask_from_bits(gb);
            update(&mut pk.groups[g], &l, m, t, V::splat(0.0), V::splat(0.0), pl.id);
        }
    }
    if accel.nodes.is_empty() || active == 0 {
        return;
    }
    let hull = Hull::of::<V>(pk, active);
    let mut stack = Stack::<(u32, u64)>::new();
    stack.push((0, active));
    while let Some((r, mask)) = stack.pop() {
        if is_leaf(r) {
            for p in &accel.prims[leaf_range(r)] {
                for (g, gb) in groups(mask) {
                    let l = lanes::<V>(&pk.groups[g]);
                    let (inside, t, u, v) = prim_lanes(accel, p, &l);
                    let m = V::mask_from_bits(gb) & inside;
                    update(&mut pk.groups[g], &l, m, t, u, v, p.id);
                }
            }
            continue;
        }
        let node = &accel.nodes[r as usize];
        let culled = hull.culled::<V>(node, max_best_t::<V>(pk, mask));
        let mut kids = [(0f32, 0u32, 0u64); WIDTH];
        let n = enter_children::<V, true>(pk, node, mask, culled, |g| V::load(&g.t), &mut kids);
        // Nearest child popped first: sort by entry distance, farthest pushed first.
        let kids = &mut kids[..n];
        kids.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
        for &(_, c, m) in kids.iter() {
            stack.push((c, m));
        }
    }
}

/// Takes the candidate `(t, u, v, id)` in the lanes of `m` where it is inside the ray's
/// interval and closer than the best so far.
#[inline(always)]
fn update<V: Lanes8>(grp: &mut RayGroup, l: &Lanes<V>, m: V::Mask, t: V, u: V, v: V, id: u32) {
    let best_t = V::load(&grp.t);
    let best_id = V::load_bits(&grp.id);
    let idv = V::splat_bits(id);
    let closer = t.lt(best_t) | (t.eq(best_t) & idv.lt_bits(best_id));
    let take = m & t.gt(l.tmin) & t.lt(l.tmax) & closer;
    if V::bits(take) != 0 {
        V::select(take, t, best_t).store(&mut grp.t);
        V::select(take, u, V::load(&grp.u)).store(&mut grp.u);
        V::select(take, v, V::load(&grp.v)).store(&mut grp.v);
        V::select(take, idv, best_id).store_bits(&mut grp.id);
    }
}

/// Marks in `done` the lanes of group `g` in `m` whose `t` is inside their interval.
#[inline(always)]
fn occlude<V: Lanes8>(g: usize, m: V::Mask, t: V, l: &Lanes<V>, done: &mut u64) {
    let take = m & t.gt(l.tmin) & t.lt(l.tmax);
    *done |= u64::from(V::bits(take)) << (LANES * g);
}

/// The rays of `pk` that hit something strictly inside their interval, as bits.
#[inline(always)]
pub(crate) fn any<V: Lanes8>(accel: &Accel, pk: &RayPacket) -> u64 {
    let active = pk.active;
    let mut done = 0u64;
    for pl in &accel.planes {
        let (point, normal) = (V3::splat(pl.point), V3::splat(pl.normal));
        for (g, gb) in groups(active & !done) {
            let l = lanes::<V>(&pk.groups[g]);
            let t = plane(&l.o, &l.d, &point, &normal);
            occlude(g, V::mask_from_bits(gb), t, &l, &mut done);
        }
    }
    if accel.nodes.is_empty() || done == active {
        return done;
    }
    let hull = Hull::of::<V>(pk, active & !done);
    let mut stack = Stack::<(u32, u64)>::new();
    stack.push((0, active & !done));
    while let Some((r, entry)) = stack.pop() {
        let mask = entry & !done;
        if mask == 0 {
            continue;
        }
        if is_leaf(r) {
            for p in &accel.prims[leaf_range(r)] {
                for (g, gb) in groups(mask & !done) {
                    let l = lanes::<V>(&pk.groups[g]);
                    let (inside, t, ..) = prim_lanes(accel, p, &l);
                    occlude(g, V::mask_from_bits(gb) & inside, t, &l, &mut done);
                }
            }
            if done == active {
                return done;
            }
            continue;
        }
        let node = &accel.nodes[r as usize];
        let culled = hull.culled::<V>(node, hull.tmax_hi);
        let mut kids = [(0f32, 0u32, 0u64); WIDTH];
        let n = enter_children::<V, false>(pk, node, mask, culled, |g| V::load(&g.tmax), &mut kids);
        for &(_, c, m) in kids[..n].iter() {
            stack.push((c, m));
        }
    }
    done
}
