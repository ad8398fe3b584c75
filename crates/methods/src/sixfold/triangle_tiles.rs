//! The triangle tile of a sixfold print and the affine map of one mesh triangle onto it
//! (thesis 4.2 and 4.2.1).
//!
//! Every print with sixfold rotations (groups p6 and p6m) has an equilateral fundamental triangle
//! whose corners are 6-fold rotation centres. With the wallpaper crate's origin convention
//! (a 6-fold centre at the origin, hexagonal lattice (1,0), (½,√3/2)) the lattice triangle
//! (0,0), (1,0), (½,√3/2) is such a tile. Because the rotations about its corners carry any
//! directed lattice edge onto any other, two triangles that share an edge agree along it modulo
//! the group whatever lattice edge each of them maps it to (4.2.1): barycentric interpolation
//! along the edge depends only on the two end values.
//!
//! Invariant: a counter-clockwise mm triangle maps onto a counter-clockwise lattice triangle
//! (p6 has no reflections, so orientation is kept). The three cyclic corner assignments differ by
//! a 120° rotation about the tile's centre, which is a 3-fold centre of the group: they print the
//! same. We still pick one deterministically — the one whose map turns the print least — so that
//! pattern coordinates stay close to "upright" and reproducible.

use unseam_geom::{Linear2, Point, Vec2};

/// The lattice triangle every mesh triangle is mapped onto, counter-clockwise.
pub const LATTICE_TRIANGLE: [Point; 3] =
    [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(0.5, 0.866_025_403_784_438_6)];

/// The linear part of the affine map taking the mm triangle `xy` to the pattern triangle `uv`
/// (corner i to corner i), or `None` for a degenerate mm triangle.
pub fn triangle_jacobian(xy: [Point; 3], uv: [Point; 3]) -> Option<Linear2> {
    // J · [x1−x0, x2−x0] = [u1−u0, u2−u0]  ⇒  J = U · X⁻¹.
    let x = Linear2 { col_x: xy[1] - xy[0], col_y: xy[2] - xy[0] };
    let u = Linear2 { col_x: uv[1] - uv[0], col_y: uv[2] - uv[0] };
    Some(u.compose(&x.inverse()?))
}

/// Rotation angle (radians) of the similarity part of a 2×2 map.
fn rotation_angle(j: &Linear2) -> f64 {
    // For M = [[a, b], [c, d]] the closest similarity is E·R(φ) with φ = atan2(c − b, a + d)
    // (the same split as `Linear2::singular_values`).
    let (a, b, c, d) = (j.col_x.x, j.col_y.x, j.col_x.y, j.col_y.y);
    (c - b).atan2(a + d)
}

/// Pattern points for the three corners of a counter-clockwise mm triangle: a cyclic
/// assignment of [`LATTICE_TRIANGLE`], the one whose map turns the print least (ties: the first).
pub fn lattice_corners(xy: [Point; 3]) -> [Point; 3] {
    let mut best = (f64::INFINITY, LATTICE_TRIANGLE);
    for r in 0..3 {
        let uv = [0, 1, 2].map(|k| LATTICE_TRIANGLE[(k + r) % 3]);
        let angle = triangle_jacobian(xy, uv).map_or(f64::INFINITY, |j| rotation_angle(&j).abs());
        // Strict comparison with a tolerance keeps the choice stable under rounding.
        if angle < best.0 - 1e-12 {
            best = (angle, uv);
        }
    }
    best.1
}

/// Barycentric coordinates of `p` in the triangle `xy` (sum 1), or `None` when degenerate.
pub fn barycentric(xy: [Point; 3], p: Point) -> Option<[f64; 3]> {
    let d = (xy[1] - xy[0]).cross(xy[2] - xy[0]);
    if d == 0.0 || !d.is_finite() {
        return None;
    }
    let l1 = (p - xy[0]).cross(xy[2] - xy[0]) / d;
    let l2 = (xy[1] - xy[0]).cross(p - xy[0]) / d;
    Some([1.0 - l1 - l2, l1, l2])
}

/// The affine interpolation of corner values `uv` at barycentric coordinates `b`.
pub fn interpolate(uv: [Point; 3], b: [f64; 3]) -> Point {
    let v: Vec2 = uv[0].to_vec2() * b[0] + uv[1].to_vec2() * b[1] + uv[2].to_vec2() * b[2];
    v.to_point()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equilateral_triangle_of_side_one_maps_isometrically() {
        let s = 3f64.sqrt() / 2.0;
        let xy = [Point::new(10.0, 5.0), Point::new(10.0 - s, 5.5), Point::new(10.0 - s, 4.5)];
        let uv = lattice_corners(xy);
        let j = triangle_jacobian(xy, uv).expect("non-degenerate");
        let sv = j.singular_values();
        assert!((sv.sigma1 - 1.0).abs() < 1e-12 && (sv.sigma2 - 1.0).abs() < 1e-12);
        assert!(sv.det > 0.0);
        assert!(rotation_angle(&j).abs() <= std::f64::consts::PI / 3.0 + 1e-12);
    }

    #[test]
    fn orientation_is_kept_and_choice_is_deterministic() {
        let xy = [Point::new(0.0, 0.0), Point::new(7.0, 1.0), Point::new(2.0, 5.0)];
        let a = lattice_corners(xy);
        let b = lattice_corners(xy);
        assert_eq!(a, b);
        let j = triangle_jacobian(xy, a).expect("non-degenerate");
        assert!(j.det() > 0.0);
        let bc = barycentric(xy, Point::new(3.0, 2.0)).expect("non-degenerate");
        assert!((bc.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        let back = interpolate(xy, bc);
        assert!((back - Point::new(3.0, 2.0)).hypot() < 1e-12);
    }
}
