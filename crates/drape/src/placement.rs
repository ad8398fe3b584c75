//! Where each flat piece starts in 3D, before sewing.
//!
//! **GarmentCode placement** (used when *every* piece has one): a piece point (x, y) in mm goes to
//! `world = R · (±x, y, 0) + translation` with `R = Rx(rx)·Ry(ry)·Rz(rz)` (intrinsic XYZ Euler
//! angles in degrees) and the minus sign when the importer mirrored the piece (see
//! `unseam_garment::Placement`). The frame is y up, the body faces +z, millimetres; GarmentCode
//! puts the body's feet at y = 0.
//!
//! **Automatic arrangement** (any piece without a placement, e.g. a hand-written native garment):
//! piece i of n is hung flat, tangent to a vertical cylinder around the y axis, at azimuth
//! θᵢ = 2π·i/n (θ = 0 faces +z, the front; θ grows towards +x), its bounding-box centre at height
//! [`ARRANGE_HEIGHT_MM`], its x axis along the cylinder's tangent (cos θ, 0, −sin θ) and its y
//! axis up, so its printed side (counter-clockwise side) faces outwards. The cylinder's radius is
//! the larger of [`ARRANGE_MIN_RADIUS_MM`] and the sum of the pieces' widths over 2π (the pieces
//! do not overlap round the circle).
//!
//! Invariant: a placement is a rigid motion (a rotation, possibly composed with the x → −x mirror),
//! so rest lengths are kept exactly; every 3D position is in millimetres.

use unseam_garment::{Garment, Placement};

/// Height of the automatically arranged pieces' centres, mm (the default body's waist).
pub const ARRANGE_HEIGHT_MM: f64 = 1100.0;
/// Smallest radius of the automatic arrangement's cylinder, mm (outside the default torso).
pub const ARRANGE_MIN_RADIUS_MM: f64 = 300.0;

/// Where the 3D start positions came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arrangement {
    /// Every piece's GarmentCode placement.
    GarmentCode,
    /// The automatic cylinder arrangement.
    Cylinder,
}

impl Arrangement {
    /// Name used in `drape.json`.
    pub fn name(self) -> &'static str {
        match self {
            Arrangement::GarmentCode => "garmentcode",
            Arrangement::Cylinder => "cylinder",
        }
    }
}

/// R = Rx·Ry·Rz for intrinsic XYZ Euler angles in degrees (row-major).
pub fn rotation_xyz(deg: [f64; 3]) -> [[f64; 3]; 3] {
    let [x, y, z] = deg.map(f64::to_radians);
    let (sx, cx) = x.sin_cos();
    let (sy, cy) = y.sin_cos();
    let (sz, cz) = z.sin_cos();
    let rx = [[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]];
    let ry = [[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]];
    let rz = [[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]];
    mat_mul(mat_mul(rx, ry), rz)
}

fn mat_mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

/// The world position (mm) of piece point (x, y) mm under a GarmentCode placement.
pub fn placed_mm(p: &Placement, x: f64, y: f64) -> [f64; 3] {
    let r = rotation_xyz(p.rotation_deg);
    let lx = if p.mirrored { -x } else { x };
    let t = p.translation_mm;
    [
        r[0][0] * lx + r[0][1] * y + t[0],
        r[1][0] * lx + r[1][1] * y + t[1],
        r[2][0] * lx + r[2][1] * y + t[2],
    ]
}

/// Start positions (mm) of every piece's vertices (`rest[piece][vertex]`, mm), and which rule
/// made them.
pub fn start_positions(g: &Garment, rest: &[Vec<[f64; 2]>]) -> (Vec<Vec<[f64; 3]>>, Arrangement) {
    let all_placed = g.pieces.iter().all(|p| p.placement.is_some());
    if all_placed {
        let pos = g
            .pieces
            .iter()
            .zip(rest)
            .map(|(piece, verts)| match &piece.placement {
                Some(pl) => verts.iter().map(|v| placed_mm(pl, v[0], v[1])).collect(),
                None => Vec::new(),
            })
            .collect();
        return (pos, Arrangement::GarmentCode);
    }
    (arrange_on_cylinder(rest), Arrangement::Cylinder)
}

/// The automatic arrangement (see the module documentation).
pub fn arrange_on_cylinder(rest: &[Vec<[f64; 2]>]) -> Vec<Vec<[f64; 3]>> {
    let boxes: Vec<([f64; 2], [f64; 2])> = rest
        .iter()
        .map(|verts| {
            let mut lo = [f64::INFINITY; 2];
            let mut hi = [f64::NEG_INFINITY; 2];
            for v in verts {
                for c in 0..2 {
                    lo[c] = lo[c].min(v[c]);
                    hi[c] = hi[c].max(v[c]);
                }
            }
            (lo, hi)
        })
        .collect();
    let total_width: f64 = boxes.iter().map(|(lo, hi)| (hi[0] - lo[0]).max(0.0)).sum();
    let radius = ARRANGE_MIN_RADIUS_MM.max(total_width / std::f64::consts::TAU);
    let n = rest.len().max(1) as f64;
    rest.iter()
        .zip(&boxes)
        .enumerate()
        .map(|(i, (verts, (lo, hi)))| {
            let theta = std::f64::consts::TAU * i as f64 / n;
            let (s, c) = theta.sin_cos();
            let centre = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
            verts
                .iter()
                .map(|v| {
                    let dx = v[0] - centre[0];
                    let dy = v[1] - centre[1];
                    [radius * s + dx * c, ARRANGE_HEIGHT_MM + dy, radius * c - dx * s]
                })
                .collect()
        })
        .collect()
}

/// Clearance kept from the body proxy when pieces are drawn in, metres.
pub const SNUG_CLEARANCE_M: f64 = 0.02;
/// Step of the drawing-in search, metres.
const SNUG_STEP_M: f64 = 0.005;

/// Draw every piece in towards the body (positions in metres, changed in place): piece by
/// piece, a horizontal translation towards the vertical axis through the origin, along the
/// direction from the axis to the piece's centroid, as far as the piece stays
/// [`SNUG_CLEARANCE_M`] clear of every capsule (searched in [`SNUG_STEP_M`] steps, never past the
/// axis). GarmentCode's placement is a loose box around its body (the skirt panels stand 0.7 m
/// out); sewn from there, light pieces such as a waistband are dragged out by the heavy ones.
/// Drawn in, each piece keeps its orientation and starts just clear of the body. A piece that
/// already touches the body, or sits on the axis, stays. Returns how far each piece moved (m).
pub fn snug(positions: &mut [Vec<[f64; 3]>], body: &crate::body::Body) -> Vec<f64> {
    let clear = |piece: &[[f64; 3]], shift: [f64; 3]| {
        piece.iter().all(|p| {
            let q = [p[0] + shift[0], p[1], p[2] + shift[2]];
            body.capsules
                .iter()
                .all(|c| c.contact(q).is_none_or(|k| k.distance >= SNUG_CLEARANCE_M))
        })
    };
    positions
        .iter_mut()
        .map(|piece| {
            if piece.is_empty() {
                return 0.0;
            }
            let n = piece.len() as f64;
            let cx = piece.iter().map(|p| p[0]).sum::<f64>() / n;
            let cz = piece.iter().map(|p| p[2]).sum::<f64>() / n;
            let r = (cx * cx + cz * cz).sqrt();
            if r < SNUG_STEP_M || !clear(piece, [0.0; 3]) {
                return 0.0;
            }
            let dir = [-cx / r, 0.0, -cz / r];
            let mut moved = 0.0;
            while moved + SNUG_STEP_M <= r {
                let next = moved + SNUG_STEP_M;
                if !clear(piece, [dir[0] * next, 0.0, dir[2] * next]) {
                    break;
                }
                moved = next;
            }
            for p in piece.iter_mut() {
                p[0] += dir[0] * moved;
                p[2] += dir[2] * moved;
            }
            moved
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_is_rx_ry_rz() {
        // Rz(90°) alone takes x to y; Rx(90°)·Rz(90°) then takes that y to z.
        let r = rotation_xyz([90.0, 0.0, 90.0]);
        let x = [r[0][0], r[1][0], r[2][0]];
        assert!((x[0]).abs() < 1e-12 && (x[1]).abs() < 1e-12 && (x[2] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn cylinder_faces_outwards_and_keeps_lengths() {
        let square = vec![[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]];
        let pos = arrange_on_cylinder(&[square.clone(), square.clone(), square]);
        for (i, p) in pos.iter().enumerate() {
            let e1 = sub(p[1], p[0]);
            let e2 = sub(p[3], p[0]);
            let n = cross(e1, e2);
            let theta = std::f64::consts::TAU * i as f64 / 3.0;
            let out = [theta.sin(), 0.0, theta.cos()];
            assert!(dot(n, out) > 0.0, "piece {i} faces inwards");
            assert!((dot(e1, e1).sqrt() - 100.0).abs() < 1e-9);
        }
    }

    fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }
    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    }
}
