//! The flattened 8-wide BVH: [`Node8`] holds the boxes of its eight children in
//! structure-of-arrays form (one 256-bit load per slab), nodes are in depth-first order with
//! the root at index 0, and a child reference is a node index, a triangle block
//! ([`crate::leaf::TriBlock`]) or a range of [`crate::primitives::LeafPrim`]s (leaves with
//! spheres). Also the traversal stack.

use crate::lanes::F8;
use std::mem::MaybeUninit;

/// Children per node.
pub(crate) const WIDTH: usize = 8;

/// The most primitives one leaf holds.
pub(crate) const MAX_LEAF: usize = 8;

/// A child slot with nothing in it (its box is inverted, so no ray ever enters it).
pub(crate) const EMPTY: u32 = u32::MAX;

/// Set in a child reference that is a leaf.
const LEAF_BIT: u32 = 1 << 31;

/// Set in a leaf reference whose triangles sit in a [`crate::leaf::TriBlock`] (else the leaf is
/// a range of [`crate::primitives::LeafPrim`]s, which may hold spheres).
const BLOCK_BIT: u32 = 1 << 30;

/// Where a leaf's primitive count (minus one) sits in its reference.
const COUNT_SHIFT: u32 = 27;

/// The count field: 3 bits, so up to 8 primitives per leaf ([`MAX_LEAF`]).
const COUNT_MASK: u32 = 0x7;

/// The most primitives a BVH can index: leaf starts have 27 bits.
pub(crate) const MAX_PRIMS: usize = (1 << COUNT_SHIFT) - 1;

/// The deepest a build may go, in binary splits (the build switches to median splits well
/// before; see `build.rs`). Bounds the traversal stacks.
pub(crate) const MAX_DEPTH: usize = 72;

/// Traversal stack entries: at most `WIDTH − 1` pending siblings per level, plus slack.
pub(crate) const STACK_SIZE: usize = (WIDTH - 1) * MAX_DEPTH + WIDTH;

/// Slab indices into [`Node8::bounds`]: min x, max x, min y, max y, min z, max z.
pub(crate) const MIN_X: usize = 0;

/// One node: the boxes of its eight children (empty slots inverted) and their references.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct Node8 {
    /// `[min x, max x, min y, max y, min z, max z]`, each for the eight children.
    pub bounds: [F8; 6],
    /// Child references ([`EMPTY`], a node index, or a leaf from [`leaf_ref`]).
    pub child: [u32; WIDTH],
}

impl Default for Node8 {
    fn default() -> Self {
        let inf = F8([f32::INFINITY; WIDTH]);
        let neg = F8([f32::NEG_INFINITY; WIDTH]);
        Node8 {
            bounds: [inf, neg, inf, neg, inf, neg],
            child: [EMPTY; WIDTH],
        }
    }
}

impl Node8 {
    /// Sets slot `i` to `child` with box `(lo, hi)`.
    pub fn set(&mut self, i: usize, child: u32, lo: [f32; 3], hi: [f32; 3]) {
        for axis in 0..3 {
            self.bounds[MIN_X + 2 * axis].0[i] = lo[axis];
            self.bounds[MIN_X + 2 * axis + 1].0[i] = hi[axis];
        }
        self.child[i] = child;
    }
}

/// The reference of a leaf holding `count` (1 to 8) primitives from `first`.
#[inline]
pub(crate) fn leaf_ref(first: usize, count: usize) -> u32 {
    debug_assert!((1..=MAX_LEAF).contains(&count) && first < MAX_PRIMS);
    LEAF_BIT | ((count as u32 - 1) << COUNT_SHIFT) | first as u32
}

/// The reference of a leaf whose `count` triangles are triangle block `block`.
#[inline]
pub(crate) fn block_ref(block: usize, count: usize) -> u32 {
    leaf_ref(block, count) | BLOCK_BIT
}

/// Whether a leaf reference points to a triangle block.
#[inline(always)]
pub(crate) fn is_block(r: u32) -> bool {
    r & BLOCK_BIT != 0
}

/// The block index and triangle count of a block leaf.
#[inline(always)]
pub(crate) fn block_of(r: u32) -> (usize, usize) {
    let range = leaf_range(r);
    (range.start, range.len())
}

/// Whether a (non-empty) child reference is a leaf.
#[inline(always)]
pub(crate) fn is_leaf(r: u32) -> bool {
    r & LEAF_BIT != 0
}

/// The primitive range `first..first + count` of a leaf reference.
#[inline(always)]
pub(crate) fn leaf_range(r: u32) -> std::ops::Range<usize> {
    let first = (r & ((1 << COUNT_SHIFT) - 1)) as usize;
    // (For a block leaf this is the block index; see `block_of`.)
    let count = ((r >> COUNT_SHIFT) & COUNT_MASK) as usize + 1;
    first..first + count
}

/// Adds `offset` to every inner-node reference of `node` (when a subtree built on its own is
/// appended after others).
pub(crate) fn relocate(node: &mut Node8, offset: u32) {
    for c in node.child.iter_mut() {
        if *c != EMPTY && !is_leaf(*c) {
            *c += offset;
        }
    }
}

/// A fixed-capacity traversal stack that is not zeroed when made: one is created per ray, and
/// clearing its [`STACK_SIZE`] entries would cost more than the traversal of a typical ray.
pub(crate) struct Stack<T: Copy> {
    items: [MaybeUninit<T>; STACK_SIZE],
    len: usize,
}

impl<T: Copy> Stack<T> {
    /// An empty stack.
    #[inline(always)]
    pub fn new() -> Self {
        Stack {
            items: [const { MaybeUninit::uninit() }; STACK_SIZE],
            len: 0,
        }
    }

    /// Pushes `v`. Panics past [`STACK_SIZE`], which the depth bound of the build rules out.
    #[inline(always)]
    pub fn push(&mut self, v: T) {
        self.items[self.len] = MaybeUninit::new(v);
        self.len += 1;
    }

    /// Pops the top entry.
    #[inline(always)]
    pub fn pop(&mut self) -> Option<T> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        // SAFETY: entries below `len` were written by `push`.
        Some(unsafe { self.items[self.len].assume_init() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A leaf reference round-trips its range, and is told apart from node indices.
    #[test]
    fn leaf_reference_round_trip() {
        let r = leaf_ref(123_456, 5);
        assert!(is_leaf(r));
        assert_eq!(leaf_range(r), 123_456..123_461);
        assert!(!is_leaf(42));
        assert_eq!(leaf_range(leaf_ref(MAX_PRIMS - 1, 8)).len(), 8);
        let b = block_ref(77, 3);
        assert!(is_leaf(b) && is_block(b) && !is_block(r));
        assert_eq!(block_of(b), (77, 3));
    }

    /// Relocation moves node references and leaves leaves and empty slots alone.
    #[test]
    fn relocation_skips_leaves() {
        let mut n = Node8::default();
        n.set(0, 3, [0.0; 3], [1.0; 3]);
        n.set(1, leaf_ref(7, 2), [0.0; 3], [1.0; 3]);
        relocate(&mut n, 10);
        assert_eq!(n.child[0], 13);
        assert_eq!(n.child[1], leaf_ref(7, 2));
        assert_eq!(n.child[2], EMPTY);
    }

    /// The stack pops what was pushed, last first, and then nothing.
    #[test]
    fn stack_is_last_in_first_out() {
        let mut s = Stack::new();
        s.push(1u32);
        s.push(2);
        assert_eq!(s.pop(), Some(2));
        assert_eq!(s.pop(), Some(1));
        assert_eq!(s.pop(), None);
    }
}
