//! Polygons given as point loops (first point not repeated at the end).

use kurbo::Point;

/// Signed area (positive for a counter-clockwise loop), by the shoelace formula.
pub fn polygon_signed_area(loop_: &[Point]) -> f64 {
    let n = loop_.len();
    (0..n)
        .map(|i| {
            let (p, q) = (loop_[i], loop_[(i + 1) % n]);
            p.x * q.y - q.x * p.y
        })
        .sum::<f64>()
        * 0.5
}

/// Even–odd point-in-polygon test. Points exactly on the boundary may go either way.
pub fn point_in_polygon(loop_: &[Point], p: Point) -> bool {
    let n = loop_.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (loop_[i], loop_[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if p.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square() {
        let sq = [Point::new(0., 0.), Point::new(2., 0.), Point::new(2., 2.), Point::new(0., 2.)];
        assert_eq!(polygon_signed_area(&sq), 4.0);
        assert!(point_in_polygon(&sq, Point::new(1., 1.)));
        assert!(!point_in_polygon(&sq, Point::new(3., 1.)));
    }
}
