//! `unseam drape OUTDIR` (and `unseam run … --drape`): sew a finished run's pieces in 3D, let
//! them settle on the body proxy, and write `garment3d.glb`, `drape.png`, `drape.json` and
//! `drape.html` into the same folder (see `docs/drape.md`). The work is the drape crate's; this
//! file parses the flags, shows a progress bar on a terminal and writes the files atomically.
//!
//! The run folder stays consistent (`docs/output.md`): the folder's lock is held from reading
//! to writing, so no run replaces it meanwhile, and the new files (also Blender's, with
//! `--blender`) are added to its `manifest.json`, rewritten atomically, so `unseam check` still
//! verifies every file.

use crate::atomic::write_atomic;
use crate::pipeline::progress::Stages;
use anyhow::Result;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use unseam_drape::blender::BlenderOutcome;
use unseam_drape::{DrapeOptions, drape_folder_with};

/// Arguments of `unseam drape`.
#[derive(clap::Args)]
pub struct Args {
    /// A finished run's output folder (`unseam run … -o OUTDIR`).
    pub dir: PathBuf,
    #[command(flatten)]
    pub settings: Settings,
    /// Also write `drape_blender.py` and, when Blender is installed (`$BLENDER` or `blender` on
    /// PATH), simulate and render the garment with Blender's cloth solver.
    #[arg(long)]
    pub blender: bool,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Drape settings (`unseam run --drape` takes the defaults).
#[derive(clap::Args, Clone, Copy, Default)]
pub struct Settings {
    /// Boundary spacing of the simulation mesh, mm [default: 15].
    #[arg(long = "drape-spacing-mm", allow_negative_numbers = true)]
    pub spacing_mm: Option<f64>,
    /// Solver substeps per 1/60 s frame, as given [default: 20, times (15 mm / spacing)² below
    /// 15 mm].
    #[arg(long = "drape-substeps")]
    pub substeps: Option<u32>,
    /// Settling time after sewing, simulated seconds [default: 2].
    #[arg(long = "drape-settle-s", allow_negative_numbers = true)]
    pub settle_s: Option<f64>,
    /// Width of each of the three views in drape.png, px (the height is 4/3 of it) [default: 480].
    #[arg(long = "drape-view-px")]
    pub view_px: Option<u32>,
}

impl Settings {
    fn options(&self) -> DrapeOptions {
        let mut o = DrapeOptions::default();
        if let Some(v) = self.spacing_mm {
            o.spacing_mm = v;
        }
        if let Some(v) = self.substeps {
            o.solver.substeps = v;
            o.scale_substeps = false;
        }
        if let Some(v) = self.settle_s {
            o.solver.settle_seconds = v;
        }
        if let Some(v) = self.view_px {
            o.view_width_px = v;
            o.view_height_px = v.saturating_mul(4) / 3;
        }
        o
    }
}

/// Drape the run folder `dir` and write the four files into it; prints the summary.
pub fn drape_into(dir: &Path, settings: &Settings, quiet: bool, blender: bool) -> Result<()> {
    // A missing folder is the drape crate's error to name; there is nothing to lock.
    let _lock = if dir.is_dir() {
        let (lock, stale) = unseam_io::FolderLock::of_folder(dir)?;
        if let Some(s) = stale {
            eprintln!("note: {s}");
        }
        Some(lock)
    } else {
        None
    };
    let opts = settings.options();
    let stages = Stages::new(quiet);
    let stage = stages.start("drape", opts.solver.frames());
    let drape = drape_folder_with(dir, &opts, &mut |_, _| stage.tick(), &mut |w| {
        eprintln!("WARNING: {w}");
    });
    let _ = stage.end();
    let drape = drape?;
    let title = format!("{} — sewn", drape.report.garment);
    write_atomic(&dir.join("garment3d.glb"), &drape.glb)?;
    write_atomic(&dir.join("drape.png"), &drape.png)?;
    write_atomic(
        &dir.join("drape.html"),
        unseam_drape::viewer::drape_html(&drape.glb, &title).as_bytes(),
    )?;
    write_atomic(&dir.join("drape.json"), drape.report.to_json().as_bytes())?;
    record(dir, &["garment3d.glb", "drape.png", "drape.html", "drape.json"])?;
    println!("{}", drape.report.summary());
    for line in drape.report.warning_lines() {
        println!("{line}");
    }
    println!("wrote garment3d.glb, drape.png, drape.html and drape.json into {}", dir.display());
    if blender {
        use unseam_drape::blender::{BLEND_NAME, LOG_NAME, RENDER_NAME, SCRIPT_NAME};
        let outcome = unseam_drape::blender::run_blender(&drape.start, dir);
        // Whatever Blender did, the files it left are the run folder's now.
        record(dir, &[SCRIPT_NAME, LOG_NAME, BLEND_NAME, RENDER_NAME])?;
        match outcome.map_err(|e| anyhow::anyhow!("{e}"))? {
            BlenderOutcome::Ran { script, output } => {
                println!("Blender ran {}: wrote {}", script.display(), output.display());
            }
            BlenderOutcome::NotInstalled { message, .. } => println!("{message}"),
        }
    }
    Ok(())
}

/// Add `names` (files in `dir`, dropped where absent) to the folder's manifest, if it has one.
fn record(dir: &Path, names: &[&str]) -> Result<()> {
    let rels: Vec<PathBuf> = names.iter().map(PathBuf::from).collect();
    unseam_io::Manifest::update_in(dir, &rels)?;
    Ok(())
}

/// Run `unseam drape`.
pub fn run(args: Args) -> Result<ExitCode> {
    drape_into(&args.dir, &args.settings, args.quiet, args.blender)?;
    Ok(ExitCode::SUCCESS)
}
