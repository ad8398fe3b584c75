//! Disjoint sets over `0..n` with path halving; a union keeps the smaller index as the root, so
//! the root of every set is its smallest member (deterministic, independent of union order).
//! Used to weld seam samples into the sewn garment's vertices (method `field`) and to gather
//! line groups (method `crossfield`). Written here because it is a dozen lines.

/// Disjoint sets over `0..n`.
pub(crate) struct UnionFind(Vec<usize>);

impl UnionFind {
    /// `n` singletons.
    pub(crate) fn new(n: usize) -> UnionFind {
        UnionFind((0..n).collect())
    }

    /// The root (smallest member) of `x`'s set.
    pub(crate) fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }

    /// Join the sets of `a` and `b`.
    pub(crate) fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            let (lo, hi) = (ra.min(rb), ra.max(rb));
            self.0[hi] = lo;
        }
    }
}
