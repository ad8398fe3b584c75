//! Seam grading: the thesis's remaining artefact (ch. 7) is that seams show as long runs of
//! aligned triangle edges against the irregular interior. Boundary samples are placed evenly
//! along each seam and the quality mesh puts a second row of vertices at about one spacing from
//! it, so the edges of that row run parallel to the seam and the print's lattice lines follow the
//! seam for its whole length.
//!
//! [`seam_alignment`] measures it: the fraction of interior edges of the triangles touching a
//! seam vertex that are parallel to the seam (within [`PARALLEL_DEG`]). [`stagger_second_row`]
//! reduces it: the free vertices adjacent to a seam are pushed alternately towards and away from
//! the seam (a fraction of their local edge length along the seam normal), which tilts the
//! second-row edges out of parallel. Seam vertices themselves never move, so the vertex
//! correspondence across every seam — hence C0 continuity — is untouched; a move that would
//! invert a triangle (exact predicate) is halved, then abandoned.

use super::smoothing::VertexTriangles;
use std::collections::{HashMap, HashSet};
use unseam_geom::{Orientation, Point, Vec2, orient2d};

/// Edges within this angle of the seam direction count as parallel (degrees).
pub const PARALLEL_DEG: f64 = 10.0;

/// Interior edges of the triangles touching a seam, and how many of them are parallel to it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Alignment {
    /// Edges parallel to the seam (within [`PARALLEL_DEG`]).
    pub parallel: usize,
    /// All interior edges of seam-touching triangles.
    pub total: usize,
}

impl Alignment {
    /// The fraction parallel (0 when there are no such edges).
    pub fn fraction(&self) -> f64 {
        if self.total == 0 { 0.0 } else { self.parallel as f64 / self.total as f64 }
    }
}

/// Count the interior edges of seam-touching triangles and those parallel to the seam.
/// `seam_tangent[v]` is the unit tangent of the seam at vertex v, `None` off seams.
pub fn seam_alignment(
    vertices: &[Point],
    triangles: &[[u32; 3]],
    seam_tangent: &[Option<Vec2>],
) -> Alignment {
    let mut count: HashMap<(u32, u32), u32> = HashMap::with_capacity(3 * triangles.len());
    for t in triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let cos_limit = PARALLEL_DEG.to_radians().cos();
    let mut seen = HashSet::new();
    let (mut parallel, mut total) = (0usize, 0usize);
    for t in triangles {
        let Some(tangent) = t.iter().find_map(|&v| seam_tangent[v as usize]) else { continue };
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            let key = (a.min(b), a.max(b));
            // Boundary edges (one triangle) are the seam itself; each edge is counted once.
            if count.get(&key).copied().unwrap_or(0) < 2 || !seen.insert(key) {
                continue;
            }
            total += 1;
            let d = vertices[b as usize] - vertices[a as usize];
            let len = d.hypot();
            if len > 0.0 && (d.dot(tangent) / len).abs() >= cos_limit {
                parallel += 1;
            }
        }
    }
    Alignment { parallel, total }
}

/// Push each free vertex adjacent to a seam vertex by ±`amount` × its mean edge length along the
/// seam's inward normal. The sign alternates along the boundary: the vertices are ranked by the
/// loop index of their first seam neighbour, then by position along the seam, and consecutive
/// ranks get opposite signs, so consecutive second-row edges tilt out of parallel.
/// `loop_index[v]` is v's position in the boundary loop (`None` inside). Returns how many moved.
pub fn stagger_second_row(
    vertices: &mut [Point],
    triangles: &[[u32; 3]],
    fixed: &[bool],
    seam_tangent: &[Option<Vec2>],
    loop_index: &[Option<usize>],
    amount: f64,
) -> usize {
    if amount == 0.0 {
        return 0;
    }
    let adjacency = VertexTriangles::new(vertices.len(), triangles);
    // (first seam neighbour's loop index, position along the seam, vertex, tangent, mean edge).
    let mut row: Vec<(usize, f64, usize, Vec2, f64)> = Vec::new();
    for v in 0..vertices.len() {
        if fixed[v] {
            continue;
        }
        let mut first: Option<(usize, Vec2)> = None;
        let mut length = 0.0;
        let mut edges = 0usize;
        for &t in adjacency.of(v) {
            for &w in &triangles[t as usize] {
                let w = w as usize;
                if w == v {
                    continue;
                }
                length += (vertices[w] - vertices[v]).hypot();
                edges += 1;
                if let (Some(tangent), Some(k)) = (seam_tangent[w], loop_index[w]) {
                    if first.is_none_or(|(k0, _)| k < k0) {
                        first = Some((k, tangent));
                    }
                }
            }
        }
        if let Some((k, tangent)) = first {
            let along = vertices[v].to_vec2().dot(tangent);
            row.push((k, along, v, tangent, length / edges.max(1) as f64));
        }
    }
    row.sort_by(|a, b| a.0.cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut moved = 0;
    for (rank, &(_, _, v, tangent, h)) in row.iter().enumerate() {
        // Inward normal of a counter-clockwise loop: the tangent turned left.
        let normal = Vec2::new(-tangent.y, tangent.x);
        let sign = if rank % 2 == 0 { 1.0 } else { -1.0 };
        let old = vertices[v];
        let ring = adjacency.of(v);
        let mut step = amount * h * sign;
        for _ in 0..4 {
            vertices[v] = old + normal * step;
            let valid = ring.iter().all(|&t| {
                let [a, b, c] = triangles[t as usize].map(|i| vertices[i as usize]);
                orient2d(a, b, c) == Orientation::Left
            });
            if valid {
                moved += 1;
                break;
            }
            vertices[v] = old;
            step *= 0.5;
        }
    }
    moved
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A strip of two rows along a straight seam: the second-row edges are parallel before and
    /// tilted after staggering; the seam vertices do not move.
    #[test]
    fn staggering_tilts_the_second_row() {
        let n = 10;
        let s = 3f64.sqrt() / 2.0;
        let mut vertices = Vec::new();
        // Row 0 (the seam, y = 0), row 1 (y = s, offset by ½), row 2 (y = 2s).
        for row in 0..3 {
            for i in 0..=n {
                let off = if row == 1 { 0.5 } else { 0.0 };
                vertices.push(Point::new(i as f64 + off, row as f64 * s));
            }
        }
        let id = |row: usize, i: usize| (row * (n + 1) + i) as u32;
        let mut triangles = Vec::new();
        for i in 0..n {
            triangles.push([id(0, i), id(0, i + 1), id(1, i)]);
            triangles.push([id(1, i), id(2, i + 1), id(2, i)]);
            if i < n - 1 {
                triangles.push([id(0, i + 1), id(1, i + 1), id(1, i)]);
                triangles.push([id(1, i), id(1, i + 1), id(2, i + 1)]);
            }
        }
        let mut tangent = vec![None; vertices.len()];
        let mut loop_index = vec![None; vertices.len()];
        let mut fixed = vec![true; vertices.len()];
        for i in 0..=n {
            tangent[id(0, i) as usize] = Some(Vec2::new(1.0, 0.0));
            loop_index[id(0, i) as usize] = Some(i);
        }
        for i in 1..n - 1 {
            fixed[id(1, i) as usize] = false;
        }
        let before = seam_alignment(&vertices, &triangles, &tangent).fraction();
        let seam: Vec<Point> = (0..=n).map(|i| vertices[id(0, i) as usize]).collect();
        let moved =
            stagger_second_row(&mut vertices, &triangles, &fixed, &tangent, &loop_index, 0.2);
        let after = seam_alignment(&vertices, &triangles, &tangent).fraction();
        assert!(moved > 0);
        assert!(before > 0.25, "before {before}");
        assert!(after < before / 2.0, "before {before}, after {after}");
        assert!((0..=n).all(|i| vertices[id(0, i) as usize] == seam[i]));
    }
}
