//! The options of method `sixfold`, their defaults, and the check that refuses unusable ones
//! before any work (a tile size that is not a positive number, a stagger of half an edge or
//! more).

use super::error::SixfoldError;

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
    /// Re-mesh (up to [`MAX_CALIBRATION_ROUNDS`](super::MAX_CALIBRATION_ROUNDS) times) with the spacing corrected until the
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

/// Refuse a tile size or option the method cannot use, naming it.
pub(crate) fn check_inputs(tile_mm: f64, opts: &SixfoldOptions) -> Result<(), SixfoldError> {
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
