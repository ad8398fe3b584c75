//! Limbs: the pieces that form a tube held away from the body's vertical (a sleeve on an arm
//! held out, a trouser leg in a wide stance), and the direction of that tube in the piece's own
//! coordinates. Used by the GarmentCode import to turn a limb's grain along the limb, and by
//! [`seam_roles`](crate::seam_roles()) to tell sleeves from body pieces.
//!
//! The rule, geometric and topological (no names):
//! * **Runs.** Walk a piece's boundary and group consecutive segments sewn to the same other
//!   piece into runs (a segment sewn to its own piece counts too, except a dart: a seam joining
//!   two neighbouring segments). A run's direction is its chord, first start to last end.
//! * **Tube axis.** Two pieces sewn together along two separate runs whose lines are within
//!   [`PARALLEL_DEG`] of each other and which lie side by side (their extents along the mean line
//!   overlap by at least [`MIN_OVERLAP`] of the shorter one) form a tube section: the two runs
//!   are its lengthwise seams (a sleeve's underarm and over-arm seams, a trouser leg's inseam and
//!   outseam, a one-piece sleeve's underarm seam sewn to itself). The axis is the length-weighted
//!   mean of the two lines. A torso's side and shoulder seams are not parallel, a half-circle
//!   skirt's side seams are collinear, not side by side: neither is a tube.
//! * **Held out.** With a 3D placement, the tube is held away from the body when its axis makes
//!   more than [`HELD_OUT_DEG`] with the world vertical projected into the piece's plane
//!   ([`vertical_in_piece`]). A tube that hangs (a leg, a skirt, a waistband) already runs along
//!   the vertical and is not reported.
//! * **Sign.** The axis returned points "up" the limb: the way the projected vertical points
//!   (towards the shoulder of an arm held below the horizontal, the waist of a leg); for a limb
//!   within [`LEVEL_DEG`] of level (an arm held straight out) towards the body's vertical axis.
//!
//! Invariants: every direction returned is a finite unit vector in piece coordinates (the
//! importer's x → −x mirroring, [`Placement::mirrored`], included); the world frame is y up with
//! the body standing along the y axis, R = Rx·Ry·Rz from `rotation_deg`.

use crate::{Garment, Piece, Placement, SegmentRef};
use unseam_geom::{Point, Vec2};

/// Largest angle between the lines of a tube's two lengthwise seams (degrees).
pub const PARALLEL_DEG: f64 = 30.0;
/// A tube whose axis is more than this far from the projected vertical is held out (degrees).
pub const HELD_OUT_DEG: f64 = 20.0;
/// How much of the shorter lengthwise seam must lie beside the other, along the axis.
pub const MIN_OVERLAP: f64 = 0.5;
/// A held-out limb within this angle of level points towards the body's axis, not "up" (degrees).
pub const LEVEL_DEG: f64 = 10.0;
/// Below this length the projected vertical is not used: the panel lies within about 6° of
/// horizontal and its plane holds no "up".
pub const MIN_VERTICAL: f64 = 0.1;

/// R = Rx(rx)·Ry(ry)·Rz(rz) from Euler angles in degrees (intrinsic XYZ, FORMAT.md §5).
pub fn rotation_matrix(deg: [f64; 3]) -> [[f64; 3]; 3] {
    let [x, y, z] = deg.map(f64::to_radians);
    let (sx, cx, sy, cy, sz, cz) = (x.sin(), x.cos(), y.sin(), y.cos(), z.sin(), z.cos());
    let rx = [[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]];
    let ry = [[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]];
    let rz = [[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]];
    mul(mul(rx, ry), rz)
}

fn mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut m = [[0.0; 3]; 3];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

/// The world direction of a direction given in piece coordinates.
pub fn world_direction(placement: &Placement, d: Vec2) -> [f64; 3] {
    let r = rotation_matrix(placement.rotation_deg);
    let x = if placement.mirrored { -d.x } else { d.x };
    [0, 1, 2].map(|i| r[i][0] * x + r[i][1] * d.y)
}

/// The world position of a point given in piece coordinates (mm).
pub fn world_point(placement: &Placement, p: Point) -> [f64; 3] {
    let d = world_direction(placement, p.to_vec2());
    [0, 1, 2].map(|i| d[i] + placement.translation_mm[i])
}

/// The world vertical (+y) projected into the piece's plane, in piece coordinates, unnormalised:
/// its length is the cosine of the plane's tilt from vertical. None without a placement.
pub fn vertical_component(piece: &Piece) -> Option<Vec2> {
    let pl = piece.placement.as_ref()?;
    let r = rotation_matrix(pl.rotation_deg);
    // (R·ex)·ey and (R·ey)·ey: row y of R; the piece's x is the source's −x when mirrored.
    let x = if pl.mirrored { -r[1][0] } else { r[1][0] };
    let v = Vec2::new(x, r[1][1]);
    (v.x.is_finite() && v.y.is_finite()).then_some(v)
}

/// The world vertical projected into the piece's plane, as a unit vector in piece coordinates;
/// None without a placement or when the panel lies flat (shorter than [`MIN_VERTICAL`]).
pub fn vertical_in_piece(piece: &Piece) -> Option<Vec2> {
    let v = vertical_component(piece)?;
    let len = v.hypot();
    (len >= MIN_VERTICAL).then(|| v / len)
}

/// For every piece and segment, the other side of its seam (None: not sewn).
pub fn seam_partners(g: &Garment) -> Vec<Vec<Option<SegmentRef>>> {
    let mut partners: Vec<Vec<Option<SegmentRef>>> =
        g.pieces.iter().map(|p| vec![None; p.boundary.len()]).collect();
    for s in &g.seams {
        for (me, other) in [(s.a, s.b), (s.b, s.a)] {
            if let Some(cell) = partners.get_mut(me.piece).and_then(|v| v.get_mut(me.segment)) {
                *cell = Some(other);
            }
        }
    }
    partners
}

/// A run of consecutive segments sewn to one piece.
#[derive(Debug, Clone, Copy)]
struct Run {
    partner: usize,
    start: Point,
    end: Point,
}

impl Run {
    fn chord(&self) -> Vec2 {
        self.end - self.start
    }
}

/// The piece each segment is sewn to, darts (a seam between neighbouring segments) left out.
fn partner_pieces(piece: usize, sides: &[Option<SegmentRef>]) -> Vec<Option<usize>> {
    let n = sides.len();
    (0..n)
        .map(|i| {
            let other = sides[i]?;
            let neighbour = other.segment == (i + 1) % n || (other.segment + 1) % n == i;
            (!(other.piece == piece && neighbour)).then_some(other.piece)
        })
        .collect()
}

/// The runs of a piece's boundary, in loop order.
fn runs(piece: &Piece, index: usize, sides: &[Option<SegmentRef>]) -> Vec<Run> {
    let of = partner_pieces(index, sides);
    let n = of.len();
    // Start the walk where the partner changes, so no run is split across the loop's start.
    let Some(first) = (0..n).find(|&i| of[i] != of[(i + n - 1) % n]) else {
        return Vec::new(); // one partner (or none) all round: no separate runs
    };
    let mut out: Vec<Run> = Vec::new();
    for k in 0..n {
        let i = (first + k) % n;
        let Some(partner) = of[i] else { continue };
        let seg = &piece.boundary[i].curve;
        match out.last_mut() {
            Some(run) if k > 0 && of[(i + n - 1) % n] == Some(partner) => run.end = seg.end(),
            _ => out.push(Run { partner, start: seg.start(), end: seg.end() }),
        }
    }
    out
}

/// A tube section: the axis of a piece's two lengthwise seams.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeAxis {
    /// Unit direction of the axis in piece coordinates (its sign carries no meaning).
    pub axis: Vec2,
    /// The piece the lengthwise seams join (the piece itself for a one-piece sleeve).
    pub partner: usize,
}

/// The piece's tube axis (module rule), if it has one: of all partners with two qualifying runs,
/// the one whose two runs are longest together.
pub fn tube_axis(
    g: &Garment,
    partners: &[Vec<Option<SegmentRef>>],
    piece: usize,
) -> Option<TubeAxis> {
    let p = g.pieces.get(piece)?;
    let all = runs(p, piece, partners.get(piece)?);
    let mut best: Option<(f64, TubeAxis)> = None;
    for q in all.iter().map(|r| r.partner) {
        let mut with_q: Vec<&Run> = all.iter().filter(|r| r.partner == q).collect();
        if with_q.len() < 2 {
            continue;
        }
        with_q.sort_by(|a, b| b.chord().hypot().total_cmp(&a.chord().hypot()));
        let (r1, r2) = (with_q[0], with_q[1]);
        let Some(axis) = lengthwise_axis(r1, r2) else { continue };
        let total = r1.chord().hypot() + r2.chord().hypot();
        if best.as_ref().is_none_or(|(t, _)| total > *t) {
            best = Some((total, TubeAxis { axis, partner: q }));
        }
    }
    best.map(|(_, t)| t)
}

/// The mean line of two runs when they are parallel within [`PARALLEL_DEG`] and side by side.
fn lengthwise_axis(r1: &Run, r2: &Run) -> Option<Vec2> {
    let (c1, c2) = (r1.chord(), r2.chord());
    let (l1, l2) = (c1.hypot(), c2.hypot());
    if !(l1 > 1e-6 && l2 > 1e-6) {
        return None;
    }
    let (d1, d2) = (c1 / l1, c2 / l2);
    if (d1.dot(d2)).abs() < PARALLEL_DEG.to_radians().cos() {
        return None;
    }
    // Mean of two lines: average the doubled angles, weighted by length.
    let doubled = |d: Vec2, w: f64| Vec2::new(d.x * d.x - d.y * d.y, 2.0 * d.x * d.y) * w;
    let m = doubled(d1, l1) + doubled(d2, l2);
    let half = 0.5 * m.y.atan2(m.x);
    let axis = Vec2::new(half.cos(), half.sin());
    let extent = |r: &Run| {
        let (a, b) = (r.start.to_vec2().dot(axis), r.end.to_vec2().dot(axis));
        (a.min(b), a.max(b))
    };
    let ((a0, a1), (b0, b1)) = (extent(r1), extent(r2));
    let overlap = a1.min(b1) - a0.max(b0);
    let shorter = (a1 - a0).min(b1 - b0);
    (overlap >= MIN_OVERLAP * shorter && shorter > 0.0).then_some(axis)
}

/// The piece's tube axis pointing up the limb (module rule, "Sign"), and its angle from the
/// projected vertical in degrees; None without a placement (or lying flat) or without a tube.
pub fn limb_axis(
    g: &Garment,
    partners: &[Vec<Option<SegmentRef>>],
    piece: usize,
) -> Option<(Vec2, f64)> {
    let p = g.pieces.get(piece)?;
    let v = vertical_in_piece(p)?;
    let tube = tube_axis(g, partners, piece)?;
    let along = tube.axis.dot(v);
    let up = if along.abs() >= LEVEL_DEG.to_radians().sin() {
        along > 0.0
    } else {
        points_inward(p, tube.axis)
    };
    let tilt = along.abs().clamp(0.0, 1.0).acos().to_degrees();
    Some((if up { tube.axis } else { -tube.axis }, tilt))
}

/// The axis of a limb held out from the body (tilted more than [`HELD_OUT_DEG`]), pointing up
/// the limb, in piece coordinates; None when the piece has no placement, no tube axis, or a
/// tube that hangs.
pub fn held_out_axis(
    g: &Garment,
    partners: &[Vec<Option<SegmentRef>>],
    piece: usize,
) -> Option<Vec2> {
    limb_axis(g, partners, piece).and_then(|(axis, tilt)| (tilt > HELD_OUT_DEG).then_some(axis))
}

/// Whether `axis` points (in the world) towards the body's vertical axis, from the piece's
/// bounding-box centre.
fn points_inward(p: &Piece, axis: Vec2) -> bool {
    let Some(pl) = &p.placement else { return true };
    let (lo, hi) = p.bounding_box();
    let c = world_point(pl, lo.midpoint(hi));
    let d = world_direction(pl, axis);
    c[0] * d[0] + c[2] * d[2] <= 0.0
}

/// The principal axis of the piece's area (second moments of the boundary polygon, 16 points per
/// segment) nearest to `towards`, with the sign of `towards`: the fallback direction of a limb
/// whose lengthwise seams cannot be read.
pub fn principal_axis_nearest(piece: &Piece, towards: Vec2) -> Vec2 {
    let pts: Vec<Point> = piece
        .boundary
        .iter()
        .flat_map(|s| (0..16).map(move |k| s.curve.eval(k as f64 / 16.0)))
        .collect();
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for (i, p) in pts.iter().enumerate() {
        let q = pts[(i + 1) % pts.len()];
        let w = p.x * q.y - q.x * p.y;
        a += w;
        cx += (p.x + q.x) * w;
        cy += (p.y + q.y) * w;
        sxx += (p.y * p.y + p.y * q.y + q.y * q.y) * w;
        syy += (p.x * p.x + p.x * q.x + q.x * q.x) * w;
        sxy += (p.x * q.y + 2.0 * p.x * p.y + 2.0 * q.x * q.y + q.x * p.y) * w;
    }
    if a.abs() < 1e-12 {
        return towards;
    }
    let (cx, cy) = (cx / (3.0 * a), cy / (3.0 * a));
    // Central second moments (the common factors do not change the axes).
    let ixx = sxx / (6.0 * a) - cy * cy; // ∫y²
    let iyy = syy / (6.0 * a) - cx * cx; // ∫x²
    let ixy = sxy / (12.0 * a) - cx * cy; // ∫xy
    let theta = 0.5 * (2.0 * ixy).atan2(iyy - ixx);
    let (e1, e2) = (Vec2::new(theta.cos(), theta.sin()), Vec2::new(-theta.sin(), theta.cos()));
    let e = if e1.dot(towards).abs() >= e2.dot(towards).abs() { e1 } else { e2 };
    if e.dot(towards) < 0.0 { -e } else { e }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Curve, Segment};
    use unseam_geom::Line;

    #[test]
    fn the_rotation_is_intrinsic_xyz() {
        let r = rotation_matrix([0.0, 0.0, 90.0]);
        assert!((r[1][0] - 1.0).abs() < 1e-15 && r[0][0].abs() < 1e-15, "{r:?}");
        // Rx(90)·Ry(45): x → (cos 45, sin 45, 0), y → +z (FORMAT.md §5, the shirt's back collar).
        let r = rotation_matrix([90.0, 45.0, 0.0]);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for (got, want) in [(r[0][0], h), (r[1][0], h), (r[2][0], 0.0), (r[2][1], 1.0)] {
            assert!((got - want).abs() < 1e-12, "{r:?}");
        }
    }

    #[test]
    fn the_principal_axis_of_a_turned_rectangle_is_its_long_side() {
        let (s, c) = 25f64.to_radians().sin_cos();
        let turn = |x: f64, y: f64| Point::new(c * x - s * y, s * x + c * y);
        let pts = [turn(0.0, 0.0), turn(300.0, 0.0), turn(300.0, 80.0), turn(0.0, 80.0)];
        let boundary = (0..4)
            .map(|i| Segment {
                id: format!("s{i}"),
                curve: Curve::Line(Line::new(pts[i], pts[(i + 1) % 4])),
            })
            .collect();
        let piece = Piece::new("p", boundary);
        let long = principal_axis_nearest(&piece, Vec2::new(1.0, 0.1));
        assert!((long - Vec2::new(c, s)).hypot() < 1e-9, "{long:?}");
        let short = principal_axis_nearest(&piece, Vec2::new(-0.2, 1.0));
        assert!((short - Vec2::new(-s, c)).hypot() < 1e-9, "{short:?}");
    }
}
