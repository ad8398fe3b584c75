//! Method `sixfold` (thesis ch. 4): prints with sixfold rotations (p6, p6m) through a
//! seam-matched triangulation.
//!
//! Every p6/p6m print has an equilateral tile whose corners are 6-fold centres; mapped affinely
//! into every triangle of a triangulation whose seam sides share their vertices, it is continuous
//! across every edge, seams included (4.2.1). The pipeline:
//!
//! 1. mesh the garment with seam-matched boundary samples ([`unseam_mesh::mesh_garment`]) at a
//!    spacing of about one tile, so that one triangle is one tile and the print keeps its size;
//!    the spacing is calibrated on the output's median scale, then each piece still off by more
//!    than [`PIECE_SCALE_TOLERANCE`] gets its own interior spacing inside its unchanged,
//!    seam-matched boundary samples (a 1-D search, `fit_pieces`);
//! 2. split the needle triangle on every boundary edge much shorter than a tile at the edge's
//!    inward equilateral apex (module `short_edges`), so that short seam segments
//!    do not fold the print back;
//! 3. pull the interior towards equilateral ([`smoothing`]: Delaunay flips and Laplacian
//!    smoothing, boundary fixed, never inverting) — a triangle's conformal distortion is exactly
//!    its deviation from equilateral;
//! 4. stagger the row of vertices next to each seam ([`seam_grading`]) so that seams do not show
//!    as long runs of aligned triangle edges (the thesis's ch. 7 limitation), measured before and
//!    after;
//! 5. map each triangle onto the lattice triangle (0,0), (1,0), (½,√3/2), counter-clockwise to
//!    counter-clockwise ([`triangle_tiles`]);
//! 6. replace every triangle with a side on a curved boundary by a fine harmonic patch that
//!    reaches the true curve ([`curved_boundary`], 4.2.2). Both sides of a seam get the same number
//!    of fine samples at equal normalised arclength and the same (arclength-linear) pattern
//!    values, so continuity holds on curved seams too.
//!
//! The result is the common [`Parameterization`], per-corner pattern points (a vertex shared by
//! two triangles may get two group-equivalent lattice points). Groups without the triangle tile
//! are refused with the methods that do apply.

pub mod curved_boundary;
pub mod seam_grading;
pub mod smoothing;
pub mod triangle_tiles;

mod assemble;
mod boundary_edges;
mod short_edges;

use rayon::prelude::*;
use serde::Serialize;
use std::time::Instant;
use unseam_garment::Garment;
use unseam_mesh::{Interior, MeshError, MeshOptions, PieceMesh, mesh_garment};
use unseam_param::{MethodName, Parameterization, PieceParam};
use unseam_wallpaper::{Group, GroupName};

/// Options of the sixfold method. Defaults are documented per field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SixfoldOptions {
    /// Mesh spacing as a multiple of `tile_mm`: interior edges come out about this many tiles
    /// long. Default 1.0 (one triangle is one tile, the print at its nominal size).
    pub spacing_factor: f64,
    /// The thesis's alternative scale control: at least this many samples strictly inside every
    /// boundary segment (it used 4, 8, 16 for the shirt). Default `None` (the spacing decides).
    pub min_samples_per_segment: Option<usize>,
    /// Minimum angle of the quality mesh (degrees). Default 28.
    pub min_angle_deg: f64,
    /// The interior is an equilateral lattice of side spacing (one tile per triangle, conformal
    /// distortion 1) kept this many spacings clear of the boundary; the band between is a
    /// constrained Delaunay refinement. Default 1.4 (with the boundary row at √3/2).
    pub lattice_clearance: f64,
    /// One vertex per boundary edge at the apex of its inward equilateral triangle (see
    /// [`unseam_mesh::Interior::Lattice`]). Default true.
    pub boundary_row: bool,
    /// Rounds of Delaunay flips + Laplacian smoothing of the interior. Default 12; 0 keeps the
    /// quality mesh as it is.
    pub smoothing_iterations: usize,
    /// Rounds of Delaunay flips + MIPS descent after the umbrella rounds: free vertices move to
    /// make their triangles' shapes equilateral (the conformal distortion the print shows).
    /// Default 10; 0 disables it.
    pub shape_iterations: usize,
    /// Largest distance (mm) between a curved boundary and the polyline the fine patches follow.
    /// Default 0.01 mm.
    pub curve_tolerance_mm: f64,
    /// Stagger of the vertex row next to each seam, as a fraction of the local edge length.
    /// Default 0.1; 0 disables it.
    pub seam_stagger: f64,
    /// Re-mesh (up to [`MAX_CALIBRATION_ROUNDS`] times) with the spacing corrected until the
    /// area-weighted median tile is within 3 % of `tile_mm`. Default true.
    pub calibrate_scale: bool,
}

impl Default for SixfoldOptions {
    fn default() -> Self {
        SixfoldOptions {
            spacing_factor: 1.0,
            min_samples_per_segment: None,
            min_angle_deg: 28.0,
            lattice_clearance: 1.4,
            boundary_row: true,
            smoothing_iterations: 12,
            shape_iterations: 10,
            curve_tolerance_mm: 0.01,
            seam_stagger: 0.1,
            calibrate_scale: true,
        }
    }
}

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

/// Why the method could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SixfoldError {
    /// The print's group has no equilateral tile with 6-fold corners.
    #[error(
        "method sixfold needs a print with sixfold rotations (p6 or p6m), not {group}: {reason}; \
         use {alternatives}"
    )]
    Group {
        /// The refused group.
        group: GroupName,
        /// Why the triangle tile does not exist.
        reason: &'static str,
        /// Methods that apply to the group.
        alternatives: &'static str,
    },
    /// The tile size is not a positive number.
    #[error("tile size must be a positive number of mm, got {0}")]
    TileSize(f64),
    /// An option is out of range.
    #[error("invalid sixfold option: {0}")]
    Options(String),
    /// Meshing failed.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// A curved boundary leaves its triangle even with denser boundary sampling.
    #[error(
        "piece '{piece}', segment '{segment}': the curve leaves its triangle even with \
         {samples} samples per segment; use a smaller tile or --min-samples"
    )]
    CurveLeavesTriangle {
        /// Piece name.
        piece: String,
        /// Segment id.
        segment: String,
        /// Samples per segment at the last attempt.
        samples: usize,
    },
    /// A fine patch could not be built.
    #[error("piece '{piece}', segment '{segment}': curved-boundary patch failed: {reason}")]
    Patch {
        /// Piece name.
        piece: String,
        /// Segment id.
        segment: String,
        /// What went wrong.
        reason: String,
    },
    /// The assembled parameterization breaks an invariant of `unseam-param`.
    #[error(transparent)]
    Param(#[from] unseam_param::ParamError),
}

/// Re-meshing rounds that correct the spacing towards the nominal tile size.
pub const MAX_CALIBRATION_ROUNDS: usize = 5;

/// Area-weighted median over all triangles of the print scale a triangle gets as one tile:
/// an equilateral lattice triangle has area √3/4 pattern units², so a mm triangle of area A has
/// scale √(√3/4 / A) · tile_mm.
fn median_scale(pieces: &[PieceMesh], tile_mm: f64) -> f64 {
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
    assemble::weighted_percentile(&mut values, 0.5)
}

/// Area-weighted median print scale of a parameterization's triangles: a triangle of mm area A
/// whose pattern triangle has area A_uv (lattice units²) prints the tile at √(A_uv / A) · tile_mm
/// of nominal.
fn output_median_scale(pieces: &[PieceParam], tile_mm: f64) -> f64 {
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
    assemble::weighted_percentile(&mut values, 0.5)
}

/// Extra meshing rounds with denser boundary sampling before a curve leaving its triangle is an
/// error.
pub const MAX_BOUNDARY_ROUNDS: usize = 4;

/// Refuse groups other than p6 and p6m, with the reason and the methods that apply.
pub fn check_group(group: &Group) -> Result<(), SixfoldError> {
    use GroupName::*;
    let refuse =
        |reason, alternatives| Err(SixfoldError::Group { group: group.name, reason, alternatives });
    match group.name {
        P6 | P6m => Ok(()),
        P3 | P3m1 | P31m => refuse(
            "its rotation centres are only 3-fold, so a lattice edge cannot be turned onto its \
             reverse and neighbouring triangles disagree along shared edges",
            "naive",
        ),
        P4 | P4m | P4g => {
            refuse("its lattice is square, with no equilateral tile", "shape (or naive)")
        }
        _ => refuse("it has no rotations of order 6", "naive"),
    }
}

/// Run the method on a garment: mesh, improve, map every triangle onto the lattice triangle,
/// warp curved-boundary triangles harmonically.
pub fn sixfold(
    garment: &Garment,
    group: &Group,
    tile_mm: f64,
    opts: &SixfoldOptions,
) -> Result<SixfoldResult, SixfoldError> {
    let start = Instant::now();
    check_group(group)?;
    check_inputs(tile_mm, opts)?;
    let mut mesh_opts = MeshOptions {
        spacing_mm: tile_mm * opts.spacing_factor,
        min_angle_deg: opts.min_angle_deg,
        min_samples_per_segment: opts.min_samples_per_segment.unwrap_or(0),
        max_area_mm2: None,
        grade_joints: false,
        interior: Interior::Lattice {
            clearance: opts.lattice_clearance,
            boundary_row: opts.boundary_row,
        },
    };
    let mut mesh_ms = 0.0;
    let mut round = 0;
    let mut calibration = 0;
    let mut best: Option<(f64, SixfoldResult, Vec<PieceMesh>, MeshOptions)> = None;
    loop {
        let t = Instant::now();
        let mesh = mesh_garment(garment, &mesh_opts)?;
        mesh_ms += t.elapsed().as_secs_f64() * 1e3;
        // Narrow pieces force triangles smaller than the spacing asks for: re-mesh with the
        // spacing corrected by the measured scale until the median tile is within 3 % of nominal.
        let scale = median_scale(&mesh.pieces, tile_mm);
        if opts.calibrate_scale
            && calibration < MAX_CALIBRATION_ROUNDS
            && (scale - 1.0).abs() > 0.03
        {
            mesh_opts.spacing_mm *= scale;
            calibration += 1;
            continue;
        }
        match sixfold_on_mesh(garment, &mesh.pieces, group, tile_mm, opts) {
            Ok(result) => {
                // Smoothing and the boundary row move triangle sizes: calibrate on the output too.
                // On pieces a few tiles wide the scale jumps with the spacing (whole rows of the
                // lattice appear or vanish), so the step is damped and the best round is kept.
                let scale = output_median_scale(&result.parameterization.pieces(), tile_mm);
                let error = (scale - 1.0).abs();
                if best.as_ref().is_none_or(|(e, ..)| error < *e) {
                    best = Some((error, result, mesh.pieces, mesh_opts));
                }
                if opts.calibrate_scale && calibration < MAX_CALIBRATION_ROUNDS && error > 0.03 {
                    mesh_opts.spacing_mm *= scale.sqrt();
                    calibration += 1;
                    continue;
                }
                let Some((error, result, pieces, best_opts)) = best.take() else { continue };
                // Pieces a few tiles wide still miss: fit each one's interior spacing alone.
                let t = Instant::now();
                let mut result = if opts.calibrate_scale {
                    fit_pieces(garment, group, tile_mm, opts, &best_opts, pieces, (error, result))?
                } else {
                    result
                };
                mesh_ms += t.elapsed().as_secs_f64() * 1e3;
                result.stats.boundary_rounds = round;
                result.stats.timings.mesh_ms = mesh_ms;
                result.stats.timings.total_ms = start.elapsed().as_secs_f64() * 1e3;
                return Ok(result);
            }
            Err(SixfoldError::CurveLeavesTriangle { piece, segment, samples })
                if round < MAX_BOUNDARY_ROUNDS =>
            {
                // Denser sampling shortens the curved sides until each stays in its triangle.
                let _ = (piece, segment);
                mesh_opts.min_samples_per_segment =
                    (2 * samples.max(mesh_opts.min_samples_per_segment)).max(2);
                round += 1;
            }
            Err(SixfoldError::CurveLeavesTriangle { piece, segment, .. }) => {
                return Err(SixfoldError::CurveLeavesTriangle {
                    piece,
                    segment,
                    samples: mesh_opts.min_samples_per_segment,
                });
            }
            Err(e) => return Err(e),
        }
    }
}

/// A piece whose own area-weighted median scale is further than this from 1 gets its interior
/// lattice spacing fitted alone (`fit_pieces`).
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
/// (a 1-D search; the output, not the mesh, is measured because smoothing moves sizes). The
/// garment is then assembled again and kept only if its median is at least as close to 1.
fn fit_pieces(
    garment: &Garment,
    group: &Group,
    tile_mm: f64,
    opts: &SixfoldOptions,
    mesh_opts: &MeshOptions,
    mut pieces: Vec<PieceMesh>,
    (error, result): (f64, SixfoldResult),
) -> Result<SixfoldResult, SixfoldError> {
    let piece_error =
        |pp: &PieceParam| (output_median_scale(std::slice::from_ref(pp), tile_mm) - 1.0).abs();
    let misses: Vec<usize> = result
        .parameterization
        .pieces()
        .iter()
        .enumerate()
        .filter(|(_, pp)| piece_error(pp) > PIECE_SCALE_TOLERANCE)
        .map(|(pi, _)| pi)
        .collect();
    if misses.is_empty() {
        return Ok(result);
    }
    let edges = boundary_edges::fine_counts(garment, &pieces, opts.curve_tolerance_mm);
    let refits: Vec<(usize, Option<PieceMesh>)> = misses
        .par_iter()
        .map(|&pi| {
            // (scale error, conformal p95 of the piece's tiles, mesh; None = the current one).
            let measure = |outcome: &assemble::PieceOutcome| {
                let mut d = outcome.distortion_final.clone();
                (piece_error(&outcome.param), assemble::weighted_percentile(&mut d, 0.95))
            };
            let mut candidates: Vec<(f64, f64, Option<PieceMesh>)> = Vec::new();
            if let Ok(outcome) = assemble::piece(garment, pi, &pieces[pi], &edges[pi], opts) {
                let (e, p95) = measure(&outcome);
                candidates.push((e, p95, None));
            }
            for f in PIECE_SPACING_FACTORS {
                let candidate_opts =
                    MeshOptions { spacing_mm: mesh_opts.spacing_mm * f, ..*mesh_opts };
                let Ok(pm) =
                    unseam_mesh::remesh_piece_interior(garment, pi, &pieces[pi], &candidate_opts)
                else {
                    continue;
                };
                let Ok(outcome) = assemble::piece(garment, pi, &pm, &edges[pi], opts) else {
                    continue;
                };
                let (e, p95) = measure(&outcome);
                candidates.push((e, p95, Some(pm)));
            }
            // Within tolerance, the most equilateral tiles win; otherwise the closest scale.
            let within = candidates.iter().any(|c| c.0 <= PIECE_SCALE_TOLERANCE);
            let p95_now = candidates.first().map_or(f64::INFINITY, |c| c.1);
            let key = |c: &(f64, f64, Option<PieceMesh>)| {
                if within {
                    if c.0 <= PIECE_SCALE_TOLERANCE { c.1 } else { f64::INFINITY }
                } else {
                    c.0 + PIECE_SHAPE_WEIGHT * (c.1 - p95_now).max(0.0)
                }
            };
            let best = candidates.into_iter().min_by(|a, b| key(a).total_cmp(&key(b)));
            (pi, best.and_then(|c| c.2))
        })
        .collect();
    let mut changed = false;
    for (pi, pm) in refits {
        if let Some(pm) = pm {
            pieces[pi] = pm;
            changed = true;
        }
    }
    if !changed {
        return Ok(result);
    }
    let fitted = sixfold_on_mesh(garment, &pieces, group, tile_mm, opts)?;
    let fitted_error =
        (output_median_scale(&fitted.parameterization.pieces(), tile_mm) - 1.0).abs();
    Ok(if fitted_error <= error { fitted } else { result })
}

fn check_inputs(tile_mm: f64, opts: &SixfoldOptions) -> Result<(), SixfoldError> {
    if !(tile_mm.is_finite() && tile_mm > 0.0) {
        return Err(SixfoldError::TileSize(tile_mm));
    }
    let positive = |x: f64| x.is_finite() && x > 0.0;
    if !positive(opts.spacing_factor) {
        return Err(SixfoldError::Options(format!(
            "spacing factor must be positive, got {}",
            opts.spacing_factor
        )));
    }
    if !positive(opts.curve_tolerance_mm) {
        return Err(SixfoldError::Options(format!(
            "curve tolerance must be a positive number of mm, got {}",
            opts.curve_tolerance_mm
        )));
    }
    if !(opts.seam_stagger.is_finite() && (0.0..0.5).contains(&opts.seam_stagger)) {
        return Err(SixfoldError::Options(format!(
            "seam stagger must be in [0, 0.5), got {}",
            opts.seam_stagger
        )));
    }
    Ok(())
}

/// The method on an existing seam-matched mesh (one [`PieceMesh`] per garment piece, in order):
/// everything after meshing. A curve leaving its triangle is
/// [`SixfoldError::CurveLeavesTriangle`] (with the boundary samples of that segment), which
/// [`sixfold`] answers by meshing again with denser sampling.
pub fn sixfold_on_mesh(
    garment: &Garment,
    mesh: &[PieceMesh],
    group: &Group,
    tile_mm: f64,
    opts: &SixfoldOptions,
) -> Result<SixfoldResult, SixfoldError> {
    let start = Instant::now();
    check_group(group)?;
    check_inputs(tile_mm, opts)?;
    if mesh.len() != garment.pieces.len() {
        return Err(SixfoldError::Options(format!(
            "the mesh has {} pieces but garment '{}' has {}",
            mesh.len(),
            garment.name,
            garment.pieces.len()
        )));
    }
    let edges = boundary_edges::fine_counts(garment, mesh, opts.curve_tolerance_mm);
    let pieces: Vec<assemble::PieceOutcome> = mesh
        .par_iter()
        .enumerate()
        .map(|(pi, pm)| assemble::piece(garment, pi, pm, &edges[pi], opts))
        .collect::<Result<_, _>>()?;
    let mut stats = SixfoldStats::default();
    let total_area: f64 = pieces.iter().map(|p| p.area_mm2).sum::<f64>().max(f64::MIN_POSITIVE);
    let weighted = |f: fn(&assemble::PieceOutcome) -> f64| {
        pieces.iter().map(|p| f(p) * p.area_mm2).sum::<f64>() / total_area
    };
    // Percentiles over the whole garment come from the pooled per-triangle values.
    let pooled = |f: fn(&assemble::PieceOutcome) -> &Vec<(f64, f64)>| {
        let mut all: Vec<(f64, f64)> = pieces.iter().flat_map(|p| f(p).iter().copied()).collect();
        assemble::weighted_percentile(&mut all, 0.95)
    };
    stats.triangles = pieces.iter().map(|p| p.coarse_triangles).sum();
    stats.output_triangles = pieces.iter().map(|p| p.param.triangles().len()).sum();
    stats.curved_triangles_refined = pieces.iter().map(|p| p.refined).sum();
    stats.mean_edge_mm = weighted(|p| p.mean_edge_mm);
    stats.conformal_p95_meshed = pooled(|p| &p.distortion_meshed);
    stats.conformal_p95_smoothed = pooled(|p| &p.distortion_smoothed);
    stats.conformal_p95_final = pooled(|p| &p.distortion_final);
    let sum = |f: fn(&assemble::PieceOutcome) -> seam_grading::Alignment| {
        pieces.iter().map(f).fold(seam_grading::Alignment::default(), |a, b| {
            seam_grading::Alignment { parallel: a.parallel + b.parallel, total: a.total + b.total }
        })
    };
    stats.seam_alignment_before = sum(|p| p.alignment_before).fraction();
    stats.seam_alignment_after = sum(|p| p.alignment_after).fraction();
    stats.timings.tiles_ms = start.elapsed().as_secs_f64() * 1e3;
    stats.timings.total_ms = stats.timings.tiles_ms;
    let parameterization = Parameterization::new(
        MethodName::Sixfold,
        group.name,
        group.lattice,
        tile_mm,
        pieces.into_iter().map(|p| p.param).collect::<Vec<PieceParam>>(),
    )?;
    Ok(SixfoldResult { parameterization, stats })
}
