//! Point location in a piece's parameterization mesh: which triangle contains a mm point, and
//! the pattern point there. Used by the seam strips, which sample the print at points a short
//! distance inside each side of a seam.
//!
//! Triangles are binned in a [`Grid`]; a query tests the triangles of one cell with barycentric
//! coordinates (a small negative tolerance accepts points on shared edges). A point outside
//! every triangle — a curved boundary bulges beyond its chords — falls back to the nearest
//! boundary edge, within `reach_mm`, and extrapolates that edge's triangle's affine map.

use crate::boundary::MeshBoundary;
use crate::grid::Grid;
use kurbo::{Point, Rect};
use unseam_geom::Linear2;
use unseam_param::PieceParam;

/// A located point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    /// Triangle whose affine map gave the pattern point.
    pub triangle: usize,
    /// Pattern point.
    pub uv: Point,
    /// Jacobian d(uv)/d(xy) of that triangle (pattern units per mm).
    pub jacobian: Linear2,
}

/// Point location over one piece's mesh.
#[derive(Debug, Clone)]
pub struct TriangleLocator<'a> {
    piece: &'a PieceParam,
    boundary: &'a MeshBoundary,
    grid: Grid,
}

impl<'a> TriangleLocator<'a> {
    /// Bin the piece's triangles.
    pub fn new(piece: &'a PieceParam, boundary: &'a MeshBoundary) -> Self {
        let boxes: Vec<Rect> = (0..piece.triangles.len())
            .map(|t| {
                let [a, b, c] = piece.triangle_xy(t);
                Rect::from_points(a, b).union_pt(c)
            })
            .collect();
        TriangleLocator { piece, boundary, grid: Grid::new(&boxes) }
    }

    /// The pattern point at `p`: inside a triangle, or extrapolated from the nearest boundary
    /// edge when `p` is outside the mesh by at most `reach_mm`; otherwise `None`.
    pub fn locate(&self, p: Point, reach_mm: f64) -> Option<Located> {
        for &t in self.grid.at(p) {
            let t = t as usize;
            let [a, b, c] = self.piece.triangle_xy(t);
            let area2 = (b - a).cross(c - a);
            if area2 == 0.0 {
                continue;
            }
            let l1 = (c - b).cross(p - b) / area2;
            let l2 = (a - c).cross(p - c) / area2;
            let l3 = 1.0 - l1 - l2;
            const EPS: f64 = -1e-9;
            if l1 >= EPS && l2 >= EPS && l3 >= EPS {
                return self.located(t, p);
            }
        }
        let hit = self.boundary.locate(self.piece, p)?;
        if hit.distance_mm <= reach_mm { self.located(hit.triangle, p) } else { None }
    }

    fn located(&self, t: usize, p: Point) -> Option<Located> {
        Some(Located {
            triangle: t,
            uv: self.piece.uv_at(t, p)?,
            jacobian: self.piece.jacobian(t)?,
        })
    }
}
