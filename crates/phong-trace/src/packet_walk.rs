//! Packet traversal: up to 64 rays walk the BVH8 together, each stack entry carrying the
//! 64-bit mask of the rays that entered it (masked packet traversal, after Wald et al. 2001,
//! with one bit per ray instead of one flag per packet).
//!
//! A node costs one interval test for the packet and one box test per (child, group with live
//! rays); a leaf one primitive test per (primitive, live group), or, for a group with fewer live
//! rays than the leaf has triangles, one 8-wide block test per ray. The primitive tests are
//! [`crate::primitives`]' routines on eight lanes, so each ray gets exactly the `(t, id, u, v)`
//! the single-ray traversal computes (the winner is the least `(t, id)`, independent of the
//! visiting order; box tests only cull).

use crate::accel::Accel;
use crate::bvh::{block_of, is_block, is_leaf, leaf_range, Stack, WIDTH};
use crate::lanes::{Lanes8, F8, U8, V3};
use crate::leaf::SplatRay;
use crate::packet::{bits_of, groups, lanes, Lanes, Mask, RayGroup, RayPacket, LANES};
use crate::packet_nodes::{enter_children, max_best_t, Hull};
use crate::primitives::{plane, sphere, triangle, LeafPrim};
use crate::ray::{Ray, NO_HIT};

/// A ray in every lane, for a block test.
#[inline(always)]
fn splat_ray<V: Lanes8>(r: &Ray) -> SplatRay<V> {
    SplatRay::new(r.origin.to_array(), r.dir.to_array(), r.tmin, r.tmax)
}

/// The `(mask, t, u, v)` of a leaf primitive for one group (before the interval test).
#[inline(always)]
fn prim_lanes<V: Lanes8>(accel: &Accel, p: &LeafPrim, l: &Lanes<V>) -> (V::Mask, V, V, V) {
    let zero = V::splat(0.0);
    if p.id < accel.tri_count {
        let (v0, v1, v2) = (V3::splat(p.v0), V3::splat(p.v1), V3::splat(p.v2));
        triangle(&l.o, &l.d, &v0, &v1, &v2)
    } else {
        let (real, t) = sphere(&l.o, &l.d, &V3::splat(p.v0), V::splat(p.v1[0]), l.tmin);
        (real, t, zero, zero)
    }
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
            update(
                &mut pk.groups[g],
                &l,
                m,
                t,
                V::splat(0.0),
                V::splat(0.0),
                pl.id,
            );
        }
    }
    if accel.nodes.is_empty() || active == 0 {
        return;
    }
    let hull = Hull::of::<V>(pk, active);
    let mut stack = Stack::<(u32, Mask)>::new();
    stack.push((0, active));
    while let Some((r, mask)) = stack.pop() {
        if is_leaf(r) && is_block(r) {
            let (b, count) = block_of(r);
            let block = &accel.blocks[b];
            for (g, gb) in groups(mask) {
                if (gb.count_ones() as usize) < count {
                    // Few rays: each meets the whole block at once.
                    for lane in bits_of(gb) {
                        let i = g * LANES + lane;
                        let ray = pk.ray(i);
                        let mut best = pk.best(i);
                        splat_ray::<V>(&ray).closest(block, &mut best);
                        pk.set_best(i, &best);
                    }
                } else {
                    let l = lanes::<V>(&pk.groups[g]);
                    for k in 0..count {
                        let (v0, v1, v2) = block.splat::<V>(k);
                        let (inside, t, u, v) = triangle(&l.o, &l.d, &v0, &v1, &v2);
                        let m = V::mask_from_bits(gb) & inside;
                        update(&mut pk.groups[g], &l, m, t, u, v, block.id.0[k]);
                    }
                }
            }
            continue;
        }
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
        let mut kids = [(0f32, 0u32, 0 as Mask); WIDTH];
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
fn occlude<V: Lanes8>(g: usize, m: V::Mask, t: V, l: &Lanes<V>, done: &mut Mask) {
    let take = m & t.gt(l.tmin) & t.lt(l.tmax);
    *done |= Mask::from(V::bits(take)) << (LANES * g);
}

/// The rays of `pk` that hit something strictly inside their interval, as bits.
#[inline(always)]
pub(crate) fn any<V: Lanes8>(accel: &Accel, pk: &RayPacket) -> Mask {
    let active = pk.active;
    let mut done: Mask = 0;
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
    let mut stack = Stack::<(u32, Mask)>::new();
    stack.push((0, active & !done));
    while let Some((r, entry)) = stack.pop() {
        let mask = entry & !done;
        if mask == 0 {
            continue;
        }
        if is_leaf(r) && is_block(r) {
            let (b, count) = block_of(r);
            let block = &accel.blocks[b];
            for (g, gb) in groups(mask) {
                if (gb.count_ones() as usize) < count {
                    for lane in bits_of(gb) {
                        let i = g * LANES + lane;
                        if splat_ray::<V>(&pk.ray(i)).any(block) {
                            done |= 1 << i;
                        }
                    }
                } else {
                    let l = lanes::<V>(&pk.groups[g]);
                    for k in 0..count {
                        let (v0, v1, v2) = block.splat::<V>(k);
                        let (inside, t, ..) = triangle(&l.o, &l.d, &v0, &v1, &v2);
                        occlude(g, V::mask_from_bits(gb) & inside, t, &l, &mut done);
                    }
                }
            }
            if done == active {
                return done;
            }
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
        let mut kids = [(0f32, 0u32, 0 as Mask); WIDTH];
        let n = enter_children::<V, false>(pk, node, mask, culled, |g| V::load(&g.tmax), &mut kids);
        for &(_, c, m) in kids[..n].iter() {
            stack.push((c, m));
        }
    }
    done
}
