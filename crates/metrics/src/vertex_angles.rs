//! Pattern-space angle sums at interior mesh vertices: irregular vertices and cone
//! singularities of the print.
//!
//! For an interior vertex v (a welded vertex on no boundary edge of the piece's
//! [`Topology`](unseam_param::Topology)) the angle sum is Σ over the triangle corners at v of
//! the corner angle of the *pattern* triangle — signed (counter-clockwise positive, times the
//! piece's majority orientation, so a mirrored piece counts like a plain one). In mm the sum is
//! 360°; a map that is continuous at v and not folded gives 360° in pattern space too. Maps
//! that send each triangle onto its own tile (per-corner pattern points) can meet at v with a
//! different total: sixfold's rosettes of 5 or 7 petals of 60° give 300° or 420°.
//!
//! - **Irregular**: |sum − 360°| > [`IRREGULAR_DEG`].
//! - **Cone**: the deficit d = 360° − sum is within [`IRREGULAR_DEG`] of k·360°/n for an integer
//!   k ≠ 0 (n the group's rotation order): the print turns by a symmetry of the group around v,
//!   so it is seamless there but for a point singularity. Its index is d / 360° (a 5-petal
//!   rosette: +1/6, a 7-petal one: −1/6). A sum that is no such multiple is a break of the print
//!   at the vertex (also visible in the cuts' C0).
//!
//! Invariants: cones ⊆ irregular ⊆ interior; counts are per welded vertex.

use serde::{Deserialize, Serialize};
use unseam_geom::Point;
use unseam_param::PieceParam;

/// An angle sum further than this from 360° makes a vertex irregular, degrees.
pub const IRREGULAR_DEG: f64 = 1.0;

/// A cone singularity of the print.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Cone {
    /// Piece name.
    pub piece: String,
    /// Vertex position in the piece, mm.
    pub at_mm: [f64; 2],
    /// Pattern-space angle sum, degrees.
    pub angle_sum_deg: f64,
    /// Angle deficit / 360° (positive: fewer petals than a full turn).
    pub index: f64,
}

/// Angle-sum figures of one piece.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VertexAngles {
    /// Interior (welded) vertices.
    pub interior: usize,
    /// Of them, those whose angle sum is off 360° by more than [`IRREGULAR_DEG`].
    pub irregular: usize,
    /// The cones among them, in vertex order.
    pub cones: Vec<Cone>,
}

/// Signed angle at corner c of the triangle with points `p`, radians, counter-clockwise
/// positive.
fn corner_angle(p: [Point; 3], c: usize) -> f64 {
    let (o, a, b) = (p[c], p[(c + 1) % 3], p[(c + 2) % 3]);
    let (u, v) = (a - o, b - o);
    u.cross(v).atan2(u.dot(v))
}

/// The pattern-space angle sum at every welded vertex (index = the welded representative),
/// radians, with the sign of the piece's majority `orientation`.
fn angle_sums(pp: &PieceParam, orientation: i8) -> Vec<f64> {
    let welded = pp.topology().welded();
    let sign = if orientation < 0 { -1.0 } else { 1.0 };
    let mut sums = vec![0.0; pp.vertices().len()];
    for (t, tri) in pp.triangles().iter().enumerate() {
        let uv = pp.uv()[t];
        for (c, &v) in tri.iter().enumerate() {
            if let Some(&w) = welded.get(v as usize) {
                sums[w as usize] += sign * corner_angle(uv, c);
            }
        }
    }
    sums
}

/// Per welded vertex: true when it lies on a boundary edge.
fn on_boundary(pp: &PieceParam) -> Vec<bool> {
    let topo = pp.topology();
    let welded = topo.welded();
    let mut on = vec![false; pp.vertices().len()];
    for side in topo.boundary() {
        let tri = pp.triangles()[side.triangle as usize];
        for c in side.corners() {
            on[welded[tri[c] as usize] as usize] = true;
        }
    }
    on
}

/// Irregular vertices and cones of one piece, for a group of rotation order `n`.
pub fn vertex_angles(pp: &PieceParam, orientation: i8, n: u32) -> VertexAngles {
    let welded = pp.topology().welded();
    let sums = angle_sums(pp, orientation);
    let boundary = on_boundary(pp);
    let step = 360.0 / f64::from(n.max(1));
    let mut used = vec![false; pp.vertices().len()];
    for tri in pp.triangles() {
        for &v in tri {
            used[welded[v as usize] as usize] = true;
        }
    }
    let mut out = VertexAngles::default();
    for v in 0..sums.len() {
        if welded[v] as usize != v || !used[v] || boundary[v] {
            continue;
        }
        out.interior += 1;
        let sum = sums[v].to_degrees();
        let deficit = 360.0 - sum;
        if deficit.abs() <= IRREGULAR_DEG {
            continue;
        }
        out.irregular += 1;
        let k = (deficit / step).round();
        if k != 0.0 && (deficit - k * step).abs() <= IRREGULAR_DEG {
            let p = pp.vertices()[v];
            out.cones.push(Cone {
                piece: pp.name().to_string(),
                at_mm: [p.x, p.y],
                angle_sum_deg: sum,
                index: deficit / 360.0,
            });
        }
    }
    out
}
