//! The harmonic map with transfer functions (thesis 5.5.2, eq. 5.7), as one symmetric positive
//! definite system for the whole garment.
//!
//! Every vertex of every piece gets a role: fixed at a pattern point, or an unknown x_I seen
//! through a transfer, u = T(x_I) = L x_I + t. A seam's side-a vertex and its side-b partner share
//! one unknown (b sees it through T⁻¹), which is the thesis's explicit/implicit pairing. Instead of
//! the thesis's normalised, non-symmetric rows we minimise the Dirichlet energy
//! E = Σ_pieces Σ_edges w_ij |u_i − u_j|² (w the cotangent weights, [`cotan_laplacian`]) with that
//! substitution: each edge contributes w |L_i x_I − L_j x_J + (t_i − t_j)|², whose normal equations
//! add w·L_iᵀL_i, w·L_jᵀL_j on the diagonal blocks and −w·L_iᵀL_j off them — symmetric, and positive
//! definite as soon as every connected group of unknowns touches a fixed vertex (the cotangent
//! energy is positive semi-definite on any planar mesh, obtuse angles included).
//!
//! Optional natural boundary: a vertex flagged `neumann` gets the extra linear term
//! −2 u_i·(L u⁰)_i with u⁰ the piece's rigid placement, so the energy is that of the displacement
//! u − u⁰ there: an unsewn boundary then follows its neighbours instead of being pinned.
//!
//! faer's sparse Cholesky factors the system; [`TransferSystem`] keeps the symbolic analysis so a
//! second numeric factorisation on the same pattern (e.g. another weighting) skips it.

use super::transfer::Transfer;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};
use kurbo::{Point, Vec2};
use unseam_mesh::{PieceMesh, cotan_laplacian};

/// What a vertex is in the global system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// Held at this pattern point.
    Fixed(Point),
    /// u = map(x_index).
    Unknown {
        /// Index of the shared unknown.
        index: usize,
        /// How this vertex sees it.
        map: Transfer,
    },
}

/// Why the system could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HarmonicError {
    /// The cotangent Laplacian of a piece could not be built.
    #[error("piece '{piece}': {message}")]
    Laplacian {
        /// Piece name.
        piece: String,
        /// What failed.
        message: String,
    },
    /// The system is singular or could not be factored.
    #[error(
        "the harmonic system cannot be factored ({0}); a group of unknowns touches no fixed vertex"
    )]
    Factor(String),
}

/// A factored garment-wide system.
pub struct TransferSystem {
    n: usize,
    symbolic: SymbolicLlt<usize>,
    llt: Llt<usize, f64>,
    rhs: Vec<f64>,
}

/// One piece's input to the global system.
pub struct PieceSystem<'a> {
    /// Piece name (for errors).
    pub name: &'a str,
    /// Its mesh.
    pub mesh: &'a PieceMesh,
    /// A role per vertex.
    pub roles: &'a [Role],
    /// The rigid placement u⁰ per vertex (used by Neumann vertices).
    pub rigid: &'a [Point],
    /// Vertices with a natural (Neumann) boundary condition.
    pub neumann: &'a [bool],
}

impl TransferSystem {
    /// Assemble and factor the normal equations for `n_unknowns` shared unknowns.
    pub fn new(
        pieces: &[PieceSystem<'_>],
        n_unknowns: usize,
    ) -> Result<TransferSystem, HarmonicError> {
        let n = 2 * n_unknowns;
        let mut trip: Vec<Triplet<usize, usize, f64>> = Vec::new();
        let mut rhs = vec![0.0; n];
        for p in pieces {
            let lap = cotan_laplacian(&p.mesh.vertices, &p.mesh.triangles).map_err(|e| {
                HarmonicError::Laplacian { piece: p.name.to_string(), message: e.to_string() }
            })?;
            let lap = lap.as_ref();
            let (cp, ri, val) = (lap.symbolic().col_ptr(), lap.symbolic().row_idx(), lap.val());
            let nv = p.mesh.vertices.len();
            let mut flux = vec![Vec2::ZERO; nv];
            for j in 0..nv {
                for k in cp[j]..cp[j + 1] {
                    let i = ri[k];
                    flux[i] += p.rigid[j].to_vec2() * val[k];
                    if i < j {
                        edge_term(&mut trip, &mut rhs, -val[k], p.roles[i], p.roles[j]);
                    }
                }
            }
            for (i, role) in p.roles.iter().enumerate() {
                if let (true, Role::Unknown { index, map }) = (p.neumann[i], role) {
                    // −2 u·g with u = L x + t adds Lᵀg to the right side.
                    let m = map.linear_matrix();
                    let g = flux[i];
                    rhs[2 * index] += m[0][0] * g.x + m[1][0] * g.y;
                    rhs[2 * index + 1] += m[0][1] * g.x + m[1][1] * g.y;
                }
            }
        }
        let mat = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &trip)
            .map_err(|e| HarmonicError::Factor(format!("{e:?}")))?;
        let symbolic = SymbolicLlt::try_new(mat.symbolic(), Side::Lower)
            .map_err(|e| HarmonicError::Factor(format!("{e:?}")))?;
        let llt = Llt::try_new_with_symbolic(symbolic.clone(), mat.as_ref(), Side::Lower)
            .map_err(|e| HarmonicError::Factor(format!("{e}")))?;
        Ok(TransferSystem { n, symbolic, llt, rhs })
    }

    /// Number of scalar unknowns (two per shared unknown).
    pub fn len(&self) -> usize {
        self.n
    }

    /// True when there is nothing to solve.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The symbolic factorisation, for reuse on another matrix with the same pattern.
    pub fn symbolic(&self) -> &SymbolicLlt<usize> {
        &self.symbolic
    }

    /// Solve; returns every shared unknown.
    pub fn solve(&self) -> Vec<Point> {
        let mut b = Mat::<f64>::from_fn(self.n, 1, |i, _| self.rhs[i]);
        if self.n > 0 {
            self.llt.solve_in_place(b.as_mut());
        }
        (0..self.n / 2).map(|i| Point::new(b[(2 * i, 0)], b[(2 * i + 1, 0)])).collect()
    }
}

/// Add w |u_i − u_j|² to the normal equations.
fn edge_term(
    trip: &mut Vec<Triplet<usize, usize, f64>>,
    rhs: &mut [f64],
    w: f64,
    ri: Role,
    rj: Role,
) {
    // d = Σ_k D_k x_k + c, with D = ±L (2×2) on each unknown side.
    let mut blocks: Vec<(usize, [[f64; 2]; 2])> = Vec::with_capacity(2);
    let mut c = Vec2::ZERO;
    for (role, sign) in [(ri, 1.0), (rj, -1.0)] {
        match role {
            Role::Fixed(p) => c += p.to_vec2() * sign,
            Role::Unknown { index, map } => {
                let m = map.linear_matrix();
                blocks.push((index, m.map(|r| r.map(|v| v * sign))));
                c += map.translation * sign;
            }
        }
    }
    // Normal equations of w|Σ D_k x_k + c|²: Σ_l w D_kᵀ D_l x_l = −w D_kᵀ c.
    for &(k, dk) in &blocks {
        for &(l, dl) in &blocks {
            for a in 0..2 {
                for b in 0..2 {
                    let v = w * (dk[0][a] * dl[0][b] + dk[1][a] * dl[1][b]);
                    if v != 0.0 {
                        trip.push(Triplet::new(2 * k + a, 2 * l + b, v));
                    }
                }
            }
        }
        for a in 0..2 {
            rhs[2 * k + a] -= w * (dk[0][a] * c.x + dk[1][a] * c.y);
        }
    }
}

/// Pattern point of every vertex of a piece from the solved unknowns.
pub fn vertex_uv(roles: &[Role], x: &[Point]) -> Vec<Point> {
    roles
        .iter()
        .map(|r| match *r {
            Role::Fixed(p) => p,
            Role::Unknown { index, map } => map.apply(x[index]),
        })
        .collect()
}
