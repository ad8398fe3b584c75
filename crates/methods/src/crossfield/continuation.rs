//! Automatic alignment of streamlines across seams (thesis 6.3.1, made automatic).
//!
//! The thesis snapped matching separatrix endpoints on the two sides of a seam by hand. Here, per
//! seam, the endpoints on both sides are paired by normalised arclength (side b's mapped through
//! the seam's correspondence) when they lie within `snap_mm`; a pair is snapped to the average
//! and each line is displaced with the thesis's (1 − t)² fall-off (t = arclength fraction from
//! the moved end). An endpoint without a partner is *continued*: a new streamline is traced into
//! the other piece from the corresponding point, along the inward normal (boundary-aligned crosses
//! meet a seam at 90° on both sides) — so both sides end up with the same endpoints, which the
//! patch layout needs (the notes found 4 of 16 tshirt seams with unequal counts). Continuations
//! can end on further seams and are continued in turn, breadth first, up to `max_rounds`.
//!
//! Invariant on success: on every seam, the two sides' interior endpoints correspond one to one
//! with equal normalised arclength (up to 1e-12).

use super::piece_field::{StreamEnd, Streamline};
use unseam_garment::{ARCLEN_ACCURACY_MM, Garment, Seam, SegmentRef};
use unseam_geom::{Point, Vec2};

/// Why a streamline exists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineOrigin {
    /// A separatrix of a singularity or reflex corner.
    Separatrix,
    /// Traced inward from a smooth segment joint that ends a seam.
    Joint,
    /// Continues a line from the other side of a seam.
    Continuation,
}

/// A streamline of the layout, on one piece.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Piece index.
    pub piece: usize,
    /// The traced polyline and its ends.
    pub stream: Streamline,
    /// Why it exists.
    pub origin: LineOrigin,
}

/// Streamline ends closer to a segment's end than this (mm along the segment) are moved onto that
/// end, which is a vertex of the layout anyway: a line landing a hair's breadth from a joint
/// would only cut a sliver, and its partner across the seam could land on the other side of the
/// joint.
pub const END_SNAP_MM: f64 = 2.0;

/// [`END_SNAP_MM`] in normalised arclength on a segment of length `len` mm (at most a quarter).
pub fn end_snap_s(len: f64) -> f64 {
    if len > 0.0 { (END_SNAP_MM / len).min(0.25) } else { 0.25 }
}

/// A tracer: (piece, start point, start end, direction) → streamline.
pub type Tracer<'a> = dyn Fn(usize, Point, StreamEnd, Vec2) -> Option<Streamline> + 'a;

/// What the alignment did, for the report.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct AlignmentReport {
    /// Endpoint pairs snapped together.
    pub snapped: usize,
    /// Largest snapping displacement, mm.
    pub max_snap_mm: f64,
    /// Continuations traced into a neighbouring piece.
    pub continued: usize,
    /// Endpoints left without a partner (continuation failed or rounds ran out): seam names.
    pub unmatched: Vec<String>,
}

/// Seam-side endpoint: line index and whether it is the line's end (else its start).
#[derive(Debug, Clone, Copy)]
struct Endpoint {
    line: usize,
    at_end: bool,
    s: f64,
}

fn endpoints_on(g: &Garment, lines: &[Line], r: SegmentRef) -> Vec<Endpoint> {
    let tol = end_snap_s(g.segment(r).length());
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        if l.piece != r.piece {
            continue;
        }
        for (at_end, e) in [(false, l.stream.start), (true, l.stream.end)] {
            if let StreamEnd::Boundary { segment, s } = e {
                if segment == r.segment && s > tol && s < 1.0 - tol {
                    out.push(Endpoint { line: i, at_end, s });
                }
            }
        }
    }
    out
}

/// Inward unit normal of segment `r` at normalised arclength s (the loop is counter-clockwise).
pub fn inward_normal(g: &Garment, r: SegmentRef, s: f64) -> Vec2 {
    let curve = &g.segment(r).curve;
    let t = curve.param_at_arclen(s * curve.arclen(ARCLEN_ACCURACY_MM), ARCLEN_ACCURACY_MM);
    let d = curve.deriv(t);
    let n = Vec2::new(-d.y, d.x);
    let len = n.hypot();
    if len > 0.0 { n / len } else { Vec2::ZERO }
}

/// Move endpoint `e` of line `l` to normalised arclength `s`, displacing the line's other points
/// by (1 − t)² of the endpoint's displacement (thesis 6.3.1).
fn snap(g: &Garment, line: &mut Line, at_end: bool, segment: usize, s: f64) -> f64 {
    let r = SegmentRef { piece: line.piece, segment };
    let target = g.segment(r).curve.point_at_normalized_arclen(s, ARCLEN_ACCURACY_MM);
    let pts = &mut line.stream.points;
    if at_end {
        pts.reverse();
    }
    let d = target - pts[0];
    let total: f64 = pts.windows(2).map(|w| (w[1] - w[0]).hypot()).sum();
    if total > 0.0 {
        let mut acc = 0.0;
        let mut prev = pts[0];
        for p in pts.iter_mut().skip(1) {
            acc += (*p - prev).hypot();
            prev = *p;
            let t = (acc / total).min(1.0);
            *p += d * (1.0 - t) * (1.0 - t);
        }
    }
    pts[0] = target;
    if at_end {
        pts.reverse();
        line.stream.end = StreamEnd::Boundary { segment, s };
    } else {
        line.stream.start = StreamEnd::Boundary { segment, s };
    }
    d.hypot()
}

/// Pair and snap endpoints on every seam, continuing unpaired ones into the other piece.
pub fn align_across_seams(
    g: &Garment,
    lines: &mut Vec<Line>,
    trace: &Tracer,
    snap_mm: f64,
    max_rounds: usize,
) -> AlignmentReport {
    let mut report = AlignmentReport::default();
    for _round in 0..max_rounds {
        let mut added = false;
        for seam in &g.seams {
            added |= align_seam(g, seam, lines, trace, snap_mm, &mut report);
        }
        if !added {
            report.unmatched.clear();
            for seam in &g.seams {
                let (ea, eb) = (endpoints_on(g, lines, seam.a), endpoints_on(g, lines, seam.b));
                if !paired_exactly(seam, &ea, &eb) {
                    report.unmatched.push(format!(
                        "{}~{}",
                        g.segment_name(seam.a),
                        g.segment_name(seam.b)
                    ));
                }
            }
            return report;
        }
    }
    for seam in &g.seams {
        let (ea, eb) = (endpoints_on(g, lines, seam.a), endpoints_on(g, lines, seam.b));
        if !paired_exactly(seam, &ea, &eb) {
            report.unmatched.push(format!("{}~{}", g.segment_name(seam.a), g.segment_name(seam.b)));
        }
    }
    report
}

fn paired_exactly(seam: &Seam, ea: &[Endpoint], eb: &[Endpoint]) -> bool {
    if ea.len() != eb.len() {
        return false;
    }
    let mut sa: Vec<f64> = ea.iter().map(|e| e.s).collect();
    let mut sb: Vec<f64> = eb.iter().map(|e| seam.partner_param(e.s)).collect();
    sa.sort_by(f64::total_cmp);
    sb.sort_by(f64::total_cmp);
    sa.iter().zip(&sb).all(|(a, b)| (a - b).abs() < 1e-12)
}

/// One seam: snap close pairs, continue the rest. Returns whether any line was added.
fn align_seam(
    g: &Garment,
    seam: &Seam,
    lines: &mut Vec<Line>,
    trace: &Tracer,
    snap_mm: f64,
    report: &mut AlignmentReport,
) -> bool {
    let len_a = g.segment(seam.a).length().max(1e-9);
    let ea = endpoints_on(g, lines, seam.a);
    let eb = endpoints_on(g, lines, seam.b);
    // Candidate pairs by distance in a's normalised arclength, closest first.
    let mut cands: Vec<(f64, usize, usize)> = Vec::new();
    for (i, a) in ea.iter().enumerate() {
        for (j, b) in eb.iter().enumerate() {
            let d = (a.s - seam.partner_param(b.s)).abs() * len_a;
            if d <= snap_mm {
                cands.push((d, i, j));
            }
        }
    }
    cands.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut used_a = vec![false; ea.len()];
    let mut used_b = vec![false; eb.len()];
    for &(d, i, j) in &cands {
        if used_a[i] || used_b[j] {
            continue;
        }
        used_a[i] = true;
        used_b[j] = true;
        if d > 1e-12 * len_a {
            let s = 0.5 * (ea[i].s + seam.partner_param(eb[j].s));
            let m1 = snap(g, &mut lines[ea[i].line], ea[i].at_end, seam.a.segment, s);
            let m2 = snap(
                g,
                &mut lines[eb[j].line],
                eb[j].at_end,
                seam.b.segment,
                seam.partner_param(s),
            );
            report.snapped += 1;
            report.max_snap_mm = report.max_snap_mm.max(m1).max(m2);
        }
    }
    let mut added = false;
    let mut continue_into =
        |from: &[Endpoint], used: &[bool], to: SegmentRef, lines: &mut Vec<Line>| {
            for (e, &u) in from.iter().zip(used) {
                if u {
                    continue;
                }
                let s = seam.partner_param(e.s);
                let p = g.segment(to).curve.point_at_normalized_arclen(s, ARCLEN_ACCURACY_MM);
                let dir = inward_normal(g, to, s);
                let start = StreamEnd::Boundary { segment: to.segment, s };
                if let Some(stream) = trace(to.piece, p, start, dir) {
                    let mut stream = stream;
                    stream.start = start;
                    if let Some(first) = stream.points.first_mut() {
                        *first = p;
                    }
                    lines.push(Line { piece: to.piece, stream, origin: LineOrigin::Continuation });
                    report.continued += 1;
                    added = true;
                }
            }
        };
    continue_into(&ea, &used_a, seam.b, lines);
    continue_into(&eb, &used_b, seam.a, lines);
    added
}
