//! The naive baseline: every piece cut from ordinary printed yardage.
//!
//! This is what a garment gets today when its pieces are laid on a printed bolt and cut: the
//! print runs straight along the fabric's grain in every piece, at its nominal size, and
//! nothing relates one piece's print to its neighbour's across a seam. Every comparison starts
//! from it (thesis ch. 1: seam breaks of the order of the tile size).
//!
//! Layout: pieces in garment order are placed side by side along the bolt (+x), each shifted so
//! its exact bounding box starts at the running cursor, with [`NAIVE_GAP_MM`] between pieces;
//! rotation 0 (the garment model carries no grainline, so the grain is the pattern's y axis).
//! The pattern point of a mm point is then uv = (xy − piece_min + (cursor, 0)) / tile_mm — a
//! translation and a uniform scale, so scale is 1 and the conformal ratio 1 everywhere, no
//! triangle flips, and the pieces do not share pattern (each sits on its own stretch of
//! yardage, as when cut).

use unseam_garment::Garment;
use unseam_mesh::{GarmentMesh, MeshError, MeshOptions, mesh_garment};
use unseam_param::{MethodName, ParamError, Parameterization, PieceParam};
use unseam_wallpaper::Group;

/// Gap between neighbouring pieces on the yardage, mm.
pub const NAIVE_GAP_MM: f64 = 20.0;

/// Options of the naive method.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NaiveOptions {
    /// The mesh the pattern points are given on. Default [`MeshOptions::default`].
    pub mesh: MeshOptions,
}

/// Why the naive method failed: the garment could not be meshed, or the mapped mesh broke the
/// parameterization's invariants (a non-finite pattern point from a degenerate tile size).
#[derive(Debug, thiserror::Error)]
pub enum NaiveError {
    /// Meshing the garment failed.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// The parameterization was refused by its checking constructor.
    #[error(transparent)]
    Param(#[from] ParamError),
}

/// Mesh the garment with `opts.mesh`, then [`naive`].
pub fn run(
    garment: &Garment,
    group: &Group,
    tile_mm: f64,
    opts: &NaiveOptions,
) -> Result<Parameterization, NaiveError> {
    let mesh = mesh_garment(garment, &opts.mesh)?;
    Ok(naive(garment, &mesh, group, tile_mm)?)
}

/// Map every piece of `mesh` (one per garment piece, in garment order) as cut from yardage.
pub fn naive(
    garment: &Garment,
    mesh: &GarmentMesh,
    group: &Group,
    tile_mm: f64,
) -> Result<Parameterization, ParamError> {
    let mut cursor = 0.0;
    let pieces = garment
        .pieces
        .iter()
        .zip(&mesh.pieces)
        .map(|(piece, pm)| {
            let (min, max) = piece.bounding_box();
            // The translation taking the piece's box corner to its place on the bolt.
            let offset = unseam_geom::Vec2::new(cursor - min.x, -min.y);
            cursor += (max.x - min.x) + NAIVE_GAP_MM;
            let uv = pm
                .triangles
                .iter()
                .map(|t| {
                    t.map(|i| ((pm.vertices[i as usize] + offset).to_vec2() / tile_mm).to_point())
                })
                .collect();
            PieceParam::new(piece.name.clone(), pm.vertices.clone(), pm.triangles.clone(), uv)
        })
        .collect::<Result<Vec<_>, _>>()?;
    Parameterization::new(MethodName::Naive, group.name, group.lattice, tile_mm, pieces)
}
