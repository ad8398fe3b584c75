//! Seam transfer functions (thesis 5.1, eq. 5.1; 5.5.2): the symmetry of the print that carries
//! one side of a seam onto the other in pattern space.
//!
//! Convention (errata to eq. 5.4, see docs/shape.md): a seam's transfer T maps pattern points of
//! side b to side a, uv_a(s) = T(uv_b(partner(s))), with T(x) = L x + t. For an ordinary seam L is
//! a rotation by 90°·k about the origin (a 4-fold centre) and t ∈ ℤ² — the symmetries every p4,
//! p4m and p4g print has. For a right-to-wrong seam L = R^k·M with M the mirror (x, y) ↦ (x, −y):
//! p4m has these with t ∈ ℤ² (its mirrors pass through the 4-fold centre), p4g with
//! t ∈ (½, ½) + ℤ² (its mirrors miss the 4-fold centres). The linear part is exact (entries 0, ±1),
//! so composing transfers accumulates no rounding.

use unseam_geom::{Point, Vec2};

/// x ↦ R^k (M^reflect x) + translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transfer {
    /// Quarter turns k ∈ {0, 1, 2, 3} (counter-clockwise).
    pub quarter_turns: u8,
    /// Whether the mirror (x, y) ↦ (x, −y) is applied first.
    pub reflect: bool,
    /// Translation (pattern units).
    pub translation: Vec2,
}

/// The linear part as exact integers: [[a, b], [c, d]].
fn matrix(k: u8, reflect: bool) -> [[i8; 2]; 2] {
    let r: [[i8; 2]; 2] = match k % 4 {
        0 => [[1, 0], [0, 1]],
        1 => [[0, -1], [1, 0]],
        2 => [[-1, 0], [0, -1]],
        _ => [[0, 1], [-1, 0]],
    };
    if reflect { [[r[0][0], -r[0][1]], [r[1][0], -r[1][1]]] } else { r }
}

impl Transfer {
    /// The identity.
    pub const IDENTITY: Transfer =
        Transfer { quarter_turns: 0, reflect: false, translation: Vec2::ZERO };

    /// The linear part applied to a vector.
    pub fn linear(&self, v: Vec2) -> Vec2 {
        let m = matrix(self.quarter_turns, self.reflect);
        Vec2::new(
            m[0][0] as f64 * v.x + m[0][1] as f64 * v.y,
            m[1][0] as f64 * v.x + m[1][1] as f64 * v.y,
        )
    }

    /// The linear part as a 2×2 matrix, rows [[a, b], [c, d]].
    pub fn linear_matrix(&self) -> [[f64; 2]; 2] {
        matrix(self.quarter_turns, self.reflect).map(|r| r.map(f64::from))
    }

    /// Apply to a point.
    pub fn apply(&self, p: Point) -> Point {
        (self.linear(p.to_vec2()) + self.translation).to_point()
    }

    /// self ∘ other (apply `other` first).
    pub fn compose(&self, other: &Transfer) -> Transfer {
        // L1(L2 x + t2) + t1. R^a M^r R^b M^s = R^(a ± b) M^(r xor s), with − when r (M R^b = R^−b M).
        let b =
            if self.reflect { (4 - other.quarter_turns % 4) % 4 } else { other.quarter_turns % 4 };
        Transfer {
            quarter_turns: (self.quarter_turns + b) % 4,
            reflect: self.reflect != other.reflect,
            translation: self.linear(other.translation) + self.translation,
        }
    }

    /// The inverse map.
    pub fn inverse(&self) -> Transfer {
        // L⁻¹ = Lᵀ for these orthogonal maps; a reflection is its own linear inverse.
        let (k, r) = if self.reflect {
            (self.quarter_turns % 4, true)
        } else {
            ((4 - self.quarter_turns % 4) % 4, false)
        };
        let lin = Transfer { quarter_turns: k, reflect: r, translation: Vec2::ZERO };
        Transfer { translation: -lin.linear(self.translation), ..lin }
    }

    /// Whether the linear part is the identity.
    pub fn is_translation(&self) -> bool {
        self.quarter_turns % 4 == 0 && !self.reflect
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Point, b: Point) -> bool {
        (a - b).hypot() < 1e-12
    }

    #[test]
    fn compose_and_inverse_agree_with_pointwise_application() {
        let p = Point::new(0.3, -1.7);
        for k1 in 0..4 {
            for r1 in [false, true] {
                for k2 in 0..4 {
                    for r2 in [false, true] {
                        let a = Transfer {
                            quarter_turns: k1,
                            reflect: r1,
                            translation: Vec2::new(1.0, -2.0),
                        };
                        let b = Transfer {
                            quarter_turns: k2,
                            reflect: r2,
                            translation: Vec2::new(0.5, 3.0),
                        };
                        assert!(close(a.compose(&b).apply(p), a.apply(b.apply(p))));
                        assert!(close(a.inverse().apply(a.apply(p)), p));
                    }
                }
            }
        }
        let quarter = Transfer { quarter_turns: 1, reflect: false, translation: Vec2::ZERO };
        assert!(close(quarter.apply(Point::new(1.0, 0.0)), Point::new(0.0, 1.0)));
    }
}
