//! `drape.json`: what the drape did and how well the garment is sewn — the measurements of
//! [`crate::measure`], the mesh and solver sizes, and wall times (so the file, unlike
//! `garment3d.glb` and `drape.png`, differs between runs in its `wall_time_s` only).

use crate::measure::Measures;
use serde::Serialize;

/// Format name written into `drape.json`.
pub const FORMAT: &str = "unseam-drape";
/// Format version.
pub const VERSION: u32 = 1;

/// Wall time of each stage, s.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WallTimes {
    /// Reading the run folder (garment, parameterization, piece prints).
    pub read: f64,
    /// Meshing, placing and drawing in the pieces.
    pub assembly: f64,
    /// The cloth simulation.
    pub simulation: f64,
    /// Measurements, glb and render.
    pub export: f64,
    /// Everything.
    pub total: f64,
}

/// The report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DrapeReport {
    /// Always [`FORMAT`].
    pub format: &'static str,
    /// Always [`VERSION`].
    pub version: u32,
    /// Garment name.
    pub garment: String,
    /// Pieces.
    pub pieces: usize,
    /// Boundary spacing of the simulation mesh, mm.
    pub spacing_mm: f64,
    /// Where the 3D start came from: `garmentcode` or `cylinder`.
    pub arrangement: &'static str,
    /// Body proxy used.
    pub body: &'static str,
    /// Mesh vertices.
    pub vertices: usize,
    /// Stretch / bending / seam constraints.
    pub constraints: Constraints,
    /// Frames simulated.
    pub frames: u64,
    /// Substeps per frame.
    pub substeps_per_frame: u32,
    /// Solver iterations in all (one Gauss–Seidel pass per substep).
    pub iterations: u64,
    /// Simulated time, s.
    pub simulated_s: f64,
    /// Height of the garment's top (its highest vertex) at the 3D start, after drawing in, m.
    pub start_top_m: f64,
    /// Height of the settled garment's top, m.
    pub top_m: f64,
    /// The garment fell off the body proxy (see [`crate::warnings`]).
    pub fell: bool,
    /// What the drape warns about, each saying what to do (see [`crate::warnings`]); empty
    /// when the drape looks right.
    pub warnings: Vec<String>,
    /// The settled garment's measurements.
    #[serde(flatten)]
    pub measures: Measures,
    /// Wall times, s.
    pub wall_time_s: WallTimes,
}

/// Constraint counts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Constraints {
    /// One per mesh edge.
    pub stretch: usize,
    /// One per interior edge.
    pub bending: usize,
    /// One per seam vertex pair.
    pub seams: usize,
}

impl DrapeReport {
    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self)
            .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"));
        s.push('\n');
        s
    }

    /// The `WARNING: …` lines the command prints after the summary, one per warning.
    pub fn warning_lines(&self) -> Vec<String> {
        self.warnings.iter().map(|w| format!("WARNING: {w}")).collect()
    }

    /// The one-line summary the command prints.
    pub fn summary(&self) -> String {
        format!(
            "{}: {} pieces, {} triangles, {} iterations; seam gap max {:.3} mm, \
             stretch p95 {:.2} % (max {:.1} %), {} inverted triangles; {:.2} s (simulation {:.2} s)",
            self.garment,
            self.pieces,
            self.measures.triangles,
            self.iterations,
            self.measures.seam_gap_max_mm,
            100.0 * self.measures.stretch_p95,
            100.0 * self.measures.stretch_max,
            self.measures.inverted_triangles,
            self.wall_time_s.total,
            self.wall_time_s.simulation
        )
    }
}
