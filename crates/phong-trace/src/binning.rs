//! Binned SAH (Wald 2007, "On fast construction of SAH-based bounding volume hierarchies"):
//! primitives are sorted into bins by centroid along each axis, and the split between bins with
//! the lowest surface-area cost wins. Also the in-place partition that applies a split.
//!
//! Everything here is exact and order-independent: bins merge by min/max and integer counts, so
//! binning a range in parallel chunks gives the same split as binning it in one go.

use glam::{Vec3A, Vec4};
use rayon::prelude::*;

/// Bins per axis for large ranges.
pub(crate) const BINS: usize = 32;

/// Ranges at least this long are binned in parallel chunks.
const PARALLEL_BINNING: usize = 1 << 16;

/// The chunk size of parallel binning.
const BINNING_CHUNK: usize = 1 << 14;

/// The cost of one node visit relative to one primitive test (the SAH's traversal constant).
pub(crate) const TRAVERSAL_COST: f32 = 3.0;

/// A box. Empty boxes have `lo = +∞`, `hi = −∞`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    /// Lower corner.
    pub lo: Vec3A,
    /// Upper corner.
    pub hi: Vec3A,
}

impl Aabb {
    /// The empty box.
    pub const EMPTY: Aabb = Aabb {
        lo: Vec3A::INFINITY,
        hi: Vec3A::NEG_INFINITY,
    };

    /// Grows to contain `(lo, hi)`.
    #[inline(always)]
    pub fn grow(&mut self, lo: Vec3A, hi: Vec3A) {
        self.lo = self.lo.min(lo);
        self.hi = self.hi.max(hi);
    }

    /// Grows to contain the point `p`.
    #[inline(always)]
    pub fn grow_point(&mut self, p: Vec3A) {
        self.grow(p, p);
    }

    /// The union.
    #[inline(always)]
    pub fn union(&self, o: &Aabb) -> Aabb {
        Aabb {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// Half the surface area (the SAH only compares ratios); 0 for an empty box.
    #[inline]
    pub fn half_area(&self) -> f32 {
        let e = (self.hi - self.lo).max(Vec3A::ZERO);
        e.x * e.y + e.y * e.z + e.z * e.x
    }
}

/// A primitive during the build: its box, with its id in the `w` lane of `lo`. 32 bytes, so
/// partitioning moves two aligned 16-byte loads.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub(crate) struct BuildPrim {
    /// Lower corner; `w` holds the primitive id's bits.
    pub lo: Vec4,
    /// Upper corner; `w` unused.
    pub hi: Vec4,
}

impl BuildPrim {
    /// A primitive with id `id` and box `(lo, hi)`.
    pub fn new(id: u32, lo: [f32; 3], hi: [f32; 3]) -> Self {
        BuildPrim {
            lo: Vec4::new(lo[0], lo[1], lo[2], f32::from_bits(id)),
            hi: Vec4::new(hi[0], hi[1], hi[2], 0.0),
        }
    }
    /// The id.
    #[inline(always)]
    pub fn id(&self) -> u32 {
        self.lo.w.to_bits()
    }
    /// Lower corner.
    #[inline(always)]
    pub fn lo(&self) -> Vec3A {
        Vec3A::from_vec4(self.lo)
    }
    /// Upper corner.
    #[inline(always)]
    pub fn hi(&self) -> Vec3A {
        Vec3A::from_vec4(self.hi)
    }
    /// Twice the centroid (`lo + hi`: the halving changes no comparison).
    #[inline(always)]
    pub fn centroid2(&self) -> Vec3A {
        self.lo() + self.hi()
    }
}

/// The bounds of a range of primitives and of their (doubled) centroids.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RangeBounds {
    /// The union of the primitive boxes.
    pub bounds: Aabb,
    /// The box of the doubled centroids.
    pub centroids: Aabb,
}

impl RangeBounds {
    /// Nothing yet.
    pub const EMPTY: RangeBounds = RangeBounds {
        bounds: Aabb::EMPTY,
        centroids: Aabb::EMPTY,
    };

    /// Adds one primitive.
    #[inline(always)]
    pub fn add(&mut self, p: &BuildPrim) {
        self.bounds.grow(p.lo(), p.hi());
        self.centroids.grow_point(p.centroid2());
    }

    /// The bounds of `prims`.
    pub fn of(prims: &[BuildPrim]) -> RangeBounds {
        let mut r = RangeBounds::EMPTY;
        prims.iter().for_each(|p| r.add(p));
        r
    }
}

/// Scales the bin mapping a little under the bin count (the largest centroid stays inside).
const BIN_SCALE_SHRINK: f32 = 1.0 - 1e-6;

/// Maps doubled centroids to bins: `bin = ⌊(c − origin) · scale⌋`, clamped.
#[derive(Clone, Copy, Debug)]
struct BinMap {
    origin: Vec3A,
    scale: Vec3A,
    count: usize,
}

impl BinMap {
    fn new(centroids: &Aabb, count: usize) -> BinMap {
        let extent = centroids.hi - centroids.lo;
        // Just under `count`, so the largest centroid lands in the last bin, not past it.
        let scale = Vec3A::select(
            extent.cmpgt(Vec3A::ZERO),
            Vec3A::splat(count as f32 * BIN_SCALE_SHRINK) / extent,
            Vec3A::ZERO,
        );
        BinMap {
            origin: centroids.lo,
            scale,
            count,
        }
    }

    /// The bin of each coordinate: `⌊x⌋` of `x = (c − origin)·scale` clamped to
    /// `[0, count − 1]` (as a float first, so the conversion needs no range checks).
    #[inline(always)]
    fn bins(&self, c: Vec3A) -> [usize; 3] {
        let last = Vec3A::splat((self.count - 1) as f32);
        let x = ((c - self.origin) * self.scale).max(Vec3A::ZERO).min(last);
        // SAFETY: every lane is finite and in [0, count − 1] (NaN is impossible: the
        // coordinates are finite and `max` with 0 would turn a NaN into 0 anyway).
        [x.x, x.y, x.z].map(|v| unsafe { v.to_int_unchecked::<u32>() } as usize)
    }

    #[inline(always)]
    fn bin(&self, c: Vec3A, axis: usize) -> usize {
        let x = ((c[axis] - self.origin[axis]) * self.scale[axis])
            .max(0.0)
            .min((self.count - 1) as f32);
        // SAFETY: as in `bins`.
        unsafe { x.to_int_unchecked::<u32>() as usize }
    }
}

/// Per axis and bin: the box of the primitives and their count.
#[derive(Clone, Copy, Debug)]
struct Bins<const N: usize> {
    boxes: [[Aabb; N]; 3],
    counts: [[u32; N]; 3],
}

impl<const N: usize> Bins<N> {
    fn new() -> Self {
        Bins {
            boxes: [[Aabb::EMPTY; N]; 3],
            counts: [[0; N]; 3],
        }
    }

    fn fill(&mut self, map: &BinMap, prims: &[BuildPrim]) {
        for p in prims {
            let (lo, hi) = (p.lo(), p.hi());
            let idx = map.bins(lo + hi);
            for (axis, &i) in idx.iter().enumerate() {
                self.boxes[axis][i].grow(lo, hi);
                self.counts[axis][i] += 1;
            }
        }
    }

    fn merge(mut self, o: Self) -> Self {
        for axis in 0..3 {
            for i in 0..N {
                self.boxes[axis][i] = self.boxes[axis][i].union(&o.boxes[axis][i]);
                self.counts[axis][i] += o.counts[axis][i];
            }
        }
        self
    }
}

/// Where a split puts the primitives of a range.
#[derive(Clone, Copy, Debug)]
enum Rule {
    /// Centroids in bins `0..=bin` of `axis` go left.
    Binned {
        axis: usize,
        bin: usize,
        map: BinMap,
    },
    /// The `left` smallest centroids along `axis` go left (exact SAH of small ranges).
    Sorted { axis: usize, left: usize },
}

/// The best SAH split of a range.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SahSplit {
    rule: Rule,
    /// `TRAVERSAL_COST + (A_L·n_L + A_R·n_R) / A`, in units of one primitive test.
    pub cost: f32,
}

/// The cheapest split of `prims` (with bounds `rb`), or `None` where all centroids coincide
/// (or fall into one bin). Ranges up to [`crate::sweep::SWEEP_MAX`] are swept exactly; larger
/// ones are binned, with more bins for larger ranges (8, 16 or 32).
pub(crate) fn find_split(prims: &[BuildPrim], rb: &RangeBounds) -> Option<SahSplit> {
    if prims.len() <= crate::sweep::SWEEP_MAX {
        let (axis, left, cost) = crate::sweep::find(prims, rb)?;
        return Some(SahSplit {
            rule: Rule::Sorted { axis, left },
            cost,
        });
    }
    match prims.len() {
        n if n <= SMALL_RANGE => find_binned::<{ BINS / 4 }>(prims, rb),
        n if n <= LARGE_RANGE => find_binned::<{ BINS / 2 }>(prims, rb),
        _ => find_binned::<BINS>(prims, rb),
    }
}

/// Ranges above this many primitives get [`BINS`] bins, smaller ones half as many.
const LARGE_RANGE: usize = 1024;

/// Ranges of at most this many primitives get a quarter of [`BINS`].
const SMALL_RANGE: usize = 128;

fn find_binned<const N: usize>(prims: &[BuildPrim], rb: &RangeBounds) -> Option<SahSplit> {
    let map = BinMap::new(&rb.centroids, N);
    let bins = if prims.len() >= PARALLEL_BINNING {
        prims
            .par_chunks(BINNING_CHUNK)
            .map(|c| {
                let mut b = Bins::<N>::new();
                b.fill(&map, c);
                b
            })
            .reduce(Bins::new, Bins::merge)
    } else {
        let mut b = Bins::<N>::new();
        b.fill(&map, prims);
        b
    };
    let parent_area = rb.bounds.half_area().max(f32::MIN_POSITIVE);
    let mut best: Option<SahSplit> = None;
    for axis in 0..3 {
        if map.scale[axis] == 0.0 {
            continue;
        }
        // Sweep from the right: the cost of everything right of each boundary.
        let mut right_cost = [0f32; N];
        let mut acc = Aabb::EMPTY;
        let mut count = 0u32;
        for i in (1..N).rev() {
            acc = acc.union(&bins.boxes[axis][i]);
            count += bins.counts[axis][i];
            right_cost[i] = if count > 0 {
                acc.half_area() * count as f32
            } else {
                f32::NAN
            };
        }
        let mut acc = Aabb::EMPTY;
        let mut count = 0u32;
        for i in 0..N - 1 {
            acc = acc.union(&bins.boxes[axis][i]);
            count += bins.counts[axis][i];
            let right = right_cost[i + 1];
            if count == 0 || right.is_nan() {
                continue;
            }
            let cost = TRAVERSAL_COST + (acc.half_area() * count as f32 + right) / parent_area;
            if best.is_none_or(|b| cost < b.cost) {
                best = Some(SahSplit {
                    rule: Rule::Binned { axis, bin: i, map },
                    cost,
                });
            }
        }
    }
    best
}

/// Reorders `prims` so those with `left(p)` come first; returns their count and the bounds of
/// both sides. Deterministic: the result depends only on the input order.
pub(crate) fn partition(
    prims: &mut [BuildPrim],
    left: impl Fn(&BuildPrim) -> bool,
) -> (usize, RangeBounds, RangeBounds) {
    let (mut l, mut r) = (RangeBounds::EMPTY, RangeBounds::EMPTY);
    let (mut i, mut j) = (0, prims.len());
    while i < j {
        if left(&prims[i]) {
            l.add(&prims[i]);
            i += 1;
        } else {
            j -= 1;
            prims.swap(i, j);
            r.add(&prims[j]);
        }
    }
    (i, l, r)
}

/// Applies an SAH split.
pub(crate) fn partition_sah(
    prims: &mut [BuildPrim],
    split: &SahSplit,
) -> (usize, RangeBounds, RangeBounds) {
    match split.rule {
        Rule::Binned { axis, bin, map } => {
            partition(prims, |p| map.bin(p.centroid2(), axis) <= bin)
        }
        Rule::Sorted { axis, left } => {
            // A stable sort, so equal centroids keep the order the sweep assumed.
            prims.sort_by(|a, b| a.centroid2()[axis].total_cmp(&b.centroid2()[axis]));
            let (l, r) = prims.split_at(left);
            (left, RangeBounds::of(l), RangeBounds::of(r))
        }
    }
}

/// Splits at the median centroid of the widest centroid axis (the fallback for degenerate
/// bins and for very deep ranges): halves the range whatever the distribution.
pub(crate) fn partition_median(
    prims: &mut [BuildPrim],
    rb: &RangeBounds,
) -> (usize, RangeBounds, RangeBounds) {
    let extent = rb.centroids.hi - rb.centroids.lo;
    let axis = if extent.x >= extent.y && extent.x >= extent.z {
        0
    } else if extent.y >= extent.z {
        1
    } else {
        2
    };
    let mid = prims.len() / 2;
    prims.select_nth_unstable_by(mid, |a, b| {
        a.centroid2()[axis].total_cmp(&b.centroid2()[axis])
    });
    (
        mid,
        RangeBounds::of(&prims[..mid]),
        RangeBounds::of(&prims[mid..]),
    )
}
