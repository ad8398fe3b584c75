//! One GarmentCode edge in absolute mm, and its conversion into `n` model segments cut at equal
//! normalised arclength.
//!
//! Bézier control points are stored relative to the edge (FORMAT.md §3): with S, E the end
//! vertices, d = E − S and n = d turned +90°, a control point is S + u·d + v·n. A quadratic
//! (S, Q, E) is raised to the cubic (S, S + ⅔(Q − S), E + ⅔(Q − E), E) exactly. Arcs are in
//! [`arc`](super::arc).
//!
//! Cutting a line or cubic into `n` parts (needed when its seam partner is an arc that takes
//! several cubics): the cut parameters are found by kurbo's `inv_arclen` at
//! [`ARCLEN_ACCURACY_MM`], and each part is the exact sub-curve (de Casteljau), so the parts
//! together are the edge unchanged. Joints are made bit-identical (a part starts at the very
//! point the previous one ends).

use super::arc::CircleArc;
use crate::Curve;
use crate::segment::ARCLEN_ACCURACY_MM;
use unseam_geom::{CubicBez, Line, ParamCurve, ParamCurveArclen, Point, Vec2};

/// An edge's geometry in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgeShape {
    /// Straight.
    Line(Line),
    /// Cubic Bézier (quadratics are raised to this).
    Cubic(CubicBez),
    /// Circular arc.
    Arc(CircleArc),
}

/// The absolute point of relative control coordinates (u, v) on the edge S→E.
pub fn rel_to_abs(s: Point, e: Point, u: f64, v: f64) -> Point {
    let d = e - s;
    let n = Vec2::new(-d.y, d.x);
    s + d * u + n * v
}

/// The cubic equal to the quadratic Bézier (s, q, e).
pub fn quadratic_to_cubic(s: Point, q: Point, e: Point) -> CubicBez {
    CubicBez::new(s, s + (q - s) * (2.0 / 3.0), e + (q - e) * (2.0 / 3.0), e)
}

impl EdgeShape {
    /// The fewest segments this edge needs on its own (arcs: to stay within the tolerance).
    pub fn min_parts(&self, arc_tolerance_mm: f64) -> usize {
        match self {
            EdgeShape::Line(_) | EdgeShape::Cubic(_) => 1,
            EdgeShape::Arc(a) => a.pieces_for_tolerance(arc_tolerance_mm),
        }
    }

    /// The edge as `n` model curves of equal arclength, in order from its start.
    pub fn parts(&self, n: usize) -> Vec<Curve> {
        let n = n.max(1);
        let mut out: Vec<Curve> = match self {
            EdgeShape::Arc(a) => a.cubics(n).into_iter().map(Curve::Cubic).collect(),
            EdgeShape::Line(l) => (0..n)
                .map(|i| {
                    let p0 = if i == 0 { l.p0 } else { l.eval(i as f64 / n as f64) };
                    let p1 = if i + 1 == n { l.p1 } else { l.eval((i + 1) as f64 / n as f64) };
                    Curve::Line(Line::new(p0, p1))
                })
                .collect(),
            EdgeShape::Cubic(c) => {
                if n == 1 {
                    vec![Curve::Cubic(*c)]
                } else {
                    let len = c.arclen(ARCLEN_ACCURACY_MM);
                    let mut ts = vec![0.0];
                    ts.extend(
                        (1..n).map(|i| c.inv_arclen(len * i as f64 / n as f64, ARCLEN_ACCURACY_MM)),
                    );
                    ts.push(1.0);
                    ts.windows(2).map(|w| Curve::Cubic(c.subsegment(w[0]..w[1]))).collect()
                }
            }
        };
        // Bit-identical joints and exact ends.
        let (first, last) = (self.start(), self.end());
        let mut prev = first;
        let count = out.len();
        for (i, curve) in out.iter_mut().enumerate() {
            let end = if i + 1 == count { last } else { curve.end() };
            *curve = match *curve {
                Curve::Line(_) => Curve::Line(Line::new(prev, end)),
                Curve::Cubic(c) => Curve::Cubic(CubicBez::new(prev, c.p1, c.p2, end)),
            };
            prev = end;
        }
        out
    }

    /// Start point.
    pub fn start(&self) -> Point {
        match self {
            EdgeShape::Line(l) => l.p0,
            EdgeShape::Cubic(c) => c.p0,
            EdgeShape::Arc(a) => a.start,
        }
    }

    /// End point.
    pub fn end(&self) -> Point {
        match self {
            EdgeShape::Line(l) => l.p1,
            EdgeShape::Cubic(c) => c.p3,
            EdgeShape::Arc(a) => a.end,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FORMAT.md §8: the t-shirt armhole and the pants quadratic (cm).
    #[test]
    fn worked_examples_from_the_format_notes() {
        let (s, e) = (Point::new(-17.2968, 46.8584), Point::new(-27.3864, 28.9738));
        let c1 = rel_to_abs(s, e, 0.49542, 0.20491);
        let c2 = rel_to_abs(s, e, 0.79476, 0.35083);
        assert!((c1 - Point::new(-18.6307, 35.9306)).hypot() < 1e-3);
        assert!((c2 - Point::new(-19.0411, 29.1046)).hypot() < 1e-3);
        let len = CubicBez::new(s, c1, c2, e).arclen(1e-9);
        assert!((len - 22.99602).abs() < 1e-3);

        let (s, e) = (Point::new(1.7281, 100.2436), Point::new(0.0, 76.7599));
        let q = rel_to_abs(s, e, 0.50145, -0.03669);
        assert!((q - Point::new(0.0, 88.5312)).hypot() < 1e-3);
        let c = quadratic_to_cubic(s, q, e);
        assert!((c.p1 - Point::new(0.5761, 92.4354)).hypot() < 1e-3);
        assert!((c.p2 - Point::new(0.0, 84.6075)).hypot() < 1e-3);
        assert!((c.arclen(1e-9) - 23.568).abs() < 1e-3);
    }

    #[test]
    fn cubic_parts_have_equal_length_and_meet_exactly() {
        let c = CubicBez::new((0.0, 0.0), (10.0, 40.0), (60.0, -20.0), (80.0, 10.0));
        let parts = EdgeShape::Cubic(c).parts(3);
        let total = c.arclen(1e-9);
        for (i, p) in parts.iter().enumerate() {
            assert!((p.arclen(1e-9) - total / 3.0).abs() < 1e-7);
            if i > 0 {
                assert_eq!(p.start(), parts[i - 1].end());
            }
        }
        assert_eq!(parts[0].start(), c.p0);
        assert_eq!(parts[2].end(), c.p3);
    }
}
