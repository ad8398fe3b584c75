//! Seam-matched boundary sampling (thesis 4.2 and 5.4, issue 2 item 6).
//!
//! Every segment is sampled at equal steps of normalised arclength; every segment endpoint is a
//! sample. A segment of length L at target spacing h gets n = max(⌈L/h⌉, m + 1) edges (m =
//! `min_samples_per_segment`); the two sides of a seam both get the larger of their two counts, so
//! they carry the same number of samples. The sample values are shared bit for bit: side `a` uses
//! s_k = k/n, side `b` of an ordinary seam (which meets `a` reversed) uses s_j = 1 − s_a[n−j] — the
//! same f64 values mirrored — and a `same_direction` seam uses s_a itself. Positions come from the
//! exact curve: lines by interpolation (normalised arclength *is* the line parameter), cubics by
//! inverting kurbo's arclength to a relative accuracy of 1e-12, so a sample's true normalised
//! arclength differs from its recorded `s` by far less than 1e-9.
//!
//! The boundary spacing must suit the triangle size: refinement keeps every boundary edge, so a
//! 3 mm edge next to a 10 mm one (a tiny segment at a coarse spacing) leaves skinny triangles that
//! no Steiner point can fix. So the counts are *graded*: wherever two segments meet, their
//! boundary edges may differ in length by at most [`MAX_EDGE_RATIO`]; the longer-edged segment
//! gets more (still uniform) samples, the change is carried across its seam, and this repeats until
//! nothing changes (counts only grow and are bounded, so it terminates).
//!
//! Output is deterministic: no hashing, no parallel reduction.

use crate::error::MeshError;
use crate::options::MeshOptions;
use unseam_garment::{Curve, Garment, SegmentRef};
use unseam_geom::Point;

/// Largest ratio between the lengths of the two boundary edges meeting at a segment endpoint.
pub const MAX_EDGE_RATIO: f64 = 1.5;

/// Relative arclength accuracy of cubic sample positions.
const RELATIVE_ARCLEN_ACCURACY: f64 = 1e-12;

/// One boundary vertex of a piece: where it sits on the piece's boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryVertex {
    /// Index of the vertex in the piece's vertex list.
    pub vertex: u32,
    /// Index of the segment (in the piece's boundary) the vertex starts or lies on.
    pub segment: usize,
    /// Normalised arclength on that segment, in [0, 1): 0 at the segment's start. A segment's end is
    /// the next segment's start and appears there with s = 0.
    pub s: f64,
}

/// The samples of one piece's boundary, in counter-clockwise loop order.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceSamples {
    /// Positions (mm), one per boundary vertex.
    pub points: Vec<Point>,
    /// Where each sample lies; `boundary[i].vertex == i`.
    pub boundary: Vec<BoundaryVertex>,
    /// Number of boundary edges on each segment (the segment's samples are `first..first + n`).
    pub edges_per_segment: Vec<usize>,
}

/// Seam-matched samples of every piece of a garment (same order as `Garment::pieces`).
#[derive(Debug, Clone, PartialEq)]
pub struct BoundarySamples {
    /// One entry per piece.
    pub pieces: Vec<PieceSamples>,
}

impl PieceSamples {
    /// Index of the first boundary vertex of each segment.
    pub fn segment_starts(&self) -> Vec<usize> {
        let mut starts = Vec::with_capacity(self.edges_per_segment.len());
        let mut at = 0;
        for &n in &self.edges_per_segment {
            starts.push(at);
            at += n;
        }
        starts
    }
}

/// Sample every piece's boundary with seam-matched counts at the options' spacing.
pub fn sample_boundaries(g: &Garment, opts: &MeshOptions) -> Result<BoundarySamples, MeshError> {
    opts.validate()?;
    let counts = edge_counts(g, opts, None)?;
    Ok(sample_with_counts(g, &counts))
}

/// Edge count of every segment: its own need at spacing h (and at the sagitta bound, when one is
/// given), then the maximum over each seam.
pub(crate) fn edge_counts(
    g: &Garment,
    opts: &MeshOptions,
    max_sagitta_mm: Option<f64>,
) -> Result<Vec<Vec<usize>>, MeshError> {
    let min_edges = opts.min_samples_per_segment.saturating_add(1);
    let mut counts = Vec::with_capacity(g.pieces.len());
    for piece in &g.pieces {
        let mut piece_counts = Vec::with_capacity(piece.boundary.len());
        for seg in &piece.boundary {
            let len = seg.length();
            if !(len.is_finite() && len > 0.0) {
                return Err(MeshError::BadSegment {
                    piece: piece.name.clone(),
                    segment: seg.id.clone(),
                    length_mm: len,
                });
            }
            let own = own_count(&seg.curve, len, opts.spacing_mm, max_sagitta_mm);
            // A count beyond u32 range could not be indexed by the mesh anyway.
            let own = if own < u32::MAX as f64 { own as usize } else { u32::MAX as usize };
            piece_counts.push(own.max(min_edges));
        }
        counts.push(piece_counts);
    }
    equalise_seams(g, &mut counts);
    if opts.grade_joints {
        grade(g, &mut counts);
    }
    Ok(counts)
}

/// Raise counts until the boundary edges meeting at every segment endpoint differ in length by at
/// most [`MAX_EDGE_RATIO`], keeping both sides of every seam equal.
pub(crate) fn grade(g: &Garment, counts: &mut [Vec<usize>]) {
    // No cap: the callers' budget check ([`boundary_edge_total`]) has refused the garments whose
    // grading does not converge.
    let _ = grade_within(g, counts, usize::MAX);
}

/// The total number of boundary edges [`sample_boundaries`] would make with these options, found
/// without sampling, or `None` when it is above `max_edges` — including when grading does not
/// converge: an eased seam (sides in a length ratio of about 1.5⁴ ≈ 5 or more) whose refinement
/// is carried round a loop of seams back to itself grows every round, without bound.
///
/// The work is bounded by `max_edges`: every round that changes a count raises the total by at
/// least one, and the rounds stop as soon as the total passes `max_edges` (each round costs one
/// pass over the segments). A budget check calls this before any meshing.
pub fn boundary_edge_total(
    g: &Garment,
    opts: &MeshOptions,
    max_sagitta_mm: Option<f64>,
    max_edges: usize,
) -> Option<usize> {
    opts.validate().ok()?;
    let mut counts = edge_counts_ungraded(g, opts, max_sagitta_mm)?;
    equalise_seams(g, &mut counts);
    if total_edges(&counts) > max_edges {
        return None;
    }
    if opts.grade_joints {
        grade_within(g, &mut counts, max_edges)?;
    }
    Some(total_edges(&counts))
}

/// Every count summed (saturating).
fn total_edges(counts: &[Vec<usize>]) -> usize {
    counts.iter().flatten().fold(0usize, |a, &n| a.saturating_add(n))
}

/// The grading rounds of [`grade`]: raise the longer-edged side at every joint to within
/// [`MAX_EDGE_RATIO`] of its neighbour, then equalise the seams, until nothing changes; `None` as
/// soon as the total passes `max_edges` (a single count is never raised past `max_edges + 1`, nor
/// past `u32::MAX`).
fn grade_within(g: &Garment, counts: &mut [Vec<usize>], max_edges: usize) -> Option<()> {
    let lengths: Vec<Vec<f64>> =
        g.pieces.iter().map(|p| p.boundary.iter().map(|s| s.length()).collect()).collect();
    let cap = (u32::MAX as usize).min(max_edges.saturating_add(1));
    loop {
        let mut changed = false;
        for (pi, piece_lengths) in lengths.iter().enumerate() {
            let m = piece_lengths.len();
            for i in 0..m {
                let j = (i + 1) % m;
                let (li, lj) = (piece_lengths[i], piece_lengths[j]);
                let (ei, ej) = (li / counts[pi][i] as f64, lj / counts[pi][j] as f64);
                // Refine whichever side has the longer edges so that it is within the ratio.
                let (k, len, short) = if ei > ej { (i, li, ej) } else { (j, lj, ei) };
                let need = (len / (MAX_EDGE_RATIO * short)).ceil();
                let need = if need < cap as f64 { need as usize } else { cap };
                if need > counts[pi][k] {
                    counts[pi][k] = need;
                    changed = true;
                }
            }
        }
        if !changed {
            return Some(());
        }
        equalise_seams(g, counts);
        if total_edges(counts) > max_edges {
            return None;
        }
    }
}

/// Each segment's own count at the options' spacing and sagitta bound (no seams, no grading);
/// `None` for a segment without a finite positive length.
fn edge_counts_ungraded(
    g: &Garment,
    opts: &MeshOptions,
    max_sagitta_mm: Option<f64>,
) -> Option<Vec<Vec<usize>>> {
    let min_edges = opts.min_samples_per_segment.saturating_add(1);
    g.pieces
        .iter()
        .map(|piece| {
            piece
                .boundary
                .iter()
                .map(|seg| {
                    let len = seg.length();
                    let own = own_count(&seg.curve, len, opts.spacing_mm, max_sagitta_mm);
                    let own = if own < u32::MAX as f64 { own as usize } else { u32::MAX as usize };
                    (len.is_finite() && len > 0.0).then_some(own.max(min_edges))
                })
                .collect()
        })
        .collect()
}

/// A segment's own edge count before seams and grading, ⌈L/h⌉, raised when a sagitta bound δ
/// is given: uniform chords of length L/n on a curve of largest curvature κ stray from it by at
/// most about κ(L/n)²/8, so n ≥ L·√(κ / (8δ)).
fn own_count(curve: &Curve, len: f64, spacing_mm: f64, max_sagitta_mm: Option<f64>) -> f64 {
    let spacing = (len / spacing_mm).ceil();
    match max_sagitta_mm {
        Some(delta) if delta > 0.0 => {
            spacing.max((len * (max_curvature(curve) / (8.0 * delta)).sqrt()).ceil())
        }
        _ => spacing,
    }
}

/// The largest curvature |c′ × c″| / |c′|³ of a curve, sampled at 129 parameters (0 for a line);
/// parameters where the curve barely moves (a control point on an end point) are skipped.
fn max_curvature(curve: &Curve) -> f64 {
    let Curve::Cubic(c) = curve else { return 0.0 };
    use unseam_geom::{ParamCurve, ParamCurveDeriv};
    let (d1, d2) = (c.deriv(), c.deriv().deriv());
    let scale = (c.p3 - c.p0).hypot().max((c.p1 - c.p0).hypot()).max(1e-12);
    (0..=128)
        .map(|i| {
            let t = i as f64 / 128.0;
            let (v, a) = (d1.eval(t).to_vec2(), d2.eval(t).to_vec2());
            let speed = v.hypot();
            if speed < 1e-6 * scale { 0.0 } else { v.cross(a).abs() / (speed * speed * speed) }
        })
        .fold(0.0, f64::max)
}

/// Give both sides of every seam the larger of their counts.
pub(crate) fn equalise_seams(g: &Garment, counts: &mut [Vec<usize>]) {
    for seam in &g.seams {
        let n = count(counts, seam.a).max(count(counts, seam.b));
        counts[seam.a.piece][seam.a.segment] = n;
        counts[seam.b.piece][seam.b.segment] = n;
    }
}

fn count(counts: &[Vec<usize>], r: SegmentRef) -> usize {
    counts[r.piece][r.segment]
}

/// The normalised-arclength values of every segment's samples (excluding s = 1), chosen so that the
/// two sides of each seam share their values exactly.
fn sample_params(g: &Garment, counts: &[Vec<usize>]) -> Vec<Vec<Vec<f64>>> {
    let forward = |n: usize| -> Vec<f64> { (0..n).map(|k| k as f64 / n as f64).collect() };
    let mut params: Vec<Vec<Vec<f64>>> =
        counts.iter().map(|pc| pc.iter().map(|&n| forward(n)).collect()).collect();
    for seam in &g.seams {
        if seam.same_direction {
            continue;
        }
        // b meets a reversed: b's j-th sample is a's (n−j)-th, s_b = 1 − s_a, as the same f64.
        let n = counts[seam.a.piece][seam.a.segment];
        let a = &params[seam.a.piece][seam.a.segment];
        let mut b = Vec::with_capacity(n);
        b.push(0.0);
        for j in 1..n {
            b.push(1.0 - a[n - j]);
        }
        params[seam.b.piece][seam.b.segment] = b;
    }
    params
}

/// Sample every piece with the given edge counts (which must already be seam-equalised).
pub(crate) fn sample_with_counts(g: &Garment, counts: &[Vec<usize>]) -> BoundarySamples {
    let params = sample_params(g, counts);
    let pieces = g
        .pieces
        .iter()
        .zip(&params)
        .zip(counts)
        .map(|((piece, piece_params), piece_counts)| {
            let total: usize = piece_counts.iter().sum();
            let mut points = Vec::with_capacity(total);
            let mut boundary = Vec::with_capacity(total);
            for (si, (seg, ss)) in piece.boundary.iter().zip(piece_params).enumerate() {
                let len = seg.length();
                for &s in ss {
                    boundary.push(BoundaryVertex { vertex: points.len() as u32, segment: si, s });
                    points.push(point_at(&seg.curve, len, s));
                }
            }
            PieceSamples { points, boundary, edges_per_segment: piece_counts.clone() }
        })
        .collect();
    BoundarySamples { pieces }
}

/// The point of a curve of length `len` at normalised arclength s ∈ [0, 1).
fn point_at(curve: &Curve, len: f64, s: f64) -> Point {
    if s == 0.0 {
        return curve.start();
    }
    match curve {
        // Normalised arclength is the line parameter.
        Curve::Line(l) => l.p0.lerp(l.p1, s),
        Curve::Cubic(_) => {
            let t = curve.param_at_arclen(s * len, RELATIVE_ARCLEN_ACCURACY * len);
            curve.eval(t)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use unseam_garment::{Piece, Seam, Segment};
    use unseam_geom::{CubicBez, Line};

    fn square(name: &str, size: f64) -> Piece {
        let p = [(0.0, 0.0), (size, 0.0), (size, size), (0.0, size)];
        let ids = ["bottom", "right", "top", "left"];
        Piece {
            name: name.into(),
            boundary: (0..4)
                .map(|i| Segment {
                    id: ids[i].into(),
                    curve: Curve::Line(Line::new(p[i], p[(i + 1) % 4])),
                })
                .collect(),
            placement: None,
            grain: unseam_garment::DEFAULT_GRAIN,
            mirror_of: None,
        }
    }

    #[test]
    fn a_sagitta_bound_raises_the_counts_of_curves_only() {
        // A quarter-circle-like cubic of radius 50 (curvature ≈ 1/50): at δ = 0.01 mm it needs
        // n ≥ L·√(κ/8δ) ≈ 78.5·0.5 ≈ 40 chords (1.96 mm, sagitta 1.96²/400 ≈ 0.0096 mm); the
        // lines keep ⌈L/h⌉.
        let k = 0.5523 * 50.0;
        let arc = CubicBez::new((50.0, 0.0), (50.0, k), (k, 50.0), (0.0, 50.0));
        let piece = Piece::new(
            "q",
            vec![
                Segment { id: "a".into(), curve: Curve::Line(Line::new((0.0, 0.0), (50.0, 0.0))) },
                Segment { id: "b".into(), curve: Curve::Cubic(arc) },
                Segment { id: "c".into(), curve: Curve::Line(Line::new((0.0, 50.0), (0.0, 0.0))) },
            ],
        );
        let g = Garment { name: "q".into(), pieces: vec![piece], seams: vec![] };
        let opts = MeshOptions { grade_joints: false, ..MeshOptions::default() };
        let plain = edge_counts(&g, &opts, None).unwrap_or_default();
        let fine = edge_counts(&g, &opts, Some(0.01)).unwrap_or_default();
        assert_eq!(plain, vec![vec![10, 16, 10]]);
        assert_eq!((fine[0][0], fine[0][2]), (10, 10));
        assert!((40..=42).contains(&fine[0][1]), "{fine:?}");
    }

    #[test]
    fn edge_total_matches_the_sampling_and_stops_on_a_growing_eased_loop() {
        // A tube of two pieces: one ordinary seam, one eased 1:1 (totals agree with sampling).
        let (a, b) = (square("a", 100.0), square("b", 100.0));
        let seam = |pa, sa, pb, sb| Seam {
            a: SegmentRef { piece: pa, segment: sa },
            b: SegmentRef { piece: pb, segment: sb },
            same_direction: false,
            matching: Default::default(),
        };
        let g = Garment {
            name: "t".into(),
            pieces: vec![a, b],
            seams: vec![seam(0, 1, 1, 3), seam(1, 1, 0, 3)],
        };
        let opts = MeshOptions::with_spacing(5.0);
        let samples = match sample_boundaries(&g, &opts) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        let n: usize = samples.pieces.iter().map(|p| p.points.len()).sum();
        assert_eq!(boundary_edge_total(&g, &opts, None, 1_000_000), Some(n));
        assert_eq!(boundary_edge_total(&g, &opts, None, n - 1), None);
        // b flattened to 100 × 10 mm: a.right (100 mm) eased 10:1 onto b.left (10 mm), and the
        // bottoms sewn together, so refinement runs a.right → b.left → b.bottom → a.bottom →
        // a.right, finer every round.
        let mut eased = g.clone();
        for seg in &mut eased.pieces[1].boundary {
            seg.curve = seg.curve.transformed(unseam_geom::Affine::scale_non_uniform(1.0, 0.1));
        }
        eased.seams = vec![seam(0, 1, 1, 3), seam(0, 0, 1, 0)];
        assert_eq!(boundary_edge_total(&eased, &opts, None, 10_000_000), None);
    }

    #[test]
    fn seam_sides_share_counts_and_mirrored_values() {
        let mut a = square("a", 100.0);
        a.boundary[1].curve =
            Curve::Cubic(CubicBez::new((100.0, 0.0), (130.0, 30.0), (70.0, 70.0), (100.0, 100.0)));
        let b = square("b", 37.0);
        let g = Garment {
            name: "t".into(),
            pieces: vec![a, b],
            seams: vec![Seam {
                a: SegmentRef { piece: 0, segment: 1 },
                b: SegmentRef { piece: 1, segment: 3 },
                same_direction: false,
                matching: Default::default(),
            }],
        };
        let samples = match sample_boundaries(&g, &MeshOptions::with_spacing(5.0)) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        let (pa, pb) = (&samples.pieces[0], &samples.pieces[1]);
        let n = pa.edges_per_segment[1];
        assert_eq!(n, pb.edges_per_segment[3]);
        // The longer, curved side sets the count.
        assert_eq!(n, (g.pieces[0].boundary[1].length() / 5.0).ceil() as usize);
        assert!(n > 8);
        let sa: Vec<f64> = pa.boundary.iter().filter(|v| v.segment == 1).map(|v| v.s).collect();
        let sb: Vec<f64> = pb.boundary.iter().filter(|v| v.segment == 3).map(|v| v.s).collect();
        for j in 1..n {
            assert_eq!(sb[j], 1.0 - sa[n - j]);
        }
    }
}
