//! The location of curve points on the boundary of a piece's parameterization mesh.
//!
//! The boundary edges are those of the piece's [`Topology`](unseam_param::Topology) (welded
//! vertices, an edge is on the boundary when exactly one triangle has it), found from the
//! triangles alone. A curve point is located on the nearest boundary edge (Euclidean, through a
//! [`Grid`]); its pattern point is the linear interpolation, along that edge, of the corner
//! pattern points of the triangle owning the edge. This uses nothing but the parameterization:
//! not the mesher's boundary records, not the method's internals.

use crate::grid::Grid;
use unseam_geom::{Point, Rect};
use unseam_param::{PieceParam, Side};

/// Where a point was located on the mesh boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryHit {
    /// Index into [`MeshBoundary::edges`].
    pub edge: usize,
    /// Owning triangle.
    pub triangle: usize,
    /// Position along the edge, 0 at its start, 1 at its end.
    pub t: f64,
    /// Distance from the query point to the edge, mm.
    pub distance_mm: f64,
    /// Interpolated pattern point.
    pub uv: Point,
}

/// The boundary edges of one piece's mesh, with a grid for nearest-edge queries.
#[derive(Debug, Clone)]
pub struct MeshBoundary {
    /// The topology's boundary edges, in its order (triangle order).
    edges: Vec<Side>,
    /// Their mm end points (start, end).
    ends: Vec<[Point; 2]>,
    grid: Grid,
}

impl MeshBoundary {
    /// The boundary of a piece's mesh (O(triangles) expected once the topology is known).
    pub fn new(piece: &PieceParam) -> MeshBoundary {
        let edges = piece.topology().boundary().to_vec();
        let ends: Vec<[Point; 2]> = edges.iter().map(|&s| piece.side_xy(s)).collect();
        let boxes: Vec<Rect> = ends.iter().map(|&[p, q]| Rect::from_points(p, q)).collect();
        MeshBoundary { grid: Grid::new(&boxes), edges, ends }
    }

    /// The boundary edges, in triangle order.
    pub fn edges(&self) -> &[Side] {
        &self.edges
    }

    /// The mm end points (start, end) of every boundary edge, in the order of [`Self::edges`].
    pub fn segments(&self) -> &[[Point; 2]] {
        &self.ends
    }

    /// The distinct boundary vertex positions (edge start points; every vertex of a closed
    /// boundary starts exactly one edge).
    pub fn vertex_points(&self) -> impl Iterator<Item = Point> + '_ {
        self.ends.iter().map(|e| e[0])
    }

    /// The nearest boundary edge to `p` and the interpolated pattern point there; `None` when
    /// the mesh has no boundary (no triangles).
    pub fn locate(&self, piece: &PieceParam, p: Point) -> Option<BoundaryHit> {
        let (edge, distance_mm) =
            self.grid.nearest(p, |i| (p - closest_on_edge(self.ends[i as usize], p).1).hypot())?;
        let side = self.edges[edge as usize];
        let (t, _) = closest_on_edge(self.ends[edge as usize], p);
        let [u0, u1] = piece.side_uv(side);
        let uv = u0.lerp(u1, t);
        Some(BoundaryHit {
            edge: edge as usize,
            triangle: side.triangle as usize,
            t,
            distance_mm,
            uv,
        })
    }
}

/// Parameter along the edge and the closest point of the edge to `p`.
fn closest_on_edge([a, b]: [Point; 2], p: Point) -> (f64, Point) {
    let d = b - a;
    let len_sq = d.hypot2();
    let t = if len_sq > 0.0 { ((p - a).dot(d) / len_sq).clamp(0.0, 1.0) } else { 0.0 };
    (t, a.lerp(b, t))
}
