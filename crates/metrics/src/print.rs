//! [`PrintMetrics`]: the fidelity of the print to the designer's intent — direction against the
//! grain, size, mirror-pair symmetry, irregular vertices and cone singularities — assembled per
//! piece from `print_direction.rs` and `vertex_angles.rs`, plus the garment-wide worst values
//! `unseam check` judges. `docs/output.md` describes each field.
//!
//! Invariants: `pieces` is in garment order (pieces with a parameterization only); `cones`
//! holds the first [`MAX_CONES_LISTED`] cones in piece and vertex order and `cones_total`
//! counts them all; shares are in [0, 1] (0 when there is nothing to count).

use crate::distortion::{count_flips, triangle_distortion};
use crate::print_direction::{MirrorPair, PiecePrint, mirror_pairs, piece_print};
use crate::vertex_angles::{Cone, vertex_angles};
use serde::{Deserialize, Serialize};
use unseam_garment::Piece;
use unseam_param::PieceParam;

/// At most this many cones are listed (all are counted).
pub const MAX_CONES_LISTED: usize = 100;

/// Print direction, size and singularities of the whole garment.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PrintMetrics {
    /// Rotation order n of the group: angles are modulo 360°/n.
    pub rotation_order: u32,
    /// One entry per measured piece, in garment order.
    pub pieces: Vec<PieceFidelity>,
    /// Mirror pairs (`mirror_of`), in garment order of the piece naming its partner.
    pub pairs: Vec<MirrorPair>,
    /// Largest |rotation_deg| over the pieces.
    pub rotation_max_abs_deg: f64,
    /// Largest spread_deg over the pieces.
    pub spread_max_deg: f64,
    /// Smallest scale_p05 over the pieces (1 when there are none).
    pub scale_p05_min: f64,
    /// Smallest scale of any triangle (1 when there are none).
    pub scale_min: f64,
    /// Share of the total mesh area whose scale is outside [0.8, 1.25].
    pub scale_outside: f64,
    /// Largest rotation asymmetry over the mirror pairs, degrees.
    pub pair_asymmetry_max_deg: f64,
    /// Largest scale difference over the mirror pairs, percent.
    pub pair_scale_difference_max_pct: f64,
    /// Interior mesh vertices, all pieces.
    pub interior_vertices: usize,
    /// Of them, those whose pattern angle sum is off 360° by more than 1°.
    pub irregular_vertices: usize,
    /// irregular_vertices / interior_vertices.
    pub irregular_share: f64,
    /// Number of cone singularities.
    pub cones_total: usize,
    /// The first cones (at most 100).
    pub cones: Vec<Cone>,
}

/// One piece's print figures: direction and size, and its vertices.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PieceFidelity {
    /// Direction and size.
    #[serde(flatten)]
    pub print: PiecePrint,
    /// Interior mesh vertices.
    pub interior_vertices: usize,
    /// Of them, irregular ones.
    pub irregular_vertices: usize,
    /// irregular / interior.
    pub irregular_share: f64,
    /// Cone singularities in this piece.
    pub cones: usize,
}

fn share(part: usize, whole: usize) -> f64 {
    if whole > 0 { part as f64 / whole as f64 } else { 0.0 }
}

/// The print figures of the measured pieces (garment piece, its parameterization), for the
/// group's rotation order `n`. `garment_pieces` gives the mirror pairs.
pub fn print_metrics(
    garment_pieces: &[Piece],
    measured: &[(&Piece, &PieceParam)],
    tile_mm: f64,
    n: u32,
) -> PrintMetrics {
    let mut out = PrintMetrics { rotation_order: n, ..Default::default() };
    let (mut outside_area, mut area) = (0.0, 0.0);
    for &(piece, pp) in measured {
        let tris = triangle_distortion(pp, tile_mm);
        let (_, _, orientation) = count_flips(&tris);
        let print = piece_print(piece, pp, &tris, orientation, n);
        let angles = vertex_angles(pp, orientation, n);
        let piece_area: f64 = tris.iter().map(|t| t.area_mm2).sum();
        outside_area += print.scale_outside * piece_area;
        area += piece_area;
        out.interior_vertices += angles.interior;
        out.irregular_vertices += angles.irregular;
        out.cones_total += angles.cones.len();
        let room = MAX_CONES_LISTED.saturating_sub(out.cones.len());
        out.cones.extend(angles.cones.iter().take(room).cloned());
        out.pieces.push(PieceFidelity {
            print,
            interior_vertices: angles.interior,
            irregular_vertices: angles.irregular,
            irregular_share: share(angles.irregular, angles.interior),
            cones: angles.cones.len(),
        });
    }
    let prints: Vec<PiecePrint> = out.pieces.iter().map(|p| p.print.clone()).collect();
    out.pairs = mirror_pairs(garment_pieces, &prints, n);
    summarise(&mut out, outside_area, area);
    out
}

/// The garment-wide worst values.
fn summarise(out: &mut PrintMetrics, outside_area: f64, area: f64) {
    let (mut p05, mut min) = (f64::INFINITY, f64::INFINITY);
    for p in out.pieces.iter().map(|p| &p.print) {
        out.rotation_max_abs_deg = out.rotation_max_abs_deg.max(p.rotation_deg.abs());
        out.spread_max_deg = out.spread_max_deg.max(p.spread_deg);
        p05 = p05.min(p.scale_p05);
        min = min.min(p.scale_min);
    }
    out.scale_p05_min = if p05.is_finite() { p05 } else { 1.0 };
    out.scale_min = if min.is_finite() { min } else { 1.0 };
    for q in &out.pairs {
        out.pair_asymmetry_max_deg = out.pair_asymmetry_max_deg.max(q.rotation_asymmetry_deg);
        out.pair_scale_difference_max_pct =
            out.pair_scale_difference_max_pct.max(q.scale_difference_pct);
    }
    out.scale_outside = if area > 0.0 { outside_area / area } else { 0.0 };
    out.irregular_share = share(out.irregular_vertices, out.interior_vertices);
}
