//! [`FidelityLimits`]: the thresholds `unseam check` holds the print's fidelity to — C0 on the
//! exact seam curves, direction against the grain, its spread, the motif's size and mirror-pair
//! symmetry — and the failures of a [`Metrics`] against them, one sentence each.
//!
//! A limit that is `None` is not checked. The defaults ([`FidelityLimits::default`]) check only
//! the size (`min_scale` 0.5 on each piece's scale p05: the motif printed at twice its size or
//! more on over 5 % of a piece); the others are off by default because today's methods do not
//! follow the grain or the mirror pairs yet (see `docs/output.md` for the values measured on the
//! test garments). A NaN figure always fails.

use crate::metrics::Metrics;

/// Thresholds on the print's fidelity; `None` = not checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FidelityLimits {
    /// Largest C0 on the exact seam curves, mm.
    pub max_curve_seam_mm: Option<f64>,
    /// Largest |rotation| of a piece's print against its grain, degrees.
    pub max_grain_deg: Option<f64>,
    /// Largest spread (p95 deviation from the piece's mean direction), degrees.
    pub max_spread_deg: Option<f64>,
    /// Smallest scale p05 of a piece.
    pub min_scale: Option<f64>,
    /// Largest rotation asymmetry of a mirror pair, degrees.
    pub max_pair_asymmetry_deg: Option<f64>,
}

/// The default size limit: scale p05 of every piece at least this.
pub const DEFAULT_MIN_SCALE: f64 = 0.5;

impl Default for FidelityLimits {
    fn default() -> Self {
        FidelityLimits {
            max_curve_seam_mm: None,
            max_grain_deg: None,
            max_spread_deg: None,
            min_scale: Some(DEFAULT_MIN_SCALE),
            max_pair_asymmetry_deg: None,
        }
    }
}

/// `value` breaks an upper `limit` (NaN breaks every limit).
fn over(value: f64, limit: Option<f64>) -> bool {
    limit.is_some_and(|l| value.is_nan() || value > l)
}

/// `value` breaks a lower `limit`.
fn under(value: f64, limit: Option<f64>) -> bool {
    limit.is_some_and(|l| value.is_nan() || value < l)
}

/// One failure sentence for the named items over a limit, or nothing when there are none.
fn failure(what: &str, limit: Option<f64>, items: Vec<String>) -> Option<String> {
    let l = limit?;
    (!items.is_empty()).then(|| format!("{what} (limit {l}): {}", items.join(", ")))
}

impl FidelityLimits {
    /// Every failure of `m` against these limits, one sentence per limit, in field order.
    pub fn failures(&self, m: &Metrics) -> Vec<String> {
        let pieces = &m.print.pieces;
        let named = |pred: &dyn Fn(&crate::PiecePrint) -> Option<f64>| -> Vec<String> {
            pieces
                .iter()
                .filter_map(|p| pred(&p.print).map(|v| format!("{} ({v:.3})", p.print.name)))
                .collect()
        };
        let curve: Vec<String> = m
            .seams
            .iter()
            .filter(|s| over(s.curve_c0_max_mm, self.max_curve_seam_mm) || s.curve_unmeasured > 0)
            .map(|s| format!("{} ({:.3} mm)", s.name, s.curve_c0_max_mm))
            .collect();
        let pairs: Vec<String> = m
            .print
            .pairs
            .iter()
            .filter(|q| over(q.rotation_asymmetry_deg, self.max_pair_asymmetry_deg))
            .map(|q| format!("{}/{} ({:.2}°)", q.piece, q.mirror_of, q.rotation_asymmetry_deg))
            .collect();
        [
            failure(
                "the print breaks on the exact seam curves by more than the limit, mm",
                self.max_curve_seam_mm,
                curve,
            ),
            failure(
                "the print turns off the grain by more than the limit, degrees",
                self.max_grain_deg,
                named(&|p| over(p.rotation_deg.abs(), self.max_grain_deg).then_some(p.rotation_deg)),
            ),
            failure(
                "the print's direction wanders over the piece by more than the limit (p95), degrees",
                self.max_spread_deg,
                named(&|p| over(p.spread_deg, self.max_spread_deg).then_some(p.spread_deg)),
            ),
            failure(
                "the motif prints larger than the limit allows on over 5 % of the piece (scale p05)",
                self.min_scale,
                named(&|p| under(p.scale_p05, self.min_scale).then_some(p.scale_p05)),
            ),
            failure(
                "mirror pairs are printed asymmetrically by more than the limit, degrees",
                self.max_pair_asymmetry_deg,
                pairs,
            ),
        ]
        .into_iter()
        .flatten()
        .collect()
    }
}
