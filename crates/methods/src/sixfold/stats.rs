//! What method `sixfold` reports: triangle counts, mesh size, the area-weighted 95th percentile
//! of the conformal distortion σ1/σ2 after each stage (meshed, smoothed, seam-graded), the seam
//! alignment before and after grading, and stage timings; pooled over the garment from the
//! per-piece outcomes.

use super::assemble::{PieceOutcome, weighted_percentile};
use super::seam_grading::Alignment;
use serde::Serialize;
use unseam_param::Parameterization;

/// Wall-clock times of the stages (milliseconds).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SixfoldTimings {
    /// Meshing (all rounds, the per-piece scale fit included).
    pub mesh_ms: f64,
    /// Smoothing, seam grading, tiles and curved patches (pieces in parallel).
    pub tiles_ms: f64,
    /// The whole method.
    pub total_ms: f64,
}

/// What the method did, with the quality measures it optimised.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct SixfoldStats {
    /// Coarse triangles, i.e. tiles.
    pub triangles: usize,
    /// Triangles in the parameterization (fine patches and split neighbours included).
    pub output_triangles: usize,
    /// Coarse triangles replaced by a fine harmonic patch reaching a curved boundary.
    pub curved_triangles_refined: usize,
    /// Meshing rounds with denser boundary sampling because a curve left its triangle.
    pub boundary_rounds: usize,
    /// Mean interior edge length of the coarse mesh (mm); the tile is `tile_mm`.
    pub mean_edge_mm: f64,
    /// Area-weighted 95th percentile of σ1/σ2 over the coarse triangles, as meshed.
    pub conformal_p95_meshed: f64,
    /// The same after smoothing.
    pub conformal_p95_smoothed: f64,
    /// The same after seam grading (the triangles actually used).
    pub conformal_p95_final: f64,
    /// Fraction of interior edges next to seams parallel to them, before seam grading.
    pub seam_alignment_before: f64,
    /// The same after seam grading.
    pub seam_alignment_after: f64,
    /// Stage timings.
    pub timings: SixfoldTimings,
}

/// The parameterization and what happened.
#[derive(Debug, Clone, PartialEq)]
pub struct SixfoldResult {
    /// The common parameterization (method `sixfold`).
    pub parameterization: Parameterization,
    /// Statistics.
    pub stats: SixfoldStats,
}

/// The garment-wide statistics of the assembled pieces: sums of counts, the area-weighted mean
/// edge length, percentiles over the pooled per-triangle values, summed alignment counts.
/// Timings are left at zero for the caller.
pub(crate) fn summarise(pieces: &[PieceOutcome]) -> SixfoldStats {
    let mut stats = SixfoldStats::default();
    let total_area: f64 = pieces.iter().map(|p| p.area_mm2).sum::<f64>().max(f64::MIN_POSITIVE);
    let weighted = |f: fn(&PieceOutcome) -> f64| {
        pieces.iter().map(|p| f(p) * p.area_mm2).sum::<f64>() / total_area
    };
    // Percentiles over the whole garment come from the pooled per-triangle values.
    let pooled = |f: fn(&PieceOutcome) -> &Vec<(f64, f64)>| {
        let mut all: Vec<(f64, f64)> = pieces.iter().flat_map(|p| f(p).iter().copied()).collect();
        weighted_percentile(&mut all, 0.95)
    };
    stats.triangles = pieces.iter().map(|p| p.coarse_triangles).sum();
    stats.output_triangles = pieces.iter().map(|p| p.param.triangles().len()).sum();
    stats.curved_triangles_refined = pieces.iter().map(|p| p.refined).sum();
    stats.mean_edge_mm = weighted(|p| p.mean_edge_mm);
    stats.conformal_p95_meshed = pooled(|p| &p.distortion_meshed);
    stats.conformal_p95_smoothed = pooled(|p| &p.distortion_smoothed);
    stats.conformal_p95_final = pooled(|p| &p.distortion_final);
    let sum = |f: fn(&PieceOutcome) -> Alignment| {
        pieces.iter().map(f).fold(Alignment::default(), |a, b| Alignment {
            parallel: a.parallel + b.parallel,
            total: a.total + b.total,
        })
    };
    stats.seam_alignment_before = sum(|p| p.alignment_before).fraction();
    stats.seam_alignment_after = sum(|p| p.alignment_after).fraction();
    stats
}
