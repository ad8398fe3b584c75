//! Streamlines and separatrices of a piece's cross field (thesis 6.3, Algorithm 1).
//!
//! A streamline is integrated with Heun's method at a step of [`STEP_FRACTION`] × the mean
//! boundary edge of the field mesh, always following the cross arm nearest to the previous
//! direction (Algorithm 1's GetArmAngle). z is interpolated linearly in the triangle that holds
//! the point (a uniform grid of triangles finds it).
//!
//! Ends, in the order they are checked after every step:
//! - the step leaves the mesh: the crossing with the sampled boundary polygon is moved onto the
//!   exact curve (the step's line is intersected with the curve between the edge's end samples,
//!   or the nearest curve point when they do not bracket it); if that point is within
//!   [`CORNER_RADIUS_MM`] of a corner the end is [`StreamEnd::Corner`] and the last point the
//!   corner, else [`StreamEnd::Boundary`] `{ segment, s }` with the last point the exact curve
//!   point at normalised arclength s;
//! - the step passes within [`SINGULARITY_RADIUS`] × edge of a singularity: [`StreamEnd::Singularity`],
//!   last point = the singularity;
//! - the step passes within [`CORNER_RADIUS_MM`] of a corner: [`StreamEnd::Corner`], last point =
//!   the corner;
//! - the length exceeds [`LENGTH_LIMIT_PERIMETERS`] × the piece's perimeter (a closed or
//!   spiralling streamline), or the start lies outside the mesh and [`MAX_OUTSIDE_STEPS`] steps do
//!   not enter it (a start on the boundary with `direction` pointing out of the piece):
//!   [`trace_streamline`] returns `None`.
//!
//! A singularity or corner within its radius of the start (the one a separatrix leaves) ends the
//! streamline only after it has run 10 radii. A start exactly on the boundary with `direction`
//! pointing outwards ends at once on the boundary next to the start.
//!
//! Separatrices of a piece ([`trace_separatrices`]): 4 − index_quarters from every singularity
//! along the directions of eq. 6.7, and 1 − valence from every corner with valence ≤ −1 (a reflex
//! corner's two continue the two adjacent segments inwards), spread evenly over the corner's
//! interior angle. A separatrix joining two singularities (or a singularity and a reflex corner)
//! is traced from both ends; only the one from the lower-numbered start is kept.

use super::piece_field::{PieceCrossField, PieceField, StreamEnd, Streamline};
use super::singularity::separatrix_directions;
use std::f64::consts::PI;
use unseam_garment::{ARCLEN_ACCURACY_MM, Curve, Garment, Piece};
use unseam_geom::{ParamCurveNearest, Point, Vec2};

/// Heun step, in units of the field mesh's mean boundary edge length.
pub const STEP_FRACTION: f64 = 0.05;
/// A streamline ends at a singularity it passes closer than this many mean edge lengths.
pub const SINGULARITY_RADIUS: f64 = 0.4;
/// A streamline ends at a corner it reaches (or passes) within this distance (mm).
pub const CORNER_RADIUS_MM: f64 = 0.5;
/// A streamline longer than this many piece perimeters is abandoned.
pub const LENGTH_LIMIT_PERIMETERS: f64 = 2.0;
/// A streamline starting outside the mesh (on a curve that bulges past its samples) gets this
/// many steps to enter it.
pub const MAX_OUTSIDE_STEPS: usize = 20;

/// The separatrices of one piece and what went wrong tracing them.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TracedSeparatrices {
    /// Traced separatrices: singularities in order, then reflex corners.
    pub streamlines: Vec<Streamline>,
    /// Singularities whose directions are the even-spread fallback.
    pub fallback_directions: Vec<usize>,
    /// Separatrices abandoned at the length limit.
    pub unfinished: usize,
}

/// Point location and interpolation on a piece's field mesh.
struct Locator<'a> {
    f: &'a PieceField,
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    cells: Vec<Vec<u32>>,
}

impl<'a> Locator<'a> {
    fn new(f: &'a PieceField, cell: f64) -> Option<Self> {
        if !f.is_consistent() {
            return None;
        }
        let (mut lo, mut hi) = (Point::new(f64::MAX, f64::MAX), Point::new(f64::MIN, f64::MIN));
        for p in &f.vertices {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        if f.triangles.is_empty() || cell.is_nan() || cell <= 0.0 || hi.x.is_nan() || hi.x < lo.x {
            return None;
        }
        let nx = (((hi.x - lo.x) / cell).ceil() as usize).max(1);
        let ny = (((hi.y - lo.y) / cell).ceil() as usize).max(1);
        let mut cells = vec![Vec::new(); nx * ny];
        for (t, tri) in f.triangles.iter().enumerate() {
            let p = tri.map(|i| f.vertices.get(i as usize).copied().unwrap_or(lo));
            let (x0, x1) = (p[0].x.min(p[1].x).min(p[2].x), p[0].x.max(p[1].x).max(p[2].x));
            let (y0, y1) = (p[0].y.min(p[1].y).min(p[2].y), p[0].y.max(p[1].y).max(p[2].y));
            let (i0, i1) = (Self::idx(x0 - lo.x, cell, nx), Self::idx(x1 - lo.x, cell, nx));
            let (j0, j1) = (Self::idx(y0 - lo.y, cell, ny), Self::idx(y1 - lo.y, cell, ny));
            for j in j0..=j1 {
                for i in i0..=i1 {
                    cells[j * nx + i].push(t as u32);
                }
            }
        }
        Some(Locator { f, origin: lo, cell, nx, ny, cells })
    }

    fn idx(d: f64, cell: f64, n: usize) -> usize {
        ((d / cell).floor().max(0.0) as usize).min(n - 1)
    }

    fn bary(&self, t: u32, q: Point) -> [f64; 3] {
        let tri = self.f.triangles[t as usize];
        let p = tri.map(|i| self.f.vertices[i as usize]);
        let d = (p[1] - p[0]).cross(p[2] - p[0]);
        let l1 = (p[2] - p[1]).cross(q - p[1]) / d;
        let l2 = (p[0] - p[2]).cross(q - p[2]) / d;
        [l1, l2, 1.0 - l1 - l2]
    }

    fn cell_of(&self, q: Point) -> Option<(usize, usize)> {
        let (dx, dy) = (q.x - self.origin.x, q.y - self.origin.y);
        if !(dx.is_finite() && dy.is_finite()) {
            return None;
        }
        let (i, j) = ((dx / self.cell).floor(), (dy / self.cell).floor());
        if i < -1.0 || j < -1.0 || i > self.nx as f64 || j > self.ny as f64 {
            return None;
        }
        Some((Self::idx(dx, self.cell, self.nx), Self::idx(dy, self.cell, self.ny)))
    }

    /// The triangle holding q (tolerance 1e-12 in barycentric coordinates).
    fn locate(&self, q: Point) -> Option<(u32, [f64; 3])> {
        let (i, j) = self.cell_of(q)?;
        for &t in &self.cells[j * self.nx + i] {
            let b = self.bary(t, q);
            if b.iter().all(|&v| v >= -1e-12) {
                return Some((t, b));
            }
        }
        None
    }

    fn interpolate(&self, t: u32, b: [f64; 3]) -> Vec2 {
        let tri = self.f.triangles[t as usize];
        let z = tri.map(|i| self.f.z[i as usize]);
        z[0] * b[0] + z[1] * b[1] + z[2] * b[2]
    }

    /// z at q; outside the mesh, z of the nearest point of a nearby triangle.
    fn eval(&self, q: Point) -> Option<Vec2> {
        if let Some((t, b)) = self.locate(q) {
            return Some(self.interpolate(t, b));
        }
        let (i, j) = self.cell_of(q)?;
        let mut best: Option<(f64, u32, [f64; 3])> = None;
        for jj in j.saturating_sub(1)..=(j + 1).min(self.ny - 1) {
            for ii in i.saturating_sub(1)..=(i + 1).min(self.nx - 1) {
                for &t in &self.cells[jj * self.nx + ii] {
                    let b = self.bary(t, q);
                    let neg: f64 = b.iter().filter(|&&v| v < 0.0).map(|v| -v).sum();
                    if best.is_none_or(|(bn, _, _)| neg < bn) {
                        best = Some((neg, t, b));
                    }
                }
            }
        }
        let (_, t, b) = best?;
        let c = b.map(|v| v.max(0.0));
        let s: f64 = c.iter().sum();
        Some(self.interpolate(t, c.map(|v| v / s)))
    }
}

/// The cross arm of z nearest to direction `dir` (unit), or `dir` where z vanishes.
pub fn nearest_arm(z: Vec2, dir: Vec2) -> Vec2 {
    if z.hypot() < 1e-12 {
        return dir;
    }
    let th = z.y.atan2(z.x) / 4.0;
    (0..4)
        .map(|k| {
            let a = th + k as f64 * PI / 2.0;
            Vec2::new(a.cos(), a.sin())
        })
        .fold((f64::NEG_INFINITY, dir), |acc, v| {
            let d = v.dot(dir);
            if d > acc.0 { (d, v) } else { acc }
        })
        .1
}

fn unit(v: Vec2) -> Option<Vec2> {
    let l = v.hypot();
    (l > 0.0 && l.is_finite()).then(|| v / l)
}

/// Distance from c to segment [p, q].
fn segment_distance(p: Point, q: Point, c: Point) -> f64 {
    let d = q - p;
    let l2 = d.hypot2();
    let u = if l2 > 0.0 { ((c - p).dot(d) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (p + d * u).distance(c)
}

fn mean_boundary_edge(f: &PieceField) -> f64 {
    let nb = f.boundary.len();
    if nb < 2 || !f.is_consistent() {
        return 0.0;
    }
    let sum: f64 = (0..nb)
        .map(|k| {
            f.vertices[f.boundary[k].vertex as usize]
                .distance(f.vertices[f.boundary[(k + 1) % nb].vertex as usize])
        })
        .sum();
    sum / nb as f64
}

fn param_of_s(curve: &Curve, s: f64) -> f64 {
    let len = curve.arclen(ARCLEN_ACCURACY_MM);
    curve.param_at_arclen(s.clamp(0.0, 1.0) * len, ARCLEN_ACCURACY_MM)
}

/// Where the step p → q leaves the piece: (segment, s, point on the exact curve).
fn boundary_exit(piece: &Piece, f: &PieceField, p: Point, q: Point) -> Option<(usize, f64, Point)> {
    let nb = f.boundary.len();
    let d = q - p;
    let mut best: Option<(f64, usize, f64)> = None; // (u along step, edge, v along edge)
    for k in 0..nb {
        let a = f.vertices[f.boundary[k].vertex as usize];
        let b = f.vertices[f.boundary[(k + 1) % nb].vertex as usize];
        let e = b - a;
        let den = d.cross(e);
        if den.abs() < 1e-300 {
            continue;
        }
        let u = (a - p).cross(e) / den;
        let v = (a - p).cross(d) / den;
        if (-1e-9..=1.0 + 1e-9).contains(&u)
            && (-1e-9..=1.0 + 1e-9).contains(&v)
            && best.is_none_or(|(bu, _, _)| u < bu)
        {
            best = Some((u, k, v.clamp(0.0, 1.0)));
        }
    }
    let (k, v) = match best {
        Some((_, k, v)) => (k, v),
        None => {
            // Numerically missed: the boundary edge nearest to q.
            let mut nearest = (f64::INFINITY, 0, 0.0);
            for k in 0..nb {
                let a = f.vertices[f.boundary[k].vertex as usize];
                let b = f.vertices[f.boundary[(k + 1) % nb].vertex as usize];
                let e = b - a;
                let l2 = e.hypot2();
                let v = if l2 > 0.0 { ((q - a).dot(e) / l2).clamp(0.0, 1.0) } else { 0.0 };
                let dist = (a + e * v).distance(q);
                if dist < nearest.0 {
                    nearest = (dist, k, v);
                }
            }
            (nearest.1, nearest.2)
        }
    };
    let b0 = f.boundary[k];
    let b1 = f.boundary[(k + 1) % nb];
    let seg = b0.segment;
    let curve = &piece.boundary.get(seg)?.curve;
    let s0 = b0.s;
    let s1 = if b1.segment == seg && b1.s > s0 { b1.s } else { 1.0 };
    let (t0, t1) = (param_of_s(curve, s0), param_of_s(curve, s1));
    // Intersect the step's line with the exact curve on [t0, t1] by bisection when bracketed.
    let side = |t: f64| d.cross(curve.eval(t) - p);
    let (mut lo, mut hi) = (t0, t1);
    let (mut flo, fhi) = (side(lo), side(hi));
    let t = if flo * fhi <= 0.0 && d.hypot() > 0.0 {
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            let fm = side(mid);
            if fm * flo <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
                flo = fm;
            }
        }
        0.5 * (lo + hi)
    } else {
        let a = f.vertices[b0.vertex as usize];
        let b = f.vertices[b1.vertex as usize];
        let x = a.lerp(b, v);
        match curve {
            Curve::Line(l) => l.nearest(x, 1e-12).t,
            Curve::Cubic(c) => c.nearest(x, 1e-12).t,
        }
    };
    let len = curve.arclen(ARCLEN_ACCURACY_MM);
    let s = if len > 0.0 {
        (curve.arclen_to(t, ARCLEN_ACCURACY_MM) / len).clamp(0.0, 1.0)
    } else {
        0.0
    };
    Some((seg, s, curve.eval(t)))
}

/// Trace a streamline of piece field `f` from point `start` (inside the piece or on its
/// boundary), leaving along the cross arm nearest to `direction`, with Heun's method (thesis
/// Algorithm 1) at a step much smaller than the edges, until it reaches the boundary, comes within
/// a small radius of a singularity or a corner (see the module doc for the exact ends); `None` if
/// it exceeds the length limit, the piece index is invalid, the field is empty or `direction` is
/// zero. `start_end` is the StreamEnd recorded as its start; when it is a singularity the first
/// step follows `direction` itself (the field vanishes there). A singularity or corner at the
/// start ends the streamline only once it has run 10 of its radii (so a loop back to it is seen).
/// A start on the boundary should have `direction` pointing into the piece (e.g. the inward
/// normal); pointing out, the streamline ends at once on the boundary beside the start, or is
/// `None` when the start lies just outside the sampled polygon.
pub fn trace_streamline(
    garment: &Garment,
    piece: usize,
    f: &PieceCrossField,
    start: Point,
    start_end: StreamEnd,
    direction: Vec2,
) -> Option<Streamline> {
    let pc = garment.pieces.get(piece)?;
    let edge = mean_boundary_edge(&f.field);
    let loc = Locator::new(&f.field, 2.0 * edge.max(1e-6))?;
    trace_with(pc, f, &loc, edge, start, start_end, direction)
}

fn trace_with(
    pc: &Piece,
    f: &PieceCrossField,
    loc: &Locator,
    edge: f64,
    start: Point,
    start_end: StreamEnd,
    direction: Vec2,
) -> Option<Streamline> {
    let h = STEP_FRACTION * edge;
    if h.is_nan() || h <= 0.0 {
        return None;
    }
    let r_sing = SINGULARITY_RADIUS * edge;
    let limit = LENGTH_LIMIT_PERIMETERS * pc.perimeter();
    let mut dir = unit(direction)?;
    let mut first_free = matches!(start_end, StreamEnd::Singularity(_));
    let mut pts = vec![start];
    let mut p = start;
    let mut inside = loc.locate(start).is_some();
    let mut outside_steps = 0;
    let mut length = 0.0;
    while length <= limit {
        let d1 = if first_free { dir } else { nearest_arm(loc.eval(p)?, dir) };
        first_free = false;
        let pred = p + d1 * h;
        let d2 = loc.eval(pred).map_or(d1, |z| nearest_arm(z, d1));
        let d = unit(d1 + d2).unwrap_or(d1);
        let q = p + d * h;
        length += h;
        if loc.locate(q).is_none() {
            if inside {
                let (segment, s, x) = boundary_exit(pc, &f.field, p, q)?;
                let end = match nearest_corner(f, x, start, length) {
                    Some(c) => {
                        pts.push(f.corners[c].point);
                        StreamEnd::Corner(c)
                    }
                    None => {
                        pts.push(x);
                        StreamEnd::Boundary { segment, s }
                    }
                };
                return Some(Streamline { points: pts, start: start_end, end });
            }
            outside_steps += 1;
            if outside_steps > MAX_OUTSIDE_STEPS {
                return None;
            }
        } else {
            inside = true;
        }
        // Singularities passed on this step.
        let hit = f.singularities.iter().enumerate().find(|&(i, s)| {
            let own = start_end == StreamEnd::Singularity(i) || s.point.distance(start) < r_sing;
            (!own || length > 10.0 * r_sing) && segment_distance(p, q, s.point) < r_sing
        });
        if let Some((i, s)) = hit {
            pts.push(s.point);
            return Some(Streamline {
                points: pts,
                start: start_end,
                end: StreamEnd::Singularity(i),
            });
        }
        let corner = f.corners.iter().enumerate().find(|&(i, c)| {
            let own =
                start_end == StreamEnd::Corner(i) || c.point.distance(start) < CORNER_RADIUS_MM;
            (!own || length > 10.0 * CORNER_RADIUS_MM)
                && segment_distance(p, q, c.point) < CORNER_RADIUS_MM
        });
        if let Some((i, c)) = corner {
            pts.push(c.point);
            return Some(Streamline { points: pts, start: start_end, end: StreamEnd::Corner(i) });
        }
        pts.push(q);
        p = q;
        dir = d;
    }
    None
}

/// The corner within [`CORNER_RADIUS_MM`] of boundary point x (not a corner at the start right
/// after leaving it).
fn nearest_corner(f: &PieceCrossField, x: Point, start: Point, length: f64) -> Option<usize> {
    f.corners
        .iter()
        .enumerate()
        .filter(|&(_, c)| {
            (c.point.distance(start) >= CORNER_RADIUS_MM || length > 10.0 * CORNER_RADIUS_MM)
                && c.point.distance(x) < CORNER_RADIUS_MM
        })
        .min_by(|a, b| a.1.point.distance(x).total_cmp(&b.1.point.distance(x)))
        .map(|(i, _)| i)
}

/// Trace every separatrix of the piece: from each singularity along its eq. 6.7 directions, from
/// each corner with valence ≤ −1 along 1 − valence directions spread over its interior angle.
pub fn trace_separatrices(
    garment: &Garment,
    piece: usize,
    f: &PieceCrossField,
) -> TracedSeparatrices {
    let mut out = TracedSeparatrices::default();
    let Some(pc) = garment.pieces.get(piece) else { return out };
    let edge = mean_boundary_edge(&f.field);
    let Some(loc) = Locator::new(&f.field, 2.0 * edge.max(1e-6)) else { return out };
    let mut lines = Vec::new();
    for (i, s) in f.singularities.iter().enumerate() {
        let (dirs, fallback) = separatrix_directions(&f.field, s);
        if fallback {
            out.fallback_directions.push(i);
        }
        for th in dirs {
            let d = Vec2::new(th.cos(), th.sin());
            match trace_with(pc, f, &loc, edge, s.point, StreamEnd::Singularity(i), d) {
                Some(l) => lines.push(l),
                None => out.unfinished += 1,
            }
        }
    }
    for (i, c) in f.corners.iter().enumerate() {
        if c.valence > -1 {
            continue;
        }
        let Some(t_out) =
            pc.boundary.get(c.segment).and_then(|s| super::corners::end_tangent(&s.curve, false))
        else {
            continue;
        };
        let interior = PI - c.turn_deg.to_radians();
        let sectors = (2 - c.valence) as usize;
        let base = t_out.y.atan2(t_out.x);
        for k in 1..sectors {
            let a = base + interior * k as f64 / sectors as f64;
            let d = Vec2::new(a.cos(), a.sin());
            match trace_with(pc, f, &loc, edge, c.point, StreamEnd::Corner(i), d) {
                Some(l) => lines.push(l),
                None => out.unfinished += 1,
            }
        }
    }
    // A line between two singular ends is traced from both: keep the one with the lower start.
    let key = |e: StreamEnd| match e {
        StreamEnd::Singularity(i) => Some((0, i)),
        StreamEnd::Corner(i) => Some((1, i)),
        StreamEnd::Boundary { .. } => None,
    };
    let mut keep = vec![true; lines.len()];
    for a in 0..lines.len() {
        for b in 0..lines.len() {
            if a == b || !keep[a] || !keep[b] {
                continue;
            }
            let (la, lb) = (&lines[a], &lines[b]);
            if let (Some(sa), Some(ea)) = (key(la.start), key(la.end)) {
                if key(lb.start) == Some(ea) && key(lb.end) == Some(sa) && sa > ea {
                    keep[a] = false;
                }
            }
        }
    }
    out.streamlines = lines.into_iter().zip(keep).filter(|(_, k)| *k).map(|(l, _)| l).collect();
    out
}
