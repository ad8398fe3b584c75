//! Stages 6–7 of method `shape`: folded triangles and flipped corners of the harmonic map, the
//! foldover-free untangling ([`untangle`]) when it folds — over the same shared unknowns, so
//! seams stay exact — and the same counts after; the per-vertex pattern points of the result.

use super::harmonic::vertex_uv;
use super::quality;
use super::roles::Roles;
use super::untangle::{UntanglePiece, UntangleRound, untangle};
use std::time::Instant;
use unseam_geom::Point;
use unseam_mesh::GarmentMesh;

/// The counts before and after untangling, and the final pattern points.
pub(crate) struct Untangled {
    /// Corners whose convexity flipped at the boundary positions (before the harmonic map).
    pub corner_violations_boundary: usize,
    /// Folded triangles of the harmonic solve.
    pub folds_first_solve: usize,
    /// Corners flipped by the harmonic map.
    pub corner_violations_harmonic: usize,
    /// The untangling rounds.
    pub rounds: Vec<UntangleRound>,
    /// Untangling wall time, seconds.
    pub seconds: f64,
    /// Folded triangles left, per piece.
    pub folds: Vec<usize>,
    /// Corners flipped in the final map.
    pub corner_violations_final: usize,
    /// Final pattern point of every vertex, per piece.
    pub uv: Vec<Vec<Point>>,
}

/// Corners flipped with the boundary at `bnd` and the interior at its rigid placement.
pub(crate) fn boundary_corner_violations(
    mesh: &GarmentMesh,
    rigid: &[Vec<Point>],
    bnd: &[Vec<Point>],
) -> usize {
    (0..mesh.pieces.len())
        .map(|p| {
            let mut full = rigid[p].clone();
            full[..bnd[p].len()].copy_from_slice(&bnd[p]);
            quality::corner_violations(&mesh.pieces[p], &full).len()
        })
        .sum()
}

/// Measure the harmonic solution `x`, untangle it in place if it folds, measure again.
pub(crate) fn untangle_folds(
    mesh: &GarmentMesh,
    roles: &Roles,
    x: &mut [Point],
    tile_mm: f64,
    corner_violations_boundary: usize,
) -> Untangled {
    let np = mesh.pieces.len();
    let roles = &roles.roles;
    let count_folds = |x: &[Point]| -> Vec<usize> {
        (0..np)
            .map(|p| quality::folded_triangles(&mesh.pieces[p], &vertex_uv(&roles[p], x)).len())
            .collect()
    };
    let folds_first_solve: usize = count_folds(x).iter().sum();
    let corner_violations_harmonic: usize = (0..np)
        .map(|p| quality::corner_violations(&mesh.pieces[p], &vertex_uv(&roles[p], x)).len())
        .sum();
    let t_u = Instant::now();
    let rounds = if folds_first_solve > 0 {
        let pieces: Vec<UntanglePiece<'_>> =
            (0..np).map(|p| UntanglePiece { mesh: &mesh.pieces[p], roles: &roles[p] }).collect();
        untangle(&pieces, x, tile_mm)
    } else {
        Vec::new()
    };
    let seconds = t_u.elapsed().as_secs_f64();
    let folds = count_folds(x);
    let uv: Vec<Vec<Point>> = roles.iter().map(|r| vertex_uv(r, x)).collect();
    let corner_violations_final: usize =
        (0..np).map(|p| quality::corner_violations(&mesh.pieces[p], &uv[p]).len()).sum();
    Untangled {
        corner_violations_boundary,
        folds_first_solve,
        corner_violations_harmonic,
        rounds,
        seconds,
        folds,
        corner_violations_final,
        uv,
    }
}
