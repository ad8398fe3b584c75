//! docs/shape.md: method `shape` on every garment at ≈1, 5 and 20 tiles across (tile = largest
//! piece extent / tiles), p4g, plus shirt_lapel under p4 (its right-to-wrong collar seams stay
//! open there). Each row runs the default transfer variant and `--seams fixed` (both with
//! `allow_folds`, so the counts are measured rather than refused) and the naive baseline on the
//! same mesh, all judged by `unseam_metrics::evaluate`. Two tables come from the same runs: the
//! measurements and the integer solvers. Fast rows: 5 tiles on tshirt, pants and shirt_lapel (p4g and p4). Stage wall times are not columns.

use crate::garments::{GARMENTS, garment, tile_for};
use crate::table::{
    Column, Memo, Rendered, Scope, Table, Tolerance::Key, Tolerance::Text, abs, col, measure_each,
    rel,
};
use anyhow::{Result, anyhow};
use unseam_garment::Garment;
use unseam_mesh::{MeshOptions, mesh_garment};
use unseam_methods::stages::naive;
use unseam_methods::stages::shape::shape_on_mesh;
use unseam_methods::{SeamMode, ShapeOptions, Solver};
use unseam_metrics::triangle_distortion;
use unseam_param::Parameterization;
use unseam_wallpaper::{Group, GroupName};

/// One run: garment, group, tiles across.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    /// Garment name.
    pub garment: &'static str,
    /// p4, p4m or p4g.
    pub group: GroupName,
    /// Tiles across the largest piece.
    pub tiles: f64,
}

impl Run {
    fn label(&self) -> String {
        format!("{} {} {} tiles", self.garment, self.group, self.tiles)
    }
}

const TILES: [f64; 3] = [1.0, 5.0, 20.0];
/// `cargo test` measures these at 5 tiles (the others' seams, folds and solvers are asserted by
/// `crates/methods/tests/shape.rs`).
const FAST_TILES: f64 = 5.0;
const FAST_GARMENTS: [&str; 3] = ["tshirt", "pants", "shirt_lapel"];

fn runs(scope: Scope) -> Vec<Run> {
    let configs =
        GARMENTS.iter().map(|&g| (g, GroupName::P4g)).chain([("shirt_lapel", GroupName::P4)]);
    let mut out = Vec::new();
    for (garment, group) in configs {
        for tiles in TILES {
            let fast = tiles == FAST_TILES && FAST_GARMENTS.contains(&garment);
            if scope == Scope::Full || fast {
                out.push(Run { garment, group, tiles });
            }
        }
    }
    out
}

/// The metrics of one parameterization that the tables show.
#[derive(Clone, Copy, Debug)]
pub struct Judged {
    /// Max seam mismatch modulo the group (mm).
    pub c0_max_mm: f64,
    /// Mean relative Jacobian jump across seams.
    pub c1_mean: f64,
    /// Flipped + degenerate triangles.
    pub flips: usize,
    /// Area-weighted conformal p95.
    pub conformal_p95: f64,
    /// Area-weighted 5th and 95th percentile of the print scale.
    pub scale_p05_p95: (f64, f64),
}

fn judge(g: &Garment, p: &Parameterization, grp: &Group) -> Judged {
    let m = unseam_metrics::evaluate(g, p, grp);
    Judged {
        c0_max_mm: m.overall.c0_max_mm,
        c1_mean: m.overall.c1_mean,
        flips: m.overall.flipped + m.overall.degenerate,
        conformal_p95: m.overall.conformal.as_ref().map_or(f64::NAN, |d| d.p95),
        scale_p05_p95: scale_p05_p95(p),
    }
}

/// Area-weighted 5th and 95th percentile of the per-triangle print scale (1 = nominal tile).
pub fn scale_p05_p95(p: &Parameterization) -> (f64, f64) {
    let mut v: Vec<(f64, f64)> = p
        .pieces()
        .iter()
        .flat_map(|piece| triangle_distortion(piece, p.tile_mm()))
        .filter(|d| d.scale.is_finite() && d.area_mm2 > 0.0)
        .map(|d| (d.scale, d.area_mm2))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = v.iter().map(|s| s.1).sum();
    let q = |f: f64| {
        let mut acc = 0.0;
        for &(x, w) in &v {
            acc += w;
            if acc >= f * total {
                return x;
            }
        }
        v.last().map_or(f64::NAN, |s| s.0)
    };
    (q(0.05), q(0.95))
}

/// One integer stage's solver, objective and lower bound.
#[derive(Clone, Copy, Debug)]
pub struct Stage {
    /// Exact or fallback.
    pub solver: Solver,
    /// Objective reached.
    pub objective: f64,
    /// Its lower bound.
    pub lower_bound: f64,
}

/// Everything one row of either table shows.
#[derive(Clone, Debug)]
pub struct Shape {
    /// What was run.
    pub run: Run,
    /// The transfer variant (default), `--seams fixed`, and naive on the same mesh.
    pub transfer: Judged,
    /// `--seams fixed`.
    pub fixed: Judged,
    /// Naive.
    pub naive: Judged,
    /// Folded triangles after the harmonic solve (transfer variant).
    pub folds_harmonic: usize,
    /// Corners whose convexity flipped: after boundary placement, harmonic map, final.
    pub corners: (usize, usize, usize),
    /// Rotation sync.
    pub rotation: Stage,
    /// Corner placement (translations).
    pub translation: Stage,
    /// Scalar unknowns of the harmonic system.
    pub harmonic_unknowns: usize,
    /// Untangling rounds.
    pub untangle_rounds: usize,
}

/// Run transfer, fixed and naive for one row.
pub fn measure(run: &Run) -> Result<Shape> {
    let g = garment(run.garment)?;
    let label = format!("shape {}", run.label());
    let mesh =
        mesh_garment(&g, &MeshOptions::default()).map_err(|e| anyhow!("{label}: mesh: {e}"))?;
    let grp = Group::new(run.group);
    let tile = tile_for(&g, run.tiles);
    let variant = |seams| {
        let opts = ShapeOptions { seams, allow_folds: true, ..ShapeOptions::default() };
        shape_on_mesh(&g, &mesh, &grp, tile, &opts).map_err(|e| anyhow!("{label} {seams:?}: {e}"))
    };
    let t = variant(SeamMode::Transfer)?;
    let f = variant(SeamMode::Fixed)?;
    let n = naive(&g, &mesh, &grp, tile).map_err(|e| anyhow!("{label} naive: {e}"))?;
    let r = &t.report;
    Ok(Shape {
        run: *run,
        transfer: judge(&g, &t.parameterization, &grp),
        fixed: judge(&g, &f.parameterization, &grp),
        naive: judge(&g, &n, &grp),
        folds_harmonic: r.folds_first_solve,
        corners: (
            r.corner_violations_boundary,
            r.corner_violations_harmonic,
            r.corner_violations_final,
        ),
        rotation: Stage {
            solver: r.rotation.solver,
            objective: r.rotation.objective,
            lower_bound: r.rotation.lower_bound,
        },
        translation: Stage {
            solver: r.translation.solver,
            objective: r.translation.objective,
            lower_bound: r.translation.lower_bound,
        },
        harmonic_unknowns: r.harmonic_unknowns,
        untangle_rounds: r.untangle.len(),
    })
}

static RUNS: Memo<Shape> = Memo::new();

fn measure_all(scope: Scope) -> Result<Vec<Shape>> {
    measure_each("shape", &runs(scope), Run::label, measure)
}

/// `a / b / c` of one number of the three variants.
fn three(m: &Shape, f: impl Fn(&Judged) -> String) -> String {
    format!("{} / {} / {}", f(&m.transfer), f(&m.fixed), f(&m.naive))
}

/// `7.54e1 (lb 2.97e-1)`; a bound under 1e-6 (the rotation's continuous relaxation, ≈ 0 up to
/// rounding noise) is written `≈0` so that noise never changes the docs.
fn objective(s: &Stage) -> String {
    let lb = if s.lower_bound.abs() < 1e-6 {
        "≈0".to_string()
    } else {
        format!("{:.2e}", s.lower_bound)
    };
    format!("{:.2e} (lb {lb})", s.objective)
}

/// The measurement table's columns.
pub const MEASURED_COLUMNS: &[Column<Shape>] = &[
    col("garment", Key, |m| m.run.garment.to_string()),
    col("group", Key, |m| m.run.group.to_string()),
    col("tiles", Key, |m| m.run.tiles.to_string()),
    col("C0 mm", rel(0.01, 0.001), |m| format!("{:.4}", m.transfer.c0_max_mm)),
    col("folds harmonic→final", rel(0.1, 0.0), |m| {
        format!("{}→{}", m.folds_harmonic, m.transfer.flips)
    }),
    col("corners bnd→harm→final", rel(0.1, 0.0), |m| {
        format!("{}→{}→{}", m.corners.0, m.corners.1, m.corners.2)
    }),
    col("C1 transfer / fixed / naive", abs(0.01), |m| three(m, |j| format!("{:.3}", j.c1_mean))),
    col("conformal p95 transfer / fixed / naive", abs(0.02), |m| {
        three(m, |j| format!("{:.2}", j.conformal_p95))
    }),
    col("scale p05–p95 transfer / fixed / naive", abs(0.02), |m| {
        three(m, |j| format!("{:.2}–{:.2}", j.scale_p05_p95.0, j.scale_p05_p95.1))
    }),
    col("folds fixed", rel(0.1, 0.0), |m| m.fixed.flips.to_string()),
];

/// The solver table's columns.
pub const SOLVER_COLUMNS: &[Column<Shape>] = &[
    col("garment", Key, |m| m.run.garment.to_string()),
    col("group", Key, |m| m.run.group.to_string()),
    col("tiles", Key, |m| m.run.tiles.to_string()),
    col("rotation solver", Text, |m| format!("{:?}", m.rotation.solver)),
    col("rotation objective (lower bound)", rel(0.01, 1e-6), |m| objective(&m.rotation)),
    col("translation solver", Text, |m| format!("{:?}", m.translation.solver)),
    col("translation objective (lower bound)", rel(0.02, 1e-6), |m| objective(&m.translation)),
    col("harmonic unknowns", rel(0.01, 0.0), |m| m.harmonic_unknowns.to_string()),
    col("untangle rounds", abs(0.0), |m| m.untangle_rounds.to_string()),
];

/// docs/shape.md, "Measured".
pub const MEASURED: Table = Table {
    id: "shape:measured",
    doc: "docs/shape.md",
    render: |scope| Ok(Rendered::new(MEASURED_COLUMNS, RUNS.get(scope, measure_all)?)),
};

/// docs/shape.md, the integer solvers of the same runs.
pub const SOLVERS: Table = Table {
    id: "shape:solvers",
    doc: "docs/shape.md",
    render: |scope| Ok(Rendered::new(SOLVER_COLUMNS, RUNS.get(scope, measure_all)?)),
};
