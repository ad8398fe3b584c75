//! [`Topology`]: the combinatorics of one piece's mesh — welded vertices, boundary edges and
//! their loops, interior edge adjacency — found from the triangles and the vertex positions
//! alone, once per piece ([`PieceParam::topology`](crate::PieceParam::topology) caches it).
//!
//! - **Welding.** Vertices at the same position (exact comparison; +0.0 and −0.0 are the same
//!   position) are one vertex, represented by the lowest index at that position, so a method
//!   that duplicated vertices per element would still have only its true outline as boundary.
//! - **Edges.** A triangle *side* runs from corner c to corner c + 1 (mod 3). Sides joining two
//!   distinct welded vertices form undirected edges; an edge used by exactly one side is a
//!   **boundary edge**, one used by two or more is an **interior edge**.
//! - **Boundary order.** Boundary edges are listed in triangle order (triangle t ascending, then
//!   corner 0, 1, 2 — deterministic, never hash order) and directed as in their triangle: the
//!   triangles are counter-clockwise in mm, so the piece's interior is on each edge's left.
//! - **Loops.** `next(e)` is the lowest-index boundary edge starting at the welded vertex where
//!   e ends; `prev(e)` the lowest-index edge whose `next` is e. A loop starts at the lowest
//!   boundary edge not yet visited and follows `next` until it returns to a visited edge or
//!   finds none: on a manifold mesh every loop is closed, the outer one counter-clockwise and
//!   each hole's clockwise.
//! - **Adjacency.** For an edge used by k ≥ 2 sides, its sides sorted by triangle give k − 1
//!   [`InteriorEdge`]s (consecutive pairs), in the order of (lower welded vertex, higher welded
//!   vertex, triangle).
//!
//! Cost: O(n log n) for n triangles (one sort of the 3n sides, one hash map each for welding and
//! loop linking).

use std::collections::HashMap;
use unseam_geom::Point;

/// Side `corner → corner + 1 (mod 3)` of triangle `triangle`, directed as in the triangle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Side {
    /// Triangle index.
    pub triangle: u32,
    /// Local corner (0..3) the side starts at.
    pub corner: u8,
}

impl Side {
    /// The side's local corners (start, end) within its triangle.
    pub fn corners(self) -> [usize; 2] {
        let c = self.corner as usize;
        [c, (c + 1) % 3]
    }
}

/// Two triangles sharing an edge between welded vertices v0 < v1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InteriorEdge {
    /// The two triangles, lower index first.
    pub triangles: [u32; 2],
    /// Per triangle, its local corners at v0 and at v1.
    pub corners: [[u8; 2]; 2],
}

/// Welded vertices, boundary edges and loops, interior adjacency of one piece's mesh.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Topology {
    welded: Vec<u32>,
    boundary: Vec<Side>,
    next: Vec<u32>,
    prev: Vec<u32>,
    loops: Vec<Vec<u32>>,
    interior: Vec<InteriorEdge>,
}

/// No such edge.
const NONE: u32 = u32::MAX;

/// One side as an undirected welded edge: (lower vertex, higher vertex, triangle, corner).
type SideKey = (u32, u32, u32, u8);

impl Topology {
    /// The topology of the mesh `triangles` over `vertices`; every index must be in range (the
    /// [`PieceParam`](crate::PieceParam) constructor guarantees it).
    pub(crate) fn new(vertices: &[Point], triangles: &[[u32; 3]]) -> Topology {
        let welded = weld(vertices);
        let sides = sorted_sides(&welded, triangles);
        let (boundary, interior) = classify(&sides, &welded, triangles);
        let ends: Vec<(u32, u32)> = boundary
            .iter()
            .map(|s| {
                let [a, b] = s.corners();
                let tri = triangles[s.triangle as usize];
                (welded[tri[a] as usize], welded[tri[b] as usize])
            })
            .collect();
        let (next, prev) = link(&ends);
        let loops = trace_loops(&next);
        Topology { welded, boundary, next, prev, loops, interior }
    }

    /// Per vertex, the lowest vertex index at the same position.
    pub fn welded(&self) -> &[u32] {
        &self.welded
    }

    /// The boundary edges, in triangle order, each directed with the interior on its left.
    pub fn boundary(&self) -> &[Side] {
        &self.boundary
    }

    /// The boundary edge following edge `e` along its loop (indices into [`Self::boundary`]).
    pub fn next(&self, e: usize) -> Option<usize> {
        self.next.get(e).filter(|&&n| n != NONE).map(|&n| n as usize)
    }

    /// The boundary edge preceding edge `e` along its loop.
    pub fn prev(&self, e: usize) -> Option<usize> {
        self.prev.get(e).filter(|&&n| n != NONE).map(|&n| n as usize)
    }

    /// The boundary loops as lists of boundary edge indices, each starting at its lowest edge.
    pub fn loops(&self) -> &[Vec<u32>] {
        &self.loops
    }

    /// Pairs of triangles sharing an edge.
    pub fn interior(&self) -> &[InteriorEdge] {
        &self.interior
    }
}

/// Per vertex, the lowest index at its position.
fn weld(vertices: &[Point]) -> Vec<u32> {
    let mut first: HashMap<(u64, u64), u32> = HashMap::with_capacity(vertices.len());
    vertices
        .iter()
        .enumerate()
        .map(|(i, p)| {
            // Adding 0.0 turns −0.0 into +0.0, so both zeros weld.
            let key = ((p.x + 0.0).to_bits(), (p.y + 0.0).to_bits());
            *first.entry(key).or_insert(i as u32)
        })
        .collect()
}

/// Every side joining two distinct welded vertices, sorted as undirected edges.
fn sorted_sides(welded: &[u32], triangles: &[[u32; 3]]) -> Vec<SideKey> {
    let mut sides = Vec::with_capacity(3 * triangles.len());
    for (t, tri) in triangles.iter().enumerate() {
        for c in 0..3 {
            let (a, b) = (welded[tri[c] as usize], welded[tri[(c + 1) % 3] as usize]);
            if a != b {
                sides.push((a.min(b), a.max(b), t as u32, c as u8));
            }
        }
    }
    sides.sort_unstable();
    sides
}

/// Split the sorted sides into boundary edges (in triangle order) and interior pairs.
fn classify(
    sides: &[SideKey],
    welded: &[u32],
    triangles: &[[u32; 3]],
) -> (Vec<Side>, Vec<InteriorEdge>) {
    let mut is_boundary = vec![[false; 3]; triangles.len()];
    let mut interior = Vec::new();
    // Local corners of triangle t at welded vertices v0 and v1.
    let corners_at = |t: u32, v0: u32, v1: u32| {
        let tri = triangles[t as usize];
        let at = |v: u32| (0..3u8).find(|&c| welded[tri[c as usize] as usize] == v).unwrap_or(0);
        [at(v0), at(v1)]
    };
    for run in sides.chunk_by(|x, y| (x.0, x.1) == (y.0, y.1)) {
        if let [(_, _, t, c)] = run {
            is_boundary[*t as usize][*c as usize] = true;
            continue;
        }
        for w in run.windows(2) {
            let ((v0, v1, t0, _), (_, _, t1, _)) = (w[0], w[1]);
            interior.push(InteriorEdge {
                triangles: [t0, t1],
                corners: [corners_at(t0, v0, v1), corners_at(t1, v0, v1)],
            });
        }
    }
    let boundary = is_boundary
        .iter()
        .enumerate()
        .flat_map(|(t, flags)| {
            (0..3u8)
                .filter(|&c| flags[c as usize])
                .map(move |corner| Side { triangle: t as u32, corner })
        })
        .collect();
    (boundary, interior)
}

/// `next` and `prev` of every boundary edge, given its (start, end) welded vertices.
fn link(ends: &[(u32, u32)]) -> (Vec<u32>, Vec<u32>) {
    let mut starting: HashMap<u32, u32> = HashMap::with_capacity(ends.len());
    for (e, &(a, _)) in ends.iter().enumerate() {
        starting.entry(a).or_insert(e as u32);
    }
    let mut next = vec![NONE; ends.len()];
    let mut prev = vec![NONE; ends.len()];
    for (e, &(_, b)) in ends.iter().enumerate() {
        if let Some(&n) = starting.get(&b) {
            next[e] = n;
            if prev[n as usize] == NONE {
                prev[n as usize] = e as u32;
            }
        }
    }
    (next, prev)
}

/// The loops of the `next` links (see the module doc).
fn trace_loops(next: &[u32]) -> Vec<Vec<u32>> {
    let mut loops = Vec::new();
    let mut seen = vec![false; next.len()];
    for start in 0..next.len() {
        if seen[start] {
            continue;
        }
        let mut lp = Vec::new();
        let mut e = start as u32;
        while e != NONE && !seen[e as usize] {
            seen[e as usize] = true;
            lp.push(e);
            e = next[e as usize];
        }
        loops.push(lp);
    }
    loops
}

#[cfg(test)]
mod tests {
    use crate::PieceParam;
    use unseam_geom::Point;

    fn piece(vertices: Vec<Point>, triangles: Vec<[u32; 3]>) -> PieceParam {
        let uv = triangles.iter().map(|t| t.map(|i| vertices[i as usize])).collect();
        PieceParam::new("p", vertices, triangles, uv).expect("valid")
    }

    fn grid_points(n: usize) -> Vec<Point> {
        (0..=n).flat_map(|j| (0..=n).map(move |i| Point::new(i as f64, j as f64))).collect()
    }

    /// The cells of an n×n grid of unit squares, two CCW triangles each, except `skip`.
    fn grid_triangles(n: u32, skip: &[(u32, u32)]) -> Vec<[u32; 3]> {
        let id = |i: u32, j: u32| j * (n + 1) + i;
        let mut t = Vec::new();
        for j in 0..n {
            for i in 0..n {
                if !skip.contains(&(i, j)) {
                    t.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                    t.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
                }
            }
        }
        t
    }

    #[test]
    fn a_square_of_two_triangles_has_one_loop_of_four_edges() {
        let pc = piece(grid_points(1), grid_triangles(1, &[]));
        let topo = pc.topology();
        assert_eq!(topo.boundary().len(), 4);
        assert_eq!(topo.loops(), &[vec![0, 1, 2, 3]]);
        assert_eq!(topo.interior().len(), 1, "the diagonal");
        assert_eq!(topo.interior()[0].triangles, [0, 1]);
        // Each edge is followed by the one starting where it ends; the loop is CCW (area > 0).
        let mut area = 0.0;
        for (e, s) in topo.boundary().iter().enumerate() {
            let n = topo.next(e).expect("valid");
            assert_eq!(topo.prev(n), Some(e));
            let [a, b] = pc.side_xy(*s);
            assert_eq!(b, pc.side_xy(topo.boundary()[n])[0]);
            area += 0.5 * a.to_vec2().cross(b.to_vec2());
        }
        assert_eq!(area, 1.0);
    }

    #[test]
    fn a_mesh_with_a_hole_has_two_loops_the_hole_clockwise() {
        // A 3×3 grid without its middle cell: 12 outer edges and 4 around the hole.
        let pc = piece(grid_points(3), grid_triangles(3, &[(1, 1)]));
        let topo = pc.topology();
        let loops = topo.loops();
        assert_eq!(loops.len(), 2);
        let signed_area = |lp: &Vec<u32>| -> f64 {
            lp.iter()
                .map(|&e| {
                    let [a, b] = pc.side_xy(topo.boundary()[e as usize]);
                    0.5 * a.to_vec2().cross(b.to_vec2())
                })
                .sum()
        };
        let mut found: Vec<(usize, f64)> =
            loops.iter().map(|l| (l.len(), signed_area(l))).collect();
        found.sort_by_key(|a| a.0);
        assert_eq!(found, vec![(4, -1.0), (12, 9.0)]);
        // Every triangle side is a boundary edge or one side of an interior edge.
        assert_eq!(topo.boundary().len() + 2 * topo.interior().len(), 3 * pc.triangles().len());
    }

    #[test]
    fn duplicated_vertices_are_welded() {
        // Two triangles, each with its own copy of the shared diagonal (one copy at −0.0).
        let v = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(-0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        let pc = piece(v, vec![[0, 1, 2], [3, 4, 5]]);
        let topo = pc.topology();
        assert_eq!(topo.welded(), &[0, 1, 2, 0, 2, 5]);
        assert_eq!(topo.boundary().len(), 4);
        assert_eq!(topo.interior().len(), 1);
        assert_eq!(topo.loops().len(), 1);
    }
}
