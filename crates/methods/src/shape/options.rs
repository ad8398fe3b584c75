//! The options of method `shape`: how seams and unsewn boundaries enter the harmonic map, the
//! seam curve's shape, the mesh, the integer-search budget, and whether a folded map may be
//! returned (for measuring).

use super::boundary::SeamCurve;
use super::lattice_search::SearchBudget;
use unseam_mesh::MeshOptions;

/// How seams enter the harmonic map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeamMode {
    /// One unknown per seam vertex pair, related by the transfer (thesis 5.5.2; default).
    #[default]
    Transfer,
    /// Seam vertices pinned at their placed positions (the thesis's comparison, Fig. 5.10).
    Fixed,
}

/// How unsewn boundaries (hems, necklines) enter the harmonic map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FreeBoundary {
    /// Pinned at the rigid shape plus interpolated corner displacements (thesis 5.5.1).
    Pinned,
    /// Natural boundary condition on the displacement from the rigid placement (default).
    #[default]
    Natural,
}

/// Options of the method (defaults: transfer seams, blended seam curves, natural free
/// boundaries, 5 mm / 28° mesh, exact search budget, untangle folds, fail on folds left).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShapeOptions {
    /// Seam handling in the harmonic map. Default [`SeamMode::Transfer`].
    pub seams: SeamMode,
    /// Seam curve shape in pattern space. Default [`SeamCurve::Blend`].
    pub seam_curve: SeamCurve,
    /// Unsewn boundary handling. Default [`FreeBoundary::Natural`].
    pub free_boundary: FreeBoundary,
    /// Meshing options (default 5 mm, 28°).
    pub mesh: MeshOptions,
    /// Integer-search budget shared by both integer stages.
    pub budget: SearchBudget,
    /// Return a folded map instead of failing (for measuring; default false).
    pub allow_folds: bool,
}
