//! One boundary segment of a piece: a straight line or a cubic Bézier, with its id.
//!
//! Arclength queries take an explicit accuracy in mm (kurbo's `arclen(accuracy)` convention);
//! lines answer exactly.

use unseam_geom::{CubicBez, Line, ParamCurve, ParamCurveArclen, ParamCurveDeriv, Point, Vec2};

/// Arclength accuracy (mm) used by the convenience queries that take none.
pub const ARCLEN_ACCURACY_MM: f64 = 1e-9;

/// The geometry of a segment, from its start to its end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Curve {
    /// A straight line.
    Line(Line),
    /// A cubic Bézier (start, two control points, end).
    Cubic(CubicBez),
}

/// A segment of a piece's boundary.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Id, unique within the piece, matching `[A-Za-z0-9_-]+`.
    pub id: String,
    /// Geometry in mm.
    pub curve: Curve,
}

impl Curve {
    /// Start point.
    pub fn start(&self) -> Point {
        match self {
            Curve::Line(l) => l.p0,
            Curve::Cubic(c) => c.p0,
        }
    }

    /// End point.
    pub fn end(&self) -> Point {
        match self {
            Curve::Line(l) => l.p1,
            Curve::Cubic(c) => c.p3,
        }
    }

    /// Point at curve parameter t ∈ [0, 1].
    pub fn eval(&self, t: f64) -> Point {
        match self {
            Curve::Line(l) => l.eval(t),
            Curve::Cubic(c) => c.eval(t),
        }
    }

    /// Derivative with respect to the curve parameter at t.
    pub fn deriv(&self, t: f64) -> Vec2 {
        match self {
            Curve::Line(l) => l.p1 - l.p0,
            Curve::Cubic(c) => c.deriv().eval(t).to_vec2(),
        }
    }

    /// Arclength, to the given accuracy (mm).
    pub fn arclen(&self, accuracy: f64) -> f64 {
        match self {
            Curve::Line(l) => l.arclen(accuracy),
            Curve::Cubic(c) => c.arclen(accuracy),
        }
    }

    /// Arclength from the start to parameter t.
    pub fn arclen_to(&self, t: f64, accuracy: f64) -> f64 {
        match self {
            Curve::Line(l) => (l.p1 - l.p0).hypot() * t,
            Curve::Cubic(c) => c.subsegment(0.0..t).arclen(accuracy),
        }
    }

    /// Curve parameter at which the arclength from the start equals `arclen`.
    pub fn param_at_arclen(&self, arclen: f64, accuracy: f64) -> f64 {
        match self {
            Curve::Line(l) => {
                let len = (l.p1 - l.p0).hypot();
                if len > 0.0 { (arclen / len).clamp(0.0, 1.0) } else { 0.0 }
            }
            Curve::Cubic(c) => c.inv_arclen(arclen, accuracy),
        }
    }

    /// Point at normalised arclength s ∈ [0, 1] (s = 0 start, s = 1 end).
    pub fn point_at_normalized_arclen(&self, s: f64, accuracy: f64) -> Point {
        let len = self.arclen(accuracy);
        self.eval(self.param_at_arclen(s.clamp(0.0, 1.0) * len, accuracy))
    }

    /// The same curve traversed backwards.
    pub fn reversed(&self) -> Curve {
        match self {
            Curve::Line(l) => Curve::Line(Line::new(l.p1, l.p0)),
            Curve::Cubic(c) => Curve::Cubic(CubicBez::new(c.p3, c.p2, c.p1, c.p0)),
        }
    }

    /// The curve mapped through an affine map.
    pub fn transformed(&self, a: unseam_geom::Affine) -> Curve {
        match self {
            Curve::Line(l) => Curve::Line(a * *l),
            Curve::Cubic(c) => Curve::Cubic(a * *c),
        }
    }

    /// True when the segment is a straight line (a cubic whose control points lie on the chord
    /// still counts as curved here; callers that care test collinearity themselves).
    pub fn is_line(&self) -> bool {
        matches!(self, Curve::Line(_))
    }

    /// The curve as a cubic (a line becomes the cubic with control points at its thirds).
    pub fn to_cubic(&self) -> CubicBez {
        match self {
            Curve::Line(l) => {
                CubicBez::new(l.p0, l.p0.lerp(l.p1, 1.0 / 3.0), l.p0.lerp(l.p1, 2.0 / 3.0), l.p1)
            }
            Curve::Cubic(c) => *c,
        }
    }
}

impl Segment {
    /// Arclength to [`ARCLEN_ACCURACY_MM`].
    pub fn length(&self) -> f64 {
        self.curve.arclen(ARCLEN_ACCURACY_MM)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arclength_of_line_and_quarter_circle_cubic() {
        let line = Curve::Line(Line::new((0.0, 0.0), (3.0, 4.0)));
        assert_eq!(line.arclen(1e-9), 5.0);
        assert_eq!(line.point_at_normalized_arclen(0.5, 1e-9), Point::new(1.5, 2.0));
        let k = 0.551_915_024_494;
        let arc = Curve::Cubic(CubicBez::new((1.0, 0.0), (1.0, k), (k, 1.0), (0.0, 1.0)));
        assert!((arc.arclen(1e-12) - std::f64::consts::FRAC_PI_2).abs() < 1e-3);
        let mid = arc.point_at_normalized_arclen(0.5, 1e-12);
        assert!((mid.x - mid.y).abs() < 1e-9);
        assert!(arc.reversed().start() == arc.end());
    }
}
