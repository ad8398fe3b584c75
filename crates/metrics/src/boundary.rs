//! The boundary of a piece's parameterization mesh, found from the triangles alone, and the
//! location of curve points on it.
//!
//! An edge is a boundary edge when exactly one triangle has it. Vertices are welded by exact
//! position first, so a method that duplicates vertices per element (each triangle on its own
//! tile) still has only its true outline as boundary. A curve point is located on the nearest
//! boundary edge (Euclidean, through a [`Grid`]); its pattern point is the linear
//! interpolation, along that edge, of the corner pattern points of the triangle owning the edge.
//! This uses nothing but the parameterization: not the mesher's boundary records, not the
//! method's internals.

use crate::grid::Grid;
use kurbo::{Point, Rect};
use std::collections::HashMap;
use unseam_param::PieceParam;

/// One boundary edge: triangle `triangle`'s corners `corners[0]` → `corners[1]` (CCW order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryEdge {
    /// Owning triangle.
    pub triangle: u32,
    /// Corner indices (0..3) within the triangle, in the triangle's order.
    pub corners: [u8; 2],
    /// Start point, mm.
    pub p: Point,
    /// End point, mm.
    pub q: Point,
}

/// Where a point was located on the mesh boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryHit {
    /// Index into [`MeshBoundary::edges`].
    pub edge: usize,
    /// Owning triangle.
    pub triangle: usize,
    /// Position along the edge, 0 at `p`, 1 at `q`.
    pub t: f64,
    /// Distance from the query point to the edge, mm.
    pub distance_mm: f64,
    /// Interpolated pattern point.
    pub uv: Point,
}

/// The boundary edges of one piece's mesh, with a grid for nearest-edge queries.
#[derive(Debug, Clone)]
pub struct MeshBoundary {
    edges: Vec<BoundaryEdge>,
    grid: Grid,
}

fn weld_key(p: Point) -> (u64, u64) {
    // +0.0 and −0.0 are the same position.
    ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits())
}

impl MeshBoundary {
    /// Find the boundary of a piece's mesh (O(triangles) expected).
    pub fn new(piece: &PieceParam) -> MeshBoundary {
        let mut ids: HashMap<(u64, u64), u32> = HashMap::new();
        let welded: Vec<u32> = piece
            .vertices
            .iter()
            .map(|&p| {
                let next = ids.len() as u32;
                *ids.entry(weld_key(p)).or_insert(next)
            })
            .collect();
        let key = |a: u32, b: u32| {
            let (a, b) = (welded[a as usize], welded[b as usize]);
            (a.min(b), a.max(b))
        };
        let mut count: HashMap<(u32, u32), u32> = HashMap::new();
        for tri in &piece.triangles {
            for c in 0..3 {
                *count.entry(key(tri[c], tri[(c + 1) % 3])).or_insert(0) += 1;
            }
        }
        // Collect in triangle order (not hash order) so the result is deterministic.
        let mut edges = Vec::new();
        for (t, tri) in piece.triangles.iter().enumerate() {
            for c in 0..3 {
                let (i, j) = (tri[c], tri[(c + 1) % 3]);
                if count.get(&key(i, j)) == Some(&1) && welded[i as usize] != welded[j as usize] {
                    edges.push(BoundaryEdge {
                        triangle: t as u32,
                        corners: [c as u8, ((c + 1) % 3) as u8],
                        p: piece.vertices[i as usize],
                        q: piece.vertices[j as usize],
                    });
                }
            }
        }
        let boxes: Vec<Rect> = edges.iter().map(|e| Rect::from_points(e.p, e.q)).collect();
        MeshBoundary { grid: Grid::new(&boxes), edges }
    }

    /// The boundary edges, in triangle order.
    pub fn edges(&self) -> &[BoundaryEdge] {
        &self.edges
    }

    /// The distinct boundary vertex positions (edge start points; every vertex of a closed
    /// boundary starts exactly one edge).
    pub fn vertex_points(&self) -> impl Iterator<Item = Point> + '_ {
        self.edges.iter().map(|e| e.p)
    }

    /// The nearest boundary edge to `p` and the interpolated pattern point there; `None` when
    /// the mesh has no boundary (no triangles).
    pub fn locate(&self, piece: &PieceParam, p: Point) -> Option<BoundaryHit> {
        let (edge, distance_mm) = self.grid.nearest(p, |i| {
            let e = &self.edges[i as usize];
            (p - closest_on_edge(e, p).1).hypot()
        })?;
        let e = &self.edges[edge as usize];
        let (t, _) = closest_on_edge(e, p);
        let uv = piece.uv[e.triangle as usize];
        let uv = uv[e.corners[0] as usize].lerp(uv[e.corners[1] as usize], t);
        Some(BoundaryHit { edge: edge as usize, triangle: e.triangle as usize, t, distance_mm, uv })
    }
}

/// Parameter along the edge and the closest point of the edge to `p`.
fn closest_on_edge(e: &BoundaryEdge, p: Point) -> (f64, Point) {
    let d = e.q - e.p;
    let len_sq = d.hypot2();
    let t = if len_sq > 0.0 { ((p - e.p).dot(d) / len_sq).clamp(0.0, 1.0) } else { 0.0 };
    (t, e.p.lerp(e.q, t))
}
