//! Stage 4 of method `shape` (end of thesis 5.5.1): where every boundary vertex goes once the
//! corners are placed. Unsewn segments keep their rigid shape plus the linearly interpolated
//! displacement of their end corners; each joined seam then gets one shared curve
//! ([`seam_curve`]) on side a and its image under the inverse transfer on side b; corners stay
//! exactly where the corner stage put them.
//!
//! Invariant: for every joined seam and every sample k strictly inside it,
//! `bnd[b][ib] = T⁻¹(bnd[a][ia])` for the twin `(a, ia, b, ib)` at k.

use super::boundary::{SeamCurve, seam_curve};
use super::corners::CornerTable;
use super::start::{Start, UsedSeam};
use super::transfer::Transfer;
use super::translation::CornerPlacement;
use unseam_geom::Point;

/// A seam sample's two sides: (piece a, boundary index on a, piece b, boundary index on b).
pub(crate) type Twin = (usize, usize, usize, usize);

/// The boundary positions and which boundary vertices lie inside a joined seam.
pub(crate) struct BoundaryPositions {
    /// Per piece, the position of every boundary vertex (pattern units).
    pub bnd: Vec<Vec<Point>>,
    /// Per piece, true for boundary vertices strictly inside a joined seam.
    pub on_seam: Vec<Vec<bool>>,
    /// Per joined seam, its samples' twins from corner to corner.
    pub twins: Vec<Vec<Twin>>,
}

/// What the earlier stages fixed: the start map, the corners and their placement, the rigid
/// position of every vertex.
struct Placement<'a> {
    start: &'a Start<'a>,
    corners: &'a CornerTable,
    placed: &'a CornerPlacement,
    rigid: &'a [Vec<Point>],
}

/// Place every boundary vertex.
pub(crate) fn place_boundary(
    start: &Start<'_>,
    used: &[UsedSeam],
    corners: &CornerTable,
    placed: &CornerPlacement,
    rigid: &[Vec<Point>],
    curve: SeamCurve,
) -> BoundaryPositions {
    let np = start.mesh.pieces.len();
    let mut out = BoundaryPositions {
        bnd: (0..np).map(|p| rigid[p][..start.mesh.pieces[p].boundary.len()].to_vec()).collect(),
        on_seam: (0..np).map(|p| vec![false; start.mesh.pieces[p].boundary.len()]).collect(),
        twins: Vec::new(),
    };
    let at = Placement { start, corners, placed, rigid };
    carry_free_segments(&mut out, &at);
    for (u, link) in used.iter().zip(&placed.transfers) {
        let pairs = share_seam_curve(&mut out, &at, u, link, curve);
        out.twins.push(pairs);
    }
    for p in 0..np {
        for seg in 0..start.samples[p].len() {
            out.bnd[p][start.samples[p][seg].first] = placed.corners[corners.corner(p, seg)];
        }
    }
    out
}

/// Every segment: its rigid shape plus its end corners' displacements, interpolated linearly
/// in the sample index (seams are overwritten afterwards).
fn carry_free_segments(out: &mut BoundaryPositions, at: &Placement<'_>) {
    let (start, corners, placed, rigid) = (at.start, at.corners, at.placed, at.rigid);
    for p in 0..start.mesh.pieces.len() {
        let n = start.mesh.pieces[p].boundary.len();
        for (seg, ss) in start.samples[p].iter().enumerate() {
            let d0 = placed.corners[corners.corner(p, seg)] - rigid[p][ss.first];
            let d1 = placed.corners[corners.corner(p, seg + 1)] - rigid[p][ss.at(ss.edges, n)];
            for k in 0..ss.edges {
                let t = k as f64 / ss.edges as f64;
                let i = ss.at(k, n);
                out.bnd[p][i] = rigid[p][i] + d0 * (1.0 - t) + d1 * t;
            }
        }
    }
}

/// One joined seam: its shared curve on side a, the curve's inverse-transfer image on side b;
/// returns the seam's twins.
fn share_seam_curve(
    out: &mut BoundaryPositions,
    at: &Placement<'_>,
    u: &UsedSeam,
    link: &Transfer,
    curve: SeamCurve,
) -> Vec<Twin> {
    let (start, corners, placed, rigid) = (at.start, at.corners, at.placed, at.rigid);
    let (a, b) = (u.seam.a, u.seam.b);
    let (sa, sb) = (&start.samples[a.piece][a.segment], &start.samples[b.piece][b.segment]);
    let (la, lb) =
        (start.mesh.pieces[a.piece].boundary.len(), start.mesh.pieces[b.piece].boundary.len());
    let m = sa.edges;
    let pairs: Vec<Twin> = (0..=m)
        .map(|k| {
            let kb = if u.seam.same_direction { k } else { m - k };
            (a.piece, sa.at(k, la), b.piece, sb.at(kb, lb))
        })
        .collect();
    let side_a: Vec<Point> = pairs.iter().map(|&(pa, ia, _, _)| rigid[pa][ia]).collect();
    let side_b: Vec<Point> =
        pairs.iter().map(|&(_, _, pb, ib)| link.apply(rigid[pb][ib])).collect();
    let p0 = placed.corners[corners.corner(a.piece, a.segment)];
    let p1 = placed.corners[corners.corner(a.piece, a.segment + 1)];
    let shared = seam_curve(curve, &side_a, &side_b, p0, p1);
    let inv = link.inverse();
    for (k, &(pa, ia, pb, ib)) in pairs.iter().enumerate() {
        if k == 0 || k == m {
            continue; // corners stay exactly where the corner stage put them
        }
        out.bnd[pa][ia] = shared[k];
        out.bnd[pb][ib] = inv.apply(shared[k]);
        out.on_seam[pa][ia] = true;
        out.on_seam[pb][ib] = true;
    }
    pairs
}
