//! The BVH8 builder: binary SAH splits (binned for large ranges, exact for small ones)
//! collapsed straight into 8-wide nodes.
//!
//! A node starts with its whole range as one candidate; the candidate with the largest surface
//! area is split (by SAH) until there are eight or none can be split, as Embree's wide builders
//! do. Each candidate is binned once, when it is made, which also decides whether it is a leaf.
//! Large nodes build their children in parallel (rayon) into separate node arrays that are then
//! appended in child order, so the tree — node order included — is the same for any thread count.

use crate::binning::{
    find_split, partition_median, partition_sah, Aabb, BuildPrim, RangeBounds, SahSplit,
    TRAVERSAL_COST,
};
use crate::bvh::{leaf_ref, relocate, Node8, EMPTY, MAX_DEPTH, MAX_LEAF, WIDTH};
use rayon::prelude::*;

/// Beyond this depth (in binary splits) the builder only splits at the median, which halves
/// the range each time and so bounds the tree depth by `MEDIAN_DEPTH + log2(n)`.
const MEDIAN_DEPTH: usize = 40;

/// Nodes over at least this many primitives build their children in parallel.
const PARALLEL_NODE: usize = 1 << 12;

/// How a candidate range will be split, decided when it is binned.
#[derive(Clone, Copy, Debug)]
enum Plan {
    /// Keep it as one leaf.
    Leaf,
    /// The SAH split found for it.
    Sah(SahSplit),
    /// Split at the median (degenerate centroids, or too deep).
    Median,
}

/// A range of primitives on its way to becoming a child.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    start: usize,
    end: usize,
    rb: RangeBounds,
    depth: usize,
    plan: Plan,
}

impl Candidate {
    /// Bins the range and decides its plan.
    fn new(prims: &[BuildPrim], start: usize, rb: RangeBounds, depth: usize) -> Candidate {
        let n = prims.len();
        // A split costs more than TRAVERSAL_COST, so a range of no more primitives than that is
        // a leaf whatever its geometry: no need to look for a split.
        let plan = if n <= 1 || (n <= MAX_LEAF && n as f32 <= TRAVERSAL_COST) {
            Plan::Leaf
        } else if depth >= MEDIAN_DEPTH {
            if n <= MAX_LEAF {
                Plan::Leaf
            } else {
                Plan::Median
            }
        } else {
            match find_split(prims, &rb) {
                // Leaf cost n (one test per primitive) against the split's SAH cost.
                Some(s) if n > MAX_LEAF || s.cost < n as f32 => Plan::Sah(s),
                _ if n <= MAX_LEAF => Plan::Leaf,
                _ => Plan::Median,
            }
        };
        Candidate {
            start,
            end: start + n,
            rb,
            depth,
            plan,
        }
    }

    fn len(&self) -> usize {
        self.end - self.start
    }
}

/// The BVH of `prims` (reordered in place into leaf order): nodes in depth-first order, root
/// first. Empty for no primitives; a lone leaf gets a root node of its own.
pub(crate) fn build(prims: &mut [BuildPrim]) -> Vec<Node8> {
    if prims.is_empty() {
        return Vec::new();
    }
    let rb = root_bounds(prims);
    let root = Candidate::new(prims, 0, rb, 0);
    let mut nodes = Vec::with_capacity(prims.len() / 4 + 1);
    if matches!(root.plan, Plan::Leaf) {
        let mut node = Node8::default();
        set_child(&mut node, 0, leaf_ref(0, prims.len()), &rb.bounds);
        nodes.push(node);
    } else {
        build_node(prims, 0, root, &mut nodes);
    }
    nodes
}

/// The bounds of all primitives (in parallel: exact min/max, so order does not matter).
fn root_bounds(prims: &[BuildPrim]) -> RangeBounds {
    prims.par_chunks(1 << 14).map(RangeBounds::of).reduce(
        || RangeBounds::EMPTY,
        |a, b| RangeBounds {
            bounds: a.bounds.union(&b.bounds),
            centroids: a.centroids.union(&b.centroids),
        },
    )
}

fn set_child(node: &mut Node8, i: usize, r: u32, b: &Aabb) {
    node.set(i, r, b.lo.to_array(), b.hi.to_array());
}

/// Splits candidates (largest area first) until there are `WIDTH` of them or none splits.
/// `prims` is the node's range; candidate ranges are relative to it.
fn expand(prims: &mut [BuildPrim], root: Candidate) -> Vec<Candidate> {
    let mut cands = vec![root];
    while cands.len() < WIDTH {
        let pick = cands
            .iter()
            .enumerate()
            .filter(|(_, c)| !matches!(c.plan, Plan::Leaf))
            .max_by(|(ia, a), (ib, b)| {
                // Largest area; of equal ones the first, for a deterministic choice.
                a.rb.bounds
                    .half_area()
                    .total_cmp(&b.rb.bounds.half_area())
                    .then(ib.cmp(ia))
            })
            .map(|(i, _)| i);
        let Some(i) = pick else { break };
        let c = cands.swap_remove(i);
        let range = &mut prims[c.start..c.end];
        let (mid, l, r) = match c.plan {
            Plan::Sah(s) => partition_sah(range, &s),
            _ => partition_median(range, &c.rb),
        };
        debug_assert!(
            mid > 0 && mid < c.len(),
            "a split must leave both sides non-empty"
        );
        assert!(
            c.depth < MAX_DEPTH,
            "BVH depth bound exceeded: a builder bug"
        );
        let (lp, rp) = range.split_at(mid);
        let left = Candidate::new(lp, c.start, l, c.depth + 1);
        let right = Candidate::new(rp, c.start + mid, r, c.depth + 1);
        cands.push(left);
        cands.push(right);
    }
    // Children in memory order: neighbours in the tree are neighbours in the leaf array.
    cands.sort_by_key(|c| c.start);
    cands
}

/// Builds the node for `root` (a splittable range at `prims`, global offset `base`) and its
/// subtree, appending them to `out` in depth-first order.
fn build_node(prims: &mut [BuildPrim], base: usize, root: Candidate, out: &mut Vec<Node8>) {
    let parallel = root.len() >= PARALLEL_NODE;
    let cands = expand(prims, root);
    let me = out.len();
    out.push(Node8::default());
    // Candidate ranges are relative to `prims`; re-base them to their own slices.
    let slices = disjoint_slices(prims, &cands);
    if parallel {
        let subtrees: Vec<Option<Vec<Node8>>> = slices
            .into_par_iter()
            .zip(cands.par_iter())
            .map(|(slice, c)| {
                (!matches!(c.plan, Plan::Leaf)).then(|| {
                    let mut sub = Vec::new();
                    build_node(slice, base + c.start, rebased(c), &mut sub);
                    sub
                })
            })
            .collect();
        for (i, (c, sub)) in cands.iter().zip(subtrees).enumerate() {
            let r = match sub {
                None => leaf_ref(base + c.start, c.len()),
                Some(mut sub) => {
                    let offset = out.len() as u32;
                    sub.iter_mut().for_each(|n| relocate(n, offset));
                    out.append(&mut sub);
                    offset
                }
            };
            set_child(&mut out[me], i, r, &c.rb.bounds);
        }
    } else {
        for (i, (slice, c)) in slices.into_iter().zip(cands.iter()).enumerate() {
            let r = if matches!(c.plan, Plan::Leaf) {
                leaf_ref(base + c.start, c.len())
            } else {
                let at = out.len() as u32;
                build_node(slice, base + c.start, rebased(c), out);
                at
            };
            set_child(&mut out[me], i, r, &c.rb.bounds);
        }
    }
    debug_assert!(out[me].child[..cands.len()].iter().all(|&c| c != EMPTY));
}

/// The candidate with its range moved to start at 0 (for its own slice).
fn rebased(c: &Candidate) -> Candidate {
    Candidate {
        start: 0,
        end: c.len(),
        ..*c
    }
}

/// Mutable slices for `cands`, which are sorted, disjoint and cover `prims`.
fn disjoint_slices<'a>(
    mut prims: &'a mut [BuildPrim],
    cands: &[Candidate],
) -> Vec<&'a mut [BuildPrim]> {
    let mut out = Vec::with_capacity(cands.len());
    for c in cands {
        let (head, tail) = std::mem::take(&mut prims).split_at_mut(c.len());
        out.push(head);
        prims = tail;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bvh::{is_leaf, leaf_range};

    fn grid(n: usize) -> Vec<BuildPrim> {
        (0..n)
            .map(|i| {
                let x = (i % 37) as f32 * 1.5;
                let y = (i / 37) as f32 * 0.7;
                BuildPrim::new(i as u32, [x, y, 0.0], [x + 1.0, y + 0.5, 0.25])
            })
            .collect()
    }

    /// Every primitive ends up in exactly one leaf, and every box contains its children.
    #[test]
    fn leaves_cover_every_primitive_once() {
        let mut prims = grid(5000);
        let nodes = build(&mut prims);
        let mut seen = vec![0u32; prims.len()];
        for node in &nodes {
            for (i, &c) in node.child.iter().enumerate() {
                if c == EMPTY || !is_leaf(c) {
                    continue;
                }
                for k in leaf_range(c) {
                    seen[k] += 1;
                    let p = &prims[k];
                    assert!(p.lo.x >= node.bounds[0].0[i] && p.hi.x <= node.bounds[1].0[i]);
                    assert!(p.lo.y >= node.bounds[2].0[i] && p.hi.y <= node.bounds[3].0[i]);
                }
            }
        }
        assert!(seen.iter().all(|&s| s == 1));
    }

    /// The tree does not depend on the thread count: 1 and 2 rayon threads give equal nodes.
    #[test]
    fn build_is_deterministic() {
        let run = |threads| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a thread pool");
            let mut prims = grid(20_000);
            let nodes = pool.install(|| build(&mut prims));
            (nodes, prims)
        };
        assert!(run(1) == run(2));
    }

    /// Identical primitives (all centroids in one point) still split, into bounded leaves.
    #[test]
    fn degenerate_centroids_split_at_the_median() {
        let mut prims: Vec<_> = (0..1000)
            .map(|i| BuildPrim::new(i, [0.0; 3], [1.0; 3]))
            .collect();
        let nodes = build(&mut prims);
        for node in &nodes {
            for &c in node.child.iter().filter(|&&c| c != EMPTY && is_leaf(c)) {
                assert!(leaf_range(c).len() <= MAX_LEAF);
            }
        }
    }
}
