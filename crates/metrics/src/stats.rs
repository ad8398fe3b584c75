//! Area-weighted order statistics (quantiles, minimum, maximum, the share outside a range) of
//! per-triangle values.
//!
//! A triangle's value counts in proportion to its area in mm², so a mesh that is fine in one
//! corner and coarse elsewhere reports what the fabric shows, not what the mesher did. The
//! weighted q-quantile is the smallest value v such that the triangles with value ≤ v cover at
//! least the fraction q of the total area (no interpolation: every reported value is attained).

use serde::{Deserialize, Serialize};

/// Area-weighted median, 95th percentile and maximum of a per-triangle quantity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Distribution {
    /// Area-weighted median.
    pub median: f64,
    /// Area-weighted 95th percentile.
    pub p95: f64,
    /// Maximum over all triangles.
    pub max: f64,
}

impl Distribution {
    /// The distribution of `(value, weight)` pairs; pairs with a non-finite value or a weight
    /// that is not positive are ignored. `None` when nothing is left.
    pub fn weighted(samples: &[(f64, f64)]) -> Option<Distribution> {
        let w = Weighted::new(samples)?;
        Some(Distribution { median: w.quantile(0.5), p95: w.quantile(0.95), max: w.max() })
    }
}

/// `(value, weight)` pairs sorted by value, for area-weighted quantiles (the rule of the module
/// doc: the smallest attained value whose cumulative weight reaches the fraction q).
#[derive(Debug, Clone, PartialEq)]
pub struct Weighted {
    sorted: Vec<(f64, f64)>,
    total: f64,
}

impl Weighted {
    /// Pairs with a finite value and a positive weight, sorted; `None` when there are none.
    pub fn new(samples: &[(f64, f64)]) -> Option<Weighted> {
        let mut sorted: Vec<(f64, f64)> =
            samples.iter().copied().filter(|&(x, w)| x.is_finite() && w > 0.0).collect();
        if sorted.is_empty() {
            return None;
        }
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        let total = sorted.iter().map(|s| s.1).sum();
        Some(Weighted { sorted, total })
    }

    /// The weighted q-quantile, q ∈ [0, 1].
    pub fn quantile(&self, q: f64) -> f64 {
        let target = q * self.total;
        let mut cum = 0.0;
        for &(x, w) in &self.sorted {
            cum += w;
            if cum >= target {
                return x;
            }
        }
        self.max()
    }

    /// The smallest value.
    pub fn min(&self) -> f64 {
        self.sorted[0].0
    }

    /// The largest value.
    pub fn max(&self) -> f64 {
        self.sorted[self.sorted.len() - 1].0
    }

    /// The share of the weight whose value lies outside `[lo, hi]`.
    pub fn share_outside(&self, lo: f64, hi: f64) -> f64 {
        let out: f64 = self.sorted.iter().filter(|s| s.0 < lo || s.0 > hi).map(|s| s.1).sum();
        // + 0.0: an empty sum is −0.0.
        out / self.total + 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_move_the_median() {
        let d = Distribution::weighted(&[(1.0, 1.0), (2.0, 1.0), (3.0, 10.0)]);
        assert_eq!(d, Some(Distribution { median: 3.0, p95: 3.0, max: 3.0 }));
        let d = Distribution::weighted(&[(1.0, 10.0), (2.0, 1.0), (5.0, 0.1)]);
        assert_eq!(d.map(|d| (d.median, d.max)), Some((1.0, 5.0)));
        assert_eq!(Distribution::weighted(&[(f64::NAN, 1.0)]), None);
    }
}
