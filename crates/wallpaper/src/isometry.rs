//! Isometries of the plane, x ↦ L·x + t with L orthogonal, stored by the columns of L.
//!
//! Composition, inverse, and a classification (translation, rotation about a centre, mirror about
//! a line, glide) used to name the generators of a group in reports.

use kurbo::{Point, Vec2};

/// An isometry of the plane: x ↦ L·x + t with L orthogonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Isometry {
    /// Image of (1,0) under the linear part.
    pub col_x: Vec2,
    /// Image of (0,1) under the linear part.
    pub col_y: Vec2,
    /// Translation.
    pub translation: Vec2,
}

impl Isometry {
    /// The identity.
    pub const IDENTITY: Isometry = Isometry {
        col_x: Vec2::new(1.0, 0.0),
        col_y: Vec2::new(0.0, 1.0),
        translation: Vec2::ZERO,
    };

    /// The translation by `t`.
    pub fn translate(t: Vec2) -> Isometry {
        Isometry { translation: t, ..Isometry::IDENTITY }
    }

    /// The rotation by `angle` radians (counter-clockwise) about the origin.
    pub fn rotation(angle: f64) -> Isometry {
        let (s, c) = angle.sin_cos();
        Isometry { col_x: Vec2::new(c, s), col_y: Vec2::new(-s, c), translation: Vec2::ZERO }
    }

    /// The reflection across the line through the origin at `angle` radians from the x axis.
    pub fn reflection(angle: f64) -> Isometry {
        // Reflection across direction u = (cos a, sin a): L = 2uuᵀ − I = [[cos 2a, sin 2a],
        // [sin 2a, −cos 2a]].
        let (s, c) = (2.0 * angle).sin_cos();
        Isometry { col_x: Vec2::new(c, s), col_y: Vec2::new(s, -c), translation: Vec2::ZERO }
    }

    /// Apply to a point.
    #[inline]
    pub fn apply(&self, p: Point) -> Point {
        (self.col_x * p.x + self.col_y * p.y + self.translation).to_point()
    }

    /// Apply the linear part to a vector.
    #[inline]
    pub fn apply_linear(&self, v: Vec2) -> Vec2 {
        self.col_x * v.x + self.col_y * v.y
    }

    /// `self ∘ other` (apply `other` first).
    pub fn then_after(&self, other: &Isometry) -> Isometry {
        Isometry {
            col_x: self.apply_linear(other.col_x),
            col_y: self.apply_linear(other.col_y),
            translation: self.apply_linear(other.translation) + self.translation,
        }
    }

    /// The inverse isometry (the linear part is orthogonal, so its inverse is its transpose).
    pub fn inverse(&self) -> Isometry {
        let col_x = Vec2::new(self.col_x.x, self.col_y.x);
        let col_y = Vec2::new(self.col_x.y, self.col_y.y);
        let lin = Isometry { col_x, col_y, translation: Vec2::ZERO };
        Isometry { translation: -lin.apply_linear(self.translation), ..lin }
    }

    /// Determinant of the linear part: +1 for rotations and translations, −1 for reflections and
    /// glides.
    pub fn det(&self) -> f64 {
        self.col_x.x * self.col_y.y - self.col_y.x * self.col_x.y
    }

    /// True when the linear parts agree within `tol`.
    pub fn same_linear(&self, other: &Isometry, tol: f64) -> bool {
        (self.col_x - other.col_x).hypot() <= tol && (self.col_y - other.col_y).hypot() <= tol
    }

    /// Rotation angle of the linear part in radians, in (−π, π] (meaningful when `det() > 0`).
    pub fn angle(&self) -> f64 {
        self.col_x.y.atan2(self.col_x.x)
    }

    /// The fixed point of a non-trivial rotation: solve (I − L)c = t.
    pub fn rotation_centre(&self) -> Option<Point> {
        let a = 1.0 - self.col_x.x;
        let b = -self.col_y.x;
        let c = -self.col_x.y;
        let d = 1.0 - self.col_y.y;
        let det = a * d - b * c;
        if det.abs() < 1e-12 {
            return None;
        }
        let t = self.translation;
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
        let a = 0.5 * self.col_x.y.atan2(self.col_x.x);
        let u = Vec2::new(a.cos(), a.sin());
        let n = Vec2::new(-u.y, u.x);
        let t = self.translation;
        // x ↦ Lx + t with t = t∥ u + t⊥ n: the axis is the line {x : x·n = t⊥/2}, the step t∥.
        let step = t.dot(u);
        let offset = t.dot(n) / 2.0;
        Some((u, (n * offset).to_point(), step))
    }
}
