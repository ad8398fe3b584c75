//! Mesh quality measures: triangle angles, the sharp input corners the refinement cannot fix, and
//! areas.
//!
//! Angles are computed from edge vectors with `atan2(|cross|, dot)`, which is accurate for angles
//! near 0 and π (unlike `acos` of a normalised dot product).

use serde::Serialize;
use unseam_geom::{Point, Vec2};

/// A boundary vertex whose interior angle (between its two boundary edges, measured inside the
/// piece) is too sharp for the triangles next to it to reach the angle limit without moving or
/// adding boundary vertices (see [`SHARP_CORNER_FACTOR`]): reported instead of fought.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SharpCorner {
    /// The boundary vertex.
    pub vertex: u32,
    /// The segment starting (or containing) that vertex.
    pub segment: usize,
    /// Interior angle (degrees).
    pub angle_deg: f64,
}

/// A corner counts as sharp when its interior angle is below this factor times the angle limit.
///
/// Why not the limit itself: the boundary is fixed and uniformly sampled, so in a corner of angle θ
/// with both legs sampled at spacing h no Steiner point fits within about 2h of the apex (the
/// legs' diametral circles cover the wedge), and the wedge is filled by triangles of leg vertices
/// only. The ear (apex θ) is fine, but its neighbour — leg points at h and 2h on one side and h on
/// the other — has sides h, 2h·sin(θ/2) and |(2, 0) − (cos θ, sin θ)|·h; by the law of cosines its
/// smallest angle is 23.8° at θ = 30°, 25.9° at 35°, 27° at 40° and 28° at about 42° ≈ 1.5 × 28°.
/// The triangles within two boundary steps of such a corner are the ones exempted from the limit.
pub const SHARP_CORNER_FACTOR: f64 = 1.5;

/// Boundary steps on each side of a sharp corner within which triangles are "next to" it.
pub const SHARP_CORNER_REACH: usize = 2;

/// Angle (radians) between two vectors, in [0, π].
pub fn angle_between(a: Vec2, b: Vec2) -> f64 {
    a.cross(b).abs().atan2(a.dot(b))
}

/// The three corner angles (radians) of a triangle, at its first, second and third vertex.
pub fn triangle_angles(p: [Point; 3]) -> [f64; 3] {
    [
        angle_between(p[1] - p[0], p[2] - p[0]),
        angle_between(p[2] - p[1], p[0] - p[1]),
        angle_between(p[0] - p[2], p[1] - p[2]),
    ]
}

/// Smallest corner angle of a triangle (degrees).
pub fn min_angle_deg(p: [Point; 3]) -> f64 {
    let [a, b, c] = triangle_angles(p);
    a.min(b).min(c).to_degrees()
}

/// Signed area of a triangle (positive when counter-clockwise).
pub fn triangle_signed_area(p: [Point; 3]) -> f64 {
    0.5 * (p[1] - p[0]).cross(p[2] - p[0])
}

/// Whether a loop is counter-clockwise (positive signed area).
pub fn loop_is_ccw(loop_: &[Point]) -> bool {
    unseam_geom::polygon_signed_area(loop_) > 0.0
}

/// Interior angle (degrees, in (0, 360)) of a counter-clockwise loop at vertex i.
pub fn interior_angle_deg(loop_: &[Point], i: usize) -> f64 {
    let n = loop_.len();
    let p = loop_[i];
    let next = loop_[(i + 1) % n] - p;
    let prev = loop_[(i + n - 1) % n] - p;
    // Counter-clockwise from the outgoing edge to the incoming edge's reverse sweeps the inside.
    let a = next.cross(prev).atan2(next.dot(prev));
    let a = if a < 0.0 { a + std::f64::consts::TAU } else { a };
    a.to_degrees()
}

/// Boundary vertices of a counter-clockwise loop whose interior angle is below `threshold_deg`
/// (callers pass [`SHARP_CORNER_FACTOR`] times the angle limit).
/// `segment_of[i]` is the segment of loop vertex i.
pub fn sharp_corners(
    loop_: &[Point],
    segment_of: &[usize],
    threshold_deg: f64,
) -> Vec<SharpCorner> {
    (0..loop_.len())
        .filter_map(|i| {
            let angle_deg = interior_angle_deg(loop_, i);
            (angle_deg < threshold_deg).then(|| SharpCorner {
                vertex: i as u32,
                segment: segment_of[i],
                angle_deg,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_of_known_triangles() {
        let eq = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(0.5, 3f64.sqrt() / 2.0)];
        assert!((min_angle_deg(eq) - 60.0).abs() < 1e-12);
        let sq = [Point::new(0., 0.), Point::new(1., 0.), Point::new(1., 1.), Point::new(0., 1.)];
        assert!((interior_angle_deg(&sq, 2) - 90.0).abs() < 1e-12);
        let notch =
            [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 0.2), Point::new(0., 2.)];
        assert!(interior_angle_deg(&notch, 2) > 180.0);
        assert!(interior_angle_deg(&notch, 1) < 12.0);
        assert_eq!(sharp_corners(&notch, &[0, 1, 2, 3], 25.0).len(), 1);
    }
}
