//! The boundary edges of each piece's coarse mesh — which segment each lies on, between which
//! normalised arclengths — and how many fine samples each curved one gets.
//!
//! Seam rule: both sides of a seam get the same fine count at matched arclength, so that the fine
//! patches on the two sides meet sample for sample (C0 on curved seams). The count is computed
//! once from the `a` side's interval (rounded to 1e-9 so both sides see identical numbers) as the
//! larger of what either curve needs to stay within the tolerance of its polyline.

use super::curved_boundary::SideSamples;
use rayon::prelude::*;
use unseam_garment::{Curve, Garment, SegmentRef};
use unseam_geom::{Point, Vec2};
use unseam_mesh::PieceMesh;

/// Arclength accuracy for placing fine samples (mm).
const ARCLEN_ACCURACY_MM: f64 = 1e-7;
/// Most fine samples one boundary edge may get.
const MAX_FINE: usize = 4096;

/// One boundary edge of a coarse mesh, from loop vertex `a` to the next loop vertex `b`.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryEdge {
    /// Start vertex.
    pub a: u32,
    /// End vertex.
    pub b: u32,
    /// Segment it lies on.
    pub segment: usize,
    /// Normalised arclength of `a` on that segment.
    pub s0: f64,
    /// Normalised arclength of `b` on that segment (1 at the segment's end).
    pub s1: f64,
    /// Fine sub-edges (1: the chord is within tolerance, no patch needed).
    pub fine: usize,
}

/// A point at normalised arclength s of a curve of length `len`.
fn point_at(curve: &Curve, len: f64, s: f64) -> Point {
    curve.eval(curve.param_at_arclen(s.clamp(0.0, 1.0) * len, ARCLEN_ACCURACY_MM))
}

/// Unit tangent of a segment at normalised arclength s.
pub fn tangent_at(garment: &Garment, r: SegmentRef, s: f64) -> Vec2 {
    let curve = &garment.segment(r).curve;
    let len = garment.segment(r).length();
    let d = curve.deriv(curve.param_at_arclen(s.clamp(0.0, 1.0) * len, ARCLEN_ACCURACY_MM));
    let l = d.hypot();
    if l > 0.0 { d / l } else { (curve.end() - curve.start()).normalize() }
}

/// How many equal-arclength sub-edges keep the curve between s0 and s1 within `tol` of its
/// polyline (measured at the sub-edges' arclength midpoints).
fn needed(curve: &Curve, len: f64, s0: f64, s1: f64, tol: f64) -> usize {
    if curve.is_line() {
        return 1;
    }
    let mut n = 1usize;
    for _ in 0..16 {
        let mut dev: f64 = 0.0;
        let mut prev = point_at(curve, len, s0);
        for j in 0..n {
            let next = point_at(curve, len, s0 + (s1 - s0) * (j + 1) as f64 / n as f64);
            let mid = point_at(curve, len, s0 + (s1 - s0) * (j as f64 + 0.5) / n as f64);
            // Distance from the midpoint to the chord's line.
            let chord = next - prev;
            let l = chord.hypot();
            let d =
                if l > 0.0 { (mid - prev).cross(chord).abs() / l } else { (mid - prev).hypot() };
            dev = dev.max(d);
            prev = next;
        }
        if dev <= tol || n >= MAX_FINE {
            return n;
        }
        // Chord deviation scales with the square of the sub-edge length.
        let grow = ((n as f64) * (dev / tol).sqrt() * 1.05).ceil() as usize;
        n = grow.max(n + 1).min(MAX_FINE);
    }
    n
}

fn quantise(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

/// Boundary edges of every piece with their seam-matched fine counts.
pub fn fine_counts(garment: &Garment, mesh: &[PieceMesh], tol: f64) -> Vec<Vec<BoundaryEdge>> {
    mesh.par_iter()
        .enumerate()
        .map(|(pi, pm)| {
            let m = pm.boundary.len();
            (0..m)
                .map(|k| {
                    let (bv, next) = (&pm.boundary[k], &pm.boundary[(k + 1) % m]);
                    let s1 = if next.segment == bv.segment && next.s > bv.s { next.s } else { 1.0 };
                    let mut e = BoundaryEdge {
                        a: bv.vertex,
                        b: next.vertex,
                        segment: bv.segment,
                        s0: bv.s,
                        s1,
                        fine: 1,
                    };
                    e.fine = seam_fine_count(
                        garment,
                        SegmentRef { piece: pi, segment: e.segment },
                        &e,
                        tol,
                    );
                    e
                })
                .collect()
        })
        .collect()
}

fn seam_fine_count(garment: &Garment, r: SegmentRef, e: &BoundaryEdge, tol: f64) -> usize {
    let own = &garment.segment(r).curve;
    let Some((si, is_b)) = garment.seam_of(r) else {
        return needed(own, garment.segment(r).length(), e.s0, e.s1, tol);
    };
    let seam = &garment.seams[si];
    let map = |(x0, x1): (f64, f64)| {
        if seam.same_direction { (x0, x1) } else { (1.0 - x1, 1.0 - x0) }
    };
    let ia = if is_b { map((e.s0, e.s1)) } else { (e.s0, e.s1) };
    let ia = (quantise(ia.0), quantise(ia.1));
    let ib = map(ia);
    let (sa, sb) = (garment.segment(seam.a), garment.segment(seam.b));
    needed(&sa.curve, sa.length(), ia.0, ia.1, tol).max(needed(
        &sb.curve,
        sb.length(),
        ib.0,
        ib.1,
        tol,
    ))
}

/// The fine samples strictly inside a curved boundary edge, at equal normalised arclength.
pub fn curve_samples(garment: &Garment, piece: usize, e: &BoundaryEdge) -> SideSamples {
    let seg = &garment.pieces[piece].boundary[e.segment];
    let len = seg.length();
    let t: Vec<f64> = (1..e.fine).map(|j| j as f64 / e.fine as f64).collect();
    let points = t.iter().map(|&t| point_at(&seg.curve, len, e.s0 + (e.s1 - e.s0) * t)).collect();
    SideSamples { points, t }
}
