//! Triangulations the methods need besides a piece's quality mesh, so that spade is reached only
//! through this crate: a polygon with given interior points refined to an angle limit (the fine
//! patches of curved boundaries, thesis 4.2.2), and the plain Delaunay triangulation of a point
//! set (splitting a triangle along samples of its sides).
//!
//! Both insert points one by one in the given order (spade's incremental insertion with its
//! last-used-vertex hint), so the output depends only on the input. [`refine_polygon`] keeps every
//! polygon edge (spade's `keep_constraint_edges`) and drops the faces outside it, so the polygon's
//! vertices stay vertices `0..n` of the result, unmoved.

use crate::error::MeshError;
use spade::{
    AngleLimit, ConstrainedDelaunayTriangulation, DelaunayTriangulation, Point2,
    RefinementParameters, Triangulation,
};
use std::collections::HashSet;
use unseam_geom::Point;
use unseam_geom::{Orientation, orient2d};

/// A refined polygon: the polygon's points first, then the interior points, then Steiner points.
#[derive(Debug, Clone, PartialEq)]
pub struct RefinedPolygon {
    /// Vertex positions (every vertex of the triangulation, used or not).
    pub vertices: Vec<Point>,
    /// Counter-clockwise triangles inside the polygon, sorted.
    pub triangles: Vec<[u32; 3]>,
}

/// Triangulate the simple polygon `boundary` with the points `interior` inside it, then refine
/// (Ruppert/Chew) towards `min_angle_deg` with at most `max_steiner` added points, keeping the
/// polygon's edges. Triangles that are not strictly counter-clockwise (exact test) are dropped.
///
/// Errors: [`MeshError::PolygonNotSimple`] when two polygon points coincide or an edge cannot be
/// added (it crosses another), [`MeshError::Triangulation`] when spade rejects a point.
pub fn refine_polygon(
    boundary: &[Point],
    interior: &[Point],
    min_angle_deg: f64,
    max_steiner: usize,
) -> Result<RefinedPolygon, MeshError> {
    let n = boundary.len();
    let fail = |what: &str, e: spade::InsertionError| MeshError::Triangulation {
        piece: "polygon".into(),
        reason: format!("cannot insert {what}: {e:?}"),
    };
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::new();
    let mut handles = Vec::with_capacity(n);
    for p in boundary {
        handles.push(cdt.insert(Point2::new(p.x, p.y)).map_err(|e| fail("a polygon point", e))?);
    }
    // Distinct points get one new handle per insertion, in order.
    if let Some(i) = handles.iter().enumerate().position(|(i, h)| h.index() != i) {
        return Err(MeshError::PolygonNotSimple(format!("polygon point {i} is repeated")));
    }
    for g in interior {
        cdt.insert(Point2::new(g.x, g.y)).map_err(|e| fail("an interior point", e))?;
    }
    for i in 0..n {
        let (a, b) = (handles[i], handles[(i + 1) % n]);
        if !cdt.can_add_constraint(a, b) {
            return Err(MeshError::PolygonNotSimple(format!("edge {i} crosses another edge")));
        }
        cdt.add_constraint(a, b);
    }
    let params = RefinementParameters::<f64>::new()
        .exclude_outer_faces(true)
        .keep_constraint_edges()
        .with_angle_limit(AngleLimit::from_deg(min_angle_deg))
        .with_max_additional_vertices(max_steiner);
    let result = cdt.refine(params);
    let excluded: HashSet<_> = result.excluded_faces.iter().copied().collect();
    let vertices: Vec<Point> =
        cdt.vertices().map(|v| Point::new(v.position().x, v.position().y)).collect();
    let mut triangles: Vec<[u32; 3]> = cdt
        .inner_faces()
        .filter(|f| !excluded.contains(&f.fix()))
        .map(|f| f.vertices().map(|v| v.fix().index() as u32))
        .filter(|t| {
            orient2d(vertices[t[0] as usize], vertices[t[1] as usize], vertices[t[2] as usize])
                == Orientation::Left
        })
        .collect();
    // Canonical order (spade's face order is deterministic, but make the output independent of it).
    triangles.sort_unstable();
    Ok(RefinedPolygon { vertices, triangles })
}

/// The Delaunay triangulation of `points`, as triangles of indices into `points` in spade's face
/// order (counter-clockwise; a repeated point stands for its last occurrence).
pub fn delaunay_triangles(points: &[Point]) -> Result<Vec<[usize; 3]>, MeshError> {
    let mut dt = DelaunayTriangulation::<Point2<f64>>::new();
    let mut local = Vec::with_capacity(points.len());
    for p in points {
        let h = dt.insert(Point2::new(p.x, p.y)).map_err(|e| MeshError::Triangulation {
            piece: "point set".into(),
            reason: format!("cannot insert a point: {e:?}"),
        })?;
        local.push(h.index());
    }
    let mut back = vec![usize::MAX; dt.num_vertices()];
    for (k, &h) in local.iter().enumerate() {
        back[h] = k;
    }
    Ok(dt
        .inner_faces()
        .map(|f| f.vertices().map(|v| back[v.fix().index()]))
        .filter(|t| t.iter().all(|&k| k < points.len()))
        .collect())
}
