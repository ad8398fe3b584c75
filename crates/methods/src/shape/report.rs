//! What method `shape` reports: each stage's result (rotation sync, corner placement), the
//! folds and corner flips before and after untangling, the harmonic system's size and timings,
//! the seams it left discontinuous; and the inputs each stage received, so every stage can be
//! re-run alone ([`StageInputs`]).

use super::boundary::SeamCurve;
use super::harmonic::Role;
use super::options::{FreeBoundary, SeamMode};
use super::rotation::{RotationEdge, RotationSync};
use super::translation::{CornerPlacement, SeamLink};
use super::untangle::UntangleRound;
use crate::warning::SeamBreak;
use unseam_geom::Point;
use unseam_param::Parameterization;

/// A seam the method could not make continuous, and why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnmatchedSeam {
    /// `piece.segment` of side a.
    pub a: String,
    /// `piece.segment` of side b.
    pub b: String,
    /// Why.
    pub why: SeamBreak,
}

/// What the method did.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShapeReport {
    /// Rotation stage.
    pub rotation: RotationSync,
    /// Endpoint stage.
    pub translation: CornerPlacement,
    /// Largest corner move from its rigid placement (mm).
    pub max_corner_move_mm: f64,
    /// Corners whose convexity flipped, after boundary placement (before the harmonic map).
    pub corner_violations_boundary: usize,
    /// Corners whose convexity flipped in the final map.
    pub corner_violations_final: usize,
    /// Corners whose convexity flipped in the harmonic map (before untangling).
    pub corner_violations_harmonic: usize,
    /// Folded triangles of the harmonic solve.
    pub folds_first_solve: usize,
    /// Folded triangles in the result.
    pub folds_final: usize,
    /// Untangling regions, in order, with the folds left after each ([`untangle`](super::untangle::untangle)).
    pub untangle: Vec<UntangleRound>,
    /// Untangling wall time, seconds.
    pub untangle_seconds: f64,
    /// Scalar unknowns of the harmonic system.
    pub harmonic_unknowns: usize,
    /// Harmonic assembly + factorisation + solve, seconds.
    pub harmonic_seconds: f64,
    /// Seams left discontinuous (right-to-wrong seams under p4).
    pub unmatched_seams: Vec<UnmatchedSeam>,
    /// Options used.
    pub seams: SeamMode,
    /// Seam curve used.
    pub seam_curve: SeamCurve,
    /// Free boundary handling used.
    pub free_boundary: FreeBoundary,
}

/// The parameterization and the report.
#[derive(Debug, Clone)]
pub struct ShapeResult {
    /// The map.
    pub parameterization: Parameterization,
    /// What happened.
    pub report: ShapeReport,
}

/// The inputs each stage received, so that every stage can be re-run (and benchmarked) alone:
/// [`sync_rotations`](super::rotation::sync_rotations),
/// [`place_corners`](super::translation::place_corners),
/// [`TransferSystem::new`](super::harmonic::TransferSystem::new) + solve,
/// [`untangle`](super::untangle::untangle).
#[derive(Debug, Clone)]
pub struct StageInputs {
    /// Pieces.
    pub n_pieces: usize,
    /// Rotation stage: one edge per used seam.
    pub rotation_edges: Vec<RotationEdge>,
    /// Endpoint stage: every corner after rotation sync (pattern units).
    pub corner_rho: Vec<Point>,
    /// Endpoint stage: the piece of every corner.
    pub corner_piece: Vec<usize>,
    /// Endpoint stage: one link per used seam.
    pub links: Vec<SeamLink>,
    /// Harmonic stage: the role of every vertex, per piece.
    pub roles: Vec<Vec<Role>>,
    /// Harmonic stage: the rigid placement of every vertex, per piece.
    pub rigid: Vec<Vec<Point>>,
    /// Harmonic stage: natural-boundary flags, per piece.
    pub neumann: Vec<Vec<bool>>,
    /// Harmonic stage: shared unknowns.
    pub n_unknowns: usize,
    /// Untangling stage: the harmonic solution (shared unknowns).
    pub harmonic_solution: Vec<Point>,
}
