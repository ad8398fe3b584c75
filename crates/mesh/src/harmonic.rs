//! Harmonic maps by the Dirichlet problem on the cotangent Laplacian (thesis 4.2.2 and 5.5: fix the
//! texture coordinates of some vertices, solve for the rest).
//!
//! With vertices split into free (I) and fixed (B), the harmonic extension solves
//! L_II x_I = −L_IB x_B. L_II is symmetric positive definite when every connected part of the mesh
//! has a fixed vertex, so it is factored once by faer's sparse Cholesky (symbolic analysis with a
//! fill-reducing ordering, then numeric LLᵀ); [`HarmonicSolver`] keeps that factor and solves any
//! number of right-hand sides — u and v of a map are two columns of one solve.

use crate::error::MeshError;
use crate::laplacian::cotan_weights;
use faer::Mat;
use faer::Side;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMat, Triplet};
use kurbo::Point;

const NOT_FREE: usize = usize::MAX;

/// A factored Dirichlet problem on one mesh with one set of fixed vertices.
#[derive(Debug, Clone)]
pub struct HarmonicSolver {
    n: usize,
    fixed: Vec<u32>,
    free: Vec<u32>,
    /// (free row, fixed slot, L_if): the coupling block L_IB.
    coupling: Vec<(usize, usize, f64)>,
    llt: Llt<usize, f64>,
}

impl HarmonicSolver {
    /// Assemble and factor L_II for a mesh with the given fixed vertices (their values come later).
    pub fn new(
        vertices: &[Point],
        triangles: &[[u32; 3]],
        fixed_vertices: &[u32],
    ) -> Result<Self, MeshError> {
        let n = vertices.len();
        let mut slot = vec![NOT_FREE; n];
        for (k, &v) in fixed_vertices.iter().enumerate() {
            let i = v as usize;
            if i >= n {
                return Err(MeshError::VertexOutOfRange { index: v, len: n });
            }
            if slot[i] != NOT_FREE {
                return Err(MeshError::FixedTwice(v));
            }
            slot[i] = k;
        }
        let mut free_index = vec![NOT_FREE; n];
        let mut free = Vec::with_capacity(n.saturating_sub(fixed_vertices.len()));
        for i in 0..n {
            if slot[i] == NOT_FREE {
                free_index[i] = free.len();
                free.push(i as u32);
            }
        }
        let weights = cotan_weights(vertices, triangles)?;
        let mut entries = Vec::with_capacity(4 * weights.len());
        let mut coupling = Vec::new();
        let mut diagonal = vec![0.0; free.len()];
        for &(i, j, w) in &weights {
            let (i, j) = (i as usize, j as usize);
            for (a, b) in [(i, j), (j, i)] {
                let fa = free_index[a];
                if fa == NOT_FREE {
                    continue;
                }
                entries.push(Triplet::new(fa, fa, w));
                diagonal[fa] += w;
                match free_index[b] {
                    NOT_FREE => coupling.push((fa, slot[b], -w)),
                    fb => entries.push(Triplet::new(fa, fb, -w)),
                }
            }
        }
        if let Some(k) = diagonal.iter().position(|&d| d == 0.0) {
            return Err(MeshError::Singular(format!("free vertex {} is in no triangle", free[k])));
        }
        let m = free.len();
        let l_ii = SparseColMat::<usize, f64>::try_new_from_triplets(m, m, &entries)
            .map_err(|e| MeshError::Singular(format!("cannot assemble L_II: {e:?}")))?;
        let llt = l_ii.sp_cholesky(Side::Lower).map_err(|e| {
            MeshError::Singular(format!("Cholesky factorisation of L_II failed ({e})"))
        })?;
        Ok(HarmonicSolver { n, fixed: fixed_vertices.to_vec(), free, coupling, llt })
    }

    /// Number of mesh vertices.
    pub fn len(&self) -> usize {
        self.n
    }

    /// True for a mesh without vertices.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The fixed vertices, in the order their values are expected.
    pub fn fixed_vertices(&self) -> &[u32] {
        &self.fixed
    }

    /// Solve for `columns.len()` scalar functions at once; `columns[c][k]` is function c's value
    /// at fixed vertex k. Returns each function's values at every vertex.
    pub fn solve_columns(&self, columns: &[&[f64]]) -> Result<Vec<Vec<f64>>, MeshError> {
        for col in columns {
            if col.len() != self.fixed.len() {
                return Err(MeshError::FixedValueCount {
                    expected: self.fixed.len(),
                    got: col.len(),
                });
            }
            if let Some(k) = col.iter().position(|x| !x.is_finite()) {
                return Err(MeshError::NonFiniteValue(self.fixed[k]));
            }
        }
        let m = self.free.len();
        let mut rhs = Mat::<f64>::zeros(m, columns.len());
        // rhs = −L_IB x_B.
        for &(row, k, l_if) in &self.coupling {
            for (c, col) in columns.iter().enumerate() {
                rhs[(row, c)] -= l_if * col[k];
            }
        }
        if m > 0 {
            self.llt.solve_in_place(rhs.as_mut());
        }
        let mut out = vec![vec![0.0; self.n]; columns.len()];
        for (c, col) in columns.iter().enumerate() {
            for (k, &v) in self.fixed.iter().enumerate() {
                out[c][v as usize] = col[k];
            }
            for (r, &v) in self.free.iter().enumerate() {
                out[c][v as usize] = rhs[(r, c)];
            }
        }
        Ok(out)
    }

    /// Solve for one scalar function.
    pub fn solve_scalar(&self, fixed_values: &[f64]) -> Result<Vec<f64>, MeshError> {
        let mut out = self.solve_columns(&[fixed_values])?;
        Ok(out.pop().unwrap_or_default())
    }

    /// Solve for a map into the plane (u and v as two right-hand sides of one solve).
    pub fn solve_points(&self, fixed_values: &[Point]) -> Result<Vec<Point>, MeshError> {
        let u: Vec<f64> = fixed_values.iter().map(|p| p.x).collect();
        let v: Vec<f64> = fixed_values.iter().map(|p| p.y).collect();
        let out = self.solve_columns(&[&u, &v])?;
        Ok(out[0].iter().zip(&out[1]).map(|(&x, &y)| Point::new(x, y)).collect())
    }
}

/// The harmonic map of a mesh that takes each `fixed` vertex to its given point.
pub fn harmonic_map(
    vertices: &[Point],
    triangles: &[[u32; 3]],
    fixed: &[(u32, Point)],
) -> Result<Vec<Point>, MeshError> {
    let ids: Vec<u32> = fixed.iter().map(|f| f.0).collect();
    let values: Vec<Point> = fixed.iter().map(|f| f.1).collect();
    HarmonicSolver::new(vertices, triangles, &ids)?.solve_points(&values)
}
