//! Boundary fidelity: how far a piece's mesh boundary strays from the piece's exact curves, mm.
//!
//! Both directions of the Hausdorff distance are sampled: curve → mesh (points of every
//! segment, spaced ≤ 0.5 mm in curve parameter, located on the nearest mesh boundary edge) and
//! mesh → curve (every boundary vertex and edge midpoint, projected onto the nearest segment;
//! a midpoint measures the chord's sagitta). A correct mesher gives about h²/(8r) for edge
//! length h on a curve of radius r; a mesh of the wrong piece gives centimetres.

use crate::arclen::ArcCurve;
use crate::boundary::MeshBoundary;
use unseam_garment::Piece;
use unseam_param::PieceParam;

/// Maximum curve→mesh and mesh→curve distances, mm.
pub fn boundary_fidelity(piece: &Piece, param: &PieceParam, boundary: &MeshBoundary) -> (f64, f64) {
    let mut curve_to_mesh: f64 = 0.0;
    let curves: Vec<ArcCurve> = piece.boundary.iter().map(|s| ArcCurve::new(s.curve)).collect();
    for (seg, arc) in piece.boundary.iter().zip(&curves) {
        let n = ((arc.len() / 0.5).ceil() as usize).clamp(32, 20_000);
        for i in 0..=n {
            let p = seg.curve.eval(i as f64 / n as f64);
            if let Some(hit) = boundary.locate(param, p) {
                curve_to_mesh = curve_to_mesh.max(hit.distance_mm);
            }
        }
    }
    let boxes: Vec<unseam_geom::Rect> = curves.iter().map(ArcCurve::bounding_box).collect();
    let mut mesh_to_curve: f64 = 0.0;
    for &[a, b] in boundary.segments() {
        for p in [a, a.midpoint(b)] {
            let mut best = f64::INFINITY;
            for (arc, bb) in curves.iter().zip(&boxes) {
                // Distance to the box is a lower bound of the distance to the curve.
                let dx = (bb.x0 - p.x).max(p.x - bb.x1).max(0.0);
                let dy = (bb.y0 - p.y).max(p.y - bb.y1).max(0.0);
                if dx.hypot(dy) >= best {
                    continue;
                }
                best = best.min(arc.nearest_s(p).1);
            }
            if best.is_finite() {
                mesh_to_curve = mesh_to_curve.max(best);
            }
        }
    }
    (curve_to_mesh, mesh_to_curve)
}
