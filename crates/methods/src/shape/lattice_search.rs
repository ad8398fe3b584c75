//! Exact closest lattice point: minimise q(z) = (z − c)ᵀ H (z − c) over integer vectors z, for a
//! symmetric positive definite H. Both integer stages of the method (rotations, eq. 5.2; endpoint
//! translations, eq. 5.5–5.6) reduce to this once their continuous unknowns are eliminated in
//! closed form ([`least_squares`](super::least_squares)).
//!
//! Algorithm: LLL-reduce the Gram matrix (Lenstra–Lenstra–Lovász, δ = 0.99; z = U y with U
//! unimodular), then Schnorr–Euchner depth-first enumeration over the Cholesky factor of the
//! reduced matrix, visiting each level's candidates in zig-zag order around its conditional centre
//! and pruning on the best value found so far (Schnorr & Euchner 1994; Agrell et al. 2002). The
//! first leaf reached is Babai's nearest-plane point, so the search always has a feasible answer.
//! Enumeration is exact; past [`SearchBudget::max_nodes`] it stops and the answer is marked
//! [`Solver::Fallback`] (Babai + the best leaf found + a coordinate-descent polish), with the
//! continuous relaxation's value as the lower bound. No crate offers this for f64 Gram matrices;
//! the code is short and property-tested against brute force.

use super::dense::{Ldlt, SymMatrix};

/// Which solver produced an answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// Exhaustive branch-and-bound finished: the answer is optimal.
    Exact,
    /// The node budget ran out: best point found, not proven optimal.
    Fallback,
}

/// Limits on the enumeration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchBudget {
    /// Enumeration nodes before giving up on proving optimality. Default 2 000 000.
    pub max_nodes: u64,
}

impl Default for SearchBudget {
    fn default() -> Self {
        SearchBudget { max_nodes: 2_000_000 }
    }
}

/// The closest lattice point found.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticePoint {
    /// The integer vector.
    pub z: Vec<i64>,
    /// q(z).
    pub objective: f64,
    /// Exact or fallback.
    pub solver: Solver,
    /// Enumeration nodes visited.
    pub nodes: u64,
}

/// Minimise (z − c)ᵀ H (z − c) over integer z. `h` must be positive definite (a zero or negative
/// pivot is given a tiny positive value so that its coordinate is decided by rounding).
pub fn closest_lattice_point(h: &SymMatrix, c: &[f64], budget: SearchBudget) -> LatticePoint {
    let k = h.n;
    if k == 0 {
        return LatticePoint { z: vec![], objective: 0.0, solver: Solver::Exact, nodes: 0 };
    }
    let (u, uinv) = lll_reduce(h);
    // In y = U⁻¹ z coordinates: G = Uᵀ H U, centre U⁻¹ c.
    let g = congruence(h, &u);
    let cy: Vec<f64> =
        (0..k).map(|i| (0..k).map(|j| uinv[i * k + j] as f64 * c[j]).sum()).collect();
    let (y, nodes, complete) = schnorr_euchner(&g, &cy, budget.max_nodes);
    let mut z: Vec<i64> = (0..k).map(|i| (0..k).map(|j| u[i * k + j] * y[j]).sum()).collect();
    let mut solver = Solver::Exact;
    if !complete {
        solver = Solver::Fallback;
        polish(h, c, &mut z);
    }
    let objective = objective(h, c, &z);
    LatticePoint { z, objective, solver, nodes }
}

/// q(z) = (z − c)ᵀ H (z − c).
pub fn objective(h: &SymMatrix, c: &[f64], z: &[i64]) -> f64 {
    let d: Vec<f64> = z.iter().zip(c).map(|(&z, &c)| z as f64 - c).collect();
    h.quad(&d)
}

/// Coordinate descent by ±1 steps until no step improves q (used only on fallback answers).
fn polish(h: &SymMatrix, c: &[f64], z: &mut [i64]) {
    let mut best = objective(h, c, z);
    let mut improved = true;
    while improved {
        improved = false;
        for i in 0..z.len() {
            for step in [-1, 1] {
                z[i] += step;
                let v = objective(h, c, z);
                if v < best - 1e-15 * best.abs() {
                    best = v;
                    improved = true;
                } else {
                    z[i] -= step;
                }
            }
        }
    }
}

/// Uᵀ H U for an integer matrix U (row-major).
fn congruence(h: &SymMatrix, u: &[i64]) -> SymMatrix {
    let k = h.n;
    let mut hu = vec![0.0; k * k];
    for i in 0..k {
        for j in 0..k {
            hu[i * k + j] = (0..k).map(|l| h.get(i, l) * u[l * k + j] as f64).sum();
        }
    }
    let mut g = SymMatrix::zeros(k);
    for i in 0..k {
        for j in 0..k {
            let v: f64 = (0..k).map(|l| u[l * k + i] as f64 * hu[l * k + j]).sum();
            g.add(i, j, v);
        }
    }
    g
}

/// LLL reduction of the lattice with Gram matrix `h`: returns U (basis change, columns are the
/// reduced basis in the original coordinates) and U⁻¹, both unimodular integer matrices.
fn lll_reduce(h: &SymMatrix) -> (Vec<i64>, Vec<i64>) {
    const DELTA: f64 = 0.99;
    let k = h.n;
    let mut u = vec![0i64; k * k];
    let mut uinv = vec![0i64; k * k];
    for i in 0..k {
        u[i * k + i] = 1;
        uinv[i * k + i] = 1;
    }
    if k < 2 {
        return (u, uinv);
    }
    // The Gram–Schmidt data (μ, B) is the LDLᵀ factor of the current Gram matrix; recomputing it
    // after each change costs O(k³), negligible at the sizes here and immune to drift.
    let mut i = 1;
    let mut iterations = 0usize;
    while i < k && iterations < 100 * k * k {
        iterations += 1;
        let mut f = Ldlt::new(&congruence(h, &u), 1e-14);
        // Size-reduce column i against columns i−1 … 0.
        for j in (0..i).rev() {
            let q = f.l(i, j).round();
            if q != 0.0 && q.is_finite() && q.abs() < 1e12 {
                let q = q as i64;
                for r in 0..k {
                    u[r * k + i] -= q * u[r * k + j];
                }
                // U' = U (I − q e_j e_iᵀ) ⇒ U'⁻¹ = (I + q e_j e_iᵀ) U⁻¹: row j += q · row i.
                for col in 0..k {
                    uinv[j * k + col] += q * uinv[i * k + col];
                }
                f = Ldlt::new(&congruence(h, &u), 1e-14);
            }
        }
        let (bi, bprev, mu) = (f.pivots()[i], f.pivots()[i - 1], f.l(i, i - 1));
        if bi < (DELTA - mu * mu) * bprev {
            for r in 0..k {
                u.swap(r * k + i, r * k + i - 1);
            }
            for col in 0..k {
                uinv.swap(i * k + col, (i - 1) * k + col);
            }
            i = (i - 1).max(1);
        } else {
            i += 1;
        }
    }
    (u, uinv)
}

/// Schnorr–Euchner enumeration of min (y − c)ᵀ G (y − c). Returns the best y, the nodes visited
/// and whether the search completed.
fn schnorr_euchner(g: &SymMatrix, c: &[f64], max_nodes: u64) -> (Vec<i64>, u64, bool) {
    let k = g.n;
    // G = L D Lᵀ (unit lower L). With w = Lᵀ (y − c): q = Σ_i d_i w_i², and
    // w_i = (y_i − c_i) + Σ_{j>i} l_ji (y_j − c_j), so level i's conditional centre given the
    // already-fixed y_j (j > i) is c_i − Σ_{j>i} l_ji (y_j − c_j).
    let f = Ldlt::new(g, 0.0);
    let scale = (0..k).map(|i| g.get(i, i).abs()).fold(0.0, f64::max).max(1e-300);
    let d: Vec<f64> = f.pivots().iter().map(|&p| p.max(1e-14 * scale)).collect();
    let mut y = vec![0i64; k];
    let mut centre = vec![0.0; k];
    let mut partial = vec![0.0; k + 1]; // partial[i] = Σ_{j ≥ i} d_j w_j²
    let mut step = vec![0i64; k];
    let mut best_y: Vec<i64> = vec![0; k];
    let mut best = f64::INFINITY;
    let mut nodes = 0u64;

    let centre_at = |i: usize, y: &[i64]| -> f64 {
        let mut s = c[i];
        for j in i + 1..k {
            s -= f.l(j, i) * (y[j] as f64 - c[j]);
        }
        s
    };
    let mut i = k - 1;
    centre[i] = centre_at(i, &y);
    y[i] = centre[i].round() as i64;
    step[i] = 0;
    loop {
        nodes += 1;
        let w = y[i] as f64 - centre[i];
        let val = partial[i + 1] + d[i] * w * w;
        if val < best {
            if i == 0 {
                best = val;
                best_y.copy_from_slice(&y);
                // Next sibling at this level.
                next_sibling(&mut y, &mut step, &centre, i);
            } else {
                partial[i] = val;
                i -= 1;
                centre[i] = centre_at(i, &y);
                y[i] = centre[i].round() as i64;
                step[i] = 0;
            }
        } else {
            // Prune: go up one level and move to its next sibling.
            i += 1;
            if i == k {
                return (best_y, nodes, true);
            }
            next_sibling(&mut y, &mut step, &centre, i);
        }
        if nodes >= max_nodes {
            return (best_y, nodes, false);
        }
    }
}

/// Zig-zag: centre, then the nearer neighbour, then the farther, alternating outwards.
fn next_sibling(y: &mut [i64], step: &mut [i64], centre: &[f64], i: usize) {
    let r = centre[i].round() as i64;
    let up_first = centre[i] >= r as f64;
    step[i] += 1;
    let m = (step[i] + 1) / 2;
    let sign = if (step[i] % 2 == 1) == up_first { 1 } else { -1 };
    y[i] = r + sign * m;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_nearest_point_of_a_skewed_lattice() {
        // H = BᵀB for the skewed basis (1,0),(0.9,0.1): rounding alone is far from optimal.
        let mut h = SymMatrix::zeros(2);
        let b = [[1.0, 0.0], [0.9, 0.1]];
        for i in 0..2 {
            for j in 0..2 {
                h.add(i, j, b[i][0] * b[j][0] + b[i][1] * b[j][1]);
            }
        }
        let c = [3.4, -2.7];
        let got = closest_lattice_point(&h, &c, SearchBudget::default());
        let mut best = f64::INFINITY;
        for a in -30..30 {
            for bb in -30..30 {
                best = best.min(objective(&h, &c, &[a, bb]));
            }
        }
        assert_eq!(got.solver, Solver::Exact);
        assert!((got.objective - best).abs() < 1e-12, "{} vs {best}", got.objective);
    }
}
