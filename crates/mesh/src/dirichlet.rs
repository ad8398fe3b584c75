//! The seam-aware Dirichlet solver: one harmonic map over one or several piece meshes whose
//! vertices are fixed, free, or shared with a seam partner through a transfer (thesis 4.2.2 and
//! 5.5; the transfer functions of 5.5.2, eq. 5.7).
//!
//! Every vertex has a [`Role`]. A fixed vertex takes the value given to [`DirichletSolver::solve`]
//! for its slot. A free vertex is an unknown x_k of its own. A shared vertex sees an unknown
//! through an affine transfer, u = T(x_k) = A x_k + t: the two sides of a seam are one unknown, the
//! thesis's explicit/implicit pairing, and the print continues across the seam by construction.
//! The map minimises the Dirichlet energy
//!
//! E(u) = Σ_pieces Σ_edges w_ij |u_i − u_j|² − 2 Σ_i g_i · u_i
//!
//! (w the cotangent weights of [`EdgeWeights`], g optional loads, e.g. the natural boundary terms
//! of a free seam allowance) over the unknowns. Substituting u = A x + t, each edge contributes
//! w |D_i x_I + D_j x_J + c|² with D = ±A and c the edge's constant part; its normal equations add
//! w·D_kᵀD_l to block (k, l) and −w·D_kᵀc to the right-hand side of unknown k. With no transfers
//! this is the classical L_II x_I = −L_IB x_B.
//!
//! Invariants: the system is symmetric; it is positive definite when every connected group of
//! unknowns touches a fixed vertex (the cotangent energy is positive semi-definite on any planar
//! mesh, obtuse angles included) — otherwise the factorisation fails with
//! [`MeshError::Singular`]. A transfer's linear part must be orthogonal (a rotation or a
//! reflection, e.g. a symmetry of the print): then |A x − A y| = |x − y| and the energy seen
//! through the transfer is the energy of the unknown, so the two sides of a seam are weighted
//! alike; any other linear part is rejected ([`MeshError::TransferNotIsometry`]).
//!
//! Two layouts ([`Components`]): `Separate` solves u and v as two columns of one scalar system
//! (fixed and free vertices only; half the size, and [`DirichletSolver::solve_columns`] takes any
//! number of scalar functions); `Joint` keeps x and y of each unknown together so that a transfer
//! may turn or mirror the print. Either way the matrix is factored once: faer's sparse Cholesky
//! (a [`SymbolicLlt`] with a fill-reducing ordering, then the numeric LLᵀ), kept for any number of
//! solves, and [`DirichletSolver::refactor`] reuses the symbolic analysis for new weights on the
//! same pattern. The assembly is written here because faer provides the factorisation but no crate
//! assembles Laplacians with seam transfers; it is deterministic (the triplet order is the order
//! of the edge weights, piece by piece).

use crate::error::MeshError;
use crate::laplacian::CrossAt;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Llt, SymbolicLlt};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};
use unseam_geom::{Affine, Point, Vec2};

/// Largest deviation of AᵀA from the identity accepted for a transfer's linear part.
const ISOMETRY_TOLERANCE: f64 = 1e-9;

/// The identity's linear part, rows [[a, b], [c, d]].
const IDENTITY: [[f64; 2]; 2] = [[1.0, 0.0], [0.0, 1.0]];

/// What a vertex is in the system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Role {
    /// Held at the value given to the solve for this fixed slot.
    Fixed(usize),
    /// Unknown number `k` itself.
    Free(usize),
    /// Sees unknown `unknown` through `transfer`: u = transfer(x_unknown).
    Shared {
        /// Index of the unknown.
        unknown: usize,
        /// How this vertex sees it (an isometry of the plane).
        transfer: Affine,
    },
}

/// How the two coordinates of the map are solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Components {
    /// u and v as two columns of one scalar system (no [`Role::Shared`] vertices).
    Separate,
    /// x and y of each unknown as a 2 × 2 block: transfers may rotate or mirror.
    Joint,
}

/// The Dirichlet energy of one mesh as edge weights: E = Σ w (u_i − u_j)² over the list.
#[derive(Debug, Clone, PartialEq)]
pub struct EdgeWeights {
    /// `(i, j, w)`; an edge may appear several times (once per triangle), the energy is the sum.
    pub edges: Vec<(u32, u32, f64)>,
}

impl EdgeWeights {
    /// One entry per triangle corner: ½ cot of the corner's angle on the opposite edge
    /// (the weights [`crate::cotan_laplacian`] sums; every edge once per triangle it is in).
    pub fn per_corner(
        vertices: &[Point],
        triangles: &[[u32; 3]],
        cross_at: CrossAt,
    ) -> Result<Self, MeshError> {
        Ok(EdgeWeights { edges: crate::laplacian::cotan_weights(vertices, triangles, cross_at)? })
    }

    /// One entry per edge, w = −L_ij of an assembled Laplacian (e.g. [`crate::cotan_laplacian`]),
    /// in its column-major order (column j, rows i < j).
    pub fn from_laplacian(laplacian: &SparseColMat<usize, f64>) -> Self {
        let l = laplacian.as_ref();
        let (cp, ri, val) = (l.symbolic().col_ptr(), l.symbolic().row_idx(), l.val());
        let mut edges = Vec::new();
        for j in 0..l.ncols() {
            for k in cp[j]..cp[j + 1] {
                if ri[k] < j {
                    edges.push((ri[k] as u32, j as u32, -val[k]));
                }
            }
        }
        EdgeWeights { edges }
    }
}

/// One piece's part of the system.
#[derive(Debug, Clone, Copy)]
pub struct PiecePart<'a> {
    /// Its edge weights.
    pub weights: &'a EdgeWeights,
    /// A role per vertex.
    pub roles: &'a [Role],
    /// Loads g_i (vertex, g) on non-fixed vertices, added after the part's edges in this order
    /// (`Joint` layout only).
    pub loads: &'a [(u32, Vec2)],
}

/// What the energy's constant part c of an edge is made of, for one end.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Constant {
    /// A fixed slot's value.
    Slot(usize),
    /// A transfer's translation.
    Shift(Vec2),
}

/// One contribution to the right-hand side, replayed at every solve in assembly order.
#[derive(Debug, Clone, PartialEq)]
enum RhsTerm {
    /// −w·D_kᵀc for the edge's unknown ends (`blocks`), c = Σ sign·constant.
    Edge { w: f64, constants: Vec<(Constant, f64)>, blocks: Vec<(usize, [[f64; 2]; 2])> },
    /// +Aᵀg for a load on a vertex seeing `unknown` through A.
    Load { unknown: usize, a: [[f64; 2]; 2], g: Vec2 },
}

/// The assembled system before factoring.
struct Assembly {
    triplets: Vec<Triplet<usize, usize, f64>>,
    rhs: Vec<RhsTerm>,
    diagonal: Vec<f64>,
}

/// A factored seam-aware Dirichlet problem.
#[derive(Debug, Clone)]
pub struct DirichletSolver {
    components: Components,
    unknowns: usize,
    fixed: usize,
    rhs: Vec<RhsTerm>,
    symbolic: Option<SymbolicLlt<usize>>,
    llt: Option<Llt<usize, f64>>,
}

/// The linear part (rows [[a, b], [c, d]]) and translation of a role's view of its unknown.
fn view(role: Role) -> Option<(usize, [[f64; 2]; 2], Vec2)> {
    match role {
        Role::Fixed(_) => None,
        Role::Free(k) => Some((k, IDENTITY, Vec2::ZERO)),
        Role::Shared { unknown, transfer } => {
            let [a, b, c, d, e, f] = transfer.as_coeffs();
            Some((unknown, [[a, c], [b, d]], Vec2::new(e, f)))
        }
    }
}

/// Check every role and load of a part against the system's sizes and the layout.
fn check_part(
    part: &PiecePart<'_>,
    unknowns: usize,
    fixed: usize,
    components: Components,
) -> Result<(), MeshError> {
    let n = part.roles.len();
    for &(i, j, _) in &part.weights.edges {
        for v in [i, j] {
            if v as usize >= n {
                return Err(MeshError::VertexOutOfRange { index: v, len: n });
            }
        }
    }
    for role in part.roles {
        match *role {
            Role::Fixed(slot) if slot >= fixed => {
                return Err(MeshError::FixedValueCount { expected: fixed, got: slot + 1 });
            }
            Role::Free(k) | Role::Shared { unknown: k, .. } if k >= unknowns => {
                return Err(MeshError::UnknownOutOfRange { index: k, len: unknowns });
            }
            Role::Shared { transfer, .. } => {
                if components == Components::Separate {
                    return Err(MeshError::NeedsJoint("a shared vertex".into()));
                }
                let coeffs = transfer.as_coeffs();
                let [a, b, c, d, ..] = coeffs;
                let off = (a * c + b * d).abs();
                let diag = (a * a + b * b - 1.0).abs().max((c * c + d * d - 1.0).abs());
                let finite = coeffs.iter().all(|v| v.is_finite());
                if !finite || off > ISOMETRY_TOLERANCE || diag > ISOMETRY_TOLERANCE {
                    return Err(MeshError::TransferNotIsometry(transfer.as_coeffs()));
                }
            }
            _ => {}
        }
    }
    if components == Components::Separate && !part.loads.is_empty() {
        return Err(MeshError::NeedsJoint("a load".into()));
    }
    for &(v, g) in part.loads {
        match part.roles.get(v as usize) {
            None => return Err(MeshError::VertexOutOfRange { index: v, len: n }),
            Some(Role::Fixed(_)) => return Err(MeshError::LoadOnFixed(v)),
            Some(_) if !(g.x.is_finite() && g.y.is_finite()) => {
                return Err(MeshError::NonFiniteValue(v));
            }
            Some(_) => {}
        }
    }
    Ok(())
}

/// Add one edge's w |u_i − u_j|² to the assembly.
fn edge_term(asm: &mut Assembly, components: Components, w: f64, ri: Role, rj: Role) {
    let mut blocks: Vec<(usize, [[f64; 2]; 2])> = Vec::with_capacity(2);
    let mut constants: Vec<(Constant, f64)> = Vec::with_capacity(2);
    let mut shifted = false;
    for (role, sign) in [(ri, 1.0), (rj, -1.0)] {
        match view(role) {
            None => {
                if let Role::Fixed(slot) = role {
                    constants.push((Constant::Slot(slot), sign));
                    shifted = true;
                }
            }
            Some((k, a, t)) => {
                blocks.push((k, a.map(|r| r.map(|v| v * sign))));
                constants.push((Constant::Shift(t), sign));
                shifted |= t != Vec2::ZERO;
            }
        }
    }
    let dim = match components {
        Components::Separate => 1,
        Components::Joint => 2,
    };
    // a and b index the block's columns in both of its rows (dk[0][a], dk[1][a]) and the global
    // matrix position (dim·k + a): a plain range reads better than zipped iterators here.
    #[allow(clippy::needless_range_loop)]
    for &(k, dk) in &blocks {
        for &(l, dl) in &blocks {
            for a in 0..dim {
                for b in 0..dim {
                    let v = w * (dk[0][a] * dl[0][b] + dk[1][a] * dl[1][b]);
                    // Joint stores non-zero entries only (a quarter turn zeroes the diagonal of
                    // its block); Separate keeps every edge in the pattern, whatever its weight.
                    if v != 0.0 || components == Components::Separate {
                        asm.triplets.push(Triplet::new(dim * k + a, dim * l + b, v));
                    }
                    if k == l && a == b {
                        asm.diagonal[dim * k + a] += v;
                    }
                }
            }
        }
    }
    if !blocks.is_empty() && shifted {
        asm.rhs.push(RhsTerm::Edge { w, constants, blocks });
    }
}

/// Assemble the normal equations of every part.
fn assemble(
    parts: &[PiecePart<'_>],
    unknowns: usize,
    fixed: usize,
    components: Components,
) -> Result<Assembly, MeshError> {
    let dim = if components == Components::Joint { 2 } else { 1 };
    let mut asm =
        Assembly { triplets: Vec::new(), rhs: Vec::new(), diagonal: vec![0.0; dim * unknowns] };
    for part in parts {
        check_part(part, unknowns, fixed, components)?;
        for &(i, j, w) in &part.weights.edges {
            edge_term(&mut asm, components, w, part.roles[i as usize], part.roles[j as usize]);
        }
        for &(v, g) in part.loads {
            if let Some((unknown, a, _)) = view(part.roles[v as usize]) {
                asm.rhs.push(RhsTerm::Load { unknown, a, g });
            }
        }
    }
    Ok(asm)
}

impl DirichletSolver {
    /// Assemble and factor the system of `parts` with `unknowns` unknowns and `fixed` fixed slots
    /// (their values come with each solve).
    pub fn new(
        parts: &[PiecePart<'_>],
        unknowns: usize,
        fixed: usize,
        components: Components,
    ) -> Result<Self, MeshError> {
        Self::factor(parts, unknowns, fixed, components, None)
    }

    /// Factor new weights (or loads) with the same roles and pattern again, reusing this
    /// solver's symbolic analysis.
    pub fn refactor(&self, parts: &[PiecePart<'_>]) -> Result<Self, MeshError> {
        Self::factor(parts, self.unknowns, self.fixed, self.components, self.symbolic.clone())
    }

    fn factor(
        parts: &[PiecePart<'_>],
        unknowns: usize,
        fixed: usize,
        components: Components,
        symbolic: Option<SymbolicLlt<usize>>,
    ) -> Result<Self, MeshError> {
        let asm = assemble(parts, unknowns, fixed, components)?;
        let n = asm.diagonal.len();
        let mut solver =
            DirichletSolver { components, unknowns, fixed, rhs: asm.rhs, symbolic, llt: None };
        if n == 0 {
            return Ok(solver);
        }
        if let Some(k) = asm.diagonal.iter().position(|&d| d == 0.0) {
            return Err(MeshError::Singular(format!(
                "unknown {} is on no edge of positive weight",
                k / if components == Components::Joint { 2 } else { 1 }
            )));
        }
        let mat = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &asm.triplets)
            .map_err(|e| MeshError::Singular(format!("cannot assemble the system: {e:?}")))?;
        let symbolic = match solver.symbolic.take() {
            Some(s) => s,
            None => SymbolicLlt::try_new(mat.symbolic(), Side::Lower)
                .map_err(|e| MeshError::Singular(format!("symbolic analysis failed ({e:?})")))?,
        };
        let llt = Llt::try_new_with_symbolic(symbolic.clone(), mat.as_ref(), Side::Lower)
            .map_err(|e| MeshError::Singular(format!("Cholesky factorisation failed ({e})")))?;
        solver.symbolic = Some(symbolic);
        solver.llt = Some(llt);
        Ok(solver)
    }

    /// Number of unknowns (points).
    pub fn unknowns(&self) -> usize {
        self.unknowns
    }

    /// Number of fixed slots a solve expects values for.
    pub fn fixed_slots(&self) -> usize {
        self.fixed
    }

    /// The layout.
    pub fn components(&self) -> Components {
        self.components
    }

    /// The symbolic factorisation (absent when there is nothing to solve).
    pub fn symbolic(&self) -> Option<&SymbolicLlt<usize>> {
        self.symbolic.as_ref()
    }

    /// Solve for every unknown's point with these fixed values (one per slot).
    pub fn solve(&self, fixed: &[Point]) -> Result<Vec<Point>, MeshError> {
        match self.components {
            Components::Separate => {
                let u: Vec<f64> = fixed.iter().map(|p| p.x).collect();
                let v: Vec<f64> = fixed.iter().map(|p| p.y).collect();
                let out = self.solve_columns(&[&u, &v])?;
                Ok(out[0].iter().zip(&out[1]).map(|(&x, &y)| Point::new(x, y)).collect())
            }
            Components::Joint => self.solve_joint(fixed),
        }
    }

    /// `Separate` layout: solve `columns.len()` scalar functions at once (`columns[c][slot]` is
    /// function c's fixed value); returns each function's value at every unknown.
    pub fn solve_columns(&self, columns: &[&[f64]]) -> Result<Vec<Vec<f64>>, MeshError> {
        if self.components != Components::Separate {
            return Err(MeshError::InvalidOptions(
                "solve_columns needs the separate layout; use solve".into(),
            ));
        }
        for col in columns {
            self.check_values(col.len(), col.iter().map(|&x| Point::new(x, 0.0)))?;
        }
        let mut rhs = Mat::<f64>::zeros(self.unknowns, columns.len());
        for term in &self.rhs {
            match term {
                RhsTerm::Edge { w, constants, blocks } => {
                    // Separate blocks are ±1: −w·d·c with c the fixed end's value (shifts are 0).
                    for &(k, dk) in blocks {
                        for (col_index, col) in columns.iter().enumerate() {
                            let mut c = 0.0;
                            for &(constant, sign) in constants {
                                if let Constant::Slot(s) = constant {
                                    c += col[s] * sign;
                                }
                            }
                            rhs[(k, col_index)] -= w * (dk[0][0] * c);
                        }
                    }
                }
                // Loads are rejected for the separate layout at assembly.
                RhsTerm::Load { .. } => {}
            }
        }
        if let Some(llt) = &self.llt {
            llt.solve_in_place(rhs.as_mut());
        }
        Ok((0..columns.len()).map(|c| (0..self.unknowns).map(|r| rhs[(r, c)]).collect()).collect())
    }

    fn check_values(
        &self,
        len: usize,
        values: impl Iterator<Item = Point>,
    ) -> Result<(), MeshError> {
        if len != self.fixed {
            return Err(MeshError::FixedValueCount { expected: self.fixed, got: len });
        }
        for (slot, p) in values.enumerate() {
            if !(p.x.is_finite() && p.y.is_finite()) {
                return Err(MeshError::NonFiniteSlot(slot));
            }
        }
        Ok(())
    }

    fn solve_joint(&self, fixed: &[Point]) -> Result<Vec<Point>, MeshError> {
        self.check_values(fixed.len(), fixed.iter().copied())?;
        let mut rhs = vec![0.0; 2 * self.unknowns];
        for term in &self.rhs {
            match term {
                RhsTerm::Edge { w, constants, blocks } => {
                    let mut c = Vec2::ZERO;
                    for &(constant, sign) in constants {
                        c += match constant {
                            Constant::Slot(s) => fixed[s].to_vec2(),
                            Constant::Shift(t) => t,
                        } * sign;
                    }
                    for &(k, dk) in blocks {
                        for a in 0..2 {
                            rhs[2 * k + a] -= w * (dk[0][a] * c.x + dk[1][a] * c.y);
                        }
                    }
                }
                RhsTerm::Load { unknown, a, g } => {
                    rhs[2 * unknown] += a[0][0] * g.x + a[1][0] * g.y;
                    rhs[2 * unknown + 1] += a[0][1] * g.x + a[1][1] * g.y;
                }
            }
        }
        let mut b = Mat::<f64>::from_fn(rhs.len(), 1, |i, _| rhs[i]);
        if let Some(llt) = &self.llt {
            llt.solve_in_place(b.as_mut());
        }
        Ok((0..self.unknowns).map(|i| Point::new(b[(2 * i, 0)], b[(2 * i + 1, 0)])).collect())
    }
}
