//! The cotangent Laplacian of a planar triangle mesh (the stiffness matrix of piecewise-linear
//! finite elements; Pinkall–Polthier, as used for the harmonic maps of thesis 4.2.2 and 5.5).
//!
//! L_ij = −½ (cot α_ij + cot β_ij) for an edge ij with opposite angles α, β; L_ii = −Σ_j L_ij.
//! So L is symmetric positive semi-definite, constants span its null space on a connected mesh,
//! and L·f vanishes at every interior vertex for f linear (linear precision) on any planar mesh,
//! Delaunay or not. Cotangents are scale-free, so the matrix is the same at any unit.

use crate::error::MeshError;
use faer::sparse::{SparseColMat, Triplet};
use unseam_geom::Point;

/// Where |e1 × e2| in cot = (e1 · e2) / |e1 × e2| is evaluated. Mathematically it is twice the
/// triangle's area at every corner; in floating point the two choices round differently in the
/// last bits, and each caller keeps the rounding its results were measured with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CrossAt {
    /// Once per triangle, at its first corner (the Laplacian's and the piece maps' convention).
    #[default]
    FirstCorner,
    /// At each corner from that corner's own edge vectors (the sixfold curved-boundary patches).
    EachCorner,
}

/// The cotangent weight ½(cot α) each triangle contributes to its three edges, as
/// `(i, j, w)` for the edges (b,c), (c,a), (a,b) opposite corners a, b, c.
pub(crate) fn cotan_weights(
    vertices: &[Point],
    triangles: &[[u32; 3]],
    cross_at: CrossAt,
) -> Result<Vec<(u32, u32, f64)>, MeshError> {
    let mut out = Vec::with_capacity(3 * triangles.len());
    for (ti, t) in triangles.iter().enumerate() {
        for &i in t {
            if i as usize >= vertices.len() {
                return Err(MeshError::VertexOutOfRange { index: i, len: vertices.len() });
            }
        }
        let p = t.map(|i| vertices[i as usize]);
        let double_area = (p[1] - p[0]).cross(p[2] - p[0]);
        let degenerate = MeshError::DegenerateTriangle {
            triangle: ti,
            a: t[0],
            b: t[1],
            c: t[2],
            area: 0.5 * double_area,
        };
        if !(double_area.is_finite() && double_area.abs() > 0.0) {
            return Err(degenerate);
        }
        for k in 0..3 {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            // cot of the angle at corner k = (e1·e2) / |e1×e2|, e1, e2 the edges leaving corner k;
            // |e1×e2| is twice the triangle's area for every corner.
            let e1 = p[i] - p[k];
            let e2 = p[j] - p[k];
            let cross = match cross_at {
                CrossAt::FirstCorner => double_area.abs(),
                CrossAt::EachCorner => e1.cross(e2).abs(),
            };
            if cross == 0.0 {
                return Err(degenerate);
            }
            out.push((t[i], t[j], 0.5 * (e1.dot(e2) / cross)));
        }
    }
    Ok(out)
}

/// The n×n cotangent Laplacian (positive semi-definite sign convention) of a triangle mesh with
/// n = `vertices.len()`.
pub fn cotan_laplacian(
    vertices: &[Point],
    triangles: &[[u32; 3]],
) -> Result<SparseColMat<usize, f64>, MeshError> {
    let weights = cotan_weights(vertices, triangles, CrossAt::FirstCorner)?;
    let mut entries = Vec::with_capacity(4 * weights.len());
    for &(i, j, w) in &weights {
        let (i, j) = (i as usize, j as usize);
        entries.push(Triplet::new(i, j, -w));
        entries.push(Triplet::new(j, i, -w));
        entries.push(Triplet::new(i, i, w));
        entries.push(Triplet::new(j, j, w));
    }
    let n = vertices.len();
    SparseColMat::try_new_from_triplets(n, n, &entries)
        .map_err(|e| MeshError::Singular(format!("cannot assemble the Laplacian: {e:?}")))
}
