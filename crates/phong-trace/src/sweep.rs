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
    for axis in 0..3 {
        if extent[axis] <= 0.0 {
            continue;
        }
        // Insertion sort of indices by centroid: stable, so ties stay in slice order.
        let mut order = [0u8; SWEEP_MAX];
        for i in 0..n {
            let key = prims[i].centroid2()[axis];
            let mut k = i;
            while k > 0 && prims[order[k - 1] as usize].centroid2()[axis] > key {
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

    /// Coincident centroids cannot be split.
    #[test]
    fn coincident_centroids_have_no_split() {
        let prims = [prim(0, 1.0), prim(1, 1.0), prim(2, 1.0)];
        assert!(find(&prims, &RangeBounds::of(&prims)).is_none());
    }
}
