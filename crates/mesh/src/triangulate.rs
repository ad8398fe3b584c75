//! Quality triangulation of one closed boundary loop (issue 2 item 7; thesis 4.2, where CGAL's
//! conforming Delaunay mesher plays this part).
//!
//! spade's constrained Delaunay triangulation is bulk-loaded with the loop's samples and its edges
//! as constraints, then refined (Ruppert/Chew) with an angle limit, an area limit and
//! `keep_constraint_edges`, so no boundary vertex is moved or added: the seam correspondence made
//! by the sampler stays exact. Faces outside the loop (spade's `exclude_outer_faces`, a flood fill
//! across constraint edges) are dropped, and so are the Steiner points only they used.
//!
//! Limits: with constraint edges kept, a triangle whose circumcentre would encroach a boundary edge
//! cannot be improved, so angles next to input corners sharper than the limit stay as they are
//! (they are reported by [`crate::quality`]). Spade can panic on a precision failure deep in its
//! refinement; that is caught here and returned as an error rather than brought down on the user.

use crate::lattice::{boundary_row, lattice_points};
use crate::options::{Interior, MeshOptions};
use spade::handles::FixedFaceHandle;
use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, Point2, RefinementParameters, Triangulation,
};
use unseam_geom::Point;

/// A triangulated loop: the loop's points first, in their order, then Steiner points.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LoopMesh {
    /// Vertex positions; `vertices[..loop_len]` are the input loop.
    pub vertices: Vec<Point>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
}

/// Why a loop could not be triangulated.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum LoopError {
    /// Loop edges (as `[i, i + 1]` index pairs into the loop) that cross or touch other loop edges.
    Crossing(Vec<usize>),
    /// Two loop points coincide; the index of the first one found.
    Coincident(usize),
    /// spade reported an error or panicked.
    Spade(String),
}

/// Triangulate the closed loop `points` (either orientation, no repeated closing point).
pub(crate) fn triangulate_loop(
    points: &[Point],
    opts: &MeshOptions,
) -> Result<LoopMesh, LoopError> {
    let n = points.len();
    if n < 3 {
        return Err(LoopError::Spade(format!("a loop needs at least 3 points, got {n}")));
    }
    let mut vertices: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p.x, p.y)).collect();
    if let Interior::Lattice { clearance, boundary_row: row } = opts.interior {
        if row {
            vertices.extend(
                boundary_row(points, opts.spacing_mm).iter().map(|p| Point2::new(p.x, p.y)),
            );
        }
        // After the loop, so the loop keeps indices 0..n; clear of the boundary, so no lattice
        // point coincides with or lies on a loop edge.
        let lattice = lattice_points(points, opts.spacing_mm, clearance * opts.spacing_mm);
        vertices.extend(lattice.iter().map(|p| Point2::new(p.x, p.y)));
    }
    let total = vertices.len();
    let edges: Vec<[usize; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
    let max_area = opts.max_area();
    // Budget of Steiner points: about two vertices per area-limit triangle of the loop's area
    // (accepted triangles are at least a quarter of the limit) plus room near the boundary.
    let area = unseam_geom::polygon_signed_area(points).abs();
    let budget = (8.0 * area / max_area).min(1e9) as usize + 20 * n + 1000;

    let outcome = std::panic::catch_unwind(move || {
        let mut conflicts = Vec::new();
        let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::try_bulk_load_cdt(
            vertices,
            edges,
            |e| conflicts.push(e),
        )
        .map_err(|e| LoopError::Spade(format!("{e:?}")))?;
        if cdt.num_vertices() != total {
            let first = first_coincident(points);
            return Err(LoopError::Coincident(first));
        }
        let mut crossing: Vec<usize> = conflicts.iter().map(|e| e[0].min(e[1])).collect();
        if crossing.is_empty() {
            // A loop point lying exactly on another loop edge splits that constraint silently.
            let handles: Vec<_> = cdt.fixed_vertices().collect();
            crossing = (0..n)
                .filter(|&i| !cdt.exists_constraint(handles[i], handles[(i + 1) % n]))
                .collect();
        }
        if !crossing.is_empty() {
            crossing.sort_unstable();
            return Err(LoopError::Crossing(crossing));
        }
        let params = RefinementParameters::<f64>::new()
            .with_angle_limit(AngleLimit::from_deg(opts.min_angle_deg))
            .with_max_allowed_area(max_area)
            .keep_constraint_edges()
            .exclude_outer_faces(true)
            .with_max_additional_vertices(budget);
        let result = cdt.refine(params);
        if !result.refinement_complete {
            return Err(LoopError::Spade(format!(
                "refinement ran out of its budget of {budget} Steiner points; use a larger spacing"
            )));
        }
        Ok(collect_inner(&cdt, &result.excluded_faces, n))
    });
    match outcome {
        Ok(r) => r,
        Err(panic) => {
            let msg = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "internal error".into());
            Err(LoopError::Spade(msg))
        }
    }
}

/// The faces inside the loop, with vertices renumbered: loop points keep their indices, used
/// Steiner points follow in spade's (deterministic, insertion) order.
fn collect_inner(
    cdt: &ConstrainedDelaunayTriangulation<Point2<f64>>,
    excluded: &[FixedFaceHandle<spade::handles::InnerTag>],
    loop_len: usize,
) -> LoopMesh {
    let mut is_excluded = vec![false; cdt.num_all_faces()];
    for f in excluded {
        is_excluded[f.index()] = true;
    }
    let mut faces = Vec::with_capacity(cdt.num_inner_faces());
    let mut used = vec![false; cdt.num_vertices()];
    for face in cdt.inner_faces() {
        if is_excluded[face.fix().index()] {
            continue;
        }
        let v = face.vertices().map(|v| v.fix().index());
        for &i in &v {
            used[i] = true;
        }
        faces.push(v);
    }
    let mut new_index = vec![u32::MAX; cdt.num_vertices()];
    let mut vertices = Vec::with_capacity(cdt.num_vertices());
    for (i, v) in cdt.vertices().enumerate() {
        if i < loop_len || used[i] {
            new_index[i] = vertices.len() as u32;
            let p = v.position();
            vertices.push(Point::new(p.x, p.y));
        }
    }
    let triangles = faces.iter().map(|f| f.map(|i| new_index[i])).collect();
    LoopMesh { vertices, triangles }
}

/// The first loop point that equals a later one (the caller knows a duplicate exists).
fn first_coincident(points: &[Point]) -> usize {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| {
        points[a]
            .x
            .total_cmp(&points[b].x)
            .then(points[a].y.total_cmp(&points[b].y))
            .then(a.cmp(&b))
    });
    order
        .windows(2)
        .filter(|w| points[w[0]] == points[w[1]])
        .map(|w| w[0].min(w[1]))
        .min()
        .unwrap_or(0)
}

/// Triangulate a polygon (e.g. a region bounded by straight sides and a finely sampled true curve,
/// thesis 4.2.2) with the options' angle and area limits. Every boundary point is kept, unmoved, as
/// vertex `i` of the result; triangles are counter-clockwise; the polygon must be simple.
pub fn triangulate_polygon(
    boundary: &[Point],
    opts: &MeshOptions,
) -> Result<(Vec<Point>, Vec<[u32; 3]>), crate::MeshError> {
    opts.validate()?;
    let piece = "polygon".to_string();
    match triangulate_loop(boundary, opts) {
        Ok(m) => Ok((m.vertices, m.triangles)),
        Err(LoopError::Crossing(edges)) => Err(crate::MeshError::Triangulation {
            piece,
            reason: format!("the polygon is not simple: edge {} crosses another edge", edges[0]),
        }),
        Err(LoopError::Coincident(i)) => Err(crate::MeshError::Triangulation {
            piece,
            reason: format!("polygon point {i} is repeated"),
        }),
        Err(LoopError::Spade(reason)) => Err(crate::MeshError::Triangulation { piece, reason }),
    }
}
