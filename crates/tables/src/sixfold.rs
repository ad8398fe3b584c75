//! docs/sixfold.md: the must-show table (every garment × p6/p6m × tile 30/60/120 mm, method
//! `sixfold` judged by `unseam_metrics::evaluate`) and the naive baseline (p6m, mesh spacing =
//! tile). Fast rows: tile 60 mm. The method's wall time is not a column (it is not reproducible);
//! the command prints it to stderr.

use crate::garments::{GARMENTS, garment};
use crate::table::{
    Column, Memo, Rendered, Scope, Table, Tolerance::Key, abs, col, measure_each, rel,
};
use anyhow::{Result, anyhow};
use unseam_mesh::{MeshOptions, mesh_garment};
use unseam_methods::SixfoldOptions;
use unseam_methods::stages::naive;
use unseam_methods::stages::sixfold::sixfold;
use unseam_metrics::evaluate;
use unseam_wallpaper::{Group, GroupName};

/// One run: garment, group, tile size.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    /// Garment name (tests/data/garmentcode).
    pub garment: &'static str,
    /// p6 or p6m.
    pub group: GroupName,
    /// Tile size (mm).
    pub tile_mm: f64,
}

impl Run {
    fn label(&self) -> String {
        format!("{} {} {} mm", self.garment, self.group, self.tile_mm)
    }
}

const TILES: [f64; 3] = [30.0, 60.0, 120.0];
const FAST_TILE: f64 = 60.0;

fn runs(scope: Scope, groups: &[GroupName]) -> Vec<Run> {
    let mut out = Vec::new();
    for &group in groups {
        for garment in GARMENTS {
            for tile_mm in TILES {
                if scope == Scope::Full || tile_mm == FAST_TILE {
                    out.push(Run { garment, group, tile_mm });
                }
            }
        }
    }
    out
}

/// The measured numbers of one `sixfold` run.
#[derive(Clone, Debug)]
pub struct Sixfold {
    /// What was run.
    pub run: Run,
    /// Max seam mismatch modulo the group (mm).
    pub c0_max_mm: f64,
    /// Flipped triangles.
    pub flipped: usize,
    /// Printed area / exact piece area, whole garment.
    pub coverage: f64,
    /// Area-weighted median print scale.
    pub scale_median: f64,
    /// Area-weighted conformal p95 of the whole output.
    pub conformal_p95: f64,
    /// Conformal p95 of the coarse mesh as meshed and as output.
    pub coarse_p95: (f64, f64),
    /// Seam alignment before and after the stagger.
    pub alignment: (f64, f64),
    /// Max distance of the print's outline from the true outline (mm).
    pub boundary_max_mm: f64,
    /// Curved boundary triangles refined (4.2.2).
    pub curved: usize,
}

/// Run `sixfold` and the metrics.
pub fn measure(run: &Run) -> Result<Sixfold> {
    let g = garment(run.garment)?;
    let group = Group::new(run.group);
    let label = format!("sixfold {}", run.label());
    let r = sixfold(&g, &group, run.tile_mm, &SixfoldOptions::default())
        .map_err(|e| anyhow!("{label}: {e}"))?;
    let m = evaluate(&g, &r.parameterization, &group);
    let o = &m.overall;
    let s = &r.stats;
    Ok(Sixfold {
        run: *run,
        c0_max_mm: o.c0_max_mm,
        flipped: o.flipped,
        coverage: o.coverage,
        scale_median: o.scale.as_ref().map_or(f64::NAN, |d| d.median),
        conformal_p95: o.conformal.as_ref().map_or(f64::NAN, |d| d.p95),
        coarse_p95: (s.conformal_p95_meshed, s.conformal_p95_final),
        alignment: (s.seam_alignment_before, s.seam_alignment_after),
        boundary_max_mm: o.boundary_max_mm,
        curved: s.curved_triangles_refined,
    })
}

/// The must-show table's columns.
pub const MUST_SHOW_COLUMNS: &[Column<Sixfold>] = &[
    col("garment", Key, |m| m.run.garment.to_string()),
    col("group", Key, |m| m.run.group.to_string()),
    col("tile", Key, |m| m.run.tile_mm.to_string()),
    col("C0 mm", abs(0.0001), |m| format!("{:.5}", m.c0_max_mm)),
    col("flips", abs(0.0), |m| m.flipped.to_string()),
    col("coverage", abs(0.01), |m| format!("{:.3} %", 100.0 * m.coverage)),
    col("scale", abs(0.01), |m| format!("{:.3}", m.scale_median)),
    col("conf p95", abs(0.02), |m| format!("{:.3}", m.conformal_p95)),
    col("coarse p95", abs(0.02), |m| format!("{:.3} → {:.3}", m.coarse_p95.0, m.coarse_p95.1)),
    col("alignment", abs(0.03), |m| format!("{:.2} → {:.2}", m.alignment.0, m.alignment.1)),
    col("boundary mm", abs(0.002), |m| format!("{:.3}", m.boundary_max_mm)),
    col("curved", rel(0.1, 0.0), |m| m.curved.to_string()),
];

static SIXFOLD_RUNS: Memo<Sixfold> = Memo::new();

fn measure_must_show(scope: Scope) -> Result<Vec<Sixfold>> {
    measure_each("sixfold", &runs(scope, &[GroupName::P6, GroupName::P6m]), Run::label, measure)
}

/// docs/sixfold.md, "Must-show table".
pub const MUST_SHOW: Table = Table {
    id: "sixfold:must-show",
    doc: "docs/sixfold.md",
    render: |scope| {
        Ok(Rendered::new(MUST_SHOW_COLUMNS, SIXFOLD_RUNS.get(scope, measure_must_show)?))
    },
};

/// The measured numbers of one naive run.
#[derive(Clone, Debug)]
pub struct Naive {
    /// What was run.
    pub run: Run,
    /// Max seam mismatch modulo the group (mm).
    pub c0_max_mm: f64,
    /// Flipped triangles.
    pub flipped: usize,
    /// Printed area / exact piece area.
    pub coverage: f64,
    /// Area-weighted median print scale.
    pub scale_median: f64,
    /// Area-weighted conformal p95.
    pub conformal_p95: f64,
}

/// Run the naive baseline (mesh at spacing = tile) and the metrics.
pub fn measure_naive(run: &Run) -> Result<Naive> {
    let g = garment(run.garment)?;
    let group = Group::new(run.group);
    let label = format!("naive {}", run.label());
    let mesh = mesh_garment(&g, &MeshOptions::with_spacing(run.tile_mm))
        .map_err(|e| anyhow!("{label}: mesh: {e}"))?;
    let p = naive(&g, &mesh, &group, run.tile_mm).map_err(|e| anyhow!("{label}: {e}"))?;
    let o = evaluate(&g, &p, &group).overall;
    Ok(Naive {
        run: *run,
        c0_max_mm: o.c0_max_mm,
        flipped: o.flipped,
        coverage: o.coverage,
        scale_median: o.scale.as_ref().map_or(f64::NAN, |d| d.median),
        conformal_p95: o.conformal.as_ref().map_or(f64::NAN, |d| d.p95),
    })
}

/// The naive baseline's columns.
pub const NAIVE_COLUMNS: &[Column<Naive>] = &[
    col("garment", Key, |m| m.run.garment.to_string()),
    col("group", Key, |m| m.run.group.to_string()),
    col("tile", Key, |m| m.run.tile_mm.to_string()),
    col("method", Key, |_| "naive".to_string()),
    col("C0 max mm", rel(0.02, 0.0), |m| format!("{:.2}", m.c0_max_mm)),
    col("flips", abs(0.0), |m| m.flipped.to_string()),
    col("coverage", abs(0.01), |m| format!("{:.3} %", 100.0 * m.coverage)),
    col("scale", abs(0.01), |m| format!("{:.3}", m.scale_median)),
    col("conf p95", abs(0.01), |m| format!("{:.3}", m.conformal_p95)),
];

fn measure_naive_rows(scope: Scope) -> Result<Vec<Naive>> {
    measure_each("naive", &runs(scope, &[GroupName::P6m]), Run::label, measure_naive)
}

/// docs/sixfold.md, the naive baseline under the must-show table.
pub const NAIVE: Table = Table {
    id: "sixfold:naive",
    doc: "docs/sixfold.md",
    render: |scope| Ok(Rendered::new(NAIVE_COLUMNS, &measure_naive_rows(scope)?)),
};
