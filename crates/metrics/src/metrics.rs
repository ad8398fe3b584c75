//! [`Metrics`]: every quality measure of a parameterization, computed by [`evaluate`] from the
//! garment, the parameterization and the group only — never from a method's internals or the
//! mesher's records, so a method cannot grade itself.
//!
//! Per seam: C0 max/mean (mm), C1 mean/max (relative), boundary fidelity along the seam, and C0
//! on the exact seam curves (`curve_seam.rs`).
//! Per piece: area-weighted scale and conformal distributions, flipped and degenerate
//! triangles, coverage (mesh area / exact piece area) and boundary fidelity (mm).
//! Overall: the same, pooled. The print's direction, size, mirror pairs and singularities are
//! [`PrintMetrics`] (`print.rs`). `docs/parameterization.md` and `docs/output.md` define each
//! number.

use crate::boundary::MeshBoundary;
use crate::curve_seam::{CurveSide, curve_continuity};
use crate::distortion::{count_flips, triangle_distortion};
use crate::fidelity::boundary_fidelity;
use crate::locate::TriangleLocator;
use crate::print::{PrintMetrics, print_metrics};
use crate::seam::{SeamSample, SeamSide, measure_seam};
use crate::stats::Distribution;
use serde::{Deserialize, Serialize};
use unseam_garment::{Garment, Piece};
use unseam_param::{MethodName, Parameterization, PieceParam};
use unseam_wallpaper::Group;

/// Continuity of the print across one seam.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeamMetrics {
    /// `piece.segment~piece.segment` (side a first).
    pub name: String,
    /// Largest position mismatch modulo the group, mm.
    pub c0_max_mm: f64,
    /// Mean position mismatch over the samples, mm.
    pub c0_mean_mm: f64,
    /// Normalised arclength on side a where the largest mismatch occurs.
    pub c0_max_at_s: f64,
    /// Mean relative Jacobian jump.
    pub c1_mean: f64,
    /// Largest relative Jacobian jump.
    pub c1_max: f64,
    /// Number of samples (≥ 201 evenly spaced plus the mesh vertices on the seam).
    pub samples: usize,
    /// Largest distance from the seam's exact curves to the mesh boundaries, mm.
    pub boundary_max_mm: f64,
    /// Fraction of the samples at which the print folds back across the seam (reflected, though
    /// C0 may be 0: see `seam.rs`). A seam with more than [`FOLDED_SEAM_FRACTION`] is folded.
    #[serde(default)]
    pub folded_fraction: f64,
    /// Largest C0 at points of the exact seam curves, each mapped through the affine map of the
    /// triangle containing it (or of the nearest boundary triangle, extrapolated), mm.
    #[serde(default)]
    pub curve_c0_max_mm: f64,
    /// 95th percentile of that C0 over the samples, mm.
    #[serde(default)]
    pub curve_c0_p95_mm: f64,
    /// Normalised arclength on side a where the largest curve C0 occurs.
    #[serde(default)]
    pub curve_c0_max_at_s: f64,
    /// Curve samples that could not be mapped (more than 2 mm outside the mesh).
    #[serde(default)]
    pub curve_unmeasured: usize,
}

/// A seam whose print folds back at more than this fraction of its samples counts as folded
/// (isolated samples on a rotation centre or a mirror may be ambiguous).
pub const FOLDED_SEAM_FRACTION: f64 = 0.25;

impl SeamMetrics {
    /// True when the print folds back across this seam (reflected at the seam line).
    pub fn folded(&self) -> bool {
        self.folded_fraction > FOLDED_SEAM_FRACTION
    }
}

/// Distortion, flips, coverage and fidelity of one piece.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PieceMetrics {
    /// Piece name.
    pub name: String,
    /// Triangle count.
    pub triangles: usize,
    /// Area-weighted √(σ1σ2) of J·tile_mm (1 = the tile at nominal size).
    pub scale: Option<Distribution>,
    /// Area-weighted σ1/σ2 (1 = no stretch).
    pub conformal: Option<Distribution>,
    /// Triangles whose orientation disagrees with the piece's majority.
    pub flipped: usize,
    /// Triangles whose pattern points are collinear.
    pub degenerate: usize,
    /// Their area, mm² (where the print is smeared along a line).
    #[serde(default)]
    pub degenerate_area_mm2: f64,
    /// Majority orientation: 1 preserved, −1 mirrored.
    pub orientation: i8,
    /// Mesh area, mm².
    pub mesh_area_mm2: f64,
    /// Exact area enclosed by the piece's curves, mm².
    pub piece_area_mm2: f64,
    /// mesh_area / piece_area.
    pub coverage: f64,
    /// Largest distance from the exact curves to the mesh boundary, mm.
    pub curve_to_mesh_mm: f64,
    /// Largest distance from the mesh boundary (vertices, edge midpoints) to the curves, mm.
    pub mesh_to_curve_mm: f64,
    /// Interior edges where the two triangles carry different pattern points (patch or tile
    /// boundaries inside the piece).
    #[serde(default)]
    pub cut_edges: usize,
    /// Largest mismatch of the print across those edges, modulo the group, mm (`cuts.rs`).
    #[serde(default)]
    pub cut_c0_max_mm: f64,
}

/// The pooled figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OverallMetrics {
    /// Largest C0 over all seams, mm.
    pub c0_max_mm: f64,
    /// Mean C0 over all seam samples, mm.
    pub c0_mean_mm: f64,
    /// Mean C1 over all seam samples.
    pub c1_mean: f64,
    /// Largest C1.
    pub c1_max: f64,
    /// Area-weighted scale over all pieces.
    pub scale: Option<Distribution>,
    /// Area-weighted conformal ratio over all pieces.
    pub conformal: Option<Distribution>,
    /// Flipped triangles, all pieces.
    pub flipped: usize,
    /// Degenerate triangles, all pieces.
    pub degenerate: usize,
    /// Their area / the total exact piece area (the share of the garment whose print is smeared
    /// along a line).
    #[serde(default)]
    pub degenerate_area_fraction: f64,
    /// Total mesh area / total exact piece area.
    pub coverage: f64,
    /// Largest boundary fidelity distance (either direction), mm.
    pub boundary_max_mm: f64,
    /// Largest mismatch across cuts inside pieces, mm.
    #[serde(default)]
    pub cut_c0_max_mm: f64,
    /// Largest C0 on the exact seam curves over all seams, mm.
    #[serde(default)]
    pub curve_c0_max_mm: f64,
}

/// Every metric of a parameterization.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Method that produced the parameterization.
    pub method: MethodName,
    /// Wallpaper group the continuity is measured modulo.
    pub group: String,
    /// Printed length of the first lattice vector, mm.
    pub tile_mm: f64,
    /// One entry per seam, in the garment's seam order.
    pub seams: Vec<SeamMetrics>,
    /// One entry per piece that has a parameterization, in the garment's piece order.
    pub pieces: Vec<PieceMetrics>,
    /// Pooled figures.
    pub overall: OverallMetrics,
    /// Direction and size of the print against the grain, mirror pairs, irregular vertices
    /// and cones.
    #[serde(default)]
    pub print: PrintMetrics,
    /// What could not be measured (a piece without a parameterization, a group mismatch, …).
    /// Empty for a complete evaluation.
    pub problems: Vec<String>,
}

/// Why a parameterization could not be evaluated completely (see [`try_evaluate`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the parameterization cannot be measured completely: {}", problems.join("; "))]
pub struct MetricsError {
    /// Every problem found.
    pub problems: Vec<String>,
}

impl Metrics {
    /// The seams whose C0 max exceeds `max_seam_mm` (a NaN C0 counts as exceeding).
    pub fn seams_over(&self, max_seam_mm: f64) -> impl Iterator<Item = &SeamMetrics> {
        self.seams
            .iter()
            .filter(move |s| s.c0_max_mm.is_nan() || s.c0_max_mm > max_seam_mm || s.folded())
    }
}

/// Like [`evaluate`], but an incomplete evaluation is an error.
pub fn try_evaluate(
    garment: &Garment,
    param: &Parameterization,
    group: &Group,
) -> Result<Metrics, MetricsError> {
    let m = evaluate(garment, param, group);
    if m.problems.is_empty() { Ok(m) } else { Err(MetricsError { problems: m.problems }) }
}

/// Compute every metric. Never fails: what cannot be measured is skipped and listed in
/// [`Metrics::problems`].
///
/// Stages: each garment piece's parameterization and boundary (`piece_sides`), the seams
/// (`seam_metrics`), the pieces (`piece_metrics`), the pooled figures (`overall_metrics`).
pub fn evaluate(garment: &Garment, param: &Parameterization, group: &Group) -> Metrics {
    let mut problems = Vec::new();
    if param.group_name() != group.name {
        problems.push(format!(
            "the parameterization is for group {} but is measured modulo {}",
            param.group_name(),
            group.name
        ));
    }
    let tile_mm = param.tile_mm();
    let sides = piece_sides(garment, param, &mut problems);
    let locators: Vec<Option<TriangleLocator>> =
        sides.iter().map(|s| s.as_ref().map(|(p, b)| TriangleLocator::new(p, b))).collect();
    let (seams, all_samples) =
        seam_metrics(garment, &sides, &locators, group, tile_mm, &mut problems);
    let mut pieces = Vec::new();
    let (mut scale_all, mut conf_all) = (Vec::new(), Vec::new());
    for (piece, side) in garment.pieces.iter().zip(&sides) {
        let Some((pp, boundary)) = side else { continue };
        let (metrics, scale, conf) = piece_metrics(piece, pp, boundary, group, tile_mm);
        pieces.push(metrics);
        scale_all.extend(scale);
        conf_all.extend(conf);
    }
    let overall = overall_metrics(&seams, &pieces, &all_samples, &scale_all, &conf_all);
    let measured: Vec<(&Piece, &PieceParam)> = garment
        .pieces
        .iter()
        .zip(&sides)
        .filter_map(|(piece, side)| side.as_ref().map(|(pp, _)| (piece, *pp)))
        .collect();
    let print = print_metrics(&garment.pieces, &measured, tile_mm, group.name.rotation_order());
    Metrics {
        method: param.method(),
        group: group.name.to_string(),
        tile_mm,
        seams,
        pieces,
        overall,
        print,
        problems,
    }
}

/// A garment piece's parameterization (matched by name) and its mesh boundary.
type PieceSide<'a> = Option<(&'a PieceParam, MeshBoundary)>;

/// Each garment piece's parameterization and boundary, in garment order; a piece without one,
/// and a parameterization piece not in the garment, is a problem.
fn piece_sides<'a>(
    garment: &Garment,
    param: &'a Parameterization,
    problems: &mut Vec<String>,
) -> Vec<PieceSide<'a>> {
    let sides = garment
        .pieces
        .iter()
        .map(|piece| {
            let found = param.piece(&piece.name);
            if found.is_none() {
                problems.push(format!(
                    "piece '{}' has no parameterization; re-run the method on this garment",
                    piece.name
                ));
            }
            found.map(|pp| (pp, MeshBoundary::new(pp)))
        })
        .collect();
    for pp in param.pieces() {
        if garment.piece_index(pp.name()).is_none() {
            problems.push(format!("parameterization piece '{}' is not in the garment", pp.name()));
        }
    }
    sides
}

/// Every seam's figures, in the garment's seam order, and all their samples pooled.
fn seam_metrics(
    garment: &Garment,
    sides: &[PieceSide],
    locators: &[Option<TriangleLocator>],
    group: &Group,
    tile_mm: f64,
    problems: &mut Vec<String>,
) -> (Vec<SeamMetrics>, Vec<SeamSample>) {
    let mut seams = Vec::new();
    let mut all_samples: Vec<SeamSample> = Vec::new();
    for seam in &garment.seams {
        let name = format!("{}~{}", garment.segment_name(seam.a), garment.segment_name(seam.b));
        let side = |i: usize| sides[i].as_ref().map(|(p, b)| SeamSide { param: p, boundary: b });
        let (Some(a), Some(b)) = (side(seam.a.piece), side(seam.b.piece)) else {
            problems.push(format!("seam {name}: a side has no parameterization; not measured"));
            continue;
        };
        let Some(samples) = measure_seam(garment, seam, a, b, group, tile_mm) else {
            problems.push(format!(
                "seam {name}: the mesh has no boundary there or a degenerate triangle; not measured"
            ));
            continue;
        };
        let curve = match (&locators[seam.a.piece], &locators[seam.b.piece]) {
            (Some(la), Some(lb)) => curve_continuity(
                garment,
                seam,
                CurveSide { side: a, locator: la },
                CurveSide { side: b, locator: lb },
                group,
                tile_mm,
            ),
            _ => Default::default(),
        };
        let n = samples.len().max(1) as f64;
        let worst = samples.iter().max_by(|x, y| x.c0_mm.total_cmp(&y.c0_mm));
        seams.push(SeamMetrics {
            name,
            c0_max_mm: worst.map_or(0.0, |w| w.c0_mm),
            c0_mean_mm: samples.iter().map(|x| x.c0_mm).sum::<f64>() / n,
            c0_max_at_s: worst.map_or(0.0, |w| w.s),
            c1_mean: samples.iter().map(|x| x.c1).sum::<f64>() / n,
            c1_max: samples.iter().map(|x| x.c1).fold(0.0, f64::max),
            samples: samples.len(),
            boundary_max_mm: samples.iter().map(|x| x.fidelity_mm).fold(0.0, f64::max),
            folded_fraction: samples.iter().filter(|x| x.folded).count() as f64 / n,
            curve_c0_max_mm: curve.max_mm,
            curve_c0_p95_mm: curve.p95_mm,
            curve_c0_max_at_s: curve.max_at_s,
            curve_unmeasured: curve.unmeasured,
        });
        all_samples.extend(samples);
    }
    (seams, all_samples)
}

/// `(value, area mm²)` pairs of one distortion measure over a piece's triangles.
type Weighted = Vec<(f64, f64)>;

/// One piece's figures, with its (scale, area) and (conformal, area) pairs for pooling.
fn piece_metrics(
    piece: &Piece,
    pp: &PieceParam,
    boundary: &MeshBoundary,
    group: &Group,
    tile_mm: f64,
) -> (PieceMetrics, Weighted, Weighted) {
    let tris = triangle_distortion(pp, tile_mm);
    let (flipped, degenerate, orientation) = count_flips(&tris);
    let degenerate_area_mm2: f64 = tris
        .iter()
        .filter(|t| t.orientation == unseam_geom::Orientation::On)
        .map(|t| t.area_mm2)
        .sum();
    let scale: Weighted = tris.iter().map(|t| (t.scale, t.area_mm2)).collect();
    let conf: Weighted = tris.iter().map(|t| (t.conformal, t.area_mm2)).collect();
    let mesh_area_mm2 = pp.mesh_area();
    let piece_area_mm2 = piece.area();
    let (curve_to_mesh_mm, mesh_to_curve_mm) = boundary_fidelity(piece, pp, boundary);
    let cuts = crate::cuts::cut_continuity(pp, group, tile_mm);
    let metrics = PieceMetrics {
        name: piece.name.clone(),
        triangles: tris.len(),
        scale: Distribution::weighted(&scale),
        conformal: Distribution::weighted(&conf),
        flipped,
        degenerate,
        degenerate_area_mm2,
        orientation,
        mesh_area_mm2,
        piece_area_mm2,
        coverage: if piece_area_mm2 > 0.0 { mesh_area_mm2 / piece_area_mm2 } else { 0.0 },
        curve_to_mesh_mm,
        mesh_to_curve_mm,
        cut_edges: cuts.cut_edges,
        cut_c0_max_mm: cuts.c0_max_mm,
    };
    (metrics, scale, conf)
}

/// The pooled figures of all seams and pieces.
fn overall_metrics(
    seams: &[SeamMetrics],
    pieces: &[PieceMetrics],
    all_samples: &[SeamSample],
    scale_all: &[(f64, f64)],
    conf_all: &[(f64, f64)],
) -> OverallMetrics {
    let n = all_samples.len().max(1) as f64;
    let piece_area: f64 = pieces.iter().map(|p| p.piece_area_mm2).sum();
    let share = |x: f64| if piece_area > 0.0 { x / piece_area } else { 0.0 };
    OverallMetrics {
        c0_max_mm: seams.iter().map(|s| s.c0_max_mm).fold(0.0, f64::max),
        c0_mean_mm: all_samples.iter().map(|x| x.c0_mm).sum::<f64>() / n,
        c1_mean: all_samples.iter().map(|x| x.c1).sum::<f64>() / n,
        c1_max: seams.iter().map(|s| s.c1_max).fold(0.0, f64::max),
        scale: Distribution::weighted(scale_all),
        conformal: Distribution::weighted(conf_all),
        flipped: pieces.iter().map(|p| p.flipped).sum(),
        degenerate: pieces.iter().map(|p| p.degenerate).sum(),
        degenerate_area_fraction: share(pieces.iter().map(|p| p.degenerate_area_mm2).sum::<f64>()),
        coverage: share(pieces.iter().map(|p| p.mesh_area_mm2).sum::<f64>()),
        boundary_max_mm: pieces
            .iter()
            .map(|p| p.curve_to_mesh_mm.max(p.mesh_to_curve_mm))
            .chain(seams.iter().map(|s| s.boundary_max_mm))
            .fold(0.0, f64::max),
        cut_c0_max_mm: pieces.iter().map(|p| p.cut_c0_max_mm).fold(0.0, f64::max),
        curve_c0_max_mm: seams.iter().map(|s| s.curve_c0_max_mm).fold(0.0, f64::max),
    }
}
