//! The print scale of method `sixfold` and its calibration: one triangle is one tile, so the
//! scale a triangle prints the tile at follows from its area (an equilateral lattice triangle
//! has √3/4 pattern units²); the garment-wide spacing is corrected on the area-weighted median,
//! and pieces only a few tiles wide get their own interior spacing ([`refit_pieces`]).

use super::assemble::{self, weighted_percentile};
use super::boundary_edges::{self, BoundaryEdge};
use super::options::SixfoldOptions;
use super::stats::SixfoldResult;
use rayon::prelude::*;
use unseam_garment::Garment;
use unseam_mesh::{MeshOptions, PieceMesh};
use unseam_param::PieceParam;

/// Area-weighted median over all triangles of the print scale a triangle gets as one tile:
/// an equilateral lattice triangle has area √3/4 pattern units², so a mm triangle of area A has
/// scale √(√3/4 / A) · tile_mm.
pub(crate) fn median_scale(pieces: &[PieceMesh], tile_mm: f64) -> f64 {
    let mut values: Vec<(f64, f64)> = pieces
        .iter()
        .flat_map(|pm| {
            pm.triangles.iter().map(|t| {
                let [a, b, c] = t.map(|i| pm.vertices[i as usize]);
                let area = 0.5 * (b - a).cross(c - a);
                ((3f64.sqrt() / 4.0 / area.max(f64::MIN_POSITIVE)).sqrt() * tile_mm, area)
            })
        })
        .collect();
    if values.is_empty() {
        return 1.0;
    }
    weighted_percentile(&mut values, 0.5)
}

/// Area-weighted median print scale of a parameterization's triangles: a triangle of mm area A
/// whose pattern triangle has area A_uv (lattice units²) prints the tile at √(A_uv / A) · tile_mm
/// of nominal.
pub(crate) fn output_median_scale(pieces: &[PieceParam], tile_mm: f64) -> f64 {
    let mut values: Vec<(f64, f64)> = pieces
        .iter()
        .flat_map(|pp| {
            pp.triangles().iter().zip(pp.uv()).map(|(t, uv)| {
                let [a, b, c] = t.map(|i| pp.vertices()[i as usize]);
                let area = 0.5 * (b - a).cross(c - a);
                let area_uv = 0.5 * (uv[1] - uv[0]).cross(uv[2] - uv[0]);
                ((area_uv.abs() / area.max(f64::MIN_POSITIVE)).sqrt() * tile_mm, area.max(0.0))
            })
        })
        .collect();
    if values.is_empty() {
        return 1.0;
    }
    weighted_percentile(&mut values, 0.5)
}

/// A piece whose own area-weighted median scale is further than this from 1 gets its interior
/// lattice spacing fitted alone ([`refit_pieces`]).
pub const PIECE_SCALE_TOLERANCE: f64 = 0.03;

/// Out of tolerance, a candidate's scale error is charged this much per unit its conformal p95
/// rises above the piece's current mesh (so a slightly better scale does not buy much worse
/// shapes).
const PIECE_SHAPE_WEIGHT: f64 = 0.25;

/// Interior spacings tried per piece, as factors on the garment's calibrated spacing.
const PIECE_SPACING_FACTORS: [f64; 18] = [
    0.73, 0.76, 0.79, 0.82, 0.85, 0.88, 0.91, 0.94, 0.97, 1.03, 1.06, 1.09, 1.12, 1.15, 1.18, 1.21,
    1.24, 1.27,
];

/// Per-piece scale fit: on pieces only 2–4 tiles wide whole lattice rows appear or vanish as the
/// spacing changes, so one garment-wide spacing cannot bring every piece to scale 1. Pieces mesh
/// independently inside their seam-matched boundary samples, so each piece whose own median scale
/// misses by more than [`PIECE_SCALE_TOLERANCE`] is re-meshed inside the *same* boundary
/// (seam sides stay matched) with the interior spacing (boundary row, lattice, band) scaled by
/// each of [`PIECE_SPACING_FACTORS`], and keeps the candidate whose output median is closest to 1
/// (a 1-D search; the output, not the mesh, is measured because smoothing moves sizes).
/// Returns the pieces with the refitted meshes, or `None` when no piece changed; the caller
/// assembles the garment again and keeps it only if its median is at least as close to 1.
pub(crate) fn refit_pieces(
    garment: &Garment,
    tile_mm: f64,
    opts: &SixfoldOptions,
    mesh_opts: &MeshOptions,
    mut pieces: Vec<PieceMesh>,
    result: &SixfoldResult,
) -> Option<Vec<PieceMesh>> {
    let misses: Vec<usize> = result
        .parameterization
        .pieces()
        .iter()
        .enumerate()
        .filter(|(_, pp)| piece_error(pp, tile_mm) > PIECE_SCALE_TOLERANCE)
        .map(|(pi, _)| pi)
        .collect();
    if misses.is_empty() {
        return None;
    }
    let edges = boundary_edges::fine_counts(garment, &pieces, opts.curve_tolerance_mm);
    let refits: Vec<(usize, Option<PieceMesh>)> = misses
        .par_iter()
        .map(|&pi| {
            let fit = PieceFit { garment, pi, edges: &edges[pi], opts, tile_mm };
            (pi, fit.best_mesh(&pieces[pi], mesh_opts))
        })
        .collect();
    let mut changed = false;
    for (pi, pm) in refits {
        if let Some(pm) = pm {
            pieces[pi] = pm;
            changed = true;
        }
    }
    changed.then_some(pieces)
}

/// A piece's own scale error: |median print scale − 1|.
fn piece_error(pp: &PieceParam, tile_mm: f64) -> f64 {
    (output_median_scale(std::slice::from_ref(pp), tile_mm) - 1.0).abs()
}

/// One candidate mesh of a piece: (scale error, conformal p95 of its tiles, the mesh; `None` =
/// the piece's current one).
type Candidate = (f64, f64, Option<PieceMesh>);

/// What assembling one piece needs, for trying its candidate meshes.
struct PieceFit<'a> {
    garment: &'a Garment,
    pi: usize,
    edges: &'a [BoundaryEdge],
    opts: &'a SixfoldOptions,
    tile_mm: f64,
}

impl PieceFit<'_> {
    /// Assemble the piece on `pm` and measure it, or `None` if it does not assemble.
    fn measure(&self, pm: &PieceMesh) -> Option<(f64, f64)> {
        let outcome = assemble::piece(self.garment, self.pi, pm, self.edges, self.opts).ok()?;
        let mut d = outcome.distortion_final.clone();
        Some((piece_error(&outcome.param, self.tile_mm), weighted_percentile(&mut d, 0.95)))
    }

    /// The current mesh and one re-meshed interior per spacing factor, each measured.
    fn candidates(&self, current: &PieceMesh, mesh_opts: &MeshOptions) -> Vec<Candidate> {
        let mut candidates: Vec<Candidate> = Vec::new();
        if let Some((e, p95)) = self.measure(current) {
            candidates.push((e, p95, None));
        }
        for f in PIECE_SPACING_FACTORS {
            let candidate_opts = MeshOptions { spacing_mm: mesh_opts.spacing_mm * f, ..*mesh_opts };
            let Ok(pm) =
                unseam_mesh::remesh_piece_interior(self.garment, self.pi, current, &candidate_opts)
            else {
                continue;
            };
            let Some((e, p95)) = self.measure(&pm) else { continue };
            candidates.push((e, p95, Some(pm)));
        }
        candidates
    }

    /// The winning mesh, `None` when the current one wins: within tolerance, the most
    /// equilateral tiles; otherwise the closest scale, charged for shapes worse than now.
    fn best_mesh(&self, current: &PieceMesh, mesh_opts: &MeshOptions) -> Option<PieceMesh> {
        let candidates = self.candidates(current, mesh_opts);
        let within = candidates.iter().any(|c| c.0 <= PIECE_SCALE_TOLERANCE);
        let p95_now = candidates.first().map_or(f64::INFINITY, |c| c.1);
        let key = |c: &Candidate| {
            if within {
                if c.0 <= PIECE_SCALE_TOLERANCE { c.1 } else { f64::INFINITY }
            } else {
                c.0 + PIECE_SHAPE_WEIGHT * (c.1 - p95_now).max(0.0)
            }
        };
        let best = candidates.into_iter().min_by(|a, b| key(a).total_cmp(&key(b)));
        best.and_then(|c| c.2)
    }
}
