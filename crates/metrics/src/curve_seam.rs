//! Seam continuity on the true seam curves: C0 of the print at points of the garment's exact
//! segment curves rather than on the mesh's boundary chords.
//!
//! The seam metric of `seam.rs` projects each exact curve point onto the nearest boundary edge
//! and interpolates along that chord, so it sees the print as the mesh's polyline carries it.
//! The fabric is cut and sewn along the curves, which bulge beyond the chords by their sagitta
//! (about h²/(8r) for chord length h on radius r). Here each curve point p is mapped through
//! the parameterization itself: the triangle containing p, or — where p lies outside the mesh —
//! the triangle of the nearest boundary edge, within [`REACH_MM`], whose affine map is
//! extrapolated to p ([`TriangleLocator::locate`]). So a side's pattern point is
//! uv(p) = uv(x₀) + J·(p − x₀) of one triangle.
//!
//! Sampling is that of `seam.rs` (s = i/(n − 1) for n ≥ 201, plus the s of every mesh vertex on
//! the seam, equal normalised arclength on both sides). At each s: c0 = min over the group of
//! |uv_a − g(uv_b)| × tile_mm (`Group::distance`), mm of fabric. Reported per seam: the maximum,
//! the p95 over the samples and where the maximum is.
//!
//! Invariants: a seam whose two maps are one linear map restricted to each side, with the curves
//! matched exactly, gives 0 up to rounding — however coarse the chords; a sample beyond
//! [`REACH_MM`] of the mesh (or on a triangle with no Jacobian) is not measured and counted in
//! [`CurveContinuity::unmeasured`].

use crate::arclen::ArcCurve;
use crate::locate::TriangleLocator;
use crate::seam::{SeamSide, sample_params};
use unseam_garment::{Garment, Seam};
use unseam_wallpaper::Group;

/// How far outside the mesh (mm) a curve point may be and still take its nearest boundary
/// triangle's map: well above any chord sagitta of a sound mesh (see the boundary fidelity).
pub const REACH_MM: f64 = 2.0;

/// C0 of one seam on its exact curves.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CurveContinuity {
    /// Largest mismatch modulo the group, mm.
    pub max_mm: f64,
    /// 95th percentile over the samples, mm.
    pub p95_mm: f64,
    /// Normalised arclength on side a of the largest mismatch.
    pub max_at_s: f64,
    /// Samples measured.
    pub samples: usize,
    /// Samples that could not be mapped (beyond the reach of the mesh).
    pub unmeasured: usize,
}

/// One side's locator and its parameterization with boundary (for the sample positions).
#[derive(Debug, Clone, Copy)]
pub struct CurveSide<'a> {
    /// The side's piece and boundary.
    pub side: SeamSide<'a>,
    /// Point location in that piece.
    pub locator: &'a TriangleLocator<'a>,
}

/// Measure one seam on its exact curves.
pub fn curve_continuity(
    garment: &Garment,
    seam: &Seam,
    a: CurveSide,
    b: CurveSide,
    group: &Group,
    tile_mm: f64,
) -> CurveContinuity {
    let ca = ArcCurve::new(garment.segment(seam.a).curve);
    let cb = ArcCurve::new(garment.segment(seam.b).curve);
    let mut c0: Vec<(f64, f64)> = Vec::new();
    let mut unmeasured = 0;
    for s in sample_params(seam, &ca, &cb, a.side, b.side) {
        let pa = ca.frame(s).point;
        let pb = cb.frame(seam.partner_param(s)).point;
        match (a.locator.locate(pa, REACH_MM), b.locator.locate(pb, REACH_MM)) {
            (Some(la), Some(lb)) => c0.push((group.distance(la.uv, lb.uv) * tile_mm, s)),
            _ => unmeasured += 1,
        }
    }
    summarise(&c0, unmeasured)
}

/// Max, p95 (nearest rank) and arg max of `(c0, s)` samples.
fn summarise(c0: &[(f64, f64)], unmeasured: usize) -> CurveContinuity {
    let mut sorted: Vec<f64> = c0.iter().map(|x| x.0).collect();
    sorted.sort_by(f64::total_cmp);
    let p95_mm = match sorted.len() {
        0 => 0.0,
        n => sorted[((0.95 * n as f64).ceil() as usize).clamp(1, n) - 1],
    };
    let worst = c0.iter().copied().max_by(|x, y| x.0.total_cmp(&y.0));
    CurveContinuity {
        max_mm: worst.map_or(0.0, |w| w.0),
        p95_mm,
        max_at_s: worst.map_or(0.0, |w| w.1),
        samples: c0.len(),
        unmeasured,
    }
}
