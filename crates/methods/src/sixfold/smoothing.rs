//! Interior improvement of the coarse mesh: every triangle becomes one equilateral tile, so a
//! triangle's conformal distortion σ1/σ2 *is* its deviation from equilateral (thesis 4.2.1: "as
//! long as the two triangles that meet along an edge are reasonably close to equilateral, the
//! derivative discontinuity will be small"). A quality Delaunay refinement bounds the smallest
//! angle only; this pass pulls the interior towards a regular lattice.
//!
//! Each iteration is a pass of Lawson flips of non-Delaunay interior edges followed by a
//! Gauss–Seidel Laplacian (umbrella) pass over the free vertices. Boundary vertices never move —
//! they carry the seam correspondence — and boundary edges are never flipped (they have one
//! triangle). A vertex move is accepted only if every incident triangle stays counter-clockwise
//! by the exact predicate; otherwise the step is halved, then abandoned. A flip is accepted only if
//! both new triangles are counter-clockwise (exact), so the mesh stays a valid triangulation.
//! Hand-written because the smoothing must respect our fixed-vertex and no-inversion invariants,
//! which the triangulation crates do not offer.

use std::collections::HashMap;
use unseam_geom::{Orientation, Point, Vec2, orient2d};

/// Vertex → incident triangles, in compressed rows.
pub struct VertexTriangles {
    start: Vec<usize>,
    tris: Vec<u32>,
}

impl VertexTriangles {
    /// Build for `n` vertices.
    pub fn new(n: usize, triangles: &[[u32; 3]]) -> Self {
        let mut count = vec![0usize; n + 1];
        for t in triangles {
            for &v in t {
                count[v as usize + 1] += 1;
            }
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut tris = vec![0u32; count[n]];
        for (ti, t) in triangles.iter().enumerate() {
            for &v in t {
                tris[fill[v as usize]] = ti as u32;
                fill[v as usize] += 1;
            }
        }
        VertexTriangles { start: count, tris }
    }

    /// Triangles incident to vertex v.
    pub fn of(&self, v: usize) -> &[u32] {
        &self.tris[self.start[v]..self.start[v + 1]]
    }
}

/// Angle at `p` in the triangle (p, a, b), radians.
fn angle_at(p: Point, a: Point, b: Point) -> f64 {
    let (u, v) = (a - p, b - p);
    u.cross(v).abs().atan2(u.dot(v))
}

/// One pass of Lawson flips; returns how many edges were flipped.
pub fn flip_pass(vertices: &[Point], triangles: &mut [[u32; 3]]) -> usize {
    let mut edge: HashMap<(u32, u32), (usize, usize)> = HashMap::with_capacity(3 * triangles.len());
    for (ti, t) in triangles.iter().enumerate() {
        for k in 0..3 {
            edge.insert((t[k], t[(k + 1) % 3]), (ti, k));
        }
    }
    let mut touched = vec![false; triangles.len()];
    let mut flips = 0;
    for t1 in 0..triangles.len() {
        for k in 0..3 {
            if touched[t1] {
                break;
            }
            let [a, b, c] =
                [triangles[t1][k], triangles[t1][(k + 1) % 3], triangles[t1][(k + 2) % 3]];
            let Some(&(t2, k2)) = edge.get(&(b, a)) else { continue };
            if a > b || touched[t2] {
                continue;
            }
            let d = triangles[t2][(k2 + 2) % 3];
            let [pa, pb, pc, pd] = [a, b, c, d].map(|i| vertices[i as usize]);
            // Non-Delaunay when the angles opposite the shared edge sum to more than π.
            if angle_at(pc, pa, pb) + angle_at(pd, pb, pa) <= std::f64::consts::PI + 1e-9 {
                continue;
            }
            // The quad a, d, b, c is counter-clockwise; the new diagonal c–d is valid iff both new
            // triangles are strictly counter-clockwise.
            if orient2d(pa, pd, pc) != Orientation::Left
                || orient2d(pd, pb, pc) != Orientation::Left
            {
                continue;
            }
            triangles[t1] = [a, d, c];
            triangles[t2] = [d, b, c];
            touched[t1] = true;
            touched[t2] = true;
            flips += 1;
        }
    }
    flips
}

/// One Gauss–Seidel umbrella pass over the free vertices; returns the largest move (mm).
pub fn laplacian_pass(
    vertices: &mut [Point],
    triangles: &[[u32; 3]],
    fixed: &[bool],
    adjacency: &VertexTriangles,
) -> f64 {
    let mut largest: f64 = 0.0;
    for v in 0..vertices.len() {
        if fixed[v] {
            continue;
        }
        // The umbrella target: the mean of the neighbours, each counted once per incident
        // triangle it appears in as the *next* corner (each neighbour of an interior vertex is
        // the next corner of exactly one incident triangle).
        let ring = adjacency.of(v);
        if ring.is_empty() {
            continue;
        }
        let mut sum = Point::ZERO.to_vec2();
        for &t in ring {
            let tri = triangles[t as usize];
            let k = tri.iter().position(|&i| i as usize == v).unwrap_or(0);
            sum += vertices[tri[(k + 1) % 3] as usize].to_vec2();
        }
        let target = (sum / ring.len() as f64).to_point();
        let old = vertices[v];
        let mut step = 1.0;
        for _ in 0..4 {
            let candidate = old.lerp(target, step);
            vertices[v] = candidate;
            let valid = ring.iter().all(|&t| {
                let [a, b, c] = triangles[t as usize].map(|i| vertices[i as usize]);
                orient2d(a, b, c) == Orientation::Left
            });
            if valid {
                largest = largest.max((candidate - old).hypot());
                break;
            }
            vertices[v] = old;
            step *= 0.5;
        }
    }
    largest
}

/// The MIPS energy of the map of a counter-clockwise triangle (p, q, r) onto an equilateral one:
/// (σ1/σ2 + σ2/σ1)/2 = (|p−q|² + |q−r|² + |r−p|²) / (4√3·A) ≥ 1, with equality exactly for
/// equilateral triangles; +∞ when the triangle is degenerate or clockwise (a barrier against
/// inversion). Returns the energy and its gradient with respect to p.
fn mips_at(p: Point, q: Point, r: Point) -> (f64, Vec2) {
    let area = 0.5 * (q - p).cross(r - p);
    if area.is_nan() || area <= 0.0 {
        return (f64::INFINITY, Vec2::ZERO);
    }
    let s = (p - q).hypot2() + (q - r).hypot2() + (r - p).hypot2();
    let k = 4.0 * 3f64.sqrt();
    // ∂S/∂p = 2(p−q) + 2(p−r); ∂A/∂p = ½ (q.y − r.y, r.x − q.x).
    let ds = (p - q) * 2.0 + (p - r) * 2.0;
    let da = Vec2::new(0.5 * (q.y - r.y), 0.5 * (r.x - q.x));
    (s / (k * area), (ds * area - da * s) / (k * area * area))
}

/// Energy and gradient at vertex v over its incident triangles.
fn vertex_mips(vertices: &[Point], triangles: &[[u32; 3]], ring: &[u32], v: usize) -> (f64, Vec2) {
    let mut e = 0.0;
    let mut g = Vec2::ZERO;
    for &t in ring {
        let tri = triangles[t as usize];
        let k = tri.iter().position(|&i| i as usize == v).unwrap_or(0);
        let (q, r) = (vertices[tri[(k + 1) % 3] as usize], vertices[tri[(k + 2) % 3] as usize]);
        let (ei, gi) = mips_at(vertices[v], q, r);
        e += ei;
        g += gi;
    }
    (e, g)
}

/// One Gauss–Seidel pass of MIPS descent over the free vertices: each moves downhill on the sum
/// of its triangles' MIPS energies (a normalised gradient step of up to a quarter of its mean
/// edge, halved until the energy drops and every incident triangle is counter-clockwise by the
/// exact predicate). The umbrella operator makes neighbours' *positions* even; this makes the
/// triangles' *shapes* equilateral, which is what the print sees (σ1/σ2). Returns the largest
/// move (mm).
pub fn mips_pass(
    vertices: &mut [Point],
    triangles: &[[u32; 3]],
    fixed: &[bool],
    adjacency: &VertexTriangles,
) -> f64 {
    let mut largest: f64 = 0.0;
    for v in 0..vertices.len() {
        if fixed[v] {
            continue;
        }
        let ring = adjacency.of(v);
        if ring.is_empty() {
            continue;
        }
        let (e0, g) = vertex_mips(vertices, triangles, ring, v);
        let gl = g.hypot();
        if !(e0.is_finite() && gl > 0.0) {
            continue;
        }
        let mut edge = 0.0;
        for &t in ring {
            let tri = triangles[t as usize];
            let k = tri.iter().position(|&i| i as usize == v).unwrap_or(0);
            edge += (vertices[tri[(k + 1) % 3] as usize] - vertices[v]).hypot();
        }
        let edge = edge / ring.len() as f64;
        let old = vertices[v];
        let dir = -g / gl;
        let mut step = 0.25 * edge;
        for _ in 0..10 {
            vertices[v] = old + dir * step;
            let (e1, _) = vertex_mips(vertices, triangles, ring, v);
            let valid = e1 < e0
                && ring.iter().all(|&t| {
                    let [a, b, c] = triangles[t as usize].map(|i| vertices[i as usize]);
                    orient2d(a, b, c) == Orientation::Left
                });
            if valid {
                largest = largest.max(step);
                break;
            }
            vertices[v] = old;
            step *= 0.5;
        }
    }
    largest
}

/// Flip and smooth: `iterations` rounds of flips + umbrella passes, then `shape_iterations`
/// rounds of flips + MIPS passes (each stage stops early when nothing changes).
pub fn smooth(
    vertices: &mut [Point],
    triangles: &mut [[u32; 3]],
    fixed: &[bool],
    iterations: usize,
    shape_iterations: usize,
) {
    for _ in 0..iterations {
        let flips = flip_pass(vertices, triangles);
        let adjacency = VertexTriangles::new(vertices.len(), triangles);
        let moved = laplacian_pass(vertices, triangles, fixed, &adjacency);
        if flips == 0 && moved < 1e-6 {
            break;
        }
    }
    for _ in 0..shape_iterations {
        let flips = flip_pass(vertices, triangles);
        let adjacency = VertexTriangles::new(vertices.len(), triangles);
        let moved = mips_pass(vertices, triangles, fixed, &adjacency);
        if flips == 0 && moved < 1e-6 {
            break;
        }
    }
    // End on a Delaunay connectivity for the final positions.
    while flip_pass(vertices, triangles) > 0 {}
}

#[cfg(test)]
mod tests {
    use super::*;

    fn distortion(xy: [Point; 3]) -> f64 {
        let j = super::super::triangle_tiles::triangle_jacobian(
            xy,
            super::super::triangle_tiles::LATTICE_TRIANGLE,
        )
        .expect("non-degenerate")
        .singular_values();
        j.sigma1 / j.sigma2
    }

    /// A jittered patch of the hexagonal lattice: smoothing keeps every triangle
    /// counter-clockwise, keeps the boundary in place and brings the triangles back to
    /// equilateral (the lattice is the fixed point of the umbrella operator).
    #[test]
    fn smoothing_keeps_validity_and_boundary_and_restores_equilateral() {
        let n = 8;
        let s = 3f64.sqrt() / 2.0;
        let mut vertices = Vec::new();
        let mut fixed = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                let on_boundary = i == 0 || j == 0 || i == n || j == n;
                let jitter =
                    if on_boundary { 0.0 } else { 0.07 * (((i * 7 + j * 13) % 5) as f64 - 2.0) };
                vertices
                    .push(Point::new(i as f64 + 0.5 * j as f64 + jitter, j as f64 * s - jitter));
                fixed.push(on_boundary);
            }
        }
        let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
        let mut triangles = Vec::new();
        for j in 0..n {
            for i in 0..n {
                triangles.push([id(i, j), id(i + 1, j), id(i, j + 1)]);
                triangles.push([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let worst = |v: &[Point], t: &[[u32; 3]]| {
            t.iter().map(|t| distortion(t.map(|i| v[i as usize]))).fold(0.0, f64::max)
        };
        let before_worst = worst(&vertices, &triangles);
        let before: Vec<Point> = vertices.clone();
        assert!(triangles.iter().all(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            orient2d(a, b, c) == Orientation::Left
        }));
        smooth(&mut vertices, &mut triangles, &fixed, 50, 0);
        for t in &triangles {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            assert_eq!(orient2d(a, b, c), Orientation::Left);
        }
        for (v, f) in fixed.iter().enumerate() {
            if *f {
                assert_eq!(vertices[v], before[v]);
            }
        }
        let after_worst = worst(&vertices, &triangles);

        assert!(before_worst > 1.3, "before {before_worst}");
        assert!(after_worst < 1.01, "after {after_worst}");
    }
}
