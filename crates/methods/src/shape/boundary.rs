//! Pattern-space boundary positions (end of thesis 5.5.1): where every boundary vertex of every
//! piece goes once the seam corners are placed.
//!
//! Seam segments take one shared curve in pattern space, so both sides are exact copies under the
//! seam's transfer: side a gets the curve C(s), side b gets T⁻¹(C(partner(s))). Two choices of C:
//! - [`SeamCurve::Chord`] — the thesis: the straight chord between the placed corners, vertices
//!   interpolated linearly in normalised arclength.
//! - [`SeamCurve::Blend`] — the thesis's "more general solution": each side's own rigidly placed
//!   curve is mapped by the similarity that puts its ends on the placed corners, and the two are
//!   averaged. Curved seams (sleeve caps, armholes) keep their bend, so a corner between two
//!   curves keeps its convexity far more often than with chords (measured in docs/shape.md).
//!
//! Other boundaries keep their rigidly placed shape plus the displacement of their end corners,
//! interpolated linearly in normalised arclength (errata: divide by edges, not vertices).

use unseam_geom::{Point, Vec2};

/// How seam curves are shaped in pattern space.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeamCurve {
    /// Straight chords (thesis 5.2).
    Chord,
    /// Average of the two sides' similarity-fitted shapes (default).
    #[default]
    Blend,
}

/// Complex multiplication of two vectors viewed as complex numbers.
fn cmul(a: Vec2, b: Vec2) -> Vec2 {
    Vec2::new(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x)
}

/// Complex division a / b (b ≠ 0).
fn cdiv(a: Vec2, b: Vec2) -> Vec2 {
    let d = b.hypot2();
    Vec2::new((a.x * b.x + a.y * b.y) / d, (a.y * b.x - a.x * b.y) / d)
}

/// Map a polyline by the similarity taking its first point to `p0` and its last to `p1`. A
/// polyline whose ends coincide (a closed curve, impossible for a seam side) is only translated.
pub fn fit_ends(curve: &[Point], p0: Point, p1: Point) -> Vec<Point> {
    let (Some(&a0), Some(&a1)) = (curve.first(), curve.last()) else { return vec![] };
    let chord = a1 - a0;
    let z = if chord.hypot2() > 0.0 { cdiv(p1 - p0, chord) } else { Vec2::new(1.0, 0.0) };
    curve.iter().map(|&q| p0 + cmul(q - a0, z)).collect()
}

/// The shared seam curve, in side a's frame, at side a's samples (k = 0..=n). `side_a` is side a
/// rigidly placed, `side_b_in_a` side b rigidly placed and carried by the transfer into a's frame,
/// already re-indexed to a's samples; `p0`, `p1` the placed corners.
pub fn seam_curve(
    mode: SeamCurve,
    side_a: &[Point],
    side_b_in_a: &[Point],
    p0: Point,
    p1: Point,
) -> Vec<Point> {
    let n = side_a.len().saturating_sub(1).max(1) as f64;
    match mode {
        SeamCurve::Chord => (0..side_a.len()).map(|k| p0.lerp(p1, k as f64 / n)).collect(),
        SeamCurve::Blend => {
            let a = fit_ends(side_a, p0, p1);
            let b = fit_ends(side_b_in_a, p0, p1);
            let mut out: Vec<Point> = a.iter().zip(&b).map(|(&x, &y)| x.midpoint(y)).collect();
            // The ends are the placed corners exactly, not a rounded average of them.
            if let Some(l) = out.last_mut() {
                *l = p1;
            }
            if let Some(f) = out.first_mut() {
                *f = p0;
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_curves_keep_their_shape_and_hit_the_corners() {
        let arc: Vec<Point> = (0..=8)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / 8.0;
                Point::new(-t.cos(), t.sin())
            })
            .collect();
        let fitted = fit_ends(&arc, Point::new(0.0, 0.0), Point::new(0.0, 4.0));
        assert!((fitted[0] - Point::new(0.0, 0.0)).hypot() < 1e-12);
        assert!((fitted[8] - Point::new(0.0, 4.0)).hypot() < 1e-12);
        // A half circle of radius 1 scaled by 2 and turned 90°: the midpoint bulges 2 to the side.
        assert!((fitted[4] - Point::new(-2.0, 2.0)).hypot() < 1e-12, "{:?}", fitted[4]);
        let both =
            seam_curve(SeamCurve::Blend, &arc, &arc, Point::new(0.0, 0.0), Point::new(0.0, 4.0));
        assert!((both[4] - fitted[4]).hypot() < 1e-12);
        let chord =
            seam_curve(SeamCurve::Chord, &arc, &arc, Point::new(0.0, 0.0), Point::new(0.0, 4.0));
        assert!((chord[4] - Point::new(0.0, 2.0)).hypot() < 1e-12);
    }
}
