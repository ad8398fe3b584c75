//! Boundary corners of a piece (thesis 6.1–6.2): at every joint between two segments the boundary
//! turns by the angle between the incoming segment's end tangent and the outgoing segment's start
//! tangent, measured on the exact curves. A joint's valence is round(turn / 90°): 1 at an ordinary
//! convex patch corner, 0 where the boundary is (nearly) smooth, −1 at a reflex corner, ±2 at a
//! cusp. In the power representation z = e^{4iθ} the field jumps by 4·turn − 2π·valence across a
//! joint, so the field's winding around a counter-clockwise piece boundary is 4 − Σ valence
//! (Poincaré–Hopf: the interior singularities' indices, in quarters, sum to that).
//!
//! Invariants: turns are in (−180°, 180°]; the corners list holds only joints with valence ≠ 0, in
//! boundary loop order; a corner is flagged `tie` when its turn is within [`TIE_DEG`] of a
//! 45° + k·90° tie, where a small change of the pattern flips its valence.

use super::error::CrossfieldError;
use super::piece_field::Corner;
use std::f64::consts::FRAC_PI_2;
use unseam_garment::{Curve, Piece};
use unseam_geom::Vec2;

/// A turn within this many degrees of 45° + k·90° is flagged as a fragile tie.
pub const TIE_DEG: f64 = 10.0;

/// Control points closer than this (mm) count as coincident when taking end tangents.
const COINCIDENT_MM: f64 = 1e-9;

/// The unit tangent of a curve at its start (`at_end == false`) or end, robust to control points
/// that coincide with the end point (the derivative vanishes there, the direction does not).
pub fn end_tangent(curve: &Curve, at_end: bool) -> Option<Vec2> {
    let pts = match curve {
        Curve::Line(l) => vec![l.p0, l.p1],
        Curve::Cubic(c) => vec![c.p0, c.p1, c.p2, c.p3],
    };
    let n = pts.len();
    let d = if at_end {
        (0..n - 1).rev().map(|i| pts[n - 1] - pts[i]).find(|d| d.hypot() > COINCIDENT_MM)
    } else {
        (1..n).map(|i| pts[i] - pts[0]).find(|d| d.hypot() > COINCIDENT_MM)
    }?;
    Some(d / d.hypot())
}

/// The unit tangent of a curve at parameter t ∈ [0, 1] (end tangents at t = 0 and 1).
pub fn unit_tangent(curve: &Curve, t: f64) -> Option<Vec2> {
    if t <= 0.0 {
        return end_tangent(curve, false);
    }
    if t >= 1.0 {
        return end_tangent(curve, true);
    }
    let d = curve.deriv(t);
    if d.hypot() > COINCIDENT_MM {
        return Some(d / d.hypot());
    }
    let (a, b) = ((t - 1e-6).max(0.0), (t + 1e-6).min(1.0));
    let d = curve.eval(b) - curve.eval(a);
    (d.hypot() > 0.0).then(|| d / d.hypot())
}

/// The turn (radians, CCW positive, in (−π, π]) of the boundary at the joint where segment
/// `segment` starts: from the previous segment's end tangent to this one's start tangent.
pub fn joint_turn(piece: &Piece, segment: usize) -> Result<f64, CrossfieldError> {
    let n = piece.boundary.len();
    let prev = (segment + n - 1) % n;
    let degenerate = |s: usize| CrossfieldError::DegenerateSegment {
        piece: piece.name.clone(),
        segment: piece.boundary[s].id.clone(),
    };
    let t_in = end_tangent(&piece.boundary[prev].curve, true).ok_or_else(|| degenerate(prev))?;
    let t_out =
        end_tangent(&piece.boundary[segment].curve, false).ok_or_else(|| degenerate(segment))?;
    Ok(t_in.cross(t_out).atan2(t_in.dot(t_out)))
}

/// Valence of a joint with the given turn (radians): round(turn / 90°).
pub fn valence_of_turn(turn: f64) -> i32 {
    (turn / FRAC_PI_2).round() as i32
}

/// The jump of arg z (z = e^{4iθ}) across a joint: 4·turn − 2π·valence, in [−π, π].
pub fn representation_jump(turn: f64) -> f64 {
    4.0 * turn - 4.0 * FRAC_PI_2 * f64::from(valence_of_turn(turn))
}

/// Every joint of the piece with valence ≠ 0, in boundary loop order.
pub fn piece_corners(piece: &Piece) -> Result<Vec<Corner>, CrossfieldError> {
    let mut out = Vec::new();
    for (segment, seg) in piece.boundary.iter().enumerate() {
        let turn = joint_turn(piece, segment)?;
        let valence = valence_of_turn(turn);
        if valence == 0 {
            continue;
        }
        let turn_deg = turn.to_degrees();
        let off_tie = (turn_deg.abs() % 90.0 - 45.0).abs();
        out.push(Corner {
            segment,
            point: seg.curve.start(),
            turn_deg,
            valence,
            tie: off_tie < TIE_DEG,
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use unseam_garment::Segment;
    use unseam_geom::{Line, Point};

    fn square() -> Piece {
        let p = [(0.0, 0.0), (100.0, 0.0), (100.0, 50.0), (0.0, 50.0)].map(Point::from);
        Piece {
            name: "sq".into(),
            boundary: (0..4)
                .map(|i| Segment {
                    id: format!("s{i}"),
                    curve: Curve::Line(Line::new(p[i], p[(i + 1) % 4])),
                })
                .collect(),
            placement: None,
            grain: unseam_garment::DEFAULT_GRAIN,
            mirror_of: None,
        }
    }

    #[test]
    fn square_has_four_convex_corners() {
        let c = piece_corners(&square()).unwrap_or_default();
        assert_eq!(c.len(), 4);
        assert!(c.iter().all(|c| c.valence == 1 && !c.tie && (c.turn_deg - 90.0).abs() < 1e-9));
    }
}
