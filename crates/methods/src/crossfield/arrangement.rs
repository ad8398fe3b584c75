//! The subdivision of one piece by its streamlines (thesis 6.4): vertices at boundary corners,
//! boundary nodes, singularities and streamline crossings; edges are polylines taken from the
//! boundary and the streamlines; faces are found by walking — at each vertex leave by the next
//! edge clockwise from the one arrived on, so every bounded face lies on the left of its edges.
//!
//! Crossings are found exactly with the robust orientation predicate (`unseam_geom`) on the
//! polyline segments, bucketed in a uniform grid so the search is near-linear in the number of
//! segments (the thesis used a divide-and-conquer heuristic or CGAL's arrangements).
//!
//! Invariants: every edge joins two distinct positions or is a closed loop through one vertex;
//! each edge appears in exactly two half-edges (2e: first → last point, 2e+1: reverse); the
//! bounded faces are counter-clockwise and tile the piece.

use std::collections::BTreeMap;
use unseam_geom::segments_cross;
use unseam_geom::{Point, Vec2};

/// A vertex of the subdivision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vertex {
    /// Position, mm.
    pub point: Point,
    /// Where it sits on the piece's boundary (segment, normalised arclength), if it does.
    pub on_boundary: Option<(usize, f64)>,
}

/// What an edge runs along.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeKind {
    /// Along boundary segment `segment`, from s0 to s1 of [`Edge::boundary_s`].
    Boundary {
        /// The segment.
        segment: usize,
    },
    /// Along streamline `line` of the piece.
    Line {
        /// The streamline's index.
        line: usize,
    },
}

/// An edge of the subdivision: a polyline from vertex `from` to vertex `to`.
#[derive(Debug, Clone, PartialEq)]
pub struct Edge {
    /// Start vertex.
    pub from: usize,
    /// End vertex.
    pub to: usize,
    /// Polyline, mm, from `from`'s point to `to`'s point.
    pub points: Vec<Point>,
    /// What it runs along.
    pub kind: EdgeKind,
    /// For a boundary edge, the normalised arclength at its start and end (s0 < s1) on
    /// `segment`; s1 is NaN when the edge runs on over later segments.
    pub boundary_s: (f64, f64),
}

/// The subdivision of one piece.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Arrangement {
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Edges.
    pub edges: Vec<Edge>,
    /// Bounded faces, each a cycle of half-edges (2e forward, 2e+1 reversed), counter-clockwise.
    pub faces: Vec<Vec<usize>>,
}

/// A boundary point where the subdivision needs a vertex (a corner, or a streamline's end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryNode {
    /// Segment index.
    pub segment: usize,
    /// Normalised arclength on the segment, in [0, 1).
    pub s: f64,
}

/// A streamline to insert: a polyline whose ends are vertices (boundary nodes or interior points
/// such as singularities, identified by exact position).
#[derive(Debug, Clone, PartialEq)]
pub struct LineInput {
    /// Polyline, mm.
    pub points: Vec<Point>,
    /// Boundary position of the first point, if it is on the boundary.
    pub start: Option<BoundaryNode>,
    /// Boundary position of the last point, if it is on the boundary.
    pub end: Option<BoundaryNode>,
}

impl Arrangement {
    /// The polyline of half-edge `h` in its direction.
    pub fn half_edge_points(&self, h: usize) -> Vec<Point> {
        let e = &self.edges[h / 2];
        if h % 2 == 0 { e.points.clone() } else { e.points.iter().rev().copied().collect() }
    }

    /// Tail vertex of half-edge `h`.
    pub fn tail(&self, h: usize) -> usize {
        let e = &self.edges[h / 2];
        if h % 2 == 0 { e.from } else { e.to }
    }

    /// Head vertex of half-edge `h`.
    pub fn head(&self, h: usize) -> usize {
        let e = &self.edges[h / 2];
        if h % 2 == 0 { e.to } else { e.from }
    }
}

/// Build the subdivision of a piece.
///
/// `boundary_point(segment, s)` evaluates the exact boundary; `boundary_nodes` must include every
/// segment start that is a corner or a seam end; `lines` are the streamlines;
/// `samples_per_segment(j)` is the number of polyline steps a whole segment j gets.
pub fn build_arrangement(
    segments: usize,
    boundary_point: &dyn Fn(usize, f64) -> Point,
    boundary_nodes: &[BoundaryNode],
    lines: &[LineInput],
    samples_per_segment: &dyn Fn(usize) -> usize,
) -> Arrangement {
    let mut arr = Arrangement::default();
    let nodes = sorted_nodes(boundary_nodes, lines);
    let boundary_vertex = add_boundary_vertices(&mut arr, &nodes, boundary_point);
    for (i, n) in nodes.iter().enumerate() {
        let m = nodes[(i + 1) % nodes.len()];
        let edge = boundary_edge(*n, m, segments, boundary_point, samples_per_segment);
        arr.edges.push(Edge {
            from: boundary_vertex[&key(n.segment, n.s)],
            to: boundary_vertex[&key(m.segment, m.s)],
            ..edge
        });
    }
    add_line_edges(&mut arr, &nodes, lines);
    arr.faces = walk_faces(&arr);
    arr
}

/// Boundary vertices, sorted along the loop by (segment, s): the given nodes and every line
/// end on the boundary, duplicates merged.
fn sorted_nodes(boundary_nodes: &[BoundaryNode], lines: &[LineInput]) -> Vec<BoundaryNode> {
    let mut nodes: Vec<BoundaryNode> = boundary_nodes.to_vec();
    for l in lines {
        nodes.extend(l.start);
        nodes.extend(l.end);
    }
    nodes.sort_by(|a, b| {
        (a.segment, a.s).partial_cmp(&(b.segment, b.s)).unwrap_or(std::cmp::Ordering::Equal)
    });
    nodes.dedup_by(|a, b| a.segment == b.segment && (a.s - b.s).abs() < 1e-12);
    nodes
}

/// One vertex per boundary node, in node order (so a node's index is its vertex id); the map
/// from (segment, s) to vertex id.
fn add_boundary_vertices(
    arr: &mut Arrangement,
    nodes: &[BoundaryNode],
    boundary_point: &dyn Fn(usize, f64) -> Point,
) -> BTreeMap<(usize, u64), usize> {
    let mut boundary_vertex = BTreeMap::new();
    for n in nodes {
        let id = arr.vertices.len();
        arr.vertices.push(Vertex {
            point: boundary_point(n.segment, n.s),
            on_boundary: Some((n.segment, n.s)),
        });
        boundary_vertex.insert(key(n.segment, n.s), id);
    }
    boundary_vertex
}

/// The boundary edge from node `n` to the next node `m` (wrapping round the loop): its polyline
/// over every segment piece it runs along, its kind and arclength span (`to`/`from` left 0).
fn boundary_edge(
    n: BoundaryNode,
    m: BoundaryNode,
    segments: usize,
    boundary_point: &dyn Fn(usize, f64) -> Point,
    samples_per_segment: &dyn Fn(usize) -> usize,
) -> Edge {
    let mut points = vec![boundary_point(n.segment, n.s)];
    // Pieces of segments the edge runs over: (segment, s from, s to).
    let mut runs = Vec::new();
    if m.segment == n.segment && m.s > n.s {
        runs.push((n.segment, n.s, m.s));
    } else {
        runs.push((n.segment, n.s, 1.0));
        let mut seg = (n.segment + 1) % segments;
        while seg != m.segment {
            runs.push((seg, 0.0, 1.0));
            seg = (seg + 1) % segments;
        }
        if m.s > 0.0 {
            runs.push((m.segment, 0.0, m.s));
        }
    }
    for &(seg, a, b) in &runs {
        let steps = ((b - a) * samples_per_segment(seg).max(1) as f64).ceil().max(1.0) as usize;
        for j in 1..=steps {
            points.push(boundary_point(seg, a + (b - a) * j as f64 / steps as f64));
        }
    }
    if let Some(p) = points.last_mut() {
        *p = boundary_point(m.segment, m.s);
    }
    let single = runs.len() == 1;
    Edge {
        from: 0,
        to: 0,
        points,
        kind: EdgeKind::Boundary { segment: n.segment },
        boundary_s: if single { (runs[0].1, runs[0].2) } else { (n.s, f64::NAN) },
    }
}

/// The vertex of a line end: its boundary node's, or an interior vertex (a singularity)
/// identified by exact position, created on first use.
struct LineEnds<'a> {
    nodes: &'a [BoundaryNode],
    interior: BTreeMap<(u64, u64), usize>,
}

impl LineEnds<'_> {
    fn vertex(&mut self, arr: &mut Arrangement, p: Point, b: Option<BoundaryNode>) -> usize {
        if let Some(n) = b {
            return node_index(self.nodes, n);
        }
        *self.interior.entry((p.x.to_bits(), p.y.to_bits())).or_insert_with(|| {
            arr.vertices.push(Vertex { point: p, on_boundary: None });
            arr.vertices.len() - 1
        })
    }
}

/// A vertex at every crossing between lines, then every line cut at its crossings into edges.
fn add_line_edges(arr: &mut Arrangement, nodes: &[BoundaryNode], lines: &[LineInput]) {
    let mut ends = LineEnds { nodes, interior: BTreeMap::new() };
    // Crossings between lines: (line, polyline segment index, t) -> vertex.
    let crossings = line_crossings(lines);
    let mut cuts: Vec<Vec<(usize, f64, usize)>> = vec![Vec::new(); lines.len()];
    for c in &crossings {
        let id = arr.vertices.len();
        arr.vertices.push(Vertex { point: c.point, on_boundary: None });
        cuts[c.a.0].push((c.a.1, c.a.2, id));
        cuts[c.b.0].push((c.b.1, c.b.2, id));
    }
    for (li, l) in lines.iter().enumerate() {
        let (Some(&first), Some(&last)) = (l.points.first(), l.points.last()) else { continue };
        let v0 = ends.vertex(arr, first, l.start);
        let v1 = ends.vertex(arr, last, l.end);
        let mut c = cuts[li].clone();
        c.sort_by(|a, b| (a.0, a.1).partial_cmp(&(b.0, b.1)).unwrap_or(std::cmp::Ordering::Equal));
        cut_line(arr, li, &l.points, (v0, v1), &c);
    }
}

/// Line `li` (polyline `points` from vertex `ends.0` to `ends.1`) as edges between its sorted
/// crossings `cuts` (polyline segment index, t, vertex).
fn cut_line(
    arr: &mut Arrangement,
    li: usize,
    points: &[Point],
    (v0, v1): (usize, usize),
    cuts: &[(usize, f64, usize)],
) {
    let mut from = v0;
    let mut pts = vec![points[0]];
    let mut next_cut = 0;
    for i in 0..points.len() - 1 {
        while next_cut < cuts.len() && cuts[next_cut].0 == i {
            let v = cuts[next_cut].2;
            let p = arr.vertices[v].point;
            pts.push(p);
            arr.edges.push(Edge {
                from,
                to: v,
                points: std::mem::take(&mut pts),
                kind: EdgeKind::Line { line: li },
                boundary_s: (0.0, 0.0),
            });
            from = v;
            pts.push(p);
            next_cut += 1;
        }
        pts.push(points[i + 1]);
    }
    if let Some(p) = pts.last_mut() {
        *p = arr.vertices[v1].point;
    }
    arr.edges.push(Edge {
        from,
        to: v1,
        points: pts,
        kind: EdgeKind::Line { line: li },
        boundary_s: (0.0, 0.0),
    });
}

/// Index of the boundary node (= its vertex id) equal to `n` up to the merge tolerance, else the
/// nearest node on the same segment (the list always holds every line end, merged).
fn node_index(nodes: &[BoundaryNode], n: BoundaryNode) -> usize {
    nodes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.segment == n.segment)
        .min_by(|a, b| (a.1.s - n.s).abs().total_cmp(&(b.1.s - n.s).abs()))
        .map_or(0, |(i, _)| i)
}

fn key(segment: usize, s: f64) -> (usize, u64) {
    (segment, s.to_bits())
}

/// A crossing of two lines: (line, polyline segment, parameter on it) for each.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    a: (usize, usize, f64),
    b: (usize, usize, f64),
    point: Point,
}

/// All proper crossings between the lines' polyline segments (not at shared ends).
fn line_crossings(lines: &[LineInput]) -> Vec<Crossing> {
    let segs: Vec<(usize, usize, Point, Point)> = lines
        .iter()
        .enumerate()
        .flat_map(|(li, l)| l.points.windows(2).enumerate().map(move |(i, w)| (li, i, w[0], w[1])))
        .collect();
    if segs.is_empty() {
        return Vec::new();
    }
    let (mut lo, mut hi) = (Point::new(f64::MAX, f64::MAX), Point::new(f64::MIN, f64::MIN));
    let mut total = 0.0;
    for &(_, _, p, q) in &segs {
        lo = Point::new(lo.x.min(p.x).min(q.x), lo.y.min(p.y).min(q.y));
        hi = Point::new(hi.x.max(p.x).max(q.x), hi.y.max(p.y).max(q.y));
        total += (q - p).hypot();
    }
    // Cells about four segments long, but never more cells than ~4 per segment (memory).
    let area = ((hi.x - lo.x) * (hi.y - lo.y)).max(0.0);
    let cell =
        (4.0 * total / segs.len() as f64).max((area / (4.0 * segs.len() as f64)).sqrt()).max(1e-6);
    let nx = (((hi.x - lo.x) / cell).ceil() as usize).clamp(1, 4096);
    let ny = (((hi.y - lo.y) / cell).ceil() as usize).clamp(1, 4096);
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); nx * ny];
    let cell_of = |v: f64, o: f64, n: usize| (((v - o) / cell) as usize).min(n - 1);
    for (k, &(_, _, p, q)) in segs.iter().enumerate() {
        for gx in cell_of(p.x.min(q.x), lo.x, nx)..=cell_of(p.x.max(q.x), lo.x, nx) {
            for gy in cell_of(p.y.min(q.y), lo.y, ny)..=cell_of(p.y.max(q.y), lo.y, ny) {
                grid[gy * nx + gx].push(k);
            }
        }
    }
    let mut found = std::collections::BTreeSet::new();
    for bucket in &grid {
        for (i, &ka) in bucket.iter().enumerate() {
            for &kb in &bucket[i + 1..] {
                let (a, b) = (segs[ka], segs[kb]);
                if a.0 == b.0 && a.1.abs_diff(b.1) <= 1 {
                    continue;
                }
                if segments_cross(a.2, a.3, b.2, b.3) {
                    found.insert((ka.min(kb), ka.max(kb)));
                }
            }
        }
    }
    found
        .into_iter()
        .filter_map(|(ka, kb)| {
            let (a, b) = (segs[ka], segs[kb]);
            let r = a.3 - a.2;
            let s = b.3 - b.2;
            let den = r.cross(s);
            if den == 0.0 {
                return None;
            }
            let t = (b.2 - a.2).cross(s) / den;
            let u = (b.2 - a.2).cross(r) / den;
            // A crossing at a line's very end is the line ending on another: not a crossing.
            let at_end = |li: usize, i: usize, t: f64| {
                let n = lines[li].points.len() - 1;
                (i == 0 && t <= 1e-9) || (i + 1 == n && t >= 1.0 - 1e-9)
            };
            if at_end(a.0, a.1, t) || at_end(b.0, b.1, u) {
                return None;
            }
            Some(Crossing {
                a: (a.0, a.1, t.clamp(0.0, 1.0)),
                b: (b.0, b.1, u.clamp(0.0, 1.0)),
                point: a.2 + r * t.clamp(0.0, 1.0),
            })
        })
        .collect()
}

/// Direction in which half-edge `h` leaves its tail, measured a short way along it.
pub fn leaving_direction(arr: &Arrangement, h: usize) -> Vec2 {
    let pts = arr.half_edge_points(h);
    direction_along(&pts)
}

/// Direction from the first point of a polyline to a point a short distance along it.
pub fn direction_along(pts: &[Point]) -> Vec2 {
    let total: f64 = pts.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
    let reach = (0.25 * total).min(1.0);
    let mut acc = 0.0;
    for w in pts.windows(2) {
        acc += (w[1] - w[0]).hypot();
        if acc >= reach {
            return w[1] - pts[0];
        }
    }
    pts[pts.len() - 1] - pts[0]
}

/// Faces by walking: from half-edge h into vertex v, continue with the outgoing half-edge that is
/// next clockwise from h's twin. Keeps the counter-clockwise (bounded) cycles.
fn walk_faces(arr: &Arrangement) -> Vec<Vec<usize>> {
    let nh = arr.edges.len() * 2;
    let mut outgoing: Vec<Vec<(f64, usize)>> = vec![Vec::new(); arr.vertices.len()];
    for h in 0..nh {
        let d = leaving_direction(arr, h);
        outgoing[arr.tail(h)].push((d.y.atan2(d.x), h));
    }
    for o in &mut outgoing {
        o.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    }
    let next = |h: usize| -> usize {
        let v = arr.head(h);
        let twin = h ^ 1;
        let o = &outgoing[v];
        let i = o.iter().position(|&(_, x)| x == twin).unwrap_or(0);
        o[(i + o.len() - 1) % o.len()].1
    };
    let mut used = vec![false; nh];
    let mut faces = Vec::new();
    for start in 0..nh {
        if used[start] {
            continue;
        }
        let mut cycle = Vec::new();
        let mut h = start;
        while !used[h] {
            used[h] = true;
            cycle.push(h);
            h = next(h);
        }
        if h != start {
            // Not a closed walk (malformed input): skip; the patch check reports missing area.
            continue;
        }
        let area: f64 = cycle
            .iter()
            .flat_map(|&h| {
                arr.half_edge_points(h)
                    .windows(2)
                    .map(|w| w[0].to_vec2().cross(w[1].to_vec2()))
                    .collect::<Vec<_>>()
            })
            .sum::<f64>()
            * 0.5;
        if area > 0.0 {
            faces.push(cycle);
        }
    }
    faces
}
