//! Mixed-integer linear least squares, solved exactly: minimise Σ_r w_r (a_r·x + b_r·z + c_r)²
//! over real x and integer z.
//!
//! For fixed z the problem in x is an ordinary least squares whose minimum is a quadratic in z
//! (the Schur complement of the normal matrix): with Q = Σ w [a;b][a;b]ᵀ, ℓ = Σ w c [a;b],
//! f(x, z) = [x;z]ᵀQ[x;z] + 2ℓ·[x;z] + Σ w c². Minimising over x gives x(z) = −Q_xx⁺(ℓ_x + Q_xz z)
//! and f*(z) = zᵀ H z + 2 hᵀz + κ with H = Q_zz − Q_zx Q_xx⁺ Q_xz, h = ℓ_z − Q_zx Q_xx⁺ ℓ_x,
//! κ = Σwc² − ℓ_xᵀ Q_xx⁺ ℓ_x. Then f*(z) = (z − z*)ᵀH(z − z*) + f_relax with z* = −H⁻¹h, and the
//! integer part is a closest-lattice-point problem ([`closest_lattice_point`]); f_relax (the
//! continuous relaxation) is a lower bound on the optimum. Q_xx may be singular (a piece with no
//! seam has free unknowns): its zero pivots are pinned, which is a valid minimiser because the
//! range of Q_xz lies in the range of Q_xx for any Gram matrix.

use super::dense::{Ldlt, SymMatrix};
use super::lattice_search::{LatticePoint, SearchBudget, Solver, closest_lattice_point};

/// One weighted residual row: w · (Σ a_i x_i + Σ b_j z_j + c)².
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// Weight (≥ 0).
    pub weight: f64,
    /// Sparse coefficients on the continuous unknowns.
    pub cont: Vec<(usize, f64)>,
    /// Sparse coefficients on the integer unknowns.
    pub int: Vec<(usize, f64)>,
    /// Constant.
    pub constant: f64,
}

/// The exact minimiser.
#[derive(Debug, Clone, PartialEq)]
pub struct MixedSolution {
    /// Continuous unknowns.
    pub x: Vec<f64>,
    /// Integer unknowns.
    pub z: Vec<i64>,
    /// The objective at (x, z).
    pub objective: f64,
    /// The continuous relaxation's minimum: a lower bound on every integer solution.
    pub lower_bound: f64,
    /// Whether the integer search was exhaustive.
    pub solver: Solver,
    /// Enumeration nodes.
    pub nodes: u64,
}

/// Solve the mixed problem exactly (or with the documented fallback past `budget`).
pub fn solve_mixed(
    n_cont: usize,
    n_int: usize,
    rows: &[Row],
    budget: SearchBudget,
) -> MixedSolution {
    let n = n_cont + n_int;
    let mut q = SymMatrix::zeros(n);
    let mut lin = vec![0.0; n];
    let mut konst = 0.0;
    for r in rows {
        let entries: Vec<(usize, f64)> =
            r.cont.iter().copied().chain(r.int.iter().map(|&(j, v)| (n_cont + j, v))).collect();
        for &(i, vi) in &entries {
            for &(j, vj) in &entries {
                q.add(i, j, r.weight * vi * vj);
            }
            lin[i] += r.weight * r.constant * vi;
        }
        konst += r.weight * r.constant * r.constant;
    }
    let mut qxx = SymMatrix::zeros(n_cont);
    for i in 0..n_cont {
        for j in 0..n_cont {
            qxx.add(i, j, q.get(i, j));
        }
    }
    let fxx = Ldlt::new(&qxx, 1e-12);
    // Columns of Q_xx⁺ Q_xz, one per integer unknown, and Q_xx⁺ ℓ_x.
    let sol_cols: Vec<Vec<f64>> = (0..n_int)
        .map(|j| fxx.solve(&(0..n_cont).map(|i| q.get(i, n_cont + j)).collect::<Vec<_>>()))
        .collect();
    let sol_lin = fxx.solve(&lin[..n_cont]);
    let mut h = SymMatrix::zeros(n_int);
    let mut hvec = vec![0.0; n_int];
    for a in 0..n_int {
        for b in 0..n_int {
            let s: f64 = (0..n_cont).map(|i| q.get(n_cont + a, i) * sol_cols[b][i]).sum();
            h.add(a, b, q.get(n_cont + a, n_cont + b) - s);
        }
        hvec[a] =
            lin[n_cont + a] - (0..n_cont).map(|i| q.get(n_cont + a, i) * sol_lin[i]).sum::<f64>();
    }
    let kappa = konst - (0..n_cont).map(|i| lin[i] * sol_lin[i]).sum::<f64>();
    let fh = Ldlt::new(&h, 1e-13);
    let centre: Vec<f64> = fh.solve(&hvec).iter().map(|v| -v).collect();
    let relax = (kappa - h.quad(&centre)).max(0.0);
    let LatticePoint { z, solver, nodes, .. } = closest_lattice_point(&h, &centre, budget);
    // Back-substitute x(z) = −Q_xx⁺(ℓ_x + Q_xz z).
    let x: Vec<f64> = (0..n_cont)
        .map(|i| -(sol_lin[i] + (0..n_int).map(|j| sol_cols[j][i] * z[j] as f64).sum::<f64>()))
        .collect();
    let objective = evaluate(rows, &x, &z);
    MixedSolution { x, z, objective, lower_bound: relax.min(objective), solver, nodes }
}

/// Σ w (a·x + b·z + c)².
pub fn evaluate(rows: &[Row], x: &[f64], z: &[i64]) -> f64 {
    rows.iter()
        .map(|r| {
            let v = r.cont.iter().map(|&(i, a)| a * x[i]).sum::<f64>()
                + r.int.iter().map(|&(j, b)| b * z[j] as f64).sum::<f64>()
                + r.constant;
            r.weight * v * v
        })
        .sum()
}
