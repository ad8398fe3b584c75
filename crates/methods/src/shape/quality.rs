//! The two failure modes of thesis ch. 7, measured with exact predicates: triangles whose pattern
//! image is folded (clockwise or degenerate while the garment triangle is counter-clockwise), and
//! piece corners whose turn changes sign between the garment and pattern space (a convex corner
//! turned concave, or the reverse) — the seed of most folds near corners.

use unseam_geom::Point;
use unseam_geom::{Orientation, orient2d};
use unseam_mesh::PieceMesh;

/// Triangles of a piece whose pattern image is not counter-clockwise.
pub fn folded_triangles(mesh: &PieceMesh, uv: &[Point]) -> Vec<usize> {
    mesh.triangles
        .iter()
        .enumerate()
        .filter(|(_, t)| {
            orient2d(uv[t[0] as usize], uv[t[1] as usize], uv[t[2] as usize]) != Orientation::Left
        })
        .map(|(i, _)| i)
        .collect()
}

/// Corners (boundary vertices with s = 0) whose boundary turn is strictly convex in the garment
/// and strictly concave in pattern space, or the reverse. Returns the boundary indices.
pub fn corner_violations(mesh: &PieceMesh, uv: &[Point]) -> Vec<usize> {
    let n = mesh.boundary.len();
    let mut out = Vec::new();
    for (i, bv) in mesh.boundary.iter().enumerate() {
        if bv.s != 0.0 || n < 3 {
            continue;
        }
        let (p, q) = ((i + n - 1) % n, (i + 1) % n);
        let xy = orient2d(mesh.vertices[p], mesh.vertices[i], mesh.vertices[q]);
        let pt = orient2d(uv[p], uv[i], uv[q]);
        let flipped = matches!(
            (xy, pt),
            (Orientation::Left, Orientation::Right) | (Orientation::Right, Orientation::Left)
        );
        if flipped {
            out.push(i);
        }
    }
    out
}
