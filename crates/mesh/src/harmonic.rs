//! Harmonic maps of one mesh by the Dirichlet problem on the cotangent Laplacian (thesis 4.2.2 and
//! 5.5: fix the texture coordinates of some vertices, solve for the rest).
//!
//! The special case of the seam-aware [`DirichletSolver`] without partners: vertices split into
//! free (I) and fixed (B), the harmonic extension solves L_II x_I = −L_IB x_B with the per-corner
//! cotangent weights, in the solver's `Separate` layout. L_II is symmetric positive definite when
//! every connected part of the mesh has a fixed vertex, so it is factored once and
//! [`HarmonicSolver`] solves any number of right-hand sides — u and v of a map are two columns of
//! one solve.

use crate::dirichlet::{Components, DirichletSolver, EdgeWeights, PiecePart, Role};
use crate::error::MeshError;
use crate::laplacian::CrossAt;
use unseam_geom::Point;

const NOT_FIXED: usize = usize::MAX;

/// A factored Dirichlet problem on one mesh with one set of fixed vertices.
#[derive(Debug, Clone)]
pub struct HarmonicSolver {
    n: usize,
    fixed: Vec<u32>,
    free: Vec<u32>,
    solver: DirichletSolver,
}

impl HarmonicSolver {
    /// Assemble and factor L_II for a mesh with the given fixed vertices (their values come later).
    pub fn new(
        vertices: &[Point],
        triangles: &[[u32; 3]],
        fixed_vertices: &[u32],
    ) -> Result<Self, MeshError> {
        Self::with_cross(vertices, triangles, fixed_vertices, CrossAt::FirstCorner)
    }

    /// [`HarmonicSolver::new`] with the cotangents' cross products evaluated as `cross_at` says.
    pub fn with_cross(
        vertices: &[Point],
        triangles: &[[u32; 3]],
        fixed_vertices: &[u32],
        cross_at: CrossAt,
    ) -> Result<Self, MeshError> {
        let n = vertices.len();
        let mut slot = vec![NOT_FIXED; n];
        for (k, &v) in fixed_vertices.iter().enumerate() {
            let i = v as usize;
            if i >= n {
                return Err(MeshError::VertexOutOfRange { index: v, len: n });
            }
            if slot[i] != NOT_FIXED {
                return Err(MeshError::FixedTwice(v));
            }
            slot[i] = k;
        }
        let mut free = Vec::with_capacity(n.saturating_sub(fixed_vertices.len()));
        let roles: Vec<Role> = (0..n)
            .map(|i| {
                if slot[i] == NOT_FIXED {
                    free.push(i as u32);
                    Role::Free(free.len() - 1)
                } else {
                    Role::Fixed(slot[i])
                }
            })
            .collect();
        let weights = EdgeWeights::per_corner(vertices, triangles, cross_at)?;
        let part = PiecePart { weights: &weights, roles: &roles, loads: &[] };
        let solver =
            DirichletSolver::new(&[part], free.len(), fixed_vertices.len(), Components::Separate)?;
        Ok(HarmonicSolver { n, fixed: fixed_vertices.to_vec(), free, solver })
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
        let free_values = self.solver.solve_columns(columns)?;
        let mut out = vec![vec![0.0; self.n]; columns.len()];
        for ((o, col), solved) in out.iter_mut().zip(columns).zip(&free_values) {
            for (k, &v) in self.fixed.iter().enumerate() {
                o[v as usize] = col[k];
            }
            for (r, &v) in self.free.iter().enumerate() {
                o[v as usize] = solved[r];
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
