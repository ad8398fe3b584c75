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
//!    than [`scale_fit::PIECE_SCALE_TOLERANCE`] gets its own interior spacing inside its unchanged,
//!    seam-matched boundary samples (a 1-D search, [`scale_fit::refit_pieces`]);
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

pub(crate) mod curved_boundary;
pub(crate) mod seam_grading;
pub(crate) mod smoothing;
pub(crate) mod triangle_tiles;

mod assemble;
mod boundary_edges;
mod error;
mod options;
mod scale_fit;
mod short_edges;
mod stats;

pub use error::SixfoldError;
pub use options::SixfoldOptions;
pub use stats::{SixfoldResult, SixfoldStats, SixfoldTimings};

use crate::warning::{MethodWarning, SeamBreak};
use options::check_inputs;
use rayon::prelude::*;
use scale_fit::{median_scale, output_median_scale};
use std::time::Instant;
use unseam_garment::Garment;
use unseam_mesh::{Interior, MeshOptions, PieceMesh, mesh_garment};
use unseam_param::{MethodName, Parameterization, PieceParam};
use unseam_wallpaper::{Group, GroupName};

/// Re-meshing rounds that correct the spacing towards the nominal tile size.
pub const MAX_CALIBRATION_ROUNDS: usize = 5;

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
                let scale = output_median_scale(result.parameterization.pieces(), tile_mm);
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

/// The per-piece scale fit ([`scale_fit::refit_pieces`]) and the garment assembled again on the
/// refitted meshes, kept only if its median scale is at least as close to 1 as `result`'s.
fn fit_pieces(
    garment: &Garment,
    group: &Group,
    tile_mm: f64,
    opts: &SixfoldOptions,
    mesh_opts: &MeshOptions,
    pieces: Vec<PieceMesh>,
    (error, result): (f64, SixfoldResult),
) -> Result<SixfoldResult, SixfoldError> {
    let Some(pieces) = scale_fit::refit_pieces(garment, tile_mm, opts, mesh_opts, pieces, &result)
    else {
        return Ok(result);
    };
    let fitted = sixfold_on_mesh(garment, &pieces, group, tile_mm, opts)?;
    let fitted_error = (output_median_scale(fitted.parameterization.pieces(), tile_mm) - 1.0).abs();
    Ok(if fitted_error <= error { fitted } else { result })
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
    let mut stats = stats::summarise(&pieces);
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

/// The seams `sixfold` leaves discontinuous: under p6 (no reflections; p6m has them) every
/// right-to-wrong seam, which only a reflection can carry the print across.
pub(crate) fn warnings(garment: &Garment, group: GroupName) -> Vec<MethodWarning> {
    if group != GroupName::P6 {
        return Vec::new();
    }
    garment
        .seams
        .iter()
        .filter(|s| s.same_direction)
        .map(|s| MethodWarning::SeamNotContinuous {
            seam: format!("{} ~ {}", garment.segment_name(s.a), garment.segment_name(s.b)),
            why: SeamBreak::FoldsBack { group },
        })
        .collect()
}
