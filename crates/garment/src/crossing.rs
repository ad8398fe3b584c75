//! Does a piece's boundary cross or touch itself?
//!
//! Each segment is replaced by a polyline within [`FLATTEN_TOLERANCE_MM`] of the curve (uniform
//! parameter steps, count from the cubic's second-difference bound), and every pair of chords is
//! tested with the exact predicate [`segments_cross`] — a yes/no decision must not depend on a
//! tolerance (the tolerance only decides how finely curves are followed). Candidate pairs come
//! from a sweep over x (chords sorted by their left end, an active list pruned by right end), so
//! the work is O(n log n + pairs whose x-ranges overlap) rather than all pairs. Chords that only
//! share an endpoint do not cross; a polyline vertex that occurs twice (a loop pinched at a
//! point) does.
//!
//! Limits: two curves closer than the tolerance may be reported as touching, and a crossing
//! smaller than the tolerance may be missed — both far below the precision of cut fabric.

use crate::{Curve, Piece};
use unseam_geom::segments_cross;
use unseam_geom::{ParamCurve, Point};

/// Largest distance (mm) between a curve and the polyline that stands for it.
pub const FLATTEN_TOLERANCE_MM: f64 = 0.01;

/// One place where a boundary meets itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// Index of one segment involved.
    pub first: usize,
    /// Index of the other (equal to `first` when a single cubic loops over itself).
    pub second: usize,
    /// Approximately where (mm).
    pub at: Point,
}

/// Points of a polyline following the curve within the tolerance; first and last are the curve's
/// exact end points.
fn flatten(curve: &Curve, tolerance: f64, out: &mut Vec<Point>) {
    match curve {
        Curve::Line(l) => out.push(l.p0),
        Curve::Cubic(c) => {
            // |B''| ≤ 6·max(|p0 − 2p1 + p2|, |p1 − 2p2 + p3|); a chord over a parameter step
            // 1/n deviates from the curve by at most |B''|/(8n²).
            let m = ((c.p0 - 2.0 * c.p1.to_vec2() + c.p2.to_vec2()).to_vec2().hypot())
                .max((c.p1 - 2.0 * c.p2.to_vec2() + c.p3.to_vec2()).to_vec2().hypot());
            let n = (6.0 * m / (8.0 * tolerance)).sqrt().ceil();
            let n = if n.is_finite() { (n as usize).clamp(4, 1024) } else { 4 };
            out.push(c.p0);
            for k in 1..n {
                out.push(c.eval(k as f64 / n as f64));
            }
        }
    }
}

/// The first place (in a deterministic order) where the boundary meets itself, if any.
pub fn find_crossing(piece: &Piece) -> Option<Crossing> {
    // The closed polyline: vertex i starts chord i; owner[i] is the segment chord i lies on.
    let mut pts = Vec::new();
    let mut owner = Vec::new();
    for (i, seg) in piece.boundary.iter().enumerate() {
        let before = pts.len();
        flatten(&seg.curve, FLATTEN_TOLERANCE_MM, &mut pts);
        owner.extend(std::iter::repeat_n(i, pts.len() - before));
    }
    let n = pts.len();
    if n < 2 {
        return None;
    }
    // A vertex visited twice pinches the loop.
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| pts[i].x.total_cmp(&pts[j].x).then(pts[i].y.total_cmp(&pts[j].y)));
    for w in order.windows(2) {
        if pts[w[0]] == pts[w[1]] {
            let (i, j) = (w[0].min(w[1]), w[0].max(w[1]));
            return Some(Crossing { first: owner[i], second: owner[j], at: pts[i] });
        }
    }
    let chord = |i: usize| (pts[i], pts[(i + 1) % n]);
    let min_x = |i: usize| chord(i).0.x.min(chord(i).1.x);
    let max_x = |i: usize| chord(i).0.x.max(chord(i).1.x);
    let mut by_left: Vec<usize> = (0..n).collect();
    by_left.sort_by(|&i, &j| min_x(i).total_cmp(&min_x(j)).then(i.cmp(&j)));
    let mut active: Vec<usize> = Vec::new();
    let mut best: Option<(usize, usize)> = None;
    for &i in &by_left {
        let left = min_x(i);
        active.retain(|&j| max_x(j) >= left);
        let (p1, p2) = chord(i);
        let (ylo, yhi) = (p1.y.min(p2.y), p1.y.max(p2.y));
        for &j in &active {
            let (q1, q2) = chord(j);
            if q1.y.max(q2.y) < ylo || q1.y.min(q2.y) > yhi {
                continue;
            }
            if segments_cross(p1, p2, q1, q2) {
                let pair = (i.min(j), i.max(j));
                if best.is_none_or(|b| pair < b) {
                    best = Some(pair);
                }
            }
        }
        active.push(i);
    }
    best.map(|(i, j)| {
        let (p1, p2) = chord(i);
        let (q1, q2) = chord(j);
        Crossing { first: owner[i], second: owner[j], at: meeting_point(p1, p2, q1, q2) }
    })
}

/// Where two chords known to meet do so (the intersection of their lines, or for collinear
/// overlapping chords an end point lying on the other).
fn meeting_point(p1: Point, p2: Point, q1: Point, q2: Point) -> Point {
    let (d, e) = (p2 - p1, q2 - q1);
    let den = d.cross(e);
    if den != 0.0 {
        let t = (q1 - p1).cross(e) / den;
        if t.is_finite() {
            return p1 + d * t.clamp(0.0, 1.0);
        }
    }
    let on = |a: Point, b: Point, c: Point| {
        c.x >= a.x.min(b.x) && c.x <= a.x.max(b.x) && c.y >= a.y.min(b.y) && c.y <= a.y.max(b.y)
    };
    [q1, q2].into_iter().find(|&c| on(p1, p2, c)).unwrap_or(p1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Segment;
    use unseam_geom::{CubicBez, Line};

    fn lines(points: &[(f64, f64)]) -> Piece {
        let n = points.len();
        Piece {
            name: "p".into(),
            boundary: (0..n)
                .map(|i| Segment {
                    id: format!("s{i}"),
                    curve: Curve::Line(Line::new(points[i], points[(i + 1) % n])),
                })
                .collect(),
            placement: None,
            grain: crate::DEFAULT_GRAIN,
            mirror_of: None,
        }
    }

    #[test]
    fn square_is_simple_bowtie_crosses() {
        assert_eq!(find_crossing(&lines(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)])), None);
        let c = find_crossing(&lines(&[(0., 0.), (1., 1.), (1., 0.), (0., 1.)]));
        let c = c.map(|c| (c.first, c.second, c.at));
        assert_eq!(c, Some((0, 2, Point::new(0.5, 0.5))));
    }

    #[test]
    fn pinched_loop_touches() {
        // Two triangles sharing the vertex (1, 0), drawn as one loop.
        let p = lines(&[(0., 0.), (1., 0.), (2., -1.), (2., 1.), (1., 0.), (0., 1.)]);
        assert!(find_crossing(&p).is_some());
    }

    #[test]
    fn cubic_bulging_across_the_loop_crosses() {
        let mut p = lines(&[(0., 0.), (10., 0.), (10., 10.), (0., 10.)]);
        // The top edge dips below the bottom edge.
        p.boundary[2].curve =
            Curve::Cubic(CubicBez::new((10., 10.), (10., -20.), (0., -20.), (0., 10.)));
        let c = find_crossing(&p).map(|c| (c.first, c.second));
        assert_eq!(c, Some((0, 2)));
    }
}
