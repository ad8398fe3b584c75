//! Isometries of the plane, x ↦ L·x + t with L orthogonal: a checked newtype over the one affine
//! type, [`Affine`] (see `unseam_geom::AffineColumns`).
//!
//! Why a newtype and not a bare `Affine`: a group element's linear part is orthogonal, and the
//! code relies on it — the inverse is the transpose (exact, no division by a determinant that
//! rounding would make 1 ± ε), [`Isometry::rotation_centre`] and [`Isometry::axis`] classify by
//! the sign of the determinant. Every constructor makes L orthogonal (rotations, reflections,
//! translations and their compositions) or checks it ([`Isometry::from_affine`]). The entries
//! stay floating point: the lattices of p3/p6 have irrational coordinates, so the groups are not
//! integer matrices here (the exact integer structure lives in the methods' solvers).
//!
//! Composition, inverse, and a classification (translation, rotation about a centre, mirror about
//! a line, glide) used to name the generators of a group in reports.

use unseam_geom::AffineColumns;
use unseam_geom::{Affine, Point, Vec2};

/// Largest deviation of LᵀL from the identity accepted by [`Isometry::from_affine`].
pub const ORTHOGONAL_TOL: f64 = 1e-9;

/// An isometry of the plane: x ↦ L·x + t with L orthogonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isometry(Affine);

impl Isometry {
    /// The identity.
    pub const IDENTITY: Isometry = Isometry(Affine::IDENTITY);

    /// The translation by `t`.
    pub fn translate(t: Vec2) -> Isometry {
        Isometry(Affine::translate(t))
    }

    /// The rotation by `angle` radians (counter-clockwise) about the origin.
    pub fn rotation(angle: f64) -> Isometry {
        let (s, c) = angle.sin_cos();
        Isometry(Affine::from_columns(Vec2::new(c, s), Vec2::new(-s, c), Vec2::ZERO))
    }

    /// The reflection across the line through the origin at `angle` radians from the x axis.
    pub fn reflection(angle: f64) -> Isometry {
        // Reflection across direction u = (cos a, sin a): L = 2uuᵀ − I = [[cos 2a, sin 2a],
        // [sin 2a, −cos 2a]].
        let (s, c) = (2.0 * angle).sin_cos();
        Isometry(Affine::from_columns(Vec2::new(c, s), Vec2::new(s, -c), Vec2::ZERO))
    }

    /// `m` as an isometry, or None when its linear part is not orthogonal within
    /// [`ORTHOGONAL_TOL`] (or not finite).
    pub fn from_affine(m: Affine) -> Option<Isometry> {
        let (x, y) = (m.col_x(), m.col_y());
        let off = [x.hypot2() - 1.0, y.hypot2() - 1.0, x.dot(y)];
        let finite = m.as_coeffs().iter().all(|c| c.is_finite());
        (finite && off.iter().all(|e| e.abs() <= ORTHOGONAL_TOL)).then_some(Isometry(m))
    }

    /// The same linear part followed by the translation `t` instead of this one's.
    pub fn with_translation(&self, t: Vec2) -> Isometry {
        Isometry(self.0.with_translation(t))
    }

    /// The map as an [`Affine`].
    pub fn affine(&self) -> Affine {
        self.0
    }

    /// Image of (1,0) under the linear part.
    pub fn col_x(&self) -> Vec2 {
        self.0.col_x()
    }

    /// Image of (0,1) under the linear part.
    pub fn col_y(&self) -> Vec2 {
        self.0.col_y()
    }

    /// Translation.
    pub fn translation(&self) -> Vec2 {
        self.0.translation()
    }

    /// Apply to a point.
    #[inline]
    pub fn apply(&self, p: Point) -> Point {
        self.0 * p
    }

    /// Apply the linear part to a vector.
    #[inline]
    pub fn apply_linear(&self, v: Vec2) -> Vec2 {
        self.0.apply_linear(v)
    }

    /// `self ∘ other` (apply `other` first).
    pub fn then_after(&self, other: &Isometry) -> Isometry {
        Isometry(self.0 * other.0)
    }

    /// The inverse isometry (the linear part is orthogonal, so its inverse is its transpose).
    pub fn inverse(&self) -> Isometry {
        let [a, b, c, d, ..] = self.0.as_coeffs();
        let lin = Affine::new([a, c, b, d, 0.0, 0.0]);
        Isometry(lin.with_translation(-lin.apply_linear(self.translation())))
    }

    /// Determinant of the linear part: +1 for rotations and translations, −1 for reflections and
    /// glides.
    pub fn det(&self) -> f64 {
        self.0.determinant()
    }

    /// True when the linear parts agree within `tol`.
    pub fn same_linear(&self, other: &Isometry, tol: f64) -> bool {
        (self.col_x() - other.col_x()).hypot() <= tol
            && (self.col_y() - other.col_y()).hypot() <= tol
    }

    /// Rotation angle of the linear part in radians, in (−π, π] (meaningful when `det() > 0`).
    pub fn angle(&self) -> f64 {
        let x = self.col_x();
        x.y.atan2(x.x)
    }

    /// The fixed point of a non-trivial rotation: solve (I − L)c = t.
    pub fn rotation_centre(&self) -> Option<Point> {
        let (x, y) = (self.col_x(), self.col_y());
        let (a, b, c, d) = (1.0 - x.x, -y.x, -x.y, 1.0 - y.y);
        let det = a * d - b * c;
        if det.abs() < 1e-12 {
            return None;
        }
        let t = self.translation();
        Some(Point::new((d * t.x - b * t.y) / det, (a * t.y - c * t.x) / det))
    }

    /// For an orientation-reversing isometry: the unit direction of its axis, a point on the
    /// axis, and the glide step along the axis (zero for a mirror).
    pub fn axis(&self) -> Option<(Vec2, Point, f64)> {
        if self.det() > 0.0 {
            return None;
        }
        // The +1 eigenvector of L = [[c, s], [s, −c]] is (cos a, sin a) with (c, s) = (cos 2a,
        // sin 2a).
        let a = 0.5 * self.angle();
        let u = Vec2::new(a.cos(), a.sin());
        let n = Vec2::new(-u.y, u.x);
        let t = self.translation();
        // x ↦ Lx + t with t = t∥ u + t⊥ n: the axis is the line {x : x·n = t⊥/2}, the step t∥.
        let step = t.dot(u);
        let offset = t.dot(n) / 2.0;
        Some((u, (n * offset).to_point(), step))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_3;

    #[test]
    fn inverse_composition_and_the_orthogonality_check() {
        let g = Isometry::rotation(FRAC_PI_3).with_translation(Vec2::new(3.0, -1.0));
        let h = Isometry::reflection(0.4).with_translation(Vec2::new(0.5, 2.0));
        for m in [g, h, g.then_after(&h)] {
            let id = m.then_after(&m.inverse());
            assert!(id.same_linear(&Isometry::IDENTITY, 1e-15) && id.translation().hypot() < 1e-14);
            assert_eq!(Isometry::from_affine(m.affine()), Some(m));
        }
        let p = Point::new(1.0, 2.0);
        assert!((g.then_after(&h).apply(p) - g.apply(h.apply(p))).hypot() < 1e-14);
        assert!(Isometry::from_affine(Affine::scale(1.001)).is_none());
        assert!(Isometry::from_affine(Affine::skew(0.1, 0.0)).is_none());
        assert!(Isometry::from_affine(Affine::translate((f64::NAN, 0.0))).is_none());
        let c = g.rotation_centre().expect("a rotation has a centre");
        assert!((g.apply(c) - c).hypot() < 1e-12);
        let (u, on_axis, step) = h.axis().expect("a reflection has an axis");
        assert!((h.apply(on_axis) - (on_axis + u * step)).hypot() < 1e-12);
    }
}
