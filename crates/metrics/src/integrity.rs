//! Integrity of a run: does the parameterization belong to the garment, whole and unaltered in
//! shape? Recomputed from `garment.unseam.json` and `parameterization.json` alone (with the
//! run's dpi from `job.toml` when known), so a file edited by hand — or by a broken method —
//! cannot pass `unseam check` on its seams alone. `docs/parameterization.md` lists the rules:
//!
//! 1. **every garment piece present exactly once** in the parameterization, and no other piece;
//! 2. **coverage**: mesh area / exact piece area within [`MAX_COVERAGE_ERROR`] of 1 (the meshes
//!    of the shared garments measure within 1e-4; half the triangles removed gives ≈ 0.5);
//! 3. **boundary fidelity**: both directions of the Hausdorff distance between the mesh boundary
//!    and the piece's exact curves at most [`MAX_BOUNDARY_MM`] (measured ≤ 0.1 mm; a piece
//!    meshed as another piece of other shape, e.g. after two names are swapped, is off by
//!    centimetres);
//! 4. **orientation**: every triangle counter-clockwise in mm, the parameterization's contract
//!    (a triangle flipped together with its pattern points keeps its print but turns clockwise);
//! 5. **plausible print size**: `tile_mm` finite, at most [`MAX_TILE_MM`], and at least
//!    [`MIN_TILE_PX`] printed pixels at the run's dpi (at [`MAX_DPI`] when the dpi is unknown);
//!    the dpi in (0, [`MAX_DPI`]] — the limits `unseam run` itself applies.
//!
//! Coverage and boundary fidelity are the [`PieceMetrics`](crate::PieceMetrics) numbers of
//! [`evaluate`](crate::evaluate); this module judges them and adds the rest.

use crate::Metrics;
use unseam_garment::Garment;
use unseam_param::Parameterization;

/// Largest |mesh area / piece area − 1|.
pub const MAX_COVERAGE_ERROR: f64 = 0.01;
/// Largest distance between the mesh boundary and the exact outline, either way, mm.
pub const MAX_BOUNDARY_MM: f64 = 1.0;
/// Fewest printed pixels per tile (as `unseam run` requires).
pub const MIN_TILE_PX: f64 = 8.0;
/// Highest dpi (as `unseam run` allows).
pub const MAX_DPI: f64 = 1200.0;
/// Largest tile, mm (100 m: no garment is printed with a larger repeat).
pub const MAX_TILE_MM: f64 = 100_000.0;

/// One broken rule, naming the piece or the field.
#[derive(Debug, Clone, PartialEq)]
pub enum Violation {
    /// A garment piece without a mesh.
    MissingPiece(String),
    /// A garment piece meshed more than once.
    DuplicatePiece {
        /// Piece.
        piece: String,
        /// How many meshes carry its name.
        count: usize,
    },
    /// A mesh whose name is no piece of the garment.
    UnknownPiece(String),
    /// Mesh area / piece area too far from 1.
    Coverage {
        /// Piece.
        piece: String,
        /// The ratio.
        coverage: f64,
    },
    /// Mesh boundary too far from the piece's outline.
    Boundary {
        /// Piece.
        piece: String,
        /// Outline → mesh boundary, mm.
        curve_to_mesh_mm: f64,
        /// Mesh boundary → outline, mm.
        mesh_to_curve_mm: f64,
    },
    /// Triangles clockwise (or of no area) in mm.
    Orientation {
        /// Piece.
        piece: String,
        /// How many.
        count: usize,
        /// The first one's index.
        first: usize,
    },
    /// `tile_mm` implausible.
    TileMm {
        /// The value.
        tile_mm: f64,
        /// Why.
        reason: String,
    },
    /// The dpi implausible.
    Dpi(f64),
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Violation::MissingPiece(p) => {
                write!(f, "piece '{p}' has no mesh in the parameterization")
            }
            Violation::DuplicatePiece { piece, count } => {
                write!(f, "piece '{piece}' appears {count} times in the parameterization")
            }
            Violation::UnknownPiece(p) => {
                write!(f, "the parameterization has a piece '{p}' that the garment has not")
            }
            Violation::Coverage { piece, coverage } => write!(
                f,
                "piece '{piece}': the mesh covers {:.1} % of the piece's area (allowed {:.0} ± {:.0} %)",
                100.0 * coverage,
                100.0,
                100.0 * MAX_COVERAGE_ERROR
            ),
            Violation::Boundary { piece, curve_to_mesh_mm, mesh_to_curve_mm } => write!(
                f,
                "piece '{piece}': the mesh boundary is {:.2} mm from the piece's outline (outline \
                 to mesh {curve_to_mesh_mm:.2} mm, mesh to outline {mesh_to_curve_mm:.2} mm; \
                 allowed {MAX_BOUNDARY_MM} mm): the mesh is not this piece's",
                curve_to_mesh_mm.max(*mesh_to_curve_mm)
            ),
            Violation::Orientation { piece, count, first } => write!(
                f,
                "piece '{piece}': {count} triangle(s) clockwise or of no area in mm (first: \
                 triangle {first}); every triangle must be counter-clockwise"
            ),
            Violation::TileMm { tile_mm, reason } => write!(f, "tile_mm {tile_mm}: {reason}"),
            Violation::Dpi(dpi) => write!(f, "dpi {dpi} is not in (0, {MAX_DPI}]"),
        }
    }
}

/// Every broken rule of the module doc, pieces in garment order. `metrics` is
/// [`evaluate`](crate::evaluate) of the same garment and parameterization; `dpi` the run's, if
/// known.
pub fn check_integrity(
    garment: &Garment,
    param: &Parameterization,
    metrics: &Metrics,
    dpi: Option<f64>,
) -> Vec<Violation> {
    let mut found = piece_set(garment, param);
    for pm in &metrics.pieces {
        // Written so that NaN fails too.
        let covered = (pm.coverage - 1.0).abs() <= MAX_COVERAGE_ERROR;
        let on_outline =
            pm.curve_to_mesh_mm <= MAX_BOUNDARY_MM && pm.mesh_to_curve_mm <= MAX_BOUNDARY_MM;
        if !covered {
            found.push(Violation::Coverage { piece: pm.name.clone(), coverage: pm.coverage });
        }
        if !on_outline {
            found.push(Violation::Boundary {
                piece: pm.name.clone(),
                curve_to_mesh_mm: pm.curve_to_mesh_mm,
                mesh_to_curve_mm: pm.mesh_to_curve_mm,
            });
        }
    }
    found.extend(orientation(param));
    found.extend(print_size(param.tile_mm(), dpi));
    found
}

/// Rule 1: each garment piece once, nothing else.
fn piece_set(garment: &Garment, param: &Parameterization) -> Vec<Violation> {
    let mut found = Vec::new();
    for gp in &garment.pieces {
        match param.pieces().iter().filter(|p| p.name() == gp.name).count() {
            0 => found.push(Violation::MissingPiece(gp.name.clone())),
            1 => {}
            count => found.push(Violation::DuplicatePiece { piece: gp.name.clone(), count }),
        }
    }
    let mut unknown: Vec<&str> = param
        .pieces()
        .iter()
        .map(|p| p.name())
        .filter(|n| !garment.pieces.iter().any(|g| g.name == *n))
        .collect();
    unknown.dedup();
    found.extend(unknown.into_iter().map(|n| Violation::UnknownPiece(n.to_string())));
    found
}

/// Rule 4: counter-clockwise triangles (signed area > 0 in mm).
fn orientation(param: &Parameterization) -> Vec<Violation> {
    param
        .pieces()
        .iter()
        .filter_map(|p| {
            let bad: Vec<usize> = (0..p.triangles().len())
                .filter(|&t| {
                    let [a, b, c] = p.triangle_xy(t);
                    let ccw = (b - a).cross(c - a) > 0.0;
                    !ccw
                })
                .collect();
            let first = *bad.first()?;
            Some(Violation::Orientation { piece: p.name().to_string(), count: bad.len(), first })
        })
        .collect()
}

/// Rule 5: the tile and the dpi.
fn print_size(tile_mm: f64, dpi: Option<f64>) -> Vec<Violation> {
    let mut found = Vec::new();
    if let Some(d) = dpi.filter(|d| !(d.is_finite() && *d > 0.0 && *d <= MAX_DPI)) {
        found.push(Violation::Dpi(d));
    }
    let at_dpi = dpi.filter(|d| d.is_finite() && *d > 0.0 && *d <= MAX_DPI).unwrap_or(MAX_DPI);
    let px = tile_mm * at_dpi / 25.4;
    let reason = if !(tile_mm.is_finite() && tile_mm > 0.0) {
        Some("not a positive number".to_string())
    } else if tile_mm > MAX_TILE_MM {
        Some(format!("larger than {MAX_TILE_MM} mm"))
    } else if px < MIN_TILE_PX {
        Some(format!(
            "only {px:.3} px at {at_dpi} dpi; a printed tile has at least {MIN_TILE_PX} px"
        ))
    } else {
        None
    };
    found.extend(reason.map(|reason| Violation::TileMm { tile_mm, reason }));
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn print_size_rules() {
        assert!(print_size(60.0, Some(150.0)).is_empty());
        assert!(print_size(60.0, None).is_empty());
        assert!(matches!(print_size(1e-9, None)[..], [Violation::TileMm { .. }]));
        assert!(matches!(print_size(1.0, Some(150.0))[..], [Violation::TileMm { .. }]));
        assert!(matches!(print_size(1e9, None)[..], [Violation::TileMm { .. }]));
        assert!(matches!(print_size(60.0, Some(f64::NAN))[..], [Violation::Dpi(_)]));
        assert!(matches!(print_size(60.0, Some(5000.0))[..], [Violation::Dpi(_)]));
    }
}
