//! Seam allowance: the print continued past the stitch line out to the cut line.
//!
//! The cut line is the stitch line offset outward by the allowance a with *rounded* corners: a
//! pixel belongs to the cut piece when its centre lies inside the mesh or within distance a of its
//! boundary (the Minkowski sum of the piece with a disc of radius a). A pixel outside the mesh
//! takes an affine map (pattern point as a function of position) of the nearest boundary edge,
//! extended outward: it reproduces the edge's own pattern points along the edge and continues
//! across it conformally (see [`edge_map`]) — so the print runs on with the scale and direction
//! it has along the stitch line: no white margin, no mirrored or smeared band, even where the
//! boundary triangle is a sliver.
//!
//! Where the nearest boundary point is a convex corner vertex v (the region of the rounded corner),
//! the two edges' maps are blended by the angle of p − v between their outward normals, so the
//! print stays continuous across the corner wedge; when the two maps disagree at v (a method that
//! puts adjacent triangles on different, group-equivalent tiles) blending would sweep across
//! unrelated print, so the nearer normal's map is taken instead.
//!
//! The edges are the boundary edges of the piece's [`Topology`](unseam_param::Topology), in its
//! order, taken to pixel coordinates. Nearest-edge queries use a uniform grid of cells about the allowance in size, each listing the
//! boundary edges within reach, so a query costs a few edges, never a scan of the boundary. The
//! rasterizer does not query per pixel: it scans whole rows ([`crate::allowance_rows`]), each
//! candidate edge visiting only the pixels of the row within its reach; both give the same
//! nearest edge (same candidates, same arithmetic, same tie rule).

use crate::uv_map::RasterTriangle;
use unseam_geom::{Affine, AffineColumns};
use unseam_geom::{Point, Vec2};
use unseam_param::{PieceFrame, PieceParam, Side};

const NONE: u32 = u32::MAX;

/// One boundary edge of the mesh in pixel coordinates, ready for the allowance: directed with
/// the interior on its left in millimetres (as the piece's [`Topology`](unseam_param::Topology)
/// lists it), with its outward normal and its map extended outward.
#[derive(Debug, Clone, Copy)]
pub struct AllowanceEdge {
    /// Start, pixels.
    pub a: Point,
    /// End, pixels.
    pub b: Point,
    /// Index of its triangle in the prepared piece's triangles (NONE if that one is degenerate).
    pub triangle: u32,
    /// Next edge along the loop (starting where this ends), or NONE.
    pub next: u32,
    /// Previous edge along the loop, or NONE.
    pub prev: u32,
    /// Outward unit normal, pixel coordinates (zero for an edge of zero length in pixels).
    pub normal: Vec2,
    /// The conformal extension of the boundary values outward (see `edge_map`).
    pub map: Affine,
}

/// The map used outside edge a→b: along the edge it interpolates the edge's two pattern points
/// exactly (so it meets the mesh on the stitch line); across the edge its derivative is the
/// along-edge derivative turned by 90° (conformal), with the orientation `sign` of the
/// triangle's map. Taking the triangle's own derivative across the edge instead would be exact
/// for a well-shaped triangle but turns a sliver's steep gradient into a smeared band.
pub fn edge_map(a: Point, b: Point, ua: Point, ub: Point, outward: Vec2, sign: f64) -> Affine {
    let d = b - a;
    let len = d.hypot();
    let t = d / len;
    let lt = (ub - ua) / len;
    // Handedness of (t, n) in pixel coordinates; R90 turns a vector counter-clockwise.
    let h = t.cross(outward).signum();
    let ln = Vec2::new(-lt.y, lt.x) * (sign * h);
    let dx = lt * t.x + ln * outward.x;
    let dy = lt * t.y + ln * outward.y;
    Affine::from_columns(dx, dy, (ua - dx * a.x - dy * a.y).to_vec2())
}

/// Result of a nearest-boundary query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// Edge index.
    pub edge: u32,
    /// Parameter of the nearest point on the edge, in [0, 1].
    pub t: f64,
    /// Distance, pixels.
    pub dist: f64,
}

/// Boundary edges of a piece mesh and a grid over them.
#[derive(Debug, Clone)]
pub struct BoundaryEdges {
    /// The edges, in the order of the piece topology's boundary (triangle order).
    pub edges: Vec<AllowanceEdge>,
    pub(crate) cell_px: f64,
    cols: u32,
    rows: u32,
    cell_start: Vec<u32>,
    cell_edges: Vec<u32>,
    /// Per grid row of cells, the edges whose reach box touches it (increasing edge order):
    /// the candidates of a row scan (`crate::allowance_rows`).
    pub(crate) row_edges: Vec<Vec<u32>>,
    pub(crate) reach_px: f64,
}

/// The uniform grid over the edges: cells about the reach in size, each edge listed in every
/// cell its box grown by the reach touches (compressed rows), and per row of cells its edges.
struct EdgeGrid {
    cell_px: f64,
    cols: u32,
    rows: u32,
    cell_start: Vec<u32>,
    cell_edges: Vec<u32>,
    row_edges: Vec<Vec<u32>>,
}

impl EdgeGrid {
    fn new(edges: &[AllowanceEdge], reach_px: f64, frame: &PieceFrame) -> EdgeGrid {
        let cell_px = (reach_px + 2.0).max(16.0);
        let cols = ((frame.width_px as f64 / cell_px).ceil() as u32).max(1);
        let rows = ((frame.height_px as f64 / cell_px).ceil() as u32).max(1);
        let cell_range = |e: &AllowanceEdge| {
            let r = reach_px + 1.0;
            let clamp_c = |v: f64, n: u32| ((v / cell_px).floor().max(0.0) as u32).min(n - 1);
            (
                clamp_c(e.a.x.min(e.b.x) - r, cols),
                clamp_c(e.a.x.max(e.b.x) + r, cols),
                clamp_c(e.a.y.min(e.b.y) - r, rows),
                clamp_c(e.a.y.max(e.b.y) + r, rows),
            )
        };
        let mut count = vec![0u32; (cols * rows) as usize + 1];
        for e in edges {
            let (x0, x1, y0, y1) = cell_range(e);
            for cy in y0..=y1 {
                for cx in x0..=x1 {
                    count[(cy * cols + cx) as usize + 1] += 1;
                }
            }
        }
        for i in 1..count.len() {
            count[i] += count[i - 1];
        }
        let cell_start = count.clone();
        let mut fill = count;
        let mut cell_edges = vec![0u32; *cell_start.last().unwrap_or(&0) as usize];
        let mut row_edges = vec![Vec::new(); rows as usize];
        for (k, e) in edges.iter().enumerate() {
            let (x0, x1, y0, y1) = cell_range(e);
            for cy in y0..=y1 {
                for cx in x0..=x1 {
                    let c = (cy * cols + cx) as usize;
                    cell_edges[fill[c] as usize] = k as u32;
                    fill[c] += 1;
                }
            }
            for list in &mut row_edges[y0 as usize..=y1 as usize] {
                list.push(k as u32);
            }
        }
        EdgeGrid { cell_px, cols, rows, cell_start, cell_edges, row_edges }
    }
}

/// One boundary side of the piece as an allowance edge (pixel vertices `px`). `sign` is the
/// orientation of the map to continue (its triangle's, or the piece's for a degenerate one).
fn allowance_edge(piece: &PieceParam, px: &[Point], side: Side, sign: f64) -> AllowanceEdge {
    let tri = piece.triangles()[side.triangle as usize];
    let [ka, kb] = side.corners();
    let (a, b, c) = (px[tri[ka] as usize], px[tri[kb] as usize], px[tri[(kb + 1) % 3] as usize]);
    let [ua, ub] = piece.side_uv(side);
    let d = b - a;
    let len = d.hypot();
    let (normal, map) = if len == 0.0 {
        // Two vertices a rounding apart in pixels: no direction. A zero normal and a constant map
        // (the edge is never nearest: its distance is NaN; a neighbour's corner keeps its own map).
        (Vec2::ZERO, Affine::from_columns(Vec2::ZERO, Vec2::ZERO, ua.to_vec2()))
    } else {
        // Outward = away from the opposite corner.
        let mut n = Vec2::new(d.y, -d.x) / len;
        if n.dot(c - a) > 0.0 {
            n = -n;
        }
        (n, edge_map(a, b, ua, ub, n, if sign == 0.0 { 1.0 } else { sign }))
    };
    AllowanceEdge { a, b, triangle: NONE, next: NONE, prev: NONE, normal, map }
}

impl BoundaryEdges {
    /// The boundary edges of `piece` (its topology's, vertices already in pixels in `px`), gridded
    /// for queries up to `reach_px` away. `tri_of_mesh` maps mesh triangles to `triangles`.
    pub fn new(
        piece: &PieceParam,
        px: &[Point],
        tri_of_mesh: &[u32],
        triangles: &[RasterTriangle],
        reach_px: f64,
        frame: &PieceFrame,
    ) -> BoundaryEdges {
        let topo = piece.topology();
        // Orientation of the piece's map (pattern area over pixel area), for degenerate triangles.
        let piece_sign = triangles.iter().map(|t| t.map.determinant()).sum::<f64>().signum();
        let link = |e: Option<usize>| e.map_or(NONE, |n| n as u32);
        let edges: Vec<AllowanceEdge> = topo
            .boundary()
            .iter()
            .enumerate()
            .map(|(e, &side)| {
                let triangle = tri_of_mesh[side.triangle as usize];
                let sign = triangles
                    .get(triangle as usize)
                    .map_or(piece_sign, |tr| tr.map.determinant().signum());
                AllowanceEdge {
                    triangle,
                    next: link(topo.next(e)),
                    prev: link(topo.prev(e)),
                    ..allowance_edge(piece, px, side, sign)
                }
            })
            .collect();
        let g = EdgeGrid::new(&edges, reach_px, frame);
        BoundaryEdges {
            edges,
            cell_px: g.cell_px,
            cols: g.cols,
            rows: g.rows,
            cell_start: g.cell_start,
            cell_edges: g.cell_edges,
            row_edges: g.row_edges,
            reach_px,
        }
    }

    /// The nearest boundary point to `p` if it is within the reach (ties: lowest edge index).
    #[inline]
    pub fn nearest(&self, p: Point) -> Option<Nearest> {
        if p.x < 0.0 || p.y < 0.0 {
            return None;
        }
        let cx = (p.x / self.cell_px) as u32;
        let cy = (p.y / self.cell_px) as u32;
        if cx >= self.cols || cy >= self.rows {
            return None;
        }
        let c = (cy * self.cols + cx) as usize;
        let list = &self.cell_edges[self.cell_start[c] as usize..self.cell_start[c + 1] as usize];
        let mut best: Option<Nearest> = None;
        let mut best_sq = self.reach_px * self.reach_px;
        for &k in list {
            let e = &self.edges[k as usize];
            let d = e.b - e.a;
            // The same arithmetic as the row scan (`crate::allowance_rows`), so both agree bit
            // for bit.
            let t = ((p - e.a).dot(d) * (1.0 / d.hypot2())).clamp(0.0, 1.0);
            let dist_sq = (p - e.a.lerp(e.b, t)).hypot2();
            // Lists are in increasing edge order: a strict `<` keeps the lowest index on ties.
            if dist_sq < best_sq || (best.is_none() && dist_sq <= best_sq) {
                best_sq = dist_sq;
                best = Some(Nearest { edge: k, t, dist: dist_sq.sqrt() });
            }
        }
        best
    }

    /// The extended map at `p` whose nearest boundary point is `n`.
    pub fn extension(&self, p: Point, n: Nearest) -> Affine {
        let e = &self.edges[n.edge as usize];
        let map_of = |k: u32| self.edges.get(k as usize).map(|e| e.map);
        let own = e.map;
        let (e_in, e_out, v) = if n.t <= 0.0 {
            (e.prev, n.edge, e.a)
        } else if n.t >= 1.0 {
            (n.edge, e.next, e.b)
        } else {
            return own;
        };
        let (Some(m_in), Some(m_out)) = (map_of(e_in), map_of(e_out)) else {
            return own;
        };
        let n_in = self.edges[e_in as usize].normal;
        let n_out = self.edges[e_out as usize].normal;
        // Signed angles from the incoming edge's normal to the outgoing one's and to p − v.
        let d = p - v;
        let total = n_in.cross(n_out).atan2(n_in.dot(n_out));
        if total.abs() < 1e-9 || d.hypot2() == 0.0 {
            return own;
        }
        let w = (n_in.cross(d).atan2(n_in.dot(d)) / total).clamp(0.0, 1.0);
        let (u_in, u_out) = (m_in.apply_translation_first(v), m_out.apply_translation_first(v));
        let scale = 1.0 + u_in.to_vec2().hypot();
        if (u_in - u_out).hypot() > 1e-6 * scale {
            return if w < 0.5 { m_in } else { m_out };
        }
        m_in.lerp(&m_out, w)
    }
}
