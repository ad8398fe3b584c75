//! Affine maps of the plane, x ↦ L·x + t: the one type is kurbo's [`Affine`] (coefficients
//! `[a, b, c, d, e, f]`, L's columns (a, b) and (c, d), t = (e, f)); this module adds the column
//! view the rest of unseam speaks in.
//!
//! Why kurbo's type and no other: every curve and point already is kurbo's, `Affine` composes
//! (`*`), inverts and transforms curves, and a second matrix type would need conversions at every
//! crate boundary. Maps with more structure are checked newtypes over it (the wallpaper crate's
//! `Isometry`: L orthogonal, so its inverse is exactly a transpose); the pixel → pattern maps of
//! the rasterizer are plain `Affine`s. A 2×2 linear map without translation (a Jacobian) is
//! [`crate::Linear2`], for its singular values.
//!
//! Floating-point order: `Affine * p` evaluates (a·x + c·y) + e. The rasterizer evaluates its
//! maps as (e + a·x) + c·y ([`AffineColumns::apply_translation_first`]), the order its print
//! bytes were produced with; the two differ in the last bit, so each caller keeps its own.

use crate::Linear2;
use kurbo::{Affine, Point, Vec2};

/// The column view of an [`Affine`] map.
pub trait AffineColumns {
    /// The map x ↦ x.x·`col_x` + x.y·`col_y` + `translation`.
    fn from_columns(col_x: Vec2, col_y: Vec2, translation: Vec2) -> Affine;
    /// Image of (1, 0) under the linear part.
    fn col_x(&self) -> Vec2;
    /// Image of (0, 1) under the linear part.
    fn col_y(&self) -> Vec2;
    /// The linear part.
    fn linear(&self) -> Linear2;
    /// The linear part applied to a vector: (a·v.x + c·v.y, b·v.x + d·v.y).
    fn apply_linear(&self, v: Vec2) -> Vec2;
    /// The map at `p`, summed as (t + col_x·p.x) + col_y·p.y (see the module doc).
    fn apply_translation_first(&self, p: Point) -> Point;
    /// The map (1 − s)·self + s·other, coefficient by coefficient as `c + s·(o − c)` (affine
    /// maps form a vector space; used to blend two extensions of a print).
    fn lerp(&self, other: &Affine, s: f64) -> Affine;
}

impl AffineColumns for Affine {
    #[inline]
    fn from_columns(col_x: Vec2, col_y: Vec2, translation: Vec2) -> Affine {
        Affine::new([col_x.x, col_x.y, col_y.x, col_y.y, translation.x, translation.y])
    }

    #[inline]
    fn col_x(&self) -> Vec2 {
        let [a, b, ..] = self.as_coeffs();
        Vec2::new(a, b)
    }

    #[inline]
    fn col_y(&self) -> Vec2 {
        let [_, _, c, d, ..] = self.as_coeffs();
        Vec2::new(c, d)
    }

    #[inline]
    fn linear(&self) -> Linear2 {
        Linear2 { col_x: self.col_x(), col_y: self.col_y() }
    }

    #[inline]
    fn apply_linear(&self, v: Vec2) -> Vec2 {
        self.col_x() * v.x + self.col_y() * v.y
    }

    #[inline]
    fn apply_translation_first(&self, p: Point) -> Point {
        self.translation().to_point() + self.col_x() * p.x + self.col_y() * p.y
    }

    fn lerp(&self, other: &Affine, s: f64) -> Affine {
        let (c, o) = (self.as_coeffs(), other.as_coeffs());
        Affine::new(std::array::from_fn(|k| c[k] + s * (o[k] - c[k])))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_round_trip_and_agree_with_kurbo() {
        let m =
            Affine::from_columns(Vec2::new(2.0, 0.5), Vec2::new(-1.0, 3.0), Vec2::new(7.0, -4.0));
        assert_eq!(m.col_x(), Vec2::new(2.0, 0.5));
        assert_eq!(m.col_y(), Vec2::new(-1.0, 3.0));
        assert_eq!(m.translation(), Vec2::new(7.0, -4.0));
        assert_eq!(m.linear().det(), m.determinant());
        let p = Point::new(0.25, -8.0);
        // Exact values here (dyadic), so both summation orders agree with kurbo's product.
        assert_eq!(m.apply_translation_first(p), m * p);
        assert_eq!(m.apply_linear(Vec2::new(1.0, 1.0)), Vec2::new(1.0, 3.5));
        let half = m.lerp(&Affine::IDENTITY, 0.5);
        assert_eq!(half.as_coeffs(), [1.5, 0.25, -0.5, 2.0, 3.5, -2.0]);
        assert_eq!(m.lerp(&Affine::IDENTITY, 0.0), m);
    }

    #[test]
    fn summation_orders_are_kept_apart() {
        // (e + a·x) + c·y and (a·x + c·y) + e round differently here: the rasterizer depends on
        // getting its own order.
        // Above 2⁵³ the spacing is 2: 2⁵³ + 1 ties to the even 2⁵³, twice; 1 + 1 = 2 does not.
        let big = 2f64.powi(53);
        let m = Affine::from_columns(Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(big, 0.0));
        let p = Point::new(1.0, 1.0);
        assert_eq!(m.apply_translation_first(p).x, big);
        assert_eq!((m * p).x, big + 2.0);
    }
}
