//! `unseam check OUTDIR`: recompute every quality metric of a run folder from its
//! `garment.unseam.json` and `parameterization.json` alone, print them as a table, and exit 1
//! when a seam's C0 max exceeds `--max-seam-mm`. With `--write-report` it also rewrites the
//! report files (keeping the timings, warnings and settings of an existing `report.json`).

use anyhow::{Context, Result, bail};
use std::path::PathBuf;
use std::process::ExitCode;
use unseam_metrics::{Report, RunInfo, evaluate, metrics_table, report_files};
use unseam_wallpaper::Tile;

/// Largest share of the garment's area whose print may be smeared along a line (degenerate
/// triangles, e.g. crossfield's collapsed slivers) before `check` fails.
pub const MAX_SMEARED_AREA: f64 = 0.05;

/// Arguments of `unseam check`.
#[derive(clap::Args)]
pub struct Args {
    /// Output folder of a run: holds garment.unseam.json and parameterization.json.
    pub outdir: PathBuf,
    /// Largest acceptable seam mismatch (C0 max), in mm of fabric.
    #[arg(long, default_value_t = 0.05)]
    pub max_seam_mm: f64,
    /// Also (re)write report.json, report.html, strips/ and heatmaps/ in OUTDIR.
    #[arg(long)]
    pub write_report: bool,
    /// Tile for the seam strips of --write-report: builtin:NAME or an image path
    /// (default: the built-in motif of the parameterization's group).
    #[arg(long, value_name = "TILE")]
    pub tile: Option<String>,
}

/// Run `unseam check`.
pub fn run(args: Args) -> Result<ExitCode> {
    if args.max_seam_mm.is_nan() || args.max_seam_mm < 0.0 {
        bail!("--max-seam-mm must be a number ≥ 0, got {}", args.max_seam_mm);
    }
    let garment_path = args.outdir.join("garment.unseam.json");
    let param_path = args.outdir.join("parameterization.json");
    let loaded = unseam_garment::load_garment(&garment_path).with_context(|| {
        format!("cannot check {}: the run folder needs its garment", args.outdir.display())
    })?;
    let garment = loaded.garment;
    let param = unseam_param::read_parameterization(&param_path)?;
    let group = param.group().map_err(|e| anyhow::anyhow!("{}: {e}", param_path.display()))?;
    let metrics = evaluate(&garment, &param, &group);
    print!("{}", metrics_table(&metrics, args.max_seam_mm));

    if args.write_report {
        let spec = args.tile.clone().unwrap_or_else(|| format!("builtin:{}", group.name));
        let tile = Tile::from_spec(&spec, &group).with_context(|| format!("tile '{spec}'"))?;
        // The strips show the print as sewn only if the tile has the run's symmetry; refuse one
        // that does not, as `unseam run` does.
        unseam_wallpaper::verify_tile(&tile, &group).map_err(|e| anyhow::anyhow!("{e}"))?;
        // Keep what only the run knew (timings, warnings, settings).
        let run = std::fs::read_to_string(args.outdir.join("report.json"))
            .ok()
            .and_then(|t| serde_json::from_str::<Report>(&t).ok())
            .map(|r| RunInfo { timings_s: r.timings_s, warnings: r.warnings, settings: r.settings })
            .unwrap_or_default();
        for (rel, bytes) in report_files(&garment, &param, &group, &tile, &metrics, &run) {
            crate::atomic::write_atomic(&args.outdir.join(rel), &bytes)?;
        }
        println!("wrote {}", args.outdir.join("report.html").display());
    }

    if !metrics.problems.is_empty() {
        bail!(
            "{} could not be measured completely ({} problems, listed above)",
            args.outdir.display(),
            metrics.problems.len()
        );
    }
    let over: Vec<&str> = metrics.seams_over(args.max_seam_mm).map(|s| s.name.as_str()).collect();
    // A cut inside a piece (a patch or tile boundary) is held to the same limit as a seam.
    let cut: Vec<&str> = metrics
        .pieces
        .iter()
        .filter(|p| p.cut_c0_max_mm.is_nan() || p.cut_c0_max_mm > args.max_seam_mm)
        .map(|p| p.name.as_str())
        .collect();
    let smeared = metrics.overall.degenerate_area_fraction;
    let mut failed = false;
    if !over.is_empty() {
        failed = true;
        println!(
            "FAIL: {} of {} seams exceed {} mm or fold the print back (worst {:.3} mm): {}",
            over.len(),
            metrics.seams.len(),
            args.max_seam_mm,
            metrics.overall.c0_max_mm,
            over.join(", ")
        );
    }
    if !cut.is_empty() {
        failed = true;
        println!(
            "FAIL: the print breaks by more than {} mm inside {} piece(s) (worst {:.3} mm): {}",
            args.max_seam_mm,
            cut.len(),
            metrics.overall.cut_c0_max_mm,
            cut.join(", ")
        );
    }
    if smeared > MAX_SMEARED_AREA {
        failed = true;
        println!(
            "FAIL: the print is smeared along a line on {:.1} % of the garment's area (limit {:.0} %): \
             the tile is too large for the pieces; use a smaller --tile-mm",
            100.0 * smeared,
            100.0 * MAX_SMEARED_AREA
        );
    }
    if failed {
        Ok(ExitCode::from(1))
    } else {
        println!("ok: every seam within {} mm", args.max_seam_mm);
        Ok(ExitCode::SUCCESS)
    }
}
