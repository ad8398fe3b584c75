//! Assembly: the run folder's garment, meshed for the cloth solver, each piece placed in 3D,
//! its texture coordinates into its piece print, and every pair of seam vertices to sew.
//!
//! **Mesh.** `unseam_mesh::mesh_garment` at the drape spacing (coarser than the run's mesh; the
//! print is a texture, so the simulation mesh need not follow the parameterization). Its boundary
//! samples are seam-matched: both sides of a seam have the same number n of boundary edges at
//! equal normalised arclength s_k = k/n, so the seam's vertex pairs are exact: on side a the
//! vertex k (k = 0..=n, the last being the next segment's first vertex), on side b the vertex
//! n − k from b's start (b runs backwards), or k for a `same_direction` seam.
//!
//! **Texture coordinates** come from the piece image's frame (`unseam_param::PieceFrame`): a
//! vertex's uv is its position in the picture, u to the right, v down from the top (glTF), the
//! same rule as the run's `garment.glb` (`PieceFrame::texcoord` with v flipped).
//!
//! **3D start** by [`crate::placement::start_positions`], converted to metres.
//!
//! Invariants of the result: see [`crate::sewn`]; seam pairs are sorted, without duplicates and
//! without a vertex paired with itself (a dart's tip is the end of both its sides).

use crate::error::DrapeError;
use crate::placement::{Arrangement, start_positions};
use crate::run_folder::RunFolder;
use crate::sewn::{SeamPair, SewnGarment, SewnPiece};
use unseam_garment::{Garment, SegmentRef};
use unseam_mesh::{MeshOptions, PieceMesh};

/// The assembled garment and how it was placed.
#[derive(Debug, Clone)]
pub struct Assembled {
    /// Pieces and seams; positions at the 3D start.
    pub sewn: SewnGarment,
    /// Which rule made the start positions.
    pub arrangement: Arrangement,
}

/// Assemble a run folder's garment with a simulation mesh of spacing `spacing_mm`.
pub fn assemble(run: &RunFolder, spacing_mm: f64) -> Result<Assembled, DrapeError> {
    let g = &run.garment;
    let mesh = unseam_mesh::mesh_garment(g, &MeshOptions::with_spacing(spacing_mm))?;
    let rest: Vec<Vec<[f64; 2]>> =
        mesh.pieces.iter().map(|m| m.vertices.iter().map(|v| [v.x, v.y]).collect()).collect();
    let (start, arrangement) = start_positions(g, &rest);
    let mut pieces = Vec::with_capacity(g.pieces.len());
    for (i, piece) in g.pieces.iter().enumerate() {
        let m = &mesh.pieces[i];
        let frame = &run.frames[i];
        let uv = m
            .vertices
            .iter()
            .map(|&v| {
                let t = frame.texcoord(v);
                [t[0] as f32, (1.0 - t[1]) as f32]
            })
            .collect();
        pieces.push(SewnPiece {
            name: piece.name.clone(),
            texture_png: format!("pieces/{}.png", run.stems[i]),
            rest: rest[i].clone(),
            position: start[i].iter().map(|p| p.map(|c| c * 1e-3)).collect(),
            uv,
            triangles: m.triangles.clone(),
        });
    }
    let seams = seam_pairs(g, &mesh.pieces)?;
    Ok(Assembled { sewn: SewnGarment { pieces, seams }, arrangement })
}

/// First boundary vertex and edge count of a segment in its piece's mesh.
fn segment_run(m: &PieceMesh, segment: usize) -> Option<(usize, usize)> {
    let first = m.boundary.iter().position(|b| b.segment == segment)?;
    let n = m.boundary.iter().filter(|b| b.segment == segment).count();
    Some((first, n))
}

/// Every seam's vertex pairs (see the module documentation).
pub fn seam_pairs(g: &Garment, meshes: &[PieceMesh]) -> Result<Vec<SeamPair>, DrapeError> {
    let run = |r: SegmentRef| {
        meshes.get(r.piece).and_then(|m| segment_run(m, r.segment).map(|(f, n)| (m, f, n)))
    };
    let mut pairs = Vec::new();
    for seam in &g.seams {
        let (Some((ma, fa, na)), Some((mb, fb, nb))) = (run(seam.a), run(seam.b)) else {
            return Err(DrapeError::Options(format!(
                "seam {} – {} has a side without boundary samples",
                g.segment_name(seam.a),
                g.segment_name(seam.b)
            )));
        };
        if na != nb {
            return Err(DrapeError::Options(format!(
                "seam {} – {} has {na} and {nb} boundary edges on its sides; the mesh is not \
                 seam-matched",
                g.segment_name(seam.a),
                g.segment_name(seam.b)
            )));
        }
        let (la, lb) = (ma.boundary.len(), mb.boundary.len());
        for k in 0..=na {
            let va = (fa + k) % la;
            let vb = if seam.same_direction { (fb + k) % lb } else { (fb + na - k) % lb };
            let a = (seam.a.piece as u32, va as u32);
            let b = (seam.b.piece as u32, vb as u32);
            if a == b {
                continue;
            }
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            pairs.push(SeamPair { a, b });
        }
    }
    pairs.sort_by_key(|p| (p.a, p.b));
    pairs.dedup();
    Ok(pairs)
}
