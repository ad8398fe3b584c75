//! Exact orientation predicates (Shewchuk's adaptive arithmetic via the `robust` crate).
//!
//! Combinatorial decisions (which side of a line, do two segments cross) must never be made with
//! a tolerance: a wrong answer there breaks an invariant rather than moving a point a little.

use kurbo::Point;

/// The side of the directed line a→b on which a point lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    /// Strictly to the left (counter-clockwise turn a→b→c).
    Left,
    /// Strictly to the right (clockwise turn).
    Right,
    /// Exactly on the line.
    On,
}

fn coord(p: Point) -> robust::Coord<f64> {
    robust::Coord { x: p.x, y: p.y }
}

/// Exact orientation of c relative to the directed line a→b.
pub fn orient2d(a: Point, b: Point, c: Point) -> Orientation {
    let d = robust::orient2d(coord(a), coord(b), coord(c));
    // robust::orient2d is positive for a counter-clockwise triple.
    if d > 0.0 {
        Orientation::Left
    } else if d < 0.0 {
        Orientation::Right
    } else {
        Orientation::On
    }
}

/// True when the closed segments p1p2 and q1q2 share a point other than a common endpoint
/// (exact). Segments that only touch at a shared endpoint do not cross.
pub fn segments_cross(p1: Point, p2: Point, q1: Point, q2: Point) -> bool {
    let o1 = orient2d(p1, p2, q1);
    let o2 = orient2d(p1, p2, q2);
    let o3 = orient2d(q1, q2, p1);
    let o4 = orient2d(q1, q2, p2);
    if o1 != o2 && o3 != o4 && ![o1, o2, o3, o4].contains(&Orientation::On) {
        return true;
    }
    // Touching or collinear cases: a point of one segment lies on the other.
    let on = |a: Point, b: Point, c: Point, o: Orientation| {
        o == Orientation::On
            && c.x >= a.x.min(b.x)
            && c.x <= a.x.max(b.x)
            && c.y >= a.y.min(b.y)
            && c.y <= a.y.max(b.y)
    };
    let touches = [
        (on(p1, p2, q1, o1), q1),
        (on(p1, p2, q2, o2), q2),
        (on(q1, q2, p1, o3), p1),
        (on(q1, q2, p2, o4), p2),
    ];
    touches.iter().any(|&(t, c)| t && !((c == p1 || c == p2) && (c == q1 || c == q2)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_signs() {
        let a = Point::new(0.0, 0.0);
        let b = Point::new(1.0, 0.0);
        assert_eq!(orient2d(a, b, Point::new(0.5, 1.0)), Orientation::Left);
        assert_eq!(orient2d(a, b, Point::new(0.5, -1.0)), Orientation::Right);
        assert_eq!(orient2d(a, b, Point::new(2.0, 0.0)), Orientation::On);
    }

    #[test]
    fn crossing_and_touching() {
        let p = |x, y| Point::new(x, y);
        assert!(segments_cross(p(0., 0.), p(1., 1.), p(0., 1.), p(1., 0.)));
        assert!(!segments_cross(p(0., 0.), p(1., 0.), p(1., 0.), p(2., 1.)));
        assert!(segments_cross(p(0., 0.), p(2., 0.), p(1., 0.), p(1., 1.)));
        assert!(!segments_cross(p(0., 0.), p(1., 0.), p(0., 1.), p(1., 1.)));
        // Collinear overlap beyond a shared endpoint is a crossing.
        assert!(segments_cross(p(0., 0.), p(2., 0.), p(0., 0.), p(1., 0.)));
    }
}
