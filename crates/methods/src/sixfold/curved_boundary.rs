//! Curved boundaries (thesis 4.2.2): the print of a triangle that has a side on a curved boundary
//! segment is warped harmonically into the region bounded by its straight sides and the true
//! curve, so that it reaches the piece outline instead of stopping at the chord (convex curves) or
//! bleeding past it (concave curves).
//!
//! The region — a loop of the three corners and fine samples on each side, the curved sides
//! sampled on the curve at equal arclength steps — is triangulated by `unseam_mesh`'s
//! [`refine_polygon`] (constrained Delaunay refinement, boundary edges kept, so every boundary
//! vertex is one of ours). Pattern points are fixed on that loop: linear in the side parameter
//! along the straight sides and arclength-linear along the curve, the thesis's boundary condition.
//! The interior is the discrete harmonic extension with cotangent weights, solved by the mesh
//! crate's [`HarmonicSolver`] (its cotangents' cross products taken at each corner).
//!
//! Invariants: the loop must be simple and counter-clockwise, otherwise [`PatchError::NotSimple`]
//! (the caller refines its boundary sampling); every output triangle is counter-clockwise in mm
//! and in pattern space, otherwise [`PatchError::Flipped`]. Non-constraint edges of a constrained
//! Delaunay triangulation are locally Delaunay, so interior cotangent weights are ≥ 0 and the
//! harmonic map obeys the discrete maximum principle onto the convex lattice triangle.

use unseam_geom::{
    Orientation, Point, Vec2, orient2d, point_in_polygon, polygon_signed_area, segments_cross,
};
use unseam_mesh::{CrossAt, HarmonicSolver, MeshError, refine_polygon};

/// Fine samples strictly inside one side of a coarse triangle, from corner k to corner k + 1.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SideSamples {
    /// Positions (mm): on the curve for a curved side, on the chord for a straight one.
    pub points: Vec<Point>,
    /// Side parameter of each sample in (0, 1): normalised arclength along the side. Pattern
    /// points are interpolated linearly in it between the corner values.
    pub t: Vec<f64>,
}

/// A finely triangulated coarse triangle with harmonic pattern points.
#[derive(Debug, Clone, PartialEq)]
pub struct FinePatch {
    /// Vertices (mm): the boundary loop first (corner 0, side 0 samples, corner 1, …), then the
    /// refinement's interior vertices.
    pub vertices: Vec<Point>,
    /// Pattern point of each vertex.
    pub uv: Vec<Point>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
    /// Number of loop vertices at the front of `vertices`.
    pub loop_len: usize,
}

/// Why a coarse triangle could not be warped onto its curved region.
#[derive(Debug, Clone, PartialEq)]
pub enum PatchError {
    /// The region's loop crosses itself or is not counter-clockwise: the curve leaves the
    /// triangle. Sampling the boundary more finely shrinks the triangle's curved sides.
    NotSimple,
    /// The sparse solve failed (a disconnected or degenerate fine mesh).
    Solve(String),
    /// A fine triangle came out inverted in pattern space.
    Flipped,
}

/// Smallest angle the fine triangulation aims for (degrees).
const FINE_MIN_ANGLE_DEG: f64 = 25.0;

/// Triangulate the region bounded by the three sides and warp the lattice triangle `uv` into it.
pub fn harmonic_patch(
    corners: [Point; 3],
    uv: [Point; 3],
    sides: &[SideSamples; 3],
) -> Result<FinePatch, PatchError> {
    let mut loop_xy = Vec::new();
    let mut loop_uv = Vec::new();
    for k in 0..3 {
        loop_xy.push(corners[k]);
        loop_uv.push(uv[k]);
        let (a, b) = (uv[k], uv[(k + 1) % 3]);
        for (&p, &t) in sides[k].points.iter().zip(&sides[k].t) {
            loop_xy.push(p);
            loop_uv.push(a.lerp(b, t));
        }
    }
    check_simple(&loop_xy)?;
    let guards = guard_points(corners, sides, &loop_xy);
    let (triangles, vertices) = triangulate_region(&loop_xy, &guards)?;
    let uv_all = harmonic_extension(&vertices, &triangles, &loop_uv)?;
    for t in &triangles {
        let [a, b, c] = t.map(|i| uv_all[i as usize]);
        if orient2d(a, b, c) != Orientation::Left {
            return Err(PatchError::Flipped);
        }
    }
    Ok(FinePatch { vertices, uv: uv_all, triangles, loop_len: loop_xy.len() })
}

/// The loop must be counter-clockwise and no two non-adjacent edges may touch (exact tests).
fn check_simple(loop_xy: &[Point]) -> Result<(), PatchError> {
    let n = loop_xy.len();
    if n < 3 || polygon_signed_area(loop_xy) <= 0.0 {
        return Err(PatchError::NotSimple);
    }
    // Edge bounding boxes let most pairs be skipped without a predicate; the loop has a few
    // hundred edges at most, so the pair scan stays cheap.
    let boxes: Vec<(Point, Point)> = (0..n)
        .map(|i| {
            let (p, q) = (loop_xy[i], loop_xy[(i + 1) % n]);
            (Point::new(p.x.min(q.x), p.y.min(q.y)), Point::new(p.x.max(q.x), p.y.max(q.y)))
        })
        .collect();
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            let (a, b) = (boxes[i], boxes[j]);
            if a.1.x < b.0.x || b.1.x < a.0.x || a.1.y < b.0.y || b.1.y < a.0.y {
                continue;
            }
            let (p1, p2) = (loop_xy[i], loop_xy[(i + 1) % n]);
            let (q1, q2) = (loop_xy[j], loop_xy[(j + 1) % n]);
            if segments_cross(p1, p2, q1, q2) {
                return Err(PatchError::NotSimple);
            }
        }
    }
    Ok(())
}

/// Interior points half a sample spacing inside every side sample. A triangle with all three
/// corners on one side would have collinear pattern points (the side maps to a straight lattice
/// edge): degenerate, or inverted by rounding. Its circumcircle through three consecutive samples
/// of a nearly straight side is huge and holds the guard point, so the Delaunay triangulation
/// cannot contain it. Guards too close to another side (near acute corners) are dropped.
fn guard_points(corners: [Point; 3], sides: &[SideSamples; 3], loop_xy: &[Point]) -> Vec<Point> {
    let mut guards = Vec::new();
    let n = loop_xy.len();
    for k in 0..3 {
        let d = corners[(k + 1) % 3] - corners[k];
        let len = d.hypot();
        if len == 0.0 || sides[k].points.is_empty() {
            continue;
        }
        let inward = Vec2::new(-d.y, d.x) / len;
        let h = len / (sides[k].points.len() + 1) as f64;
        for &p in &sides[k].points {
            let g = p + inward * (0.5 * h);
            // Keep guards at least a quarter spacing from every loop edge, and inside the loop.
            let clear = (0..n)
                .all(|i| distance_to_segment(g, loop_xy[i], loop_xy[(i + 1) % n]) >= 0.25 * h);
            if clear && point_in_polygon(loop_xy, g) {
                guards.push(g);
            }
        }
    }
    guards
}

fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let l2 = ab.hypot2();
    let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (p - a.lerp(b, t)).hypot()
}

/// Constrained Delaunay refinement of the simple loop with the guard points inside; loop
/// vertices keep their indices.
fn triangulate_region(
    loop_xy: &[Point],
    guards: &[Point],
) -> Result<(Vec<[u32; 3]>, Vec<Point>), PatchError> {
    match refine_polygon(loop_xy, guards, FINE_MIN_ANGLE_DEG, 20 * loop_xy.len()) {
        Ok(r) => Ok((r.triangles, r.vertices)),
        Err(MeshError::PolygonNotSimple(_)) => Err(PatchError::NotSimple),
        Err(e) => Err(PatchError::Solve(e.to_string())),
    }
}

/// Harmonic extension of the loop values into the interior vertices (indices ≥ loop length).
fn harmonic_extension(
    vertices: &[Point],
    triangles: &[[u32; 3]],
    loop_uv: &[Point],
) -> Result<Vec<Point>, PatchError> {
    let m = loop_uv.len();
    if vertices.len() == m {
        return Ok(loop_uv.to_vec());
    }
    let fixed: Vec<u32> = (0..m as u32).collect();
    let solver = HarmonicSolver::with_cross(vertices, triangles, &fixed, CrossAt::EachCorner)
        .map_err(|e| PatchError::Solve(e.to_string()))?;
    let uv = solver.solve_points(loop_uv).map_err(|e| PatchError::Solve(e.to_string()))?;
    if uv.iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
        return Err(PatchError::Solve("non-finite pattern point".into()));
    }
    Ok(uv)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn straight(a: Point, b: Point, n: usize) -> SideSamples {
        let t: Vec<f64> = (1..n).map(|j| j as f64 / n as f64).collect();
        SideSamples { points: t.iter().map(|&t| a.lerp(b, t)).collect(), t }
    }

    /// With straight sides only, the harmonic map reproduces the affine map exactly (linear
    /// functions are discrete-harmonic for cotangent weights).
    #[test]
    fn straight_sides_reproduce_the_affine_map() {
        let c = [Point::new(0.0, 0.0), Point::new(40.0, 3.0), Point::new(15.0, 35.0)];
        let uv = super::super::triangle_tiles::lattice_corners(c);
        let sides = [straight(c[0], c[1], 9), straight(c[1], c[2], 9), straight(c[2], c[0], 9)];
        let patch = harmonic_patch(c, uv, &sides).expect("patch");
        assert!(patch.vertices.len() > patch.loop_len, "refinement adds interior vertices");
        for (p, q) in patch.vertices.iter().zip(&patch.uv) {
            let b = super::super::triangle_tiles::barycentric(c, *p).expect("non-degenerate");
            let exact = super::super::triangle_tiles::interpolate(uv, b);
            assert!((exact - *q).hypot() < 1e-9, "{p:?}: {q:?} vs {exact:?}");
        }
    }

    /// A side bulging out of the triangle (convex) and one bulging in (concave) both give a
    /// flip-free patch whose area is the region's.
    #[test]
    fn convex_and_concave_curves() {
        let c = [Point::new(0.0, 0.0), Point::new(40.0, 0.0), Point::new(20.0, 34.6)];
        let uv = super::super::triangle_tiles::lattice_corners(c);
        for bulge in [-6.0, 6.0] {
            let n = 16;
            let t: Vec<f64> = (1..n).map(|j| j as f64 / n as f64).collect();
            let points =
                t.iter().map(|&t| Point::new(40.0 * t, bulge * 4.0 * t * (1.0 - t))).collect();
            let sides = [
                SideSamples { points, t: t.clone() },
                straight(c[1], c[2], 8),
                straight(c[2], c[0], 8),
            ];
            let patch = harmonic_patch(c, uv, &sides).expect("patch");
            let area: f64 = patch
                .triangles
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| patch.vertices[i as usize]);
                    0.5 * (b - a).cross(c - a)
                })
                .sum();
            let loop_area = polygon_signed_area(&patch.vertices[..patch.loop_len]);
            assert!((area - loop_area).abs() < 1e-9 * loop_area);
            // Bulging outwards (negative y, outside the CCW triangle) adds area.
            let chord_area = 0.5 * 40.0 * 34.6;
            assert_eq!(area > chord_area, bulge < 0.0);
        }
    }

    #[test]
    fn a_curve_leaving_the_triangle_is_reported() {
        let c = [Point::new(0.0, 0.0), Point::new(40.0, 0.0), Point::new(20.0, 10.0)];
        let uv = super::super::triangle_tiles::lattice_corners(c);
        let t = vec![0.5];
        let sides = [
            SideSamples { points: vec![Point::new(20.0, 30.0)], t },
            SideSamples::default(),
            SideSamples::default(),
        ];
        assert_eq!(harmonic_patch(c, uv, &sides), Err(PatchError::NotSimple));
    }
}
