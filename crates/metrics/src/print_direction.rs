//! Print direction and size per piece: which way the print's "up" runs against the piece's
//! grain, how much that direction wanders over the piece, how large the motif prints, and how
//! the two pieces of a mirror pair (`mirror_of`) compare.
//!
//! Per triangle, J = d(uv)/d(xy) × tile_mm (the nominal map has singular values 1).
//!
//! - **Rotation.** θ = −atan2(J₁₀ − J₀₁, J₀₀ + J₁₁), the angle of the rotation in J's polar
//!   decomposition, negated: for J = R(−φ) the print's up (the fabric direction J⁻¹(0, 1)) is
//!   turned by φ counter-clockwise from the piece's +y, and θ = φ. The piece's deviation is
//!   φ_t = θ_t − grain angle (`Piece::grain_angle`, same convention: counter-clockwise from +y).
//! - **Mirrored triangles and pieces.** Where the map reverses orientation (det J < 0) the
//!   print is a mirror image, compared as the mirror of the piece: J ← J·diag(−1, 1) with the
//!   grain mirrored with it (angle −α) gives θ′ − (−α), measured in the *mirrored* piece's
//!   frame, where counter-clockwise is the piece's clockwise; it is turned back into the piece's
//!   own sense by negating it: φ = −(θ(J·diag(−1, 1)) + α) = θ(diag(−1, 1)·J) − α (conjugation
//!   by a reflection negates a rotation angle). So a mirrored print whose up is 10°
//!   counter-clockwise of the grain reports +10°, as a plain one does, and a piece printed as the
//!   exact mirror image of its partner reports the opposite deviation — which is what makes a
//!   symmetric pair's asymmetry 0. This is done per triangle (a flipped triangle inside a plain
//!   piece gets its mirror image's direction, not the meaningless angle of a reflection); a
//!   piece is reported `mirrored` when det J < 0 on most of its area (the majority of
//!   [`count_flips`](crate::count_flips)). Under every group with reflections but p31m the
//!   left–right mirror is a symmetry of the print, so the mirror image *is* the print; under
//!   p31m it is the print turned by 60°.
//! - **Per piece**, with n the group's rotation order (360°/n is the print's rotational
//!   period): the area-weighted circular mean of φ modulo 360°/n, arg(Σ area·e^{i n φ}) / n,
//!   reported in (−180°/n, 180°/n]; the spread is the area-weighted p95 of |φ − mean| wrapped
//!   to the same interval. Triangles without a Jacobian or with scale 0 carry no direction and
//!   are left out.
//! - **Scale** √(σ₁σ₂) of J (1 = the tile at its size; below 1 the motif prints larger):
//!   area-weighted p05, p50 and minimum, and the area share outside [`SCALE_RANGE`]. (The
//!   conformal ratio stays in [`PieceMetrics::conformal`](crate::PieceMetrics).)
//! - **Mirror pairs** (a piece and the piece its `mirror_of` names): rotation asymmetry
//!   |wrap(mean_a + mean_b)| modulo 360°/n — 0 when one is the mirror image of the other — and
//!   the relative difference of the scale medians, 100·|m_a − m_b| / ((m_a + m_b)/2) %.
//!
//! Invariants: every angle is finite and within (−180°/n, 180°/n] (spread and asymmetry within
//! [0, 180°/n]); a piece with no usable triangle reports zeros and `measured_area_mm2` 0.

use crate::distortion::TriangleDistortion;
use crate::stats::Weighted;
use serde::{Deserialize, Serialize};
use unseam_garment::Piece;
use unseam_geom::Linear2;
use unseam_param::PieceParam;

/// Scales inside this range count as the tile at about its size ([`PiecePrint::scale_outside`]).
pub const SCALE_RANGE: (f64, f64) = (0.8, 1.25);

/// Direction and size of the print on one piece.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PiecePrint {
    /// Piece name.
    pub name: String,
    /// The piece is printed mirrored (its map reverses orientation on most of its area).
    pub mirrored: bool,
    /// The piece's grain, degrees counter-clockwise from +y.
    pub grain_deg: f64,
    /// The print's up relative to the grain, degrees counter-clockwise, modulo 360°/n, in
    /// (−180°/n, 180°/n] (area-weighted circular mean).
    pub rotation_deg: f64,
    /// Area-weighted p95 of the deviation from that mean, degrees.
    pub spread_deg: f64,
    /// Area-weighted 5th percentile of the scale √(σ₁σ₂).
    pub scale_p05: f64,
    /// Area-weighted median of the scale.
    pub scale_p50: f64,
    /// Smallest scale of any triangle.
    pub scale_min: f64,
    /// Share of the piece's mesh area whose scale is outside [0.8, 1.25].
    pub scale_outside: f64,
    /// The area the direction was measured on, mm² (triangles with a Jacobian and scale > 0).
    pub measured_area_mm2: f64,
}

/// Two pieces cut as mirror images of each other (`mirror_of`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MirrorPair {
    /// The piece that names its partner.
    pub piece: String,
    /// The partner it mirrors.
    pub mirror_of: String,
    /// |rotation_a + rotation_b| wrapped modulo 360°/n, degrees (0 = symmetric).
    pub rotation_asymmetry_deg: f64,
    /// Relative difference of the two scale medians, percent.
    pub scale_difference_pct: f64,
}

/// θ of the module doc, radians: the polar decomposition's rotation angle, negated.
pub fn rotation_angle(j: &Linear2) -> f64 {
    let (j00, j01, j10, j11) = (j.col_x.x, j.col_y.x, j.col_x.y, j.col_y.y);
    -(j10 - j01).atan2(j00 + j11)
}

/// `x` wrapped into (−period/2, period/2].
pub fn wrap(x: f64, period: f64) -> f64 {
    x - period * ((x - 0.5 * period) / period).ceil()
}

/// The deviation φ of one triangle from the grain (radians, unwrapped), or `None` when the
/// triangle has no Jacobian. A triangle whose map reverses orientation is compared as its mirror
/// image (module doc).
fn deviation(pp: &PieceParam, t: usize, grain: f64) -> Option<f64> {
    let j = pp.jacobian(t)?;
    let j = if j.det() < 0.0 { mirror_left_right(&j) } else { j };
    Some(rotation_angle(&j) - grain)
}

/// diag(−1, 1)·J: the print mirrored left–right, which keeps its up.
fn mirror_left_right(j: &Linear2) -> Linear2 {
    Linear2::new(-j.col_x.x, -j.col_y.x, j.col_x.y, j.col_y.y)
}

/// The area-weighted circular mean of `angles` (radians) modulo `period`, wrapped into
/// (−period/2, period/2], and the weighted p95 of the wrapped deviations from it. `None` when
/// no angle carries weight.
pub fn circular_mean_and_spread(angles: &[(f64, f64)], period: f64) -> Option<(f64, f64)> {
    let k = std::f64::consts::TAU / period;
    let (mut sx, mut sy) = (0.0, 0.0);
    for &(a, w) in angles {
        sx += w * (k * a).cos();
        sy += w * (k * a).sin();
    }
    if sx == 0.0 && sy == 0.0 {
        return None;
    }
    let mean = wrap(sy.atan2(sx) / k, period);
    let dev: Vec<(f64, f64)> =
        angles.iter().map(|&(a, w)| (wrap(a - mean, period).abs(), w)).collect();
    let spread = Weighted::new(&dev).map_or(0.0, |d| d.quantile(0.95));
    Some((mean, spread))
}

/// Direction and size of the print on one piece. `tris` are the piece's
/// [`triangle_distortion`](crate::triangle_distortion)s, `orientation` its majority (−1 =
/// mirrored), `n` the group's rotation order.
pub fn piece_print(
    piece: &Piece,
    pp: &PieceParam,
    tris: &[TriangleDistortion],
    orientation: i8,
    n: u32,
) -> PiecePrint {
    let period = std::f64::consts::TAU / f64::from(n.max(1));
    let mirrored = orientation < 0;
    let grain = piece.grain_angle();
    let angles: Vec<(f64, f64)> = tris
        .iter()
        .enumerate()
        .filter(|(_, d)| d.scale > 0.0 && d.scale.is_finite())
        .filter_map(|(t, d)| Some((deviation(pp, t, grain)?, d.area_mm2)))
        .collect();
    let measured_area_mm2 = angles.iter().map(|a| a.1).sum();
    let (mean, spread) = circular_mean_and_spread(&angles, period).unwrap_or((0.0, 0.0));
    let scale: Vec<(f64, f64)> = tris.iter().map(|t| (t.scale, t.area_mm2)).collect();
    let w = Weighted::new(&scale);
    let q = |f: &dyn Fn(&Weighted) -> f64| w.as_ref().map_or(0.0, f);
    PiecePrint {
        name: piece.name.clone(),
        mirrored,
        grain_deg: grain.to_degrees() + 0.0,
        // + 0.0: no −0.0 in the report.
        rotation_deg: mean.to_degrees() + 0.0,
        spread_deg: spread.to_degrees(),
        scale_p05: q(&|w| w.quantile(0.05)),
        scale_p50: q(&|w| w.quantile(0.5)),
        scale_min: q(&|w| w.min()),
        scale_outside: q(&|w| w.share_outside(SCALE_RANGE.0, SCALE_RANGE.1)),
        measured_area_mm2,
    }
}

/// The mirror pairs among `pieces` (by each garment piece's `mirror_of`), in garment order;
/// a partner without figures is skipped.
pub fn mirror_pairs(garment_pieces: &[Piece], pieces: &[PiecePrint], n: u32) -> Vec<MirrorPair> {
    let period_deg = 360.0 / f64::from(n.max(1));
    let find = |name: &str| pieces.iter().find(|p| p.name == name);
    garment_pieces
        .iter()
        .filter_map(|gp| {
            let partner = gp.mirror_of.as_deref()?;
            let (a, b) = (find(&gp.name)?, find(partner)?);
            let mean = 0.5 * (a.scale_p50 + b.scale_p50);
            Some(MirrorPair {
                piece: a.name.clone(),
                mirror_of: b.name.clone(),
                rotation_asymmetry_deg: wrap(a.rotation_deg + b.rotation_deg, period_deg).abs(),
                scale_difference_pct: if mean > 0.0 {
                    100.0 * (a.scale_p50 - b.scale_p50).abs() / mean
                } else {
                    0.0
                },
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_keeps_the_upper_end_and_drops_the_lower() {
        assert!((wrap(95.0, 90.0) - 5.0).abs() < 1e-12);
        assert_eq!(wrap(45.0, 90.0), 45.0);
        assert_eq!(wrap(-45.0, 90.0), 45.0);
        assert!((wrap(-50.0, 90.0) - 40.0).abs() < 1e-12);
        assert!((wrap(190.0, 360.0) + 170.0).abs() < 1e-12);
    }

    #[test]
    fn rotation_of_a_rotation_matrix_is_its_negated_angle() {
        let a = 0.3_f64;
        let r = Linear2::new(a.cos(), -a.sin(), a.sin(), a.cos());
        assert!((rotation_angle(&r) + a).abs() < 1e-12);
    }

    #[test]
    fn circular_mean_straddles_the_period_end() {
        let d = std::f64::consts::PI / 180.0;
        let p = 90.0 * d;
        let (m, s) =
            circular_mean_and_spread(&[(44.0 * d, 1.0), (-44.0 * d, 1.0)], p).unwrap_or_default();
        assert!((m.to_degrees() - 45.0).abs() < 1e-9, "{}", m.to_degrees());
        assert!((s.to_degrees() - 1.0).abs() < 1e-9);
    }
}
