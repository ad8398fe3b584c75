//! Small dense symmetric positive (semi-)definite matrices: the Gram matrices of the integer
//! stages (one row per piece, per independent cycle, per sewn corner — tens to a few hundred).
//!
//! Hand-written rather than faer's dense Cholesky because the integer stages need two things a
//! general factorisation does not give directly: (1) *semi*-definite systems whose zero pivots are
//! dropped consistently (a piece with no seam has a free rotation; pinning it to zero is the
//! minimum-norm choice), and (2) the factor's entries, row by row, for the enumeration in
//! [`lattice_search`](super::lattice_search). Matrices are row-major `n × n`.

/// A dense symmetric matrix, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct SymMatrix {
    /// Order.
    pub n: usize,
    /// Entries, `a[i * n + j]`.
    pub a: Vec<f64>,
}

impl SymMatrix {
    /// The zero matrix of order n.
    pub fn zeros(n: usize) -> SymMatrix {
        SymMatrix { n, a: vec![0.0; n * n] }
    }

    /// Entry (i, j).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.a[i * self.n + j]
    }

    /// Add `v` to entry (i, j) only (the caller keeps symmetry).
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        self.a[i * self.n + j] += v;
    }

    /// y = A x.
    pub fn mul(&self, x: &[f64]) -> Vec<f64> {
        (0..self.n).map(|i| (0..self.n).map(|j| self.get(i, j) * x[j]).sum()).collect()
    }

    /// xᵀ A x.
    pub fn quad(&self, x: &[f64]) -> f64 {
        self.mul(x).iter().zip(x).map(|(a, b)| a * b).sum()
    }
}

/// An LDLᵀ factorisation of a symmetric positive semi-definite matrix with unit lower L. Pivots
/// below `tol · max|diag|` are treated as zero: their column of L is zeroed and the matching
/// unknown is pinned to 0 in solves, which gives a minimiser of the quadratic whenever the right
/// side lies in the range (always the case for the normal equations of a least-squares problem).
#[derive(Debug, Clone)]
pub struct Ldlt {
    n: usize,
    l: Vec<f64>,
    d: Vec<f64>,
}

impl Ldlt {
    /// Factor `m`; `tol` is relative to the largest diagonal entry.
    pub fn new(m: &SymMatrix, tol: f64) -> Ldlt {
        let n = m.n;
        let scale = (0..n).map(|i| m.get(i, i).abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
        let mut l = vec![0.0; n * n];
        let mut d = vec![0.0; n];
        for j in 0..n {
            // d_j = a_jj − Σ_k l_jk² d_k ; l_ij = (a_ij − Σ_k l_ik l_jk d_k) / d_j.
            let mut dj = m.get(j, j);
            for k in 0..j {
                dj -= l[j * n + k] * l[j * n + k] * d[k];
            }
            l[j * n + j] = 1.0;
            if dj <= tol * scale {
                d[j] = 0.0;
                continue;
            }
            d[j] = dj;
            for i in j + 1..n {
                let mut v = m.get(i, j);
                for k in 0..j {
                    v -= l[i * n + k] * l[j * n + k] * d[k];
                }
                l[i * n + j] = v / dj;
            }
        }
        Ldlt { n, l, d }
    }

    /// Number of dropped (zero) pivots.
    #[cfg(test)]
    pub fn null_dim(&self) -> usize {
        self.d.iter().filter(|&&d| d == 0.0).count()
    }

    /// Pivots (the diagonal of D).
    pub fn pivots(&self) -> &[f64] {
        &self.d
    }

    /// Entry (i, j) of the unit lower factor.
    pub fn l(&self, i: usize, j: usize) -> f64 {
        self.l[i * self.n + j]
    }

    /// Solve A x = b (unknowns with a dropped pivot are 0).
    pub fn solve(&self, b: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut y = b.to_vec();
        for i in 0..n {
            for k in 0..i {
                y[i] -= self.l[i * n + k] * y[k];
            }
        }
        for i in 0..n {
            y[i] = if self.d[i] == 0.0 { 0.0 } else { y[i] / self.d[i] };
        }
        for i in (0..n).rev() {
            if self.d[i] == 0.0 {
                y[i] = 0.0;
                continue;
            }
            for k in i + 1..n {
                y[i] -= self.l[k * n + i] * y[k];
            }
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_semidefinite_laplacian_up_to_its_null_space() {
        // Path graph Laplacian on 3 vertices: null space is the constants.
        let mut m = SymMatrix::zeros(3);
        for (i, j) in [(0, 1), (1, 2)] {
            m.add(i, i, 1.0);
            m.add(j, j, 1.0);
            m.add(i, j, -1.0);
            m.add(j, i, -1.0);
        }
        let f = Ldlt::new(&m, 1e-12);
        assert_eq!(f.null_dim(), 1);
        let b = [1.0, 0.0, -1.0];
        let x = f.solve(&b);
        let r = m.mul(&x);
        for i in 0..3 {
            assert!((r[i] - b[i]).abs() < 1e-12, "{r:?}");
        }
    }
}
