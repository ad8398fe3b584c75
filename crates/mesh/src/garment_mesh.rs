//! Mesh a whole garment: seam-matched boundary samples, then a quality triangulation of every
//! piece (in parallel), with statistics that say what happened.
//!
//! If a piece's sampled boundary crosses itself (two curves closer than the spacing, e.g. near a
//! dart tip), the segments at the crossing — and their seam partners, so the seam correspondence
//! survives — get twice as many samples and the piece is tried again, up to
//! [`MAX_RESAMPLING_ROUNDS`] times; then the crossing is an error naming both segments.

use crate::error::MeshError;
use crate::options::MeshOptions;
use crate::quality::{
    SHARP_CORNER_FACTOR, SHARP_CORNER_REACH, SharpCorner, min_angle_deg, sharp_corners,
    triangle_signed_area,
};
use crate::sampling::{
    BoundarySamples, BoundaryVertex, edge_counts, equalise_seams, grade, sample_with_counts,
};
use crate::triangulate::{LoopError, triangulate_loop};
use rayon::prelude::*;
use serde::Serialize;
use unseam_garment::Garment;
use unseam_geom::Point;

/// How many times the sampling around a boundary self-crossing is doubled before giving up.
pub const MAX_RESAMPLING_ROUNDS: usize = 6;

/// The triangulation of one piece.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceMesh {
    /// Vertex positions (mm). Vertices `0..boundary.len()` are the boundary samples in
    /// counter-clockwise loop order; Steiner points follow.
    pub vertices: Vec<Point>,
    /// Counter-clockwise triangles (vertex indices).
    pub triangles: Vec<[u32; 3]>,
    /// Where each boundary vertex lies; `boundary[i].vertex == i`.
    pub boundary: Vec<BoundaryVertex>,
}

/// Statistics of one piece's mesh.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PieceStats {
    /// Piece name.
    pub name: String,
    /// Vertices.
    pub vertices: usize,
    /// Boundary vertices.
    pub boundary_vertices: usize,
    /// Triangles.
    pub triangles: usize,
    /// Smallest triangle angle (degrees).
    pub min_angle_deg: f64,
    /// Smallest angle over triangles with no vertex within
    /// [`SHARP_CORNER_REACH`](crate::quality::SHARP_CORNER_REACH) boundary steps of a sharp corner.
    pub min_angle_away_from_sharp_corners_deg: f64,
    /// Sum of triangle areas (mm²).
    pub mesh_area_mm2: f64,
    /// Area enclosed by the exact boundary curves (mm²).
    pub exact_area_mm2: f64,
    /// Boundary vertices too sharp for the angle limit (interior angle below
    /// [`SHARP_CORNER_FACTOR`](crate::quality::SHARP_CORNER_FACTOR) × the limit).
    pub sharp_corners: Vec<SharpCorner>,
    /// Rounds of local resampling needed to make the sampled boundary simple (usually 0).
    pub resampling_rounds: usize,
}

/// Statistics of a garment's mesh.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MeshStats {
    /// Boundary spacing used (mm).
    pub spacing_mm: f64,
    /// Angle limit used (degrees).
    pub min_angle_limit_deg: f64,
    /// Triangle area limit used (mm²).
    pub max_area_mm2: f64,
    /// Pieces.
    pub pieces: usize,
    /// Vertices over all pieces.
    pub vertices: usize,
    /// Triangles over all pieces.
    pub triangles: usize,
    /// Smallest triangle angle over all pieces (degrees).
    pub min_angle_deg: f64,
    /// Smallest angle over triangles not touching a sharp corner (degrees).
    pub min_angle_away_from_sharp_corners_deg: f64,
    /// Per-piece statistics, in garment order.
    pub per_piece: Vec<PieceStats>,
}

/// The triangulation of every piece of a garment (same order as `Garment::pieces`).
#[derive(Debug, Clone, PartialEq)]
pub struct GarmentMesh {
    /// One mesh per piece.
    pub pieces: Vec<PieceMesh>,
    /// What the meshing produced.
    pub stats: MeshStats,
}

/// Sample every boundary with seam-matched counts and triangulate every piece.
pub fn mesh_garment(g: &Garment, opts: &MeshOptions) -> Result<GarmentMesh, MeshError> {
    mesh_garment_within_sagitta(g, opts, None)
}

/// [`mesh_garment`], with curved segments sampled finely enough that every boundary chord strays
/// at most about `max_sagitta_mm` from its exact curve (opt-in: `None` is [`mesh_garment`]).
/// For measuring the print on the exact seam curves; it changes the mesh, so runs that use it
/// are not comparable to the default meshes byte for byte.
pub fn mesh_garment_within_sagitta(
    g: &Garment,
    opts: &MeshOptions,
    max_sagitta_mm: Option<f64>,
) -> Result<GarmentMesh, MeshError> {
    opts.validate()?;
    if let Some(d) = max_sagitta_mm.filter(|d| !(d.is_finite() && *d > 0.0)) {
        return Err(MeshError::InvalidOptions(format!(
            "the sagitta bound must be a positive number of mm, got {d}"
        )));
    }
    let mut counts = edge_counts(g, opts, max_sagitta_mm)?;
    let mut rounds = vec![0usize; g.pieces.len()];
    let mut done: Vec<Option<PieceMesh>> = vec![None; g.pieces.len()];
    loop {
        let samples = sample_with_counts(g, &counts);
        let todo: Vec<usize> = (0..g.pieces.len()).filter(|&i| done[i].is_none()).collect();
        if todo.is_empty() {
            break;
        }
        let results: Vec<(usize, Result<PieceMesh, LoopError>)> =
            todo.par_iter().map(|&pi| (pi, mesh_piece(&samples, pi, opts))).collect();
        let mut changed = false;
        for (pi, result) in results {
            match result {
                Ok(mesh) => done[pi] = Some(mesh),
                Err(LoopError::Crossing(edges)) => {
                    let piece = &samples.pieces[pi];
                    let segs: Vec<usize> =
                        edges.iter().map(|&e| piece.boundary[e].segment).collect();
                    if rounds[pi] >= MAX_RESAMPLING_ROUNDS {
                        let name = |s: usize| g.pieces[pi].boundary[s].id.clone();
                        let first = segs[0];
                        let other = segs.iter().copied().find(|&s| s != first).unwrap_or(first);
                        return Err(MeshError::BoundaryCrossing {
                            piece: g.pieces[pi].name.clone(),
                            segment_a: name(first),
                            segment_b: name(other),
                            samples: piece.points.len(),
                        });
                    }
                    rounds[pi] += 1;
                    for s in segs {
                        counts[pi][s] = counts[pi][s].saturating_mul(2);
                    }
                    changed = true;
                }
                Err(LoopError::Coincident(v)) => {
                    let seg = samples.pieces[pi].boundary[v].segment;
                    return Err(MeshError::CoincidentSamples {
                        piece: g.pieces[pi].name.clone(),
                        segment: g.pieces[pi].boundary[seg].id.clone(),
                    });
                }
                Err(LoopError::Spade(reason)) => {
                    return Err(MeshError::Triangulation {
                        piece: g.pieces[pi].name.clone(),
                        reason,
                    });
                }
            }
        }
        if changed {
            // Doubling one side of a seam doubles its partner too; a piece already meshed
            // whose counts grew must be meshed again.
            equalise_seams(g, &mut counts);
            if opts.grade_joints {
                grade(g, &mut counts);
            }
            for (pi, slot) in done.iter_mut().enumerate() {
                if let Some(m) = slot {
                    if m.boundary.len() != counts[pi].iter().sum::<usize>() {
                        *slot = None;
                    }
                }
            }
        }
    }
    let pieces: Vec<PieceMesh> = done.into_iter().flatten().collect();
    let stats = garment_stats(g, &pieces, opts, &rounds);
    Ok(GarmentMesh { pieces, stats })
}

/// Triangulate one piece of an existing garment mesh again inside its boundary samples, with
/// other options (e.g. another interior lattice spacing for this piece alone).
///
/// The boundary vertices, their order, indices `0..boundary.len()` and their [`BoundaryVertex`]
/// records are kept exactly, so seam matching with the other pieces is untouched; only the
/// boundary row, the lattice and the refined band inside follow `opts.spacing_mm` (the boundary
/// counts that `opts` would give are not used).
pub fn remesh_piece_interior(
    g: &Garment,
    pi: usize,
    piece: &PieceMesh,
    opts: &MeshOptions,
) -> Result<PieceMesh, MeshError> {
    opts.validate()?;
    let name = || g.pieces.get(pi).map_or_else(|| format!("#{pi}"), |p| p.name.clone());
    let n = piece.boundary.len();
    let loop_points = piece.vertices.get(..n).ok_or_else(|| MeshError::Triangulation {
        piece: name(),
        reason: format!("the mesh has {} vertices but {n} boundary samples", piece.vertices.len()),
    })?;
    let segment_id = |v: usize| {
        let seg = piece.boundary.get(v).map_or(0, |b| b.segment);
        g.pieces
            .get(pi)
            .and_then(|p| p.boundary.get(seg))
            .map_or_else(String::new, |s| s.id.clone())
    };
    match triangulate_loop(loop_points, opts) {
        Ok(m) => Ok(PieceMesh {
            vertices: m.vertices,
            triangles: m.triangles,
            boundary: piece.boundary.clone(),
        }),
        Err(LoopError::Crossing(edges)) => {
            let first = edges.first().copied().unwrap_or(0);
            let other = edges.iter().copied().find(|&e| e != first).unwrap_or(first);
            Err(MeshError::BoundaryCrossing {
                piece: name(),
                segment_a: segment_id(first),
                segment_b: segment_id(other),
                samples: n,
            })
        }
        Err(LoopError::Coincident(v)) => {
            Err(MeshError::CoincidentSamples { piece: name(), segment: segment_id(v) })
        }
        Err(LoopError::Spade(reason)) => Err(MeshError::Triangulation { piece: name(), reason }),
    }
}

fn mesh_piece(
    samples: &BoundarySamples,
    pi: usize,
    opts: &MeshOptions,
) -> Result<PieceMesh, LoopError> {
    let s = &samples.pieces[pi];
    let m = triangulate_loop(&s.points, opts)?;
    Ok(PieceMesh { vertices: m.vertices, triangles: m.triangles, boundary: s.boundary.clone() })
}

/// Statistics of one piece's mesh.
pub fn piece_stats(g: &Garment, pi: usize, mesh: &PieceMesh, limit_deg: f64) -> PieceStats {
    let n = mesh.boundary.len();
    let segment_of: Vec<usize> = mesh.boundary.iter().map(|b| b.segment).collect();
    let sharp = sharp_corners(&mesh.vertices[..n], &segment_of, SHARP_CORNER_FACTOR * limit_deg);
    // Boundary vertices within SHARP_CORNER_REACH steps of a sharp corner.
    let mut is_sharp = vec![false; n];
    for c in &sharp {
        let reach = SHARP_CORNER_REACH.min(n / 2);
        for d in 0..=2 * reach {
            is_sharp[(c.vertex as usize + n + d - reach) % n] = true;
        }
    }
    let mut min_all = f64::INFINITY;
    let mut min_away = f64::INFINITY;
    let mut area = 0.0;
    for t in &mesh.triangles {
        let p = t.map(|i| mesh.vertices[i as usize]);
        let a = min_angle_deg(p);
        min_all = min_all.min(a);
        if !t.iter().any(|&i| (i as usize) < n && is_sharp[i as usize]) {
            min_away = min_away.min(a);
        }
        area += triangle_signed_area(p);
    }
    PieceStats {
        name: g.pieces[pi].name.clone(),
        vertices: mesh.vertices.len(),
        boundary_vertices: n,
        triangles: mesh.triangles.len(),
        min_angle_deg: min_all,
        min_angle_away_from_sharp_corners_deg: min_away,
        mesh_area_mm2: area,
        exact_area_mm2: g.pieces[pi].area(),
        sharp_corners: sharp,
        resampling_rounds: 0,
    }
}

fn garment_stats(
    g: &Garment,
    pieces: &[PieceMesh],
    opts: &MeshOptions,
    rounds: &[usize],
) -> MeshStats {
    let per_piece: Vec<PieceStats> = pieces
        .iter()
        .enumerate()
        .map(|(pi, m)| PieceStats {
            resampling_rounds: rounds[pi],
            ..piece_stats(g, pi, m, opts.min_angle_deg)
        })
        .collect();
    MeshStats {
        spacing_mm: opts.spacing_mm,
        min_angle_limit_deg: opts.min_angle_deg,
        max_area_mm2: opts.max_area(),
        pieces: pieces.len(),
        vertices: per_piece.iter().map(|p| p.vertices).sum(),
        triangles: per_piece.iter().map(|p| p.triangles).sum(),
        min_angle_deg: per_piece.iter().map(|p| p.min_angle_deg).fold(f64::INFINITY, f64::min),
        min_angle_away_from_sharp_corners_deg: per_piece
            .iter()
            .map(|p| p.min_angle_away_from_sharp_corners_deg)
            .fold(f64::INFINITY, f64::min),
        per_piece,
    }
}
