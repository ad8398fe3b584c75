//! Short boundary edges: a segment much shorter than the tile (the 5.6 mm armpit segments of the
//! tshirt at 60 mm) is one coarse edge, and its triangle reaches a vertex about a tile away — a
//! needle mapped onto the equilateral lattice triangle. The print is then squeezed about tenfold
//! along the seam but hardly across it, differently on the two sides of the seam (their far
//! vertices lie at different distances), so the two prints meet at very different angles and the
//! print folds back across the seam (the metrics crate's fold test).
//!
//! Remedy: such an edge gets the apex of the equilateral triangle erected inwards on it as a new
//! free vertex, splitting its triangle in three (only where the apex lies strictly inside the
//! triangle, so nothing inverts). The needle moves inside, among free vertices the smoothing then
//! improves; the smoothing also moves the apex, so the result is a better-shaped triangle on the
//! short edge, not an equilateral one. Measured (tshirt, p6m, 60 mm): the folded fraction of the
//! armpit seams drops from 0.39 / 0.27 to 0.08 / 0.03. It is a heuristic: the two sides are not
//! made to match exactly, and at 30 and 120 mm the same seams still fold (docs/sixfold.md).
//!
//! Invariants: existing vertex indices are unchanged (the new vertices are appended, so the
//! boundary loop stays first); every boundary edge keeps its direction in its triangle.

use std::collections::HashSet;
use unseam_geom::{Orientation, Point, orient2d};

/// An edge shorter than this fraction of the median edge is short.
pub const SHORT_EDGE_FRACTION: f64 = 0.4;

/// The opposite vertex must be this many apex heights from a short edge for the split to help.
pub const NEEDLE_HEIGHTS: f64 = 2.0;

/// Median coarse edge length (mm), each edge counted once per triangle side.
fn median_edge(vertices: &[Point], triangles: &[[u32; 3]]) -> f64 {
    let mut lengths: Vec<f64> = triangles
        .iter()
        .flat_map(|t| {
            (0..3).map(move |k| (vertices[t[k] as usize], vertices[t[(k + 1) % 3] as usize]))
        })
        .map(|(p, q)| (p - q).hypot())
        .collect();
    if lengths.is_empty() {
        return 0.0;
    }
    let mid = lengths.len() / 2;
    lengths.select_nth_unstable_by(mid, f64::total_cmp);
    lengths[mid]
}

fn ccw(a: Point, b: Point, c: Point) -> bool {
    orient2d(a, b, c) == Orientation::Left
}

/// Split every triangle on a short boundary edge at the edge's inward equilateral apex. Returns
/// the number of vertices added; `fixed` grows with them (they are free).
pub fn split_short_boundary_edges(
    vertices: &mut Vec<Point>,
    triangles: &mut Vec<[u32; 3]>,
    fixed: &mut Vec<bool>,
) -> usize {
    let limit = SHORT_EDGE_FRACTION * median_edge(vertices, triangles);
    let directed: HashSet<(u32, u32)> =
        triangles.iter().flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3]))).collect();
    let height = 3f64.sqrt() / 2.0;
    let mut added = 0;
    let count = triangles.len();
    for ti in 0..count {
        let t = triangles[ti];
        for k in 0..3 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            if directed.contains(&(b, a)) {
                continue; // interior edge
            }
            let (pa, pb, pc) = (vertices[a as usize], vertices[b as usize], vertices[c as usize]);
            let e = (pb - pa).hypot();
            if !(e > 0.0 && e < limit) {
                continue;
            }
            let tangent = (pb - pa) / e;
            let inward = tangent.turn_90();
            let apex = pa.midpoint(pb) + inward * (height * e);
            if (pc - pa).dot(inward) < NEEDLE_HEIGHTS * height * e {
                continue;
            }
            if !(ccw(pa, pb, apex) && ccw(pb, pc, apex) && ccw(pc, pa, apex)) {
                continue;
            }
            let p = vertices.len() as u32;
            vertices.push(apex);
            fixed.push(false);
            triangles[ti] = [a, b, p];
            triangles.push([b, c, p]);
            triangles.push([c, a, p]);
            added += 1;
            break; // one split per triangle
        }
    }
    added
}
