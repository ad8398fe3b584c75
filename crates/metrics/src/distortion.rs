//! Per-triangle distortion of the print and flipped triangles.
//!
//! For triangle t the parameterization is affine, with Jacobian J = d(uv)/d(xy) (pattern units
//! per mm). Scaled by `tile_mm`, J is the identity exactly when the tile is printed at its
//! nominal size without rotation-free shear; its singular values σ1 ≥ σ2 give
//! - scale √(σ1σ2): the linear size of the printed tile relative to nominal (1 = nominal);
//! - conformal ratio σ1/σ2 ≥ 1: how much a circle of the motif is stretched into an ellipse.
//!
//! (Thesis §2: the same two invariants judge every method.) Orientation is decided exactly:
//! a triangle is flipped when `orient2d` of its three pattern points disagrees with the
//! orientation of the piece's majority of triangles (counted by area). A triangle whose pattern
//! points are collinear is *degenerate* (no finite conformal ratio) and counted separately.

use unseam_geom::{Orientation, orient2d};
use unseam_param::PieceParam;

/// The distortion of one triangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriangleDistortion {
    /// Area in mm².
    pub area_mm2: f64,
    /// √(σ1σ2) of J·tile_mm.
    pub scale: f64,
    /// σ1/σ2 (infinite for a degenerate triangle).
    pub conformal: f64,
    /// Exact orientation of the pattern triangle relative to the mm triangle.
    pub orientation: Orientation,
}

/// Distortion of every triangle of a piece, in triangle order.
pub fn triangle_distortion(piece: &PieceParam, tile_mm: f64) -> Vec<TriangleDistortion> {
    (0..piece.triangles().len())
        .map(|t| {
            let [a, b, c] = piece.triangle_xy(t);
            let area_mm2 = 0.5 * (b - a).cross(c - a);
            let [p, q, r] = piece.uv()[t];
            let uv_side = orient2d(p, q, r);
            let xy_side = orient2d(a, b, c);
            // The orientation of the map is the product of the two triangle orientations.
            let orientation = match (xy_side, uv_side) {
                (Orientation::On, _) | (_, Orientation::On) => Orientation::On,
                (x, u) if x == u => Orientation::Left,
                _ => Orientation::Right,
            };
            let (scale, conformal) = match piece.jacobian(t) {
                Some(j) => {
                    let s = j.singular_values();
                    let (s1, s2) = (s.sigma1 * tile_mm, s.sigma2 * tile_mm);
                    let conformal = if s2 > 0.0 { s1 / s2 } else { f64::INFINITY };
                    ((s1 * s2).sqrt(), conformal)
                }
                None => (0.0, f64::INFINITY),
            };
            TriangleDistortion { area_mm2: area_mm2.abs(), scale, conformal, orientation }
        })
        .collect()
}

/// Flip count of a piece: (flipped, degenerate, majority orientation sign +1/−1).
///
/// The majority is decided by area, so a mirrored piece (every triangle reversed, legitimate
/// for a group with reflections) has no flipped triangles and reports orientation −1.
pub fn count_flips(tris: &[TriangleDistortion]) -> (usize, usize, i8) {
    let (mut pos, mut neg) = (0.0, 0.0);
    for t in tris {
        match t.orientation {
            Orientation::Left => pos += t.area_mm2,
            Orientation::Right => neg += t.area_mm2,
            Orientation::On => {}
        }
    }
    let majority = if neg > pos { Orientation::Right } else { Orientation::Left };
    let flipped = tris
        .iter()
        .filter(|t| t.orientation != majority && t.orientation != Orientation::On)
        .count();
    let degenerate = tris.iter().filter(|t| t.orientation == Orientation::On).count();
    (flipped, degenerate, if majority == Orientation::Left { 1 } else { -1 })
}
