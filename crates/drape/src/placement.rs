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
/// Farthest a piece may start from the body proxy, metres: a piece whose nearest vertex is
/// farther from the proxy's bounding box than this is refused ([`snug`]), since its placement is
/// certainly wrong (GarmentCode places pieces within about 1 m of the body).
pub const MAX_START_DISTANCE_M: f64 = 10.0;

/// The smallest shift s ≥ 0 along the horizontal unit direction `dir` at which the horizontal
/// point `(x, z)` comes within `radius` of the vertical axis: the first root of
/// |(x, z) + s·dir|² = radius²; `None` when the line misses the disc or the point leaves it
/// behind (then the point never enters the disc while s grows).
fn enter_disc(x: f64, z: f64, dir: [f64; 2], radius: f64) -> Option<f64> {
    // s² + 2·b·s + c = 0 with b = p·dir, c = |p|² − radius².
    let b = x * dir[0] + z * dir[1];
    let c = x * x + z * z - radius * radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let disc = b * b - c;
    if disc < 0.0 || b >= 0.0 {
        return None;
    }
    Some(-b - disc.sqrt())
}

/// Distance (m) of point `p` from the axis-aligned box `(lo, hi)` (0 inside).
fn box_distance(p: [f64; 3], lo: [f64; 3], hi: [f64; 3]) -> f64 {
    (0..3).map(|c| (lo[c] - p[c]).max(p[c] - hi[c]).max(0.0).powi(2)).sum::<f64>().sqrt()
}

/// Draw every piece in towards the body (positions in metres, changed in place): piece by
/// piece, a horizontal translation towards the vertical axis through the origin, along the
/// direction from the axis to the piece's centroid, as far as the piece stays
/// [`SNUG_CLEARANCE_M`] clear of every capsule (the largest multiple of `SNUG_STEP_M` before
/// the first step that comes closer, never past the axis). GarmentCode's placement is a loose
/// box around its body (the skirt panels stand 0.7 m out); sewn from there, light pieces such as
/// a waistband are dragged out by the heavy ones. Drawn in, each piece keeps its orientation and
/// starts just clear of the body. A piece that already touches the body, or sits on the axis,
/// stays. Returns how far each piece moved (m).
///
/// The cost does not grow with the distance: every capsule lies within the radius R of the
/// axis (its farthest horizontal point, plus the clearance), so no step is tested before the
/// first shift s₀ at which some vertex enters that disc (solved exactly per vertex, see
/// `enter_disc`); from ⌊s₀ / step⌋ on the steps are tested one by one, at most (2R + piece
/// width) / step of them.
///
/// A piece whose nearest vertex is more than [`MAX_START_DISTANCE_M`] from the body proxy's
/// bounding box is refused with an error naming it.
pub fn snug(
    positions: &mut [Vec<[f64; 3]>],
    names: &[String],
    body: &crate::body::Body,
) -> Result<Vec<f64>, crate::error::DrapeError> {
    let clear = |piece: &[[f64; 3]], shift: [f64; 3]| {
        piece.iter().all(|p| {
            let q = [p[0] + shift[0], p[1], p[2] + shift[2]];
            body.capsules
                .iter()
                .all(|c| c.contact(q).is_none_or(|k| k.distance >= SNUG_CLEARANCE_M))
        })
    };
    let bounds = body.bounds(0.0);
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let mut reach = 0.0f64;
    for (b_lo, b_hi) in &bounds {
        for c in 0..3 {
            lo[c] = lo[c].min(b_lo[c]);
            hi[c] = hi[c].max(b_hi[c]);
        }
        for x in [b_lo[0], b_hi[0]] {
            for z in [b_lo[2], b_hi[2]] {
                reach = reach.max((x * x + z * z).sqrt());
            }
        }
    }
    let radius = reach + SNUG_CLEARANCE_M;
    let mut moves = Vec::with_capacity(positions.len());
    for (index, piece) in positions.iter_mut().enumerate() {
        if piece.is_empty() {
            moves.push(0.0);
            continue;
        }
        let name = names.get(index).map_or("?", String::as_str);
        if piece.iter().any(|p| p.iter().any(|c| !c.is_finite())) {
            return Err(crate::error::DrapeError::Placement(format!(
                "piece '{name}' has a 3D start that is not a finite number; fix its placement \
                 (translation, rotation) in garment.unseam.json"
            )));
        }
        let nearest = piece.iter().map(|&p| box_distance(p, lo, hi)).fold(f64::INFINITY, f64::min);
        if lo[0] <= hi[0] && nearest > MAX_START_DISTANCE_M {
            return Err(crate::error::DrapeError::Placement(format!(
                "piece '{name}' starts {:.1} m from the body proxy (more than {} m): its 3D \
                 placement is wrong; fix its translation (mm, y up, the body's feet at the origin) \
                 in garment.unseam.json or in the GarmentCode source, or remove every piece's \
                 placement to arrange the pieces automatically",
                nearest, MAX_START_DISTANCE_M
            )));
        }
        let n = piece.len() as f64;
        let cx = piece.iter().map(|p| p[0]).sum::<f64>() / n;
        let cz = piece.iter().map(|p| p[2]).sum::<f64>() / n;
        let r = (cx * cx + cz * cz).sqrt();
        if r < SNUG_STEP_M || !clear(piece, [0.0; 3]) {
            moves.push(0.0);
            continue;
        }
        let dir = [-cx / r, 0.0, -cz / r];
        // Every step before the first vertex enters the disc is clear.
        let first = piece
            .iter()
            .filter_map(|p| enter_disc(p[0], p[2], [dir[0], dir[2]], radius))
            .fold(f64::INFINITY, f64::min);
        let last = (r / SNUG_STEP_M).floor() as u64;
        let mut k =
            if first.is_finite() { ((first / SNUG_STEP_M).floor() as u64).min(last) } else { last };
        while k < last {
            let next = (k + 1) as f64 * SNUG_STEP_M;
            if !clear(piece, [dir[0] * next, 0.0, dir[2] * next]) {
                break;
            }
            k += 1;
        }
        let moved = k as f64 * SNUG_STEP_M;
        for p in piece.iter_mut() {
            p[0] += dir[0] * moved;
            p[2] += dir[2] * moved;
        }
        moves.push(moved);
    }
    Ok(moves)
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

    /// The drawing-in of the original search, a test at every step from the start: the
    /// reference the direct one must reproduce.
    fn snug_by_steps(piece: &mut [[f64; 3]], body: &crate::body::Body) -> f64 {
        let clear = |shift: f64, dir: [f64; 3]| {
            piece.iter().all(|p| {
                let q = [p[0] + dir[0] * shift, p[1], p[2] + dir[2] * shift];
                body.capsules
                    .iter()
                    .all(|c| c.contact(q).is_none_or(|k| k.distance >= SNUG_CLEARANCE_M))
            })
        };
        let n = piece.len() as f64;
        let cx = piece.iter().map(|p| p[0]).sum::<f64>() / n;
        let cz = piece.iter().map(|p| p[2]).sum::<f64>() / n;
        let r = (cx * cx + cz * cz).sqrt();
        let dir = [-cx / r, 0.0, -cz / r];
        let mut k = 0u64;
        while ((k + 1) as f64) * SNUG_STEP_M <= r && clear((k + 1) as f64 * SNUG_STEP_M, dir) {
            k += 1;
        }
        k as f64 * SNUG_STEP_M
    }

    /// A 300 × 400 mm panel (metres) facing the body from `at`, rotated by `turn` about y.
    fn panel(at: [f64; 3], turn: f64) -> Vec<[f64; 3]> {
        let (s, c) = turn.sin_cos();
        let mut v = Vec::new();
        for i in 0..=6 {
            for j in 0..=8 {
                let (x, y) = (-0.15 + 0.05 * i as f64, -0.2 + 0.05 * j as f64);
                v.push([at[0] + c * x, at[1] + y, at[2] - s * x]);
            }
        }
        v
    }

    #[test]
    fn snug_matches_the_step_search_and_ignores_distance() {
        let body = crate::body::Body::standard();
        let names = vec!["p".to_string()];
        for (at, turn) in [
            ([0.0, 1.1, 0.7], 0.0),
            ([0.5, 1.0, -0.4], 0.9),
            ([-0.8, 0.6, 0.1], 1.5),
            ([0.03, 1.25, 0.9], 0.3),
            ([6.0, 1.2, 7.0], 2.2),
        ] {
            let mut direct = vec![panel(at, turn)];
            let mut stepped = panel(at, turn);
            let moved = match snug(&mut direct, &names, &body) {
                Ok(m) => m[0],
                Err(e) => panic!("{at:?}: {e}"),
            };
            let want = snug_by_steps(&mut stepped, &body);
            assert!((moved - want).abs() < 1e-9, "{at:?}: drawn in {moved} m, steps give {want} m");
        }
        // 9 km out is refused at once, naming the piece; 9 m out is drawn in (8.4 m, like the
        // step search) in the time of 0.7 m.
        let start = std::time::Instant::now();
        let mut far = vec![panel([9000.0, 1.1, 0.0], 0.0)];
        let e = snug(&mut far, &names, &body).err().map(|e| e.to_string()).unwrap_or_default();
        assert!(e.contains("piece 'p'") && e.contains("10 m"), "{e}");
        let mut near_limit = vec![panel([9.0, 1.1, 0.0], 1.5)];
        let moved = snug(&mut near_limit, &names, &body).map(|m| m[0]).unwrap_or(0.0);
        let took = start.elapsed().as_secs_f64();
        let want = snug_by_steps(&mut panel([9.0, 1.1, 0.0], 1.5), &body);
        assert!(moved > 8.0 && (moved - want).abs() < 1e-9, "{moved} m, steps give {want} m");
        assert!(took < 0.5, "{took} s");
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
