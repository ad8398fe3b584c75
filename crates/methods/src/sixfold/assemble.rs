//! One piece through the method, after meshing: improve the coarse mesh, assign lattice
//! triangles, replace curved-boundary triangles by fine harmonic patches and split their
//! neighbours along shared sampled sides (so the output has no T-junctions), and measure.
//!
//! Output vertex order: the coarse vertices (boundary loop first, as meshed), then samples on
//! shared straight sides, then each patch's curve samples and interior vertices, in triangle
//! order — deterministic for a given mesh.

use super::boundary_edges::{BoundaryEdge, curve_samples, tangent_at};
use super::curved_boundary::{PatchError, SideSamples, harmonic_patch};
use super::error::SixfoldError;
use super::options::SixfoldOptions;
use super::seam_grading::{Alignment, seam_alignment, stagger_second_row};
use super::short_edges::split_short_boundary_edges;
use super::smoothing::smooth;
use super::triangle_tiles::{
    LATTICE_TRIANGLE, barycentric, interpolate, lattice_corners, triangle_jacobian,
};
use std::collections::HashMap;
use unseam_garment::{Garment, SegmentRef};
use unseam_geom::{Orientation, Point, Vec2, orient2d};
use unseam_mesh::{PieceMesh, delaunay_triangles};
use unseam_param::PieceParam;

/// Most samples on a straight side of a patch; the refinement grades from the fine curve samples.
const MAX_STRAIGHT_SAMPLES: usize = 6;

/// What one piece produced.
pub struct PieceOutcome {
    /// The piece's parameterization.
    pub param: PieceParam,
    /// Coarse triangles (tiles).
    pub coarse_triangles: usize,
    /// Coarse triangles replaced by fine patches.
    pub refined: usize,
    /// Area of the coarse mesh (mm²), for weighting.
    pub area_mm2: f64,
    /// Mean coarse edge length (mm).
    pub mean_edge_mm: f64,
    /// (σ1/σ2, area) per coarse triangle as meshed, after smoothing, after grading.
    pub distortion_meshed: Vec<(f64, f64)>,
    /// See `distortion_meshed`.
    pub distortion_smoothed: Vec<(f64, f64)>,
    /// See `distortion_meshed`.
    pub distortion_final: Vec<(f64, f64)>,
    /// Seam alignment before grading.
    pub alignment_before: Alignment,
    /// Seam alignment after grading.
    pub alignment_after: Alignment,
}

/// (σ1/σ2 of the map onto an equilateral triangle, area) per triangle.
fn distortions(vertices: &[Point], triangles: &[[u32; 3]]) -> Vec<(f64, f64)> {
    triangles
        .iter()
        .map(|t| {
            let xy = t.map(|i| vertices[i as usize]);
            let area = 0.5 * (xy[1] - xy[0]).cross(xy[2] - xy[0]);
            let k = triangle_jacobian(xy, LATTICE_TRIANGLE).map(|j| j.singular_values()).map_or(
                f64::INFINITY,
                |s| {
                    if s.sigma2 > 0.0 { s.sigma1 / s.sigma2 } else { f64::INFINITY }
                },
            );
            (k, area)
        })
        .collect()
}

/// Weighted q-quantile of (value, weight) pairs (sorts in place); 0 when empty.
pub fn weighted_percentile(values: &mut [(f64, f64)], q: f64) -> f64 {
    values.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = values.iter().map(|v| v.1).sum();
    let mut acc = 0.0;
    for &(v, w) in values.iter() {
        acc += w;
        if acc >= q * total {
            return v;
        }
    }
    values.last().map_or(0.0, |v| v.0)
}

fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

/// The coarse mesh after smoothing and seam grading, with its distortion at each step.
struct Coarse {
    vertices: Vec<Point>,
    triangles: Vec<[u32; 3]>,
    distortion_meshed: Vec<(f64, f64)>,
    distortion_smoothed: Vec<(f64, f64)>,
    distortion_final: Vec<(f64, f64)>,
    alignment_before: Alignment,
    alignment_after: Alignment,
}

/// Stage 1: split short boundary edges, smooth, and stagger the second row along seams.
fn improve_coarse(garment: &Garment, pi: usize, pm: &PieceMesh, opts: &SixfoldOptions) -> Coarse {
    let mut vertices = pm.vertices.clone();
    let mut triangles = pm.triangles.clone();
    let mut fixed = vec![false; vertices.len()];
    for bv in &pm.boundary {
        fixed[bv.vertex as usize] = true;
    }
    let distortion_meshed = distortions(&vertices, &triangles);
    split_short_boundary_edges(&mut vertices, &mut triangles, &mut fixed);
    let n = vertices.len();
    smooth(&mut vertices, &mut triangles, &fixed, opts.smoothing_iterations, opts.shape_iterations);
    let distortion_smoothed = distortions(&vertices, &triangles);

    // Seam tangents and loop positions of the boundary vertices.
    let mut tangent: Vec<Option<Vec2>> = vec![None; n];
    let mut loop_index = vec![None; n];
    for (k, bv) in pm.boundary.iter().enumerate() {
        let r = SegmentRef { piece: pi, segment: bv.segment };
        loop_index[bv.vertex as usize] = Some(k);
        if garment.seam_of(r).is_some() {
            tangent[bv.vertex as usize] = Some(tangent_at(garment, r, bv.s));
        }
    }
    let alignment_before = seam_alignment(&vertices, &triangles, &tangent);
    stagger_second_row(&mut vertices, &triangles, &fixed, &tangent, &loop_index, opts.seam_stagger);
    let alignment_after = seam_alignment(&vertices, &triangles, &tangent);
    let distortion_final = distortions(&vertices, &triangles);
    Coarse {
        vertices,
        triangles,
        distortion_meshed,
        distortion_smoothed,
        distortion_final,
        alignment_before,
        alignment_after,
    }
}

/// Which coarse triangles become fine patches, and how finely their straight sides are sampled.
struct RefinePlan {
    /// Curved boundary edge (index into the edges) of each directed coarse edge on a curve.
    curved: HashMap<(u32, u32), usize>,
    /// Sample spacing wanted on each undirected straight side next to a patch.
    spacing: HashMap<(u32, u32), f64>,
    /// Whether each coarse triangle is replaced by a patch.
    refined: Vec<bool>,
}

impl RefinePlan {
    /// The curved boundary edge on side k (corner k to k + 1) of a triangle.
    fn curved_side(&self, t: &[u32; 3], k: usize) -> Option<usize> {
        self.curved.get(&(t[k], t[(k + 1) % 3])).copied()
    }
}

/// Stage 2: a triangle with a side on a finely sampled curve is refined; its straight sides get
/// that curve's sample spacing (the finest over the triangles sharing them).
fn plan_refinement(
    vertices: &[Point],
    triangles: &[[u32; 3]],
    edges: &[BoundaryEdge],
) -> RefinePlan {
    let curved: HashMap<(u32, u32), usize> = edges
        .iter()
        .enumerate()
        .filter(|(_, e)| e.fine > 1)
        .map(|(k, e)| ((e.a, e.b), k))
        .collect();
    let mut plan =
        RefinePlan { curved, spacing: HashMap::new(), refined: vec![false; triangles.len()] };
    for (ti, t) in triangles.iter().enumerate() {
        let h = (0..3)
            .filter_map(|k| plan.curved_side(t, k))
            .map(|e| {
                let e = &edges[e];
                (vertices[e.b as usize] - vertices[e.a as usize]).hypot() / e.fine as f64
            })
            .fold(f64::INFINITY, f64::min);
        if h.is_finite() {
            plan.refined[ti] = true;
            for k in 0..3 {
                if plan.curved_side(t, k).is_none() {
                    let e = plan.spacing.entry(key(t[k], t[(k + 1) % 3])).or_insert(h);
                    *e = e.min(h);
                }
            }
        }
    }
    plan
}

/// Samples of each sampled straight side, from its lower to its higher vertex index.
struct SideIds(HashMap<(u32, u32), Vec<u32>>);

impl SideIds {
    /// The sampled ids of side (a → b), in order from a.
    fn along(&self, a: u32, b: u32) -> Vec<u32> {
        let Some(ids) = self.0.get(&key(a, b)) else { return Vec::new() };
        if a < b { ids.clone() } else { ids.iter().rev().copied().collect() }
    }
}

/// Stage 3: put the samples of every straight side next to a patch into `out_vertices` (in
/// triangle order), shared by the two triangles on that side.
fn sample_straight_sides(
    vertices: &[Point],
    triangles: &[[u32; 3]],
    plan: &RefinePlan,
    out_vertices: &mut Vec<Point>,
) -> SideIds {
    let mut side_ids: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
    for t in triangles {
        for k in 0..3 {
            let kk = key(t[k], t[(k + 1) % 3]);
            let Some(&h) = plan.spacing.get(&kk) else { continue };
            if side_ids.contains_key(&kk) {
                continue;
            }
            let (p, q) = (vertices[kk.0 as usize], vertices[kk.1 as usize]);
            let count =
                ((p - q).hypot() / h).ceil().clamp(1.0, MAX_STRAIGHT_SAMPLES as f64) as usize;
            let ids = (1..count)
                .map(|j| {
                    out_vertices.push(p.lerp(q, j as f64 / count as f64));
                    (out_vertices.len() - 1) as u32
                })
                .collect();
            side_ids.insert(kk, ids);
        }
    }
    SideIds(side_ids)
}

/// The output mesh being built: vertices, triangles and their pattern points.
struct FineMesh {
    vertices: Vec<Point>,
    triangles: Vec<[u32; 3]>,
    uv: Vec<[Point; 3]>,
}

/// What one piece's patches need to know about it.
struct PieceContext<'a> {
    garment: &'a Garment,
    pi: usize,
    pm: &'a PieceMesh,
    edges: &'a [BoundaryEdge],
    plan: &'a RefinePlan,
    sides: &'a SideIds,
}

/// Stage 4a: replace coarse triangle `t` by a fine harmonic patch reaching the true curve.
fn emit_patch(
    cx: &PieceContext<'_>,
    t: &[u32; 3],
    corners: [Point; 3],
    uv: [Point; 3],
    out: &mut FineMesh,
) -> Result<(), SixfoldError> {
    let mut sides: [SideSamples; 3] = Default::default();
    let mut loop_ids: Vec<Option<u32>> = Vec::new();
    for k in 0..3 {
        loop_ids.push(Some(t[k]));
        if let Some(e) = cx.plan.curved_side(t, k) {
            sides[k] = curve_samples(cx.garment, cx.pi, &cx.edges[e]);
            loop_ids.extend(sides[k].points.iter().map(|_| None));
        } else {
            let ids = cx.sides.along(t[k], t[(k + 1) % 3]);
            let m = ids.len() + 1;
            sides[k] = SideSamples {
                points: ids.iter().map(|&i| out.vertices[i as usize]).collect(),
                t: (1..m).map(|j| j as f64 / m as f64).collect(),
            };
            loop_ids.extend(ids.into_iter().map(Some));
        }
    }
    let patch = harmonic_patch(corners, uv, &sides).map_err(|err| patch_error(cx, t, err))?;
    let global: Vec<u32> = (0..patch.vertices.len())
        .map(|i| match loop_ids.get(i).copied().flatten() {
            Some(id) => id,
            None => {
                out.vertices.push(patch.vertices[i]);
                (out.vertices.len() - 1) as u32
            }
        })
        .collect();
    for ft in &patch.triangles {
        out.triangles.push(ft.map(|i| global[i as usize]));
        out.uv.push(ft.map(|i| patch.uv[i as usize]));
    }
    Ok(())
}

/// The method's error for a patch that failed, naming the curved segment.
fn patch_error(cx: &PieceContext<'_>, t: &[u32; 3], err: PatchError) -> SixfoldError {
    let piece = &cx.garment.pieces[cx.pi];
    let e = (0..3).find_map(|k| cx.plan.curved_side(t, k)).map_or(0, |e| cx.edges[e].segment);
    let segment = piece.boundary[e].id.clone();
    match err {
        PatchError::NotSimple => SixfoldError::CurveLeavesTriangle {
            piece: piece.name.clone(),
            segment,
            samples: cx.pm.boundary.iter().filter(|bv| bv.segment == e).count(),
        },
        PatchError::Solve(reason) => {
            SixfoldError::Patch { piece: piece.name.clone(), segment, reason }
        }
        PatchError::Flipped => SixfoldError::Patch {
            piece: piece.name.clone(),
            segment,
            reason: "a fine triangle is inverted in pattern space".into(),
        },
    }
}

/// Stage 4b: split a neighbour of patches along its sampled sides, same affine map.
fn emit_split(
    sides: &SideIds,
    t: &[u32; 3],
    corners: [Point; 3],
    uv: [Point; 3],
    out: &mut FineMesh,
) {
    let mut ids = Vec::new();
    let mut side_of = Vec::new();
    for k in 0..3 {
        ids.push(t[k]);
        side_of.push([(k + 2) % 3, k]);
        let samples = sides.along(t[k], t[(k + 1) % 3]);
        side_of.extend(samples.iter().map(|_| [k, k]));
        ids.extend(samples);
    }
    for sub in split_sampled_triangle(&out.vertices, &ids, &side_of) {
        let xy = sub.map(|i| out.vertices[i as usize]);
        out.triangles.push(sub);
        out.uv.push(xy.map(|p| barycentric(corners, p).map_or(uv[0], |b| interpolate(uv, b))));
    }
}

/// Mean edge length of a mesh (every triangle side counted once per triangle).
fn mean_edge(vertices: &[Point], triangles: &[[u32; 3]]) -> f64 {
    let (mut len_sum, mut len_n) = (0.0, 0usize);
    for t in triangles {
        for k in 0..3 {
            len_sum += (vertices[t[k] as usize] - vertices[t[(k + 1) % 3] as usize]).hypot();
            len_n += 1;
        }
    }
    len_sum / len_n.max(1) as f64
}

/// Run everything after meshing on piece `pi`: improve the coarse mesh (stage 1), plan which
/// triangles reach a curve (2), sample the straight sides next to them (3), then emit every
/// triangle — a fine patch, a split neighbour or the lattice triangle itself (4).
pub fn piece(
    garment: &Garment,
    pi: usize,
    pm: &PieceMesh,
    edges: &[BoundaryEdge],
    opts: &SixfoldOptions,
) -> Result<PieceOutcome, SixfoldError> {
    let coarse = improve_coarse(garment, pi, pm, opts);
    let (vertices, triangles) = (&coarse.vertices, &coarse.triangles);
    let coarse_uv: Vec<[Point; 3]> =
        triangles.iter().map(|t| lattice_corners(t.map(|i| vertices[i as usize]))).collect();
    let plan = plan_refinement(vertices, triangles, edges);
    let mut out = FineMesh {
        vertices: vertices.clone(),
        triangles: Vec::with_capacity(triangles.len()),
        uv: Vec::with_capacity(triangles.len()),
    };
    let sides = sample_straight_sides(vertices, triangles, &plan, &mut out.vertices);
    let cx = PieceContext { garment, pi, pm, edges, plan: &plan, sides: &sides };
    let mut refined_count = 0;
    for (ti, t) in triangles.iter().enumerate() {
        let corners = t.map(|i| vertices[i as usize]);
        let uv = coarse_uv[ti];
        if plan.refined[ti] {
            refined_count += 1;
            emit_patch(&cx, t, corners, uv, &mut out)?;
        } else if (0..3).any(|k| plan.spacing.contains_key(&key(t[k], t[(k + 1) % 3]))) {
            emit_split(&sides, t, corners, uv, &mut out);
        } else {
            out.triangles.push(*t);
            out.uv.push(uv);
        }
    }
    Ok(PieceOutcome {
        param: PieceParam::new(
            garment.pieces[pi].name.clone(),
            out.vertices,
            out.triangles,
            out.uv,
        )?,
        coarse_triangles: triangles.len(),
        refined: refined_count,
        area_mm2: coarse.distortion_final.iter().map(|d| d.1).sum(),
        mean_edge_mm: mean_edge(vertices, triangles),
        distortion_meshed: coarse.distortion_meshed,
        distortion_smoothed: coarse.distortion_smoothed,
        distortion_final: coarse.distortion_final,
        alignment_before: coarse.alignment_before,
        alignment_after: coarse.alignment_after,
    })
}

/// Triangulate a triangle whose sides carry extra samples (loop `ids`, `side_of[i]` the one or
/// two sides loop vertex i lies on). Delaunay of the points; a face with all three corners on one
/// side is a rounding sliver of zero area (the samples are collinear up to rounding) and is left
/// out. Counter-clockwise output in the loop's indices.
fn split_sampled_triangle(
    vertices: &[Point],
    ids: &[u32],
    side_of: &[[usize; 2]],
) -> Vec<[u32; 3]> {
    let points: Vec<Point> = ids.iter().map(|&i| vertices[i as usize]).collect();
    let Ok(faces) = delaunay_triangles(&points) else { return Vec::new() };
    let mut out: Vec<[u32; 3]> = faces
        .into_iter()
        .filter(|t| {
            let on = |s: usize| t.iter().all(|&k| side_of[k].contains(&s));
            !(on(0) || on(1) || on(2))
        })
        .map(|t| t.map(|k| ids[k]))
        .filter(|t| {
            let [a, b, c] = t.map(|i| vertices[i as usize]);
            orient2d(a, b, c) == Orientation::Left
        })
        .collect();
    out.sort_unstable();
    out
}
