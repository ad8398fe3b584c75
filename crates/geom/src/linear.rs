//! 2×2 linear maps (Jacobians of parameterizations) and their singular values.

use kurbo::Vec2;

/// A 2×2 matrix stored by columns: the images of the unit x and y vectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Linear2 {
    /// Image of (1, 0).
    pub col_x: Vec2,
    /// Image of (0, 1).
    pub col_y: Vec2,
}

/// Singular values σ1 ≥ σ2 ≥ 0 and the sign of the determinant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularValues {
    /// Largest singular value.
    pub sigma1: f64,
    /// Smallest singular value.
    pub sigma2: f64,
    /// Determinant (negative for an orientation-reversing map).
    pub det: f64,
}

impl Linear2 {
    /// The matrix [[a, b], [c, d]] acting on column vectors.
    pub fn new(a: f64, b: f64, c: f64, d: f64) -> Self {
        Linear2 { col_x: Vec2::new(a, c), col_y: Vec2::new(b, d) }
    }

    /// Determinant.
    pub fn det(&self) -> f64 {
        self.col_x.x * self.col_y.y - self.col_y.x * self.col_x.y
    }

    /// Apply to a vector.
    pub fn apply(&self, v: Vec2) -> Vec2 {
        self.col_x * v.x + self.col_y * v.y
    }

    /// Inverse, or `None` when the determinant is zero or not finite.
    pub fn inverse(&self) -> Option<Linear2> {
        let det = self.det();
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let (a, b, c, d) = (self.col_x.x, self.col_y.x, self.col_x.y, self.col_y.y);
        Some(Linear2::new(d / det, -b / det, -c / det, a / det))
    }

    /// Product self · other (apply `other` first).
    pub fn compose(&self, other: &Linear2) -> Linear2 {
        Linear2 { col_x: self.apply(other.col_x), col_y: self.apply(other.col_y) }
    }

    /// Singular values, in closed form.
    pub fn singular_values(&self) -> SingularValues {
        // Write M = [[a, b], [c, d]] as a similarity part E·R(φ) plus an anti-similarity part
        // F·reflection: E = |((a+d)/2, (c−b)/2)|, F = |((a−d)/2, (c+b)/2)|. Then σ1 = E + F and
        // σ2 = |E − F| (Blinn, "Consider the lowly 2×2 matrix"; as in kurbo's `Affine::svd`).
        let (a, b, c, d) = (self.col_x.x, self.col_y.x, self.col_x.y, self.col_y.y);
        let e = 0.5 * (a + d).hypot(c - b);
        let f = 0.5 * (a - d).hypot(c + b);
        SingularValues { sigma1: e + f, sigma2: (e - f).abs(), det: self.det() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn singular_values_of_known_maps() {
        let s = Linear2::new(2.0, 0.0, 0.0, 0.5).singular_values();
        assert!((s.sigma1 - 2.0).abs() < 1e-12 && (s.sigma2 - 0.5).abs() < 1e-12);
        let r = std::f64::consts::FRAC_PI_6;
        let rot = Linear2::new(3.0 * r.cos(), -3.0 * r.sin(), 3.0 * r.sin(), 3.0 * r.cos());
        let s = rot.singular_values();
        assert!((s.sigma1 - 3.0).abs() < 1e-12 && (s.sigma2 - 3.0).abs() < 1e-12);
        let flip = Linear2::new(1.0, 0.0, 0.0, -1.0).singular_values();
        assert!(flip.det < 0.0 && (flip.sigma2 - 1.0).abs() < 1e-12);
        let shear = Linear2::new(1.0, 1.0, 0.0, 1.0).singular_values();
        assert!((shear.sigma1 * shear.sigma2 - 1.0).abs() < 1e-12);
    }
}
