//! The exact SAH of a small range: along each axis, sort the primitives by centroid and try
//! every split between neighbours (what binning approximates for large ranges). Below a few
//! dozen primitives this is cheaper than filling and sweeping bins, and it finds the best
//! split rather than the best binned one.

use crate::binning::{Aabb, BuildPrim, RangeBounds, TRAVERSAL_COST};

/// Ranges of at most this many primitives are swept exactly.
pub(crate) const SWEEP_MAX: usize = 16;

/// The best split of `prims` (at most [`SWEEP_MAX`] of them, with bounds `rb`):
/// `(axis, primitives left, SAH cost)`, or `None` where all centroids coincide. The left side
/// is the first primitives in stable centroid order along the axis, ties kept in slice order.
pub(crate) fn find(prims: &[BuildPrim], rb: &RangeBounds) -> Option<(usize, usize, f32)> {
    let n = prims.len();
    debug_assert!(n <= SWEEP_MAX);
    if n < 2 {
        return None;
    }
    let parent_area = rb.bounds.half_area().max(f32::MIN_POSITIVE);
    let extent = rb.centroids.hi - rb.centroids.lo;
    let mut best: Option<(usize, usize, f32)> = None;
    let mut centroids = [glam::Vec3A::ZERO; SWEEP_MAX];
    for (c, p) in centroids.iter_mut().zip(prims) {
        *c = p.centroid2();
    }
    for axis in 0..3 {
        if extent[axis] <= 0.0 {
            continue;
        }
        // Insertion sort of indices by centroid: stable, so ties stay in slice order.
        let mut order = [0u8; SWEEP_MAX];
        for i in 0..n {
            let key = centroids[i][axis];
            let mut k = i;
            while k > 0 && centroids[order[k - 1] as usize][axis] > key {
                order[k] = order[k - 1];
                k -= 1;
            }
            order[k] = i as u8;
        }
        let boxed = |k: usize| {
            let p = &prims[order[k] as usize];
            (p.lo(), p.hi())
        };
        let mut right_cost = [0f32; SWEEP_MAX];
        let mut acc = Aabb::EMPTY;
        for k in (1..n).rev() {
            let (lo, hi) = boxed(k);
            acc.grow(lo, hi);
            right_cost[k] = acc.half_area() * (n - k) as f32;
        }
        let mut acc = Aabb::EMPTY;
        for (k, right) in right_cost.iter().enumerate().take(n).skip(1) {
            let (lo, hi) = boxed(k - 1);
            acc.grow(lo, hi);
            let cost = TRAVERSAL_COST + (acc.half_area() * k as f32 + right) / parent_area;
            if best.is_none_or(|b| cost < b.2) {
                best = Some((axis, k, cost));
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prim(id: u32, x: f32) -> BuildPrim {
        BuildPrim::new(id, [x, 0.0, 0.0], [x + 1.0, 1.0, 1.0])
    }

    /// Two clusters far apart along x, given shuffled: the best split separates them
    /// (3 left, 2 right), whatever the input order.
    #[test]
    fn separates_clusters() {
        let prims = [
            prim(0, 10.0),
            prim(1, 0.0),
            prim(2, 10.5),
            prim(3, 0.5),
            prim(4, 0.2),
        ];
        let rb = RangeBounds::of(&prims);
        let (axis, left, cost) = find(&prims, &rb).expect("a split");
        assert_eq!((axis, left), (0, 3));
        // Both sides are far smaller than the parent, so the split beats a leaf of 5.
        assert!(cost < 5.0, "{cost}");
    }

    /// The prefix and suffix sweeps give the cost of every split: against unions computed from
    /// scratch for each of them (12 scattered boxes), the best cost and split agree.
    #[test]
    fn sweep_equals_every_split_from_scratch() {
        let mut seed = 12345u32;
        let mut next = || {
            seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (seed >> 8) as f32 / (1 << 24) as f32 * 10.0
        };
        let prims: Vec<BuildPrim> = (0..12)
            .map(|i| {
                let lo = [next(), next(), next()];
                BuildPrim::new(i, lo, [lo[0] + 1.0, lo[1] + 0.5, lo[2] + 2.0])
            })
            .collect();
        let rb = RangeBounds::of(&prims);
        let mut best = (f32::INFINITY, 0, 0);
        for axis in 0..3 {
            let mut sorted = prims.clone();
            sorted.sort_by(|a, b| a.centroid2()[axis].total_cmp(&b.centroid2()[axis]));
            for k in 1..sorted.len() {
                let (l, r) = (RangeBounds::of(&sorted[..k]), RangeBounds::of(&sorted[k..]));
                let cost = TRAVERSAL_COST
                    + (l.bounds.half_area() * k as f32 + r.bounds.half_area() * (12 - k) as f32)
                        / rb.bounds.half_area();
                if cost < best.0 {
                    best = (cost, axis, k);
                }
            }
        }
        let (axis, left, cost) = find(&prims, &rb).expect("a split");
        assert_eq!((axis, left), (best.1, best.2));
        assert!(
            (cost - best.0).abs() < 1e-5 * best.0,
            "{cost} vs {}",
            best.0
        );
    }

    /// Coincident centroids cannot be split.
    #[test]
    fn coincident_centroids_have_no_split() {
        let prims = [prim(0, 1.0), prim(1, 1.0), prim(2, 1.0)];
        assert!(find(&prims, &RangeBounds::of(&prims)).is_none());
    }
}
