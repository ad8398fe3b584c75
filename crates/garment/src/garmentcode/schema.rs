//! The JSON shape of a GarmentCode (pygarment 2.0.2) specification, as far as unseam reads it
//! (FORMAT.md §1–§3, §6). Fields unseam does not use (`panel_order`, `parameters`, labels) are
//! ignored. Curvatures and stitches are kept as raw JSON and decoded by the importer, which can
//! then name the panel, edge or stitch in its message.

use serde::Deserialize;
use std::collections::BTreeMap;

/// The whole file.
#[derive(Deserialize)]
pub struct GcFile {
    /// Panels and stitches.
    pub pattern: GcPattern,
    /// Units and coordinate conventions.
    #[serde(default)]
    pub properties: GcProperties,
}

/// `pattern`.
#[derive(Deserialize)]
pub struct GcPattern {
    /// Panels by name. A `BTreeMap`, so everything downstream runs in name order whatever the
    /// (unstable) key order in the file.
    pub panels: BTreeMap<String, GcPanel>,
    /// Stitches, each `[side, side]` or `[side, side, "right_wrong"]`.
    #[serde(default)]
    pub stitches: Vec<Vec<serde_json::Value>>,
}

/// `properties`.
#[derive(Deserialize, Default)]
pub struct GcProperties {
    /// File units per metre (100 = cm).
    pub units_in_meter: Option<f64>,
    /// `"relative"` (GarmentCode output) or `"absolute"` (old templates; not read).
    pub curvature_coords: Option<String>,
}

/// One panel.
#[derive(Deserialize)]
pub struct GcPanel {
    /// World position of the local origin, file units.
    #[serde(default)]
    pub translation: [f64; 3],
    /// Euler angles, degrees (intrinsic XYZ).
    #[serde(default)]
    pub rotation: [f64; 3],
    /// Panel-local 2D vertices, file units, y up.
    pub vertices: Vec<[f64; 2]>,
    /// The boundary loop.
    pub edges: Vec<GcEdge>,
}

/// One edge.
#[derive(Deserialize)]
pub struct GcEdge {
    /// Indices of the start and end vertex.
    pub endpoints: [usize; 2],
    /// None (a line), `{"type", "params"}`, or the legacy `[u, v]` quadratic.
    #[serde(default)]
    pub curvature: Option<serde_json::Value>,
}
