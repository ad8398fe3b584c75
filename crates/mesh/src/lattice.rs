//! A regular interior: the points of an equilateral (hexagonal) lattice of side h clipped to a
//! piece's sampled boundary and kept at least a clearance away from it.
//!
//! Used by [`crate::Interior::Lattice`]: a constrained Delaunay triangulation of the boundary
//! samples plus these points has exactly equilateral triangles of side h everywhere except in a
//! band along the boundary (the hexagonal lattice's Delaunay triangulation is unique: no four
//! lattice points are cocircular). Methods that map one tile per triangle (thesis ch. 4) then
//! have conformal distortion 1 and nominal print scale over the whole interior, and only the band
//! distorts; a quality refinement (Ruppert/Chew) of a free interior grades triangle sizes and
//! shapes everywhere instead.
//!
//! The lattice rows run along the x axis of the piece (its pattern-space horizontal), starting at
//! the lower-left corner of the boundary's bounding box, so the result is deterministic and a
//! print mapped one tile per triangle stays upright on the piece.
//!
//! Hand-written, in O(boundary edges × rows they span + lattice points): a scanline gives each
//! row's inside intervals (even–odd crossings of the closed polyline), and a uniform grid of
//! boundary edges with cells no smaller than the clearance answers "is any boundary edge closer
//! than the clearance" from the 3 × 3 cells around a point. No triangulation crate offers a
//! clipped lattice with clearance.

use std::collections::HashMap;
use unseam_geom::{Point, Vec2};

/// √3/2: the row spacing of a hexagonal lattice of side 1.
const ROW: f64 = 0.866_025_403_784_438_6;

/// Distance from p to the segment a–b.
fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let len_sq = d.hypot2();
    let t = if len_sq > 0.0 { ((p - a).dot(d) / len_sq).clamp(0.0, 1.0) } else { 0.0 };
    (p - (a + d * t)).hypot()
}

/// Boundary edges bucketed in square cells of side `cell`.
struct EdgeGrid {
    cell: f64,
    origin: Point,
    cells: HashMap<(i64, i64), Vec<u32>>,
}

impl EdgeGrid {
    fn new(loop_: &[Point], origin: Point, cell: f64) -> Self {
        let n = loop_.len();
        let mut cells: HashMap<(i64, i64), Vec<u32>> = HashMap::new();
        let grid = EdgeGrid { cell, origin, cells: HashMap::new() };
        for i in 0..n {
            let (a, b) = (loop_[i], loop_[(i + 1) % n]);
            let (i0, j0) = grid.index(Point::new(a.x.min(b.x), a.y.min(b.y)));
            let (i1, j1) = grid.index(Point::new(a.x.max(b.x), a.y.max(b.y)));
            for ci in i0..=i1 {
                for cj in j0..=j1 {
                    cells.entry((ci, cj)).or_default().push(i as u32);
                }
            }
        }
        EdgeGrid { cells, ..grid }
    }

    fn index(&self, p: Point) -> (i64, i64) {
        (
            ((p.x - self.origin.x) / self.cell).floor() as i64,
            ((p.y - self.origin.y) / self.cell).floor() as i64,
        )
    }

    /// Whether some boundary edge is closer to p than `clearance` (≤ the cell side).
    fn any_closer(&self, loop_: &[Point], p: Point, clearance: f64) -> bool {
        let n = loop_.len();
        let (ci, cj) = self.index(p);
        (ci - 1..=ci + 1).any(|i| {
            (cj - 1..=cj + 1).any(|j| {
                self.cells.get(&(i, j)).is_some_and(|edges| {
                    edges.iter().any(|&e| {
                        let e = e as usize;
                        distance_to_segment(p, loop_[e], loop_[(e + 1) % n]) < clearance
                    })
                })
            })
        })
    }
}

/// The points of the hexagonal lattice of side `spacing` (rows along x) that lie inside the closed
/// loop and at least `clearance` from every loop edge, row by row from the bottom, left to right.
/// Empty when the loop has fewer than 3 points or the numbers are not positive and finite.
pub(crate) fn lattice_points(loop_: &[Point], spacing: f64, clearance: f64) -> Vec<Point> {
    let n = loop_.len();
    if n < 3 || !(spacing.is_finite() && spacing > 0.0 && clearance.is_finite() && clearance >= 0.0)
    {
        return Vec::new();
    }
    let (mut lo, mut hi) = (loop_[0], loop_[0]);
    for p in loop_ {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let row_h = ROW * spacing;
    let rows = ((hi.y - lo.y) / row_h).floor();
    // A lattice with more rows than u32 could not be indexed by the mesh anyway.
    if !(rows.is_finite() && rows < u32::MAX as f64) {
        return Vec::new();
    }
    let rows = rows as usize + 1;
    let row_y = |j: usize| lo.y + j as f64 * row_h;
    // Scanline: the x of every crossing of each row's line by a loop edge (half-open in y, so a
    // vertex exactly on a row is counted once).
    let mut crossings: Vec<Vec<f64>> = vec![Vec::new(); rows];
    for i in 0..n {
        let (a, b) = (loop_[i], loop_[(i + 1) % n]);
        let (y0, y1) = (a.y.min(b.y), a.y.max(b.y));
        let first = ((y0 - lo.y) / row_h).ceil().max(0.0) as usize;
        let mut j = first;
        while j < rows && row_y(j) < y1 {
            let y = row_y(j);
            if y >= y0 {
                crossings[j].push(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
            }
            j += 1;
        }
    }
    let cell = clearance.max(spacing * 0.25);
    let grid = EdgeGrid::new(loop_, lo, cell);
    let mut points = Vec::new();
    for (j, xs) in crossings.iter_mut().enumerate() {
        xs.sort_by(f64::total_cmp);
        let y = row_y(j);
        // Odd rows are offset by half a side.
        let offset = if j % 2 == 1 { 0.5 * spacing } else { 0.0 };
        for pair in xs.chunks_exact(2) {
            let (x0, x1) = (pair[0], pair[1]);
            let k0 = ((x0 - lo.x - offset) / spacing).ceil();
            let mut x = lo.x + offset + k0 * spacing;
            while x <= x1 {
                let p = Point::new(x, y);
                if x >= x0 && !grid.any_closer(loop_, p, clearance) {
                    points.push(p);
                }
                x += spacing;
            }
        }
    }
    points
}

/// One point per boundary edge of length e ≥ [`ROW_MIN_EDGE`] × `spacing`: the apex of the
/// equilateral triangle erected inwards on it (midpoint + (√3/2)·e along the inward normal), so the
/// triangles on the boundary can be equilateral even though the boundary is fixed. An apex is kept
/// only if no boundary edge is closer than [`ROW_MIN_CLEARANCE`] × its height (concave corners,
/// narrow parts) and no earlier apex is closer than [`ROW_MIN_GAP`] × e (convex corners).
pub(crate) fn boundary_row(loop_: &[Point], spacing: f64) -> Vec<Point> {
    let n = loop_.len();
    if n < 3 || !(spacing.is_finite() && spacing > 0.0) {
        return Vec::new();
    }
    let (mut lo, mut hi) = (loop_[0], loop_[0]);
    for p in loop_ {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let _ = hi;
    // Counter-clockwise loops have the inside on the left.
    let side = if crate::quality::loop_is_ccw(loop_) { 1.0 } else { -1.0 };
    let grid = EdgeGrid::new(loop_, lo, spacing);
    let mut kept: HashMap<(i64, i64), Vec<Point>> = HashMap::new();
    let mut row = Vec::new();
    for i in 0..n {
        let (a, b) = (loop_[i], loop_[(i + 1) % n]);
        let d = b - a;
        let e = d.hypot();
        if !(e >= ROW_MIN_EDGE * spacing && e <= spacing * 1.0001) {
            continue;
        }
        let height = ROW * e;
        let p = a.midpoint(b) + Vec2::new(-d.y, d.x) * (side * height / e);
        if grid.any_closer(loop_, p, ROW_MIN_CLEARANCE * height) {
            continue;
        }
        let (ci, cj) = grid.index(p);
        let crowded = (ci - 1..=ci + 1).any(|i| {
            (cj - 1..=cj + 1).any(|j| {
                kept.get(&(i, j))
                    .is_some_and(|ps| ps.iter().any(|q| (*q - p).hypot() < ROW_MIN_GAP * e))
            })
        });
        if crowded {
            continue;
        }
        kept.entry((ci, cj)).or_default().push(p);
        row.push(p);
    }
    row
}

/// Shortest boundary edge (in spacings) that gets a boundary-row apex.
const ROW_MIN_EDGE: f64 = 0.3;
/// An apex must be at least this fraction of its height from every boundary edge.
const ROW_MIN_CLEARANCE: f64 = 0.8;
/// An apex must be at least this fraction of its edge from every earlier apex.
const ROW_MIN_GAP: f64 = 0.6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_gets_clipped_lattice_with_clearance() {
        let sq = [
            Point::new(0., 0.),
            Point::new(100., 0.),
            Point::new(100., 100.),
            Point::new(0., 100.),
        ];
        let pts = lattice_points(&sq, 10.0, 5.0);
        assert!(!pts.is_empty());
        for p in &pts {
            let d = p.x.min(p.y).min(100.0 - p.x).min(100.0 - p.y);
            assert!(d >= 5.0 - 1e-9, "{p:?}");
        }
        // Neighbours in a row are exactly one side apart.
        assert!(((pts[1] - pts[0]).hypot() - 10.0).abs() < 1e-9);
        // About area / (√3/2 h²) points on the inner 90 × 90 square.
        let expect = 90.0 * 90.0 / (ROW * 100.0);
        assert!((pts.len() as f64 - expect).abs() < 0.2 * expect, "{} vs {expect}", pts.len());
    }
}
