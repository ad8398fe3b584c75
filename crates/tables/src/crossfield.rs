//! docs/crossfield.md: method `crossfield` on every garment, p4g, 60 mm tile (p4g because
//! shirt_lapel's right-to-wrong collar seams need a reflection). Three tables: per piece the
//! layout's counts (pieces of one family with identical rows merged, `btorso (×2)`), the
//! distortion beside `shape` and `naive` at the same tile, and the integer size rules
//! (Balanced, the default, against the thesis's Mean and Max, and their mean over the garments).
//! Fast rows: tshirt, pants and shirt_lapel (size rules: tshirt and shirt_lapel; no mean row). Stage wall
//! times are not columns.

use crate::garments::{garment, garments, merge_mirrored};
use crate::table::{
    Column, Memo, Rendered, Scope, Table, Tolerance::Key, abs, col, measure_each, rel,
};
use anyhow::{Result, anyhow};
use unseam_mesh::{MeshOptions, mesh_garment};
use unseam_methods::stages::crossfield::crossfield;
use unseam_methods::stages::naive;
use unseam_methods::stages::shape::shape;
use unseam_methods::{CrossfieldOptions, ShapeOptions, SizeRule};
use unseam_metrics::Metrics;
use unseam_wallpaper::{Group, GroupName};

/// The tile of every crossfield table (mm).
pub const TILE_MM: f64 = 60.0;
/// The group of every crossfield table.
pub const GROUP: GroupName = GroupName::P4g;

/// Seam C0 max, conformal p95 and scale median of one parameterization.
#[derive(Clone, Copy, Debug)]
pub struct Judged {
    /// Max seam mismatch modulo the group (mm).
    pub c0_max_mm: f64,
    /// Area-weighted conformal p95.
    pub conformal_p95: f64,
    /// Area-weighted median print scale.
    pub scale_median: f64,
}

fn judged(m: &Metrics) -> Judged {
    Judged {
        c0_max_mm: m.overall.c0_max_mm,
        conformal_p95: m.overall.conformal.map_or(f64::NAN, |d| d.p95),
        scale_median: m.overall.scale.map_or(f64::NAN, |d| d.median),
    }
}

/// One piece's layout counts.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceCounts {
    /// Interior singularities of the cross field.
    pub singularities: usize,
    /// Separatrices traced.
    pub separatrices: usize,
    /// Lines continued across seams or started at seam-ending joints.
    pub continuations: usize,
    /// Four-sided patches.
    pub patches: usize,
    /// Quads (tiles).
    pub quads: u64,
}

/// One garment's crossfield run with shape and naive beside it.
#[derive(Clone, Debug)]
pub struct Crossfield {
    /// Garment name.
    pub garment: &'static str,
    /// Per piece (name, counts), in garment order.
    pub pieces: Vec<(String, PieceCounts)>,
    /// crossfield, shape (default options), naive (default mesh).
    pub judged: [Judged; 3],
    /// Smallest and largest quad side (mm), and the same without sliver collapsing.
    pub quad_side_mm: ((f64, f64), (f64, f64)),
}

/// Run crossfield, shape and naive on one garment.
pub fn measure(name: &'static str) -> Result<Crossfield> {
    let g = garment(name)?;
    let grp = Group::new(GROUP);
    let label = format!("{name} {GROUP} {TILE_MM} mm");
    let r = crossfield(&g, &grp, TILE_MM, &CrossfieldOptions::default())
        .map_err(|e| anyhow!("crossfield {label}: {e}"))?;
    let sh = shape(&g, &grp, TILE_MM, &ShapeOptions::default())
        .map_err(|e| anyhow!("shape {label}: {e}"))?;
    let mesh =
        mesh_garment(&g, &MeshOptions::default()).map_err(|e| anyhow!("mesh {label}: {e}"))?;
    let nv = naive(&g, &mesh, &grp, TILE_MM).map_err(|e| anyhow!("naive {label}: {e}"))?;
    let ev = |p| judged(&unseam_metrics::evaluate(&g, p, &grp));
    Ok(Crossfield {
        garment: name,
        pieces: r
            .report
            .pieces
            .iter()
            .map(|p| {
                let counts = PieceCounts {
                    singularities: p.singularities,
                    separatrices: p.separatrices,
                    continuations: p.continuations,
                    patches: p.patches,
                    quads: p.quads,
                };
                (p.name.clone(), counts)
            })
            .collect(),
        judged: [ev(&r.parameterization), ev(&sh.parameterization), ev(&nv)],
        quad_side_mm: (r.report.quad_side_mm, r.report.quad_side_thesis_mm),
    })
}

static RUNS: Memo<Crossfield> = Memo::new();

/// `cargo test` measures these (every garment's continuity is asserted by
/// `crates/methods/tests/crossfield.rs`).
const FAST_GARMENTS: [&str; 3] = ["tshirt", "pants", "shirt_lapel"];

fn measure_all(scope: Scope) -> Result<Vec<Crossfield>> {
    measure_each(
        "crossfield, shape, naive",
        &garments(scope, &FAST_GARMENTS),
        |n| n.to_string(),
        |&n| measure(n),
    )
}

/// A row of the per-piece table.
pub struct PieceRow {
    /// Garment name.
    pub garment: &'static str,
    /// Piece name, or `family (×n)` for merged identical pieces.
    pub piece: String,
    /// The counts.
    pub counts: PieceCounts,
}

/// The per-piece table's columns.
pub const PIECE_COLUMNS: &[Column<PieceRow>] = &[
    col("garment", Key, |r| r.garment.to_string()),
    col("piece", Key, |r| r.piece.clone()),
    col("singularities", abs(0.0), |r| r.counts.singularities.to_string()),
    col("separatrices", abs(0.0), |r| r.counts.separatrices.to_string()),
    col("continued / joint lines", abs(0.0), |r| r.counts.continuations.to_string()),
    col("patches", abs(0.0), |r| r.counts.patches.to_string()),
    col("quads", abs(0.0), |r| r.counts.quads.to_string()),
];

/// docs/crossfield.md, per piece.
pub const PIECES: Table = Table {
    id: "crossfield:pieces",
    doc: "docs/crossfield.md",
    render: |scope| {
        let rows: Vec<PieceRow> = RUNS
            .get(scope, measure_all)?
            .iter()
            .flat_map(|c| {
                merge_mirrored(&c.pieces).into_iter().map(|(piece, counts)| PieceRow {
                    garment: c.garment,
                    piece,
                    counts,
                })
            })
            .collect();
        Ok(Rendered::new(PIECE_COLUMNS, &rows))
    },
};

fn three(c: &Crossfield, f: impl Fn(&Judged) -> String) -> String {
    c.judged.iter().map(f).collect::<Vec<_>>().join(" / ")
}

/// The distortion table's columns (crossfield / shape / naive in each).
pub const DISTORTION_COLUMNS: &[Column<Crossfield>] = &[
    col("garment", Key, |c| c.garment.to_string()),
    col("seam C0 max, mm", rel(0.01, 0.001), |c| {
        let [a, b, n] = c.judged;
        format!("{:.4} / {:.4} / {:.1}", a.c0_max_mm, b.c0_max_mm, n.c0_max_mm)
    }),
    col("conformal p95", abs(0.03), |c| three(c, |j| format!("{:.2}", j.conformal_p95))),
    col("scale median", abs(0.02), |c| three(c, |j| format!("{:.2}", j.scale_median))),
    col("quad side, mm (without collapsing)", rel(0.05, 0.0), |c| {
        let ((a, b), (ta, tb)) = c.quad_side_mm;
        let side = format!("{a:.1}–{b:.1}");
        if (a, b) == (ta, tb) { side } else { format!("{side} ({ta:.1}–{tb:.1})") }
    }),
];

/// docs/crossfield.md, distortion beside shape and naive.
pub const DISTORTION: Table = Table {
    id: "crossfield:distortion",
    doc: "docs/crossfield.md",
    render: |scope| Ok(Rendered::new(DISTORTION_COLUMNS, RUNS.get(scope, measure_all)?)),
};

/// The integer size rules compared, in column order.
pub const SIZE_RULES_COMPARED: [SizeRule; 3] = [SizeRule::Balanced, SizeRule::Mean, SizeRule::Max];

/// Conformal p95 and scale median of one garment under each rule of [`SIZE_RULES_COMPARED`];
/// `garment` is `None` for the mean over garments (a `Full` row only).
pub struct SizeRow {
    /// Garment name, or `None` for the mean row.
    pub garment: Option<&'static str>,
    /// (conformal p95, scale median) per rule.
    pub rules: [(f64, f64); 3],
}

fn measure_size_rules(scope: Scope) -> Result<Vec<SizeRow>> {
    let grp = Group::new(GROUP);
    let mut rows = measure_each(
        "crossfield size rules",
        &garments(scope, &["tshirt", "shirt_lapel"]),
        |n| n.to_string(),
        |&name| {
            let g = garment(name)?;
            let mut rules = [(0.0, 0.0); 3];
            for (out, size_rule) in rules.iter_mut().zip(SIZE_RULES_COMPARED) {
                let opts = CrossfieldOptions { size_rule, ..CrossfieldOptions::default() };
                let r = crossfield(&g, &grp, TILE_MM, &opts).map_err(|e| {
                    anyhow!("crossfield {name} {GROUP} {TILE_MM} mm {size_rule:?}: {e}")
                })?;
                let j = judged(&unseam_metrics::evaluate(&g, &r.parameterization, &grp));
                *out = (j.conformal_p95, j.scale_median);
            }
            Ok(SizeRow { garment: Some(name), rules })
        },
    )?;
    if scope == Scope::Fast {
        return Ok(rows);
    }
    let n = rows.len() as f64;
    let mut mean = [(0.0, 0.0); 3];
    for (k, m) in mean.iter_mut().enumerate() {
        *m = (
            rows.iter().map(|r| r.rules[k].0).sum::<f64>() / n,
            rows.iter().map(|r| r.rules[k].1).sum::<f64>() / n,
        );
    }
    rows.push(SizeRow { garment: None, rules: mean });
    Ok(rows)
}

fn rule_cell(r: &SizeRow, k: usize) -> String {
    format!("{:.2} / {:.2}", r.rules[k].0, r.rules[k].1)
}

/// The size-rule table's columns.
pub const SIZE_RULE_COLUMNS: &[Column<SizeRow>] = &[
    col("garment", Key, |r| r.garment.unwrap_or("mean").to_string()),
    col("Balanced (default): conformal p95 / scale median", abs(0.03), |r| rule_cell(r, 0)),
    col("Mean (thesis)", abs(0.03), |r| rule_cell(r, 1)),
    col("Max (thesis)", abs(0.03), |r| rule_cell(r, 2)),
];

/// docs/crossfield.md, "Integer sizes".
pub const SIZE_RULES: Table = Table {
    id: "crossfield:size-rules",
    doc: "docs/crossfield.md",
    render: |scope| Ok(Rendered::new(SIZE_RULE_COLUMNS, &measure_size_rules(scope)?)),
};
