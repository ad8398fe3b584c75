//! Options of the meshing stage: boundary spacing, the triangle-quality target and the area limit.
//!
//! One options struct for the whole stage (lyon's `FillOptions` habit): the same numbers drive the
//! seam-matched boundary sampling (thesis 4.2, 5.4) and the Delaunay refinement, so that the
//! boundary spacing suits the triangle size.

use crate::error::MeshError;

/// How to sample boundaries and triangulate pieces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshOptions {
    /// Target distance between consecutive boundary samples, and the target triangle edge length
    /// inside the pieces (mm). Default 5 mm.
    pub spacing_mm: f64,
    /// Refinement aims for no triangle angle below this (degrees). Spade's Ruppert/Chew refinement
    /// terminates reliably up to about 30°; default 28°. Input corners sharper than this are
    /// reported in the statistics, not fought.
    pub min_angle_deg: f64,
    /// Every segment gets at least this many samples strictly between its endpoints, i.e. at least
    /// `min_samples_per_segment + 1` boundary edges. Default 1 (a short segment still bends the
    /// mesh boundary once, and both sides of a seam always have an interior vertex to match).
    pub min_samples_per_segment: usize,
    /// Largest triangle area the refinement accepts (mm²). `None` (the default) derives it from the
    /// spacing: [`MeshOptions::AREA_FACTOR`] times the area √3/4·h² of the equilateral triangle of
    /// side h, which makes interior edges about as long as boundary edges.
    pub max_area_mm2: Option<f64>,
    /// Grade the boundary counts at segment joints (edges meeting at a joint within
    /// a length ratio of 1.5 (`MAX_EDGE_RATIO`), carried across seams) so refinement
    /// reaches the angle limit next to short segments. Default true. Off, every segment gets
    /// ⌈L/h⌉ edges (at least `min_samples_per_segment + 1`, the larger over each seam) and a short
    /// segment stays one edge or a few: the boundary spacing stays ≈ h everywhere, at the price of
    /// a few triangles below the angle limit at joints with short segments.
    pub grade_joints: bool,
    /// How the interior is filled. Default [`Interior::Refined`].
    pub interior: Interior,
}

/// How a piece's interior is filled with vertices.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Interior {
    /// Steiner points from spade's quality refinement only (angle and area limits).
    Refined,
    /// First the points of an equilateral lattice of side `spacing_mm` (rows along x) inside the
    /// piece at least `clearance × spacing_mm` from the boundary, then the quality refinement;
    /// interior triangles are exactly equilateral and only a band along the boundary is graded.
    Lattice {
        /// Clearance from the sampled boundary, in units of the spacing (≥ 0; about 0.5 suits,
        /// about 1.4 with `boundary_row`).
        clearance: f64,
        /// Also put one vertex per boundary edge at the apex of the equilateral triangle erected
        /// inwards on it (where it fits), so that the triangles on the fixed boundary can be
        /// equilateral and the irregular transition to the lattice lies among free vertices.
        boundary_row: bool,
    },
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            spacing_mm: 5.0,
            min_angle_deg: 28.0,
            min_samples_per_segment: 1,
            max_area_mm2: None,
            grade_joints: true,
            interior: Interior::Refined,
        }
    }
}

impl MeshOptions {
    /// Factor on √3/4·h² giving the default area limit. Refinement splits every triangle above the
    /// limit, so accepted triangles end up with areas between about a quarter of it and all of
    /// it; 1.5 puts the mean edge length close to h (measured on the GarmentCode garments).
    pub const AREA_FACTOR: f64 = 1.5;

    /// Options with this spacing and every other field at its default.
    pub fn with_spacing(spacing_mm: f64) -> Self {
        MeshOptions { spacing_mm, ..MeshOptions::default() }
    }

    /// The area limit actually used (mm²).
    pub fn max_area(&self) -> f64 {
        self.max_area_mm2
            .unwrap_or(Self::AREA_FACTOR * 3f64.sqrt() / 4.0 * self.spacing_mm * self.spacing_mm)
    }

    /// Check that the options can be used: positive finite spacing and area, an angle limit in
    /// (0°, 34°] (above that refinement need not terminate).
    pub fn validate(&self) -> Result<(), MeshError> {
        if !(self.spacing_mm.is_finite() && self.spacing_mm > 0.0) {
            return Err(MeshError::InvalidOptions(format!(
                "spacing must be a positive number of mm, got {}",
                self.spacing_mm
            )));
        }
        if !(self.min_angle_deg.is_finite()
            && self.min_angle_deg > 0.0
            && self.min_angle_deg <= 34.0)
        {
            return Err(MeshError::InvalidOptions(format!(
                "minimum angle must be in (0°, 34°] (refinement need not terminate above), got {}°",
                self.min_angle_deg
            )));
        }
        if let Interior::Lattice { clearance, .. } = self.interior {
            if !(clearance.is_finite() && clearance >= 0.0) {
                return Err(MeshError::InvalidOptions(format!(
                    "lattice clearance must be a non-negative multiple of the spacing, got {clearance}"
                )));
            }
        }
        let area = self.max_area();
        if !(area.is_finite() && area > 0.0) {
            return Err(MeshError::InvalidOptions(format!(
                "maximum triangle area must be a positive number of mm², got {area}"
            )));
        }
        Ok(())
    }
}
