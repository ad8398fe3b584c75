//! The drape of a run folder, start to end: read the folder ([`crate::run_folder`]), assemble
//! ([`crate::assembly`]), draw the pieces in to the body ([`crate::placement::snug`]; the body is
//! [`Body::standard_for`] the garment's height), simulate ([`crate::solver`]),
//! measure ([`crate::measure`]), judge ([`crate::warnings`]), and make the bytes of
//! `garment3d.glb` ([`crate::glb`]) and `drape.png` ([`crate::raster`]) and the report. Writing
//! files is the caller's (the command line writes them atomically).

use crate::assembly::assemble;
use crate::body::Body;
use crate::body_mesh::body_mesh;
use crate::error::DrapeError;
use crate::glb::garment3d_glb;
use crate::measure::measure;
use crate::placement::snug;
use crate::raster::render_drape;
use crate::report::{Constraints, DrapeReport, FORMAT, VERSION, WallTimes};
use crate::run_folder::{RunFolder, read_run_folder};
use crate::sewn::SewnGarment;
use crate::solver::{SolverOptions, simulate};
use crate::warnings::{outcome_warnings, slow_warning};
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

/// Default boundary spacing of the simulation mesh, mm.
pub const DEFAULT_SPACING_MM: f64 = 15.0;
/// The mesh spacing [`SolverOptions::bend_compliance`] is given for, mm: the cross-edge bending
/// constraints' compliance is scaled by (spacing / this)², so that a finer mesh (lighter
/// vertices, more and shorter bending constraints) is not softer in bending.
pub const BEND_REFERENCE_SPACING_MM: f64 = 15.0;

/// Settings of a drape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrapeOptions {
    /// Boundary spacing of the simulation mesh, mm.
    pub spacing_mm: f64,
    /// The solver's settings.
    pub solver: SolverOptions,
    /// Scale the solver's substeps per frame by (15 mm / spacing)², rounded up, for a mesh finer
    /// than 15 mm (see [`BEND_REFERENCE_SPACING_MM`]): one Gauss–Seidel pass per substep
    /// propagates a correction one edge, so a finer mesh needs more passes for the same
    /// stiffness (at 12 mm with 20 substeps a skirt's waistband stretches over the hips and the
    /// skirt falls; with 32 it holds). Off, `solver.substeps` is used as given.
    pub scale_substeps: bool,
    /// Width of each of the three views in `drape.png`, px.
    pub view_width_px: u32,
    /// Height of `drape.png`, px.
    pub view_height_px: u32,
}

impl Default for DrapeOptions {
    fn default() -> Self {
        DrapeOptions {
            spacing_mm: DEFAULT_SPACING_MM,
            solver: SolverOptions::default(),
            scale_substeps: true,
            view_width_px: 480,
            view_height_px: 640,
        }
    }
}

/// A finished drape.
#[derive(Debug, Clone)]
pub struct Drape {
    /// The garment at its 3D start, before sewing (after [`crate::placement::snug`]): what the
    /// Blender path simulates itself.
    pub start: SewnGarment,
    /// The settled garment.
    pub sewn: SewnGarment,
    /// `garment3d.glb`.
    pub glb: Vec<u8>,
    /// `drape.png`.
    pub png: Vec<u8>,
    /// `drape.json`'s content.
    pub report: DrapeReport,
    /// The run folder as read.
    pub run: RunFolder,
}

/// Drape the run folder `dir`; `progress(frame, frames)` is called after each simulated frame.
pub fn drape_folder(
    dir: &Path,
    opts: &DrapeOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<Drape, DrapeError> {
    drape_folder_with(dir, opts, progress, &mut |_| {})
}

/// [`drape_folder`], calling `notice(warning)` as soon as a warning is known before the
/// simulation (a slow simulation, see [`crate::warnings::slow_warning`]) so that it can be shown
/// while the simulation runs; every warning is also in the report.
pub fn drape_folder_with(
    dir: &Path,
    opts: &DrapeOptions,
    progress: &mut dyn FnMut(u64, u64),
    notice: &mut dyn FnMut(&str),
) -> Result<Drape, DrapeError> {
    if !(opts.spacing_mm.is_finite() && opts.spacing_mm >= 2.0) {
        return Err(DrapeError::Options(format!(
            "the drape mesh spacing must be at least 2 mm, got {}",
            opts.spacing_mm
        )));
    }
    if !(16..=4096).contains(&opts.view_width_px) || !(16..=4096).contains(&opts.view_height_px) {
        return Err(DrapeError::Options("drape.png views must be 16–4096 px".into()));
    }
    opts.solver.validate()?;
    let t0 = Instant::now();
    let run = read_run_folder(dir)?;
    let t_read = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let assembled = assemble(&run, opts.spacing_mm)?;
    let mut sewn = assembled.sewn;
    let body = Body::standard_for(garment_top(&sewn));
    let mut start: Vec<Vec<[f64; 3]>> = sewn.pieces.iter().map(|p| p.position.clone()).collect();
    let names: Vec<String> = sewn.pieces.iter().map(|p| p.name.clone()).collect();
    snug(&mut start, &names, &body)?;
    for (p, s) in sewn.pieces.iter_mut().zip(start) {
        p.position = s;
    }
    let start = sewn.clone();
    let t_assembly = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let mut solver = opts.solver;
    let fineness = BEND_REFERENCE_SPACING_MM / opts.spacing_mm;
    solver.bend_compliance /= fineness * fineness;
    if opts.scale_substeps && fineness > 1.0 {
        let scaled = (solver.substeps as f64 * fineness * fineness).ceil();
        solver.substeps = scaled.min(1000.0) as u32;
    }
    let vertices: usize = sewn.pieces.iter().map(|p| p.position.len()).sum();
    let mut warnings = Vec::new();
    if let Some(w) = slow_warning(
        opts.spacing_mm,
        vertices,
        solver.substeps,
        solver.frames() * solver.substeps as u64,
    ) {
        notice(&w);
        warnings.push(w);
    }
    let start_top_m = garment_top(&start);
    let stats = simulate(&mut sewn, &body, &solver, progress)?;
    let top_m = garment_top(&sewn);
    let t_sim = t2.elapsed().as_secs_f64();
    let t3 = Instant::now();
    let measures = measure(&sewn);
    let pngs: Vec<Result<Vec<u8>, DrapeError>> = run
        .textures
        .par_iter()
        .zip(&run.frames)
        .zip(&run.stems)
        .map(|((t, f), stem)| {
            let dpi = f.dpi() * t.width as f64 / f.width_px.max(1) as f64;
            unseam_render::encode_png(&t.rgba, t.width, t.height, dpi, stem).map_err(|e| {
                DrapeError::Encode { what: format!("the texture of {stem}"), reason: e.to_string() }
            })
        })
        .collect();
    let pngs = pngs.into_iter().collect::<Result<Vec<_>, _>>()?;
    let proxy = body_mesh(&body);
    let glb = garment3d_glb(&sewn, &pngs, Some(&proxy));
    let (rgba, w, h) =
        render_drape(&sewn, &run.textures, Some(&proxy), opts.view_width_px, opts.view_height_px);
    let png = unseam_render::encode_png(&rgba, w, h, 96.0, "drape")
        .map_err(|e| DrapeError::Encode { what: "drape.png".into(), reason: e.to_string() })?;
    let t_export = t3.elapsed().as_secs_f64();
    let unplaced = run.garment.pieces.iter().filter(|p| p.placement.is_none()).count();
    let (fell, outcome) = outcome_warnings(
        &measures,
        assembled.arrangement,
        unplaced,
        sewn.pieces.len(),
        start_top_m,
        top_m,
    );
    warnings.extend(outcome);
    let report = DrapeReport {
        format: FORMAT,
        version: VERSION,
        garment: run.garment.name.clone(),
        pieces: sewn.pieces.len(),
        spacing_mm: opts.spacing_mm,
        arrangement: assembled.arrangement.name(),
        body: "standard",
        vertices,
        constraints: Constraints {
            stretch: stats.stretch_constraints,
            bending: stats.bend_constraints,
            seams: stats.seam_constraints,
        },
        frames: stats.frames,
        substeps_per_frame: solver.substeps,
        iterations: stats.substeps,
        simulated_s: stats.simulated_seconds,
        start_top_m,
        top_m,
        fell,
        warnings,
        measures,
        wall_time_s: WallTimes {
            read: t_read,
            assembly: t_assembly,
            simulation: t_sim,
            export: t_export,
            total: t0.elapsed().as_secs_f64(),
        },
    };
    Ok(Drape { start, sewn, glb, png, report, run })
}

/// Height of a garment's highest vertex, m (−∞ without vertices).
fn garment_top(g: &SewnGarment) -> f64 {
    g.pieces.iter().flat_map(|p| p.position.iter().map(|q| q[1])).fold(f64::NEG_INFINITY, f64::max)
}
