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
//! Nearest-edge queries use a uniform grid of cells about the allowance in size, each listing the
//! boundary edges within reach, so a query costs a few edges, never a scan of the boundary. The
//! rasterizer does not query per pixel: it scans whole rows ([`crate::allowance_rows`]), each
//! candidate edge visiting only the pixels of the row within its reach; both give the same
//! nearest edge (same candidates, same arithmetic, same tie rule).

use crate::frame::PieceFrame;
use crate::prepared::RasterTriangle;
use kurbo::{Point, Vec2};
use std::collections::HashMap;
use unseam_geom::{Affine, AffineColumns};
use unseam_param::PieceParam;

const NONE: u32 = u32::MAX;

/// One boundary edge of the mesh (used by one triangle), directed with the interior on its left
/// in millimetres (counter-clockwise loops).
#[derive(Debug, Clone, Copy)]
pub struct BoundaryEdge {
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
    /// Outward unit normal, pixel coordinates.
    pub normal: Vec2,
    /// Arclength along its loop at `a`, pixels.
    pub s_px: f64,
    /// The conformal extension of the boundary values outward (see [`edge_map`]).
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
    /// The edges, in triangle order (deterministic).
    pub edges: Vec<BoundaryEdge>,
    /// Loops as lists of edge indices, each starting at its lowest edge index.
    pub loops: Vec<Vec<u32>>,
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

impl BoundaryEdges {
    /// Collect the boundary edges of `piece` (vertices already in pixels in `px`) and grid them
    /// for queries up to `reach_px` away.
    pub fn new(
        piece: &PieceParam,
        px: &[Point],
        tri_of_mesh: &[u32],
        triangles: &[RasterTriangle],
        reach_px: f64,
        frame: &PieceFrame,
    ) -> BoundaryEdges {
        // Vertices at the same position are one vertex (methods that map triangles onto their
        // own tiles duplicate vertices; their shared edges are still interior).
        let mut canon: HashMap<(u64, u64), u32> = HashMap::with_capacity(px.len());
        let id: Vec<u32> = px
            .iter()
            .enumerate()
            .map(|(i, p)| *canon.entry((p.x.to_bits(), p.y.to_bits())).or_insert(i as u32))
            .collect();
        // Orientation of the piece's map (pattern area over pixel area), for degenerate triangles.
        let piece_sign = triangles.iter().map(|t| t.map.determinant()).sum::<f64>().signum();
        // An edge is on the boundary when exactly one triangle uses it (in either direction).
        let key = |a: u32, b: u32| if a < b { (a, b) } else { (b, a) };
        let mut uses: HashMap<(u32, u32), u32> = HashMap::with_capacity(piece.triangles.len() * 2);
        for tri in &piece.triangles {
            let tri = tri.map(|i| id[i as usize]);
            for k in 0..3 {
                *uses.entry(key(tri[k], tri[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        let mut edges = Vec::new();
        let mut ends = Vec::new();
        for (t, raw) in piece.triangles.iter().enumerate() {
            let tri = raw.map(|i| id[i as usize]);
            for k in 0..3 {
                let (i, j, o) = (tri[k], tri[(k + 1) % 3], tri[(k + 2) % 3]);
                if uses.get(&key(i, j)) != Some(&1) {
                    continue;
                }
                let (a, b, c) = (px[i as usize], px[j as usize], px[o as usize]);
                let (ua, ub) = (piece.uv[t][k], piece.uv[t][(k + 1) % 3]);
                let d = b - a;
                let len = d.hypot();
                if len == 0.0 {
                    continue;
                }
                // Outward = away from the opposite corner.
                let mut n = Vec2::new(d.y, -d.x) / len;
                if n.dot(c - a) > 0.0 {
                    n = -n;
                }
                let sign = triangles
                    .get(tri_of_mesh[t] as usize)
                    .map_or(piece_sign, |tr| tr.map.determinant().signum());
                let map = edge_map(a, b, ua, ub, n, if sign == 0.0 { 1.0 } else { sign });
                // Orient a→b with the interior on the left in mm: the mesh triangles are CCW in
                // mm, so a triangle's own edge order already does this.
                edges.push(BoundaryEdge {
                    a,
                    b,
                    triangle: tri_of_mesh[t],
                    next: NONE,
                    prev: NONE,
                    normal: n,
                    s_px: 0.0,
                    map,
                });
                ends.push((i, j));
            }
        }
        // Link loops: next(e) is the edge that starts where e ends.
        let mut starting: HashMap<u32, u32> = HashMap::with_capacity(ends.len());
        for (e, &(i, _)) in ends.iter().enumerate() {
            starting.entry(i).or_insert(e as u32);
        }
        for e in 0..edges.len() {
            if let Some(&n) = starting.get(&ends[e].1) {
                edges[e].next = n;
                if edges[n as usize].prev == NONE {
                    edges[n as usize].prev = e as u32;
                }
            }
        }
        let mut loops = Vec::new();
        let mut seen = vec![false; edges.len()];
        for start in 0..edges.len() {
            if seen[start] {
                continue;
            }
            let mut lp = Vec::new();
            let mut e = start as u32;
            let mut s = 0.0;
            while e != NONE && !seen[e as usize] {
                seen[e as usize] = true;
                edges[e as usize].s_px = s;
                s += (edges[e as usize].b - edges[e as usize].a).hypot();
                lp.push(e);
                e = edges[e as usize].next;
            }
            loops.push(lp);
        }
        // Grid: cells about the reach in size; each edge listed in every cell its box (grown by
        // the reach) touches.
        let cell_px = (reach_px + 2.0).max(16.0);
        let cols = ((frame.width_px as f64 / cell_px).ceil() as u32).max(1);
        let rows = ((frame.height_px as f64 / cell_px).ceil() as u32).max(1);
        let cell_range = |e: &BoundaryEdge| {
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
        for e in &edges {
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
        for (k, e) in edges.iter().enumerate() {
            let (x0, x1, y0, y1) = cell_range(e);
            for cy in y0..=y1 {
                for cx in x0..=x1 {
                    let c = (cy * cols + cx) as usize;
                    cell_edges[fill[c] as usize] = k as u32;
                    fill[c] += 1;
                }
            }
        }
        let mut row_edges = vec![Vec::new(); rows as usize];
        for (k, e) in edges.iter().enumerate() {
            let (_, _, y0, y1) = cell_range(e);
            for list in &mut row_edges[y0 as usize..=y1 as usize] {
                list.push(k as u32);
            }
        }
        BoundaryEdges {
            edges,
            loops,
            cell_px,
            cols,
            rows,
            cell_start,
            cell_edges,
            row_edges,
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
