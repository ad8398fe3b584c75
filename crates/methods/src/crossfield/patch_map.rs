//! Each four-sided patch onto the rectangle [0, w] × [0, h] of pattern space, w and h its line
//! groups' integers (thesis 6.5): every unit square is one tile, whose corners are 4-fold centres
//! of p4/p4m/p4g, so neighbouring patches continue each other's print whatever their orientation.
//!
//! Sides are sampled once per subdivision edge and shared by the two patches on it: seam edges at
//! equal steps of the segment's normalised arclength (so both sides of a seam are sampled at
//! corresponding points, and the map along them is linear in that arclength on both), other edges
//! at equal steps of their own arclength. Each patch is triangulated with the quality mesher, its
//! boundary fixed on the rectangle in order, and its interior solved harmonically by the mesh
//! crate's seam-aware Dirichlet solver in its single-mesh form, `unseam_mesh::HarmonicSolver`
//! (cotangent weights, one sparse Cholesky factor for u and v). The triangulation is Delaunay with
//! angles ≥ the mesher's limit, so its cotangent weights are positive and, the rectangle being
//! convex, Tutte's theorem makes the map one-to-one (no flips); a triangle left with all three
//! corners on one side is split at its centroid first.
//!
//! A collapsed patch (one size 0, a sliver: `line_groups`) maps onto a segment of a grid line;
//! its triangles are degenerate in pattern space but the print stays continuous past it.
//!
//! Invariant: vertices on a subdivision edge are shared (one index) by the patches on both sides;
//! each triangle's pattern points are its own patch's.

use super::arrangement::{Arrangement, EdgeKind};
use super::line_groups::{PieceLayout, Sizes, edge_length};
use super::patches::Patch;
use unseam_garment::{ARCLEN_ACCURACY_MM, Piece};
use unseam_geom::Point;
use unseam_mesh::{HarmonicSolver, MeshOptions, triangulate_polygon};
use unseam_param::PieceParam;

/// How far from a sharp tip its degenerate side is cut, mm: small enough that the print's error
/// along the seam there (the cut fraction of a tile) stays far below 0.01 mm.
pub const TIP_CUT_MM: f64 = 0.005;

/// Samples of every edge (first to last point, in the edge's direction), sharing vertex ids.
struct EdgeSamples {
    /// Vertex ids along each edge.
    ids: Vec<Vec<u32>>,
}

fn resample_polyline(pts: &[Point], k: usize) -> Vec<Point> {
    let total: f64 = pts.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
    let mut out = Vec::with_capacity(k + 1);
    out.push(pts[0]);
    let mut seg = 0;
    let mut acc = 0.0;
    for j in 1..k {
        let target = total * j as f64 / k as f64;
        while seg + 1 < pts.len() - 1 && acc + (pts[seg + 1] - pts[seg]).hypot() < target {
            acc += (pts[seg + 1] - pts[seg]).hypot();
            seg += 1;
        }
        let l = (pts[seg + 1] - pts[seg]).hypot();
        let t = if l > 0.0 { ((target - acc) / l).clamp(0.0, 1.0) } else { 0.0 };
        out.push(pts[seg].lerp(pts[seg + 1], t));
    }
    out.push(pts[pts.len() - 1]);
    out
}

/// Stage 1: sample every edge of the arrangement once (new sample vertices appended to
/// `vertices`): seam edges at equal steps of the segment's normalised arclength, others along
/// their polyline.
fn sample_edges(
    piece: &Piece,
    arr: &Arrangement,
    steps: &[usize],
    vertices: &mut Vec<Point>,
) -> EdgeSamples {
    let mut samples = EdgeSamples { ids: Vec::with_capacity(arr.edges.len()) };
    for (e, edge) in arr.edges.iter().enumerate() {
        let k = steps[e].max(1);
        let pts: Vec<Point> = match edge.kind {
            EdgeKind::Boundary { segment } if !edge.boundary_s.1.is_nan() => {
                let (s0, s1) = edge.boundary_s;
                let curve = &piece.boundary[segment].curve;
                (0..=k)
                    .map(|j| {
                        curve.point_at_normalized_arclen(
                            s0 + (s1 - s0) * j as f64 / k as f64,
                            ARCLEN_ACCURACY_MM,
                        )
                    })
                    .collect()
            }
            _ => resample_polyline(&edge.points, k),
        };
        let mut ids = vec![edge.from as u32];
        for p in &pts[1..k] {
            ids.push(vertices.len() as u32);
            vertices.push(*p);
        }
        ids.push(edge.to as u32);
        samples.ids.push(ids);
    }
    samples
}

/// A patch's boundary ring: vertex ids and their points on the rectangle.
struct Ring {
    ids: Vec<u32>,
    uv: Vec<Point>,
}

/// Stage 2: the ring of one patch, its sides' samples in order, each side mapped linearly onto
/// its side of the rectangle with the given corners.
fn patch_ring(patch: &Patch, samples: &EdgeSamples, corners: &[Point; 4]) -> Ring {
    let mut ring = Ring { ids: Vec::new(), uv: Vec::new() };
    for (k, side) in patch.sides.iter().enumerate() {
        let Some(&hedge) = side.first() else { continue };
        let mut ids = samples.ids[hedge / 2].clone();
        if hedge % 2 == 1 {
            ids.reverse();
        }
        let n = ids.len() - 1;
        for (j, &id) in ids[..n].iter().enumerate() {
            ring.ids.push(id);
            ring.uv.push(corners[k].lerp(corners[(k + 1) % 4], j as f64 / n as f64));
        }
    }
    ring
}

/// Stage 3: open every degenerate side (a sharp tip counted as two corners) at vertex V: V keeps
/// the end of one of its two sides (a seam side if there is one, so the seam is exact to its end)
/// and a point TIP_CUT_MM along the other side starts that one; the short ring edge between them
/// spans the rectangle's side (a sliver of the tip, ~TIP_CUT_MM², is left out).
fn cut_tips(
    arr: &Arrangement,
    patch: &Patch,
    seam_segments: &[bool],
    corners: &[Point; 4],
    ring: &mut Ring,
    vertices: &mut Vec<Point>,
) {
    for (k, tip) in patch.degenerate_at.iter().enumerate() {
        let Some(v) = *tip else { continue };
        let Some(r) = ring.ids.iter().position(|&i| i as usize == v) else { continue };
        let m = ring.ids.len();
        let on_seam = |side: usize| {
            patch.sides[side].first().is_some_and(|&h| match arr.edges[h / 2].kind {
                EdgeKind::Boundary { segment } => {
                    seam_segments.get(segment).copied().unwrap_or(false)
                }
                EdgeKind::Line { .. } => false,
            })
        };
        let (before, after) = ((k + 3) % 4, (k + 1) % 4);
        // Keep V on side `before` (uv = corner k) and cut side `after`, or the other way.
        let keep_before = on_seam(before) || !on_seam(after);
        let at = vertices[v];
        let (other, corner_v, corner_cut) = if keep_before {
            ((r + 1) % m, corners[k], corners[after])
        } else {
            ((r + m - 1) % m, corners[after], corners[k])
        };
        let q = vertices[ring.ids[other] as usize];
        let t = (TIP_CUT_MM / (q - at).hypot().max(TIP_CUT_MM)).min(0.5);
        let cut_uv = corner_cut.lerp(ring.uv[other], t);
        let id = vertices.len() as u32;
        vertices.push(at.lerp(q, t));
        ring.uv[r] = corner_v;
        let at_ring = if keep_before { r + 1 } else { r };
        ring.ids.insert(at_ring, id);
        ring.uv.insert(at_ring, cut_uv);
    }
}

/// Map every patch of a piece; returns its parameterization (mesh and per-corner pattern points).
pub fn map_piece(
    piece: &Piece,
    layout: &PieceLayout,
    tiles: &[u32],
    steps: &[usize],
    seam_segments: &[bool],
    opts: &MeshOptions,
) -> Result<PieceParam, String> {
    let arr: &Arrangement = &layout.arrangement;
    let mut vertices: Vec<Point> = arr.vertices.iter().map(|v| v.point).collect();
    let samples = sample_edges(piece, arr, steps, &mut vertices);
    let mut triangles = Vec::new();
    let mut uv = Vec::new();
    for patch in &layout.patches {
        let w = tiles[patch.sizing_edge(0) / 2] as f64;
        let h = tiles[patch.sizing_edge(1) / 2] as f64;
        let corners =
            [Point::new(0.0, 0.0), Point::new(w, 0.0), Point::new(w, h), Point::new(0.0, h)];
        let mut ring = patch_ring(patch, &samples, &corners);
        cut_tips(arr, patch, seam_segments, &corners, &mut ring, &mut vertices);
        // Stage 4: triangulate the ring, fix it on the rectangle, solve the interior.
        let polygon: Vec<Point> = ring.ids.iter().map(|&i| vertices[i as usize]).collect();
        let (mut pv, mut pt) = triangulate_polygon(&polygon, opts)
            .map_err(|e| format!("patch {}: {e}", patch.face))?;
        let m = ring.ids.len();
        if w > 0.0 && h > 0.0 {
            split_flat_triangles(&mut pv, &mut pt, &ring.uv, m);
        }
        let fixed: Vec<u32> = (0..m as u32).collect();
        let solver = HarmonicSolver::new(&pv, &pt, &fixed)
            .map_err(|e| format!("patch {}: {e}", patch.face))?;
        let puv =
            solver.solve_points(&ring.uv).map_err(|e| format!("patch {}: {e}", patch.face))?;
        let mut global = ring.ids.clone();
        for p in &pv[m..] {
            global.push(vertices.len() as u32);
            vertices.push(*p);
        }
        for t in &pt {
            triangles.push(t.map(|i| global[i as usize]));
            uv.push(t.map(|i| puv[i as usize]));
        }
    }
    PieceParam::new(piece.name.clone(), vertices, triangles, uv).map_err(|e| e.to_string())
}

/// Split every triangle whose three corners lie on one side of the rectangle (it would map to a
/// segment) at its centroid.
fn split_flat_triangles(pv: &mut Vec<Point>, pt: &mut Vec<[u32; 3]>, ring_uv: &[Point], m: usize) {
    let mut k = 0;
    while k < pt.len() {
        let t = pt[k];
        if t.iter().all(|&i| (i as usize) < m) {
            let [a, b, c] = t.map(|i| ring_uv[i as usize]);
            if (b - a).cross(c - a).abs() < 1e-12 {
                let centre = Point::new(
                    (pv[t[0] as usize].x + pv[t[1] as usize].x + pv[t[2] as usize].x) / 3.0,
                    (pv[t[0] as usize].y + pv[t[1] as usize].y + pv[t[2] as usize].y) / 3.0,
                );
                let c_id = pv.len() as u32;
                pv.push(centre);
                pt[k] = [t[0], t[1], c_id];
                pt.push([t[1], t[2], c_id]);
                pt.push([t[2], t[0], c_id]);
            }
        }
        k += 1;
    }
}

/// Polyline steps per edge: equal on all edges of a line group, so both sides of a seam get the
/// same samples; about `spacing_mm` apart on the longest edge of the group.
pub fn edge_steps(layouts: &[PieceLayout], sizes: &Sizes, spacing_mm: f64) -> Vec<Vec<usize>> {
    let mut longest = vec![0.0f64; sizes.groups];
    for (pi, l) in layouts.iter().enumerate() {
        for e in 0..l.arrangement.edges.len() {
            let g = sizes.group[pi][e];
            longest[g] = longest[g].max(edge_length(&l.arrangement, e));
        }
    }
    layouts
        .iter()
        .enumerate()
        .map(|(pi, l)| {
            (0..l.arrangement.edges.len())
                .map(|e| ((longest[sizes.group[pi][e]] / spacing_mm).ceil() as usize).max(2))
                .collect()
        })
        .collect()
}
