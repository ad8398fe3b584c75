//! Lattices in the normal form e₁ = (1, 0), e₂ = (s, h) with h > 0, and the two lattice queries
//! the group operations are built on: every lattice vector in a disc, and the exact closest
//! lattice vector to a point.
//!
//! The closest-vector search is exact without a reduced basis: Babai's rounding gives some lattice
//! vector at distance r₀, and the disc of radius r₀ around the target is then enumerated row by
//! row (rows j·h, then an interval of i), which always contains the true closest vector.

use unseam_geom::Vec2;

/// A lattice {i·e₁ + j·e₂} with e₁ = (1, 0) and e₂ = (s, h), h > 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lattice {
    /// e₂ = (s, h).
    pub s: f64,
    /// e₂'s height h > 0 (also the area of a primitive cell, since |e₁| = 1).
    pub h: f64,
}

impl Lattice {
    pub(crate) fn new(e2: Vec2) -> Lattice {
        Lattice { s: e2.x, h: e2.y }
    }

    #[inline]
    pub(crate) fn vector(&self, i: f64, j: f64) -> Vec2 {
        Vec2::new(i + j * self.s, j * self.h)
    }

    /// Call `f(l)` for every lattice vector l with |l − d| ≤ r, rows bottom to top, each row
    /// left to right (deterministic).
    #[inline]
    pub(crate) fn for_each_in_disc(&self, d: Vec2, r: f64, mut f: impl FnMut(Vec2)) {
        if r.is_nan() || r < 0.0 {
            return;
        }
        let j0 = ((d.y - r) / self.h).ceil();
        let j1 = ((d.y + r) / self.h).floor();
        let mut j = j0;
        while j <= j1 {
            let dy = j * self.h - d.y;
            let rem = (r * r - dy * dy).max(0.0).sqrt();
            let shift = j * self.s;
            let mut i = (d.x - rem - shift).ceil();
            let i1 = (d.x + rem - shift).floor();
            while i <= i1 {
                f(self.vector(i, j));
                i += 1.0;
            }
            j += 1.0;
        }
    }

    /// The lattice vector closest to `d` (exact; ties go to the first in disc order), and the
    /// distance.
    #[inline]
    pub(crate) fn closest(&self, d: Vec2) -> (Vec2, f64) {
        let j = (d.y / self.h).round();
        let i = (d.x - j * self.s).round();
        let babai = self.vector(i, j);
        let r0 = (d - babai).hypot();
        // Fast path: a point within half the shortest row spacing and half of |e₁| of a lattice
        // vector is closer to it than to any other (the disc of radius r₀ holds only it).
        if r0 < 0.5 * self.h.min(1.0) * 0.999 {
            return (babai, r0);
        }
        let mut best = (babai, r0);
        self.for_each_in_disc(d, r0 * (1.0 + 1e-12) + 1e-300, |l| {
            let dist = (d - l).hypot();
            if dist < best.1 {
                best = (l, dist);
            }
        });
        best
    }
}
