//! A segment's exact curve addressed by normalised arclength s ∈ [0, 1], the parameter seams are
//! matched by: point, unit tangent and inward normal at s, and the s of the curve point nearest
//! to a given point.
//!
//! Accuracy: arclengths to [`ACCURACY_MM`]; nearest points through kurbo's
//! `ParamCurveNearest` to the same accuracy.

use unseam_garment::Curve;
use unseam_geom::{ParamCurveNearest, Point, Vec2};

/// Arclength and nearest-point accuracy, mm.
pub const ACCURACY_MM: f64 = 1e-7;

/// A curve with its length, queried by normalised arclength.
#[derive(Debug, Clone, Copy)]
pub struct ArcCurve {
    curve: Curve,
    len: f64,
}

/// Point, unit tangent (direction of increasing s) and inward unit normal at some s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Point on the curve, mm.
    pub point: Point,
    /// Unit tangent.
    pub tangent: Vec2,
    /// Unit normal towards the piece's interior: the tangent turned +90°, because every
    /// boundary loop runs counter-clockwise (interior on the left).
    pub inward: Vec2,
}

impl ArcCurve {
    /// Wrap a curve, measuring its length once.
    pub fn new(curve: Curve) -> Self {
        ArcCurve { len: curve.arclen(ACCURACY_MM), curve }
    }

    /// Length, mm.
    pub fn len(&self) -> f64 {
        self.len
    }

    /// The frame at normalised arclength s (clamped to [0, 1]).
    pub fn frame(&self, s: f64) -> Frame {
        let t = self.curve.param_at_arclen(s.clamp(0.0, 1.0) * self.len, ACCURACY_MM);
        let point = self.curve.eval(t);
        let mut d = self.curve.deriv(t);
        if d.hypot2() == 0.0 {
            // A cubic with a control point on an end point has a zero derivative there; the
            // chord to a point slightly inside gives the direction.
            let t2 = if t < 0.5 { t + 1e-6 } else { t - 1e-6 };
            d = (self.curve.eval(t2) - point) * if t < 0.5 { 1.0 } else { -1.0 };
        }
        let tangent = d.normalize();
        Frame { point, tangent, inward: tangent.turn_90() }
    }

    /// Normalised arclength of the curve point nearest to `p`, and the distance, mm.
    pub fn nearest_s(&self, p: Point) -> (f64, f64) {
        let n = match self.curve {
            Curve::Line(l) => l.nearest(p, ACCURACY_MM),
            Curve::Cubic(c) => c.nearest(p, ACCURACY_MM),
        };
        let s = if self.len > 0.0 {
            (self.curve.arclen_to(n.t, ACCURACY_MM) / self.len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (s, n.distance_sq.sqrt())
    }

    /// Bounding box of the exact curve.
    pub fn bounding_box(&self) -> unseam_geom::Rect {
        match self.curve {
            Curve::Line(l) => unseam_geom::Rect::from_points(l.p0, l.p1),
            Curve::Cubic(c) => unseam_geom::ParamCurveExtrema::bounding_box(&c),
        }
    }
}
