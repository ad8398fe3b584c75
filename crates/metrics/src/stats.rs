//! Area-weighted order statistics (median, 95th percentile, maximum) of per-triangle values.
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
        let mut v: Vec<(f64, f64)> =
            samples.iter().copied().filter(|&(x, w)| x.is_finite() && w > 0.0).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        let total: f64 = v.iter().map(|s| s.1).sum();
        let quantile = |q: f64| {
            let target = q * total;
            let mut cum = 0.0;
            for &(x, w) in &v {
                cum += w;
                if cum >= target {
                    return x;
                }
            }
            v[v.len() - 1].0
        };
        Some(Distribution { median: quantile(0.5), p95: quantile(0.95), max: v[v.len() - 1].0 })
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
