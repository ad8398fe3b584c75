//! Point location in a piece's parameterization mesh: which triangle contains a mm point, and
//! the pattern point there. Used by the seam strips, which sample the print at points a short
//! distance inside each side of a seam.
//!
//! Triangles are binned in a [`Grid`]; a query tests the triangles of one cell with barycentric
//! coordinates (a small negative tolerance accepts points on shared edges). Corner positions,
//! doubled areas and Jacobians are computed once when the locator is built — the seam strips
//! query it about a million times per garment — with exactly the arithmetic of
//! [`PieceParam::triangle_xy`], [`PieceParam::jacobian`] and [`PieceParam::uv_at`], so a
//! located point is bit-identical to computing it from the parameterization directly. A point outside
//! every triangle — a curved boundary bulges beyond its chords — falls back to the nearest
//! boundary edge, within `reach_mm`, and extrapolates that edge's triangle's affine map.

use crate::boundary::MeshBoundary;
use crate::grid::Grid;
use unseam_geom::Linear2;
use unseam_geom::{Point, Rect};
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

/// Point location over one piece's mesh. Build it once per piece and share it (it is `Sync`).
#[derive(Debug, Clone)]
pub struct TriangleLocator<'a> {
    piece: &'a PieceParam,
    boundary: &'a MeshBoundary,
    grid: Grid,
    /// Per triangle: corners (mm), doubled signed area, Jacobian (None if degenerate).
    tris: Vec<LocatorTriangle>,
}

#[derive(Debug, Clone, Copy)]
struct LocatorTriangle {
    corners: [Point; 3],
    area2: f64,
    jacobian: Option<Linear2>,
}

impl<'a> TriangleLocator<'a> {
    /// Bin the piece's triangles.
    pub fn new(piece: &'a PieceParam, boundary: &'a MeshBoundary) -> Self {
        let tris: Vec<LocatorTriangle> = (0..piece.triangles().len())
            .map(|t| {
                let corners = piece.triangle_xy(t);
                let [a, b, c] = corners;
                LocatorTriangle {
                    corners,
                    area2: (b - a).cross(c - a),
                    jacobian: piece.jacobian(t),
                }
            })
            .collect();
        let boxes: Vec<Rect> = tris
            .iter()
            .map(|t| {
                let [a, b, c] = t.corners;
                Rect::from_points(a, b).union_pt(c)
            })
            .collect();
        TriangleLocator { piece, boundary, grid: Grid::new(&boxes), tris }
    }

    /// The pattern point at `p`: inside a triangle, or extrapolated from the nearest boundary
    /// edge when `p` is outside the mesh by at most `reach_mm`; otherwise `None`.
    pub fn locate(&self, p: Point, reach_mm: f64) -> Option<Located> {
        for &t in self.grid.at(p) {
            let t = t as usize;
            let tri = &self.tris[t];
            let [a, b, c] = tri.corners;
            let area2 = tri.area2;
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
        let tri = self.tris.get(t)?;
        let jacobian = tri.jacobian?;
        // As PieceParam::uv_at: uv of corner 0 plus J·(p − corner 0).
        let uv = self.piece.uv()[t][0] + jacobian.apply(p - tri.corners[0]);
        Some(Located { triangle: t, uv, jacobian })
    }
}
