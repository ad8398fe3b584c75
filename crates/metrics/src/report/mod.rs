//! The report files every run writes (and `unseam check --write-report` rewrites):
//! `report.json` (metrics, per-stage timings, warnings, settings), `report.html` (static, no
//! network: the summary tables, the seam strips and the heat maps), `strips/<seam>.png` and
//! `heatmaps/<piece>.png`. The files are returned as (relative path, bytes) so the caller
//! decides where and how (atomically) to write them.

mod heatmap;
mod html;
mod raster;
mod strip;

pub use heatmap::{CONFORMAL_TOP, conformal_colour, heat_map};
pub use raster::{Canvas, colormap};
pub use strip::{StripSide, seam_strip};

use crate::boundary::MeshBoundary;
use crate::distortion::triangle_distortion;
use crate::metrics::Metrics;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use unseam_garment::Garment;
use unseam_param::Parameterization;
use unseam_wallpaper::{Group, Tile};

/// What the run did besides producing the parameterization.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct RunInfo {
    /// Wall time of each stage, seconds, in stage order.
    pub timings_s: Vec<(String, f64)>,
    /// Warnings (from loading, meshing, the method), already formatted.
    pub warnings: Vec<String>,
    /// The settings the run used (method, tile, dpi, …), as given.
    pub settings: serde_json::Value,
}

/// The content of `report.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// Always `unseam-report`.
    pub format: String,
    /// Format version, 1.
    pub version: u32,
    /// Garment name.
    pub garment: String,
    /// Every metric.
    pub metrics: Metrics,
    /// Wall time of each stage, seconds.
    pub timings_s: Vec<(String, f64)>,
    /// Warnings.
    pub warnings: Vec<String>,
    /// Settings.
    pub settings: serde_json::Value,
}

/// The `report.json` text.
pub fn report_json(garment: &Garment, metrics: &Metrics, run: &RunInfo) -> String {
    let report = Report {
        format: "unseam-report".into(),
        version: 1,
        garment: garment.name.clone(),
        metrics: metrics.clone(),
        timings_s: run.timings_s.clone(),
        warnings: run.warnings.clone(),
        settings: run.settings.clone(),
    };
    // Non-finite numbers serialise as null; nothing else can fail for these types.
    serde_json::to_string_pretty(&report).unwrap_or_default()
}

/// File name of a seam's strip, relative to the output folder.
pub fn strip_path(seam_name: &str) -> PathBuf {
    PathBuf::from("strips").join(format!("{seam_name}.png"))
}

/// File name of a piece's heat map, relative to the output folder.
pub fn heat_map_path(piece_name: &str) -> PathBuf {
    PathBuf::from("heatmaps").join(format!("{piece_name}.png"))
}

/// Every report file, as (path relative to the output folder, bytes), in a fixed order:
/// report.json, strips in seam order, heat maps in piece order, report.html.
pub fn report_files(
    garment: &Garment,
    param: &Parameterization,
    _group: &Group,
    tile: &Tile,
    metrics: &Metrics,
    run: &RunInfo,
) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files =
        vec![(PathBuf::from("report.json"), report_json(garment, metrics, run).into_bytes())];
    let sides: Vec<Option<(&unseam_param::PieceParam, MeshBoundary)>> = garment
        .pieces
        .iter()
        .map(|p| param.piece(&p.name).map(|pp| (pp, MeshBoundary::new(pp))))
        .collect();
    let valid = param.check().is_ok();
    let mut strips = Vec::new();
    if valid {
        for seam in &garment.seams {
            let name = format!("{}~{}", garment.segment_name(seam.a), garment.segment_name(seam.b));
            let side =
                |i: usize| sides[i].as_ref().map(|(p, b)| StripSide { param: p, boundary: b });
            if let (Some(a), Some(b)) = (side(seam.a.piece), side(seam.b.piece)) {
                let canvas = seam_strip(garment, seam, a, b, tile, param.tile_mm);
                files.push((strip_path(&name), canvas.png()));
                strips.push(name);
            }
        }
    }
    let mut maps = Vec::new();
    if valid {
        for (p, side) in garment.pieces.iter().zip(&sides) {
            if let Some((pp, _)) = side {
                let tris = triangle_distortion(pp, param.tile_mm);
                files.push((heat_map_path(&p.name), heat_map(pp, &tris).png()));
                maps.push(p.name.clone());
            }
        }
    }
    let page = html::report_html(garment, metrics, run, &strips, &maps);
    files.push((PathBuf::from("report.html"), page.into_bytes()));
    files
}
