//! Singularities of a piece's cross field and their separatrix directions (thesis 6.2,
//! eq. 6.1–6.7).
//!
//! A triangle holds a singularity when arg z winds around its three edges (each edge's change of
//! arg z taken in (−π, π]); the winding in turns is the singularity's index in quarters (+1: a
//! +1/4 singularity with 3 separatrices, −1: −1/4 with 5). Its position solves the linear
//! interpolation F = G = 0 in the triangle (eq. 6.1, barycentric, clamped to the triangle).
//! Singular triangles touching a corner vertex are omitted: that winding is the corner's.
//! Close ±1/4 pairs in regions where |z| is near zero are cancelled as noise (the harmonic field
//! decays in the middle of wide pieces and its rounding noise then winds).
//!
//! Separatrix directions: with the constant gradients a = ∂F/∂x, b = ∂F/∂y, c = ∂G/∂x,
//! d = ∂G/∂y in the singularity's triangle (eq. 6.2–6.6), a separatrix leaves at angle θ where
//! the linearised field points along 4θ: sin 4θ (a cos θ + b sin θ) = cos 4θ (c cos θ + d sin θ)
//! (eq. 6.7) with the linearised field and (cos 4θ, sin 4θ) on the same side (the thesis's sign
//! condition). Roots are bracketed on [`DIRECTION_SAMPLES`] samples of [0, 2π) and refined by
//! bisection; when their number is not 4 − index_quarters the directions are spread evenly from
//! the best root, and the caller records that.
//!
//! Invariant: Σ index_quarters over the singularities of a piece = 4 − Σ corner valences
//! (Poincaré–Hopf on a disk), checked on every piece of the GarmentCode garments by the tests.

use super::piece_field::{Corner, PieceField, Singularity};
use std::f64::consts::PI;
use unseam_geom::{Point, Vec2};

/// Samples of [0, 2π) used to bracket the roots of eq. 6.7.
pub const DIRECTION_SAMPLES: usize = 7200;
/// A ±1/4 pair closer than this many spacings is noise when |z| is small around both.
pub const NOISE_PAIR_SPACINGS: f64 = 4.0;
/// "Small" |z| for noise pairs: below this at every vertex of both triangles.
pub const NOISE_MAGNITUDE: f64 = 0.05;

/// Singularities found in a piece's field, and what was removed.
#[derive(Debug, Clone, PartialEq)]
pub struct FoundSingularities {
    /// The singularities kept, in triangle order.
    pub singularities: Vec<Singularity>,
    /// ±1/4 pairs cancelled as noise.
    pub cancelled_pairs: usize,
    /// Singular triangles omitted because they touch a corner vertex.
    pub corner_omitted: usize,
}

fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(2.0 * PI);
    if r > PI { r - 2.0 * PI } else { r }
}

fn arg(z: Vec2) -> f64 {
    z.y.atan2(z.x)
}

/// The winding of arg z around a triangle (in turns), i.e. the singularity index in quarters.
pub fn triangle_index_quarters(field: &PieceField, t: usize) -> i32 {
    let Some(tri) = field.triangles.get(t) else { return 0 };
    let z = tri.map(|i| field.z.get(i as usize).copied().unwrap_or(Vec2::ZERO));
    let w: f64 = (0..3).map(|k| wrap(arg(z[(k + 1) % 3]) - arg(z[k]))).sum();
    (w / (2.0 * PI)).round() as i32
}

/// Barycentric zero of the linear interpolation of z in triangle `t` (eq. 6.1), clamped.
fn triangle_zero(field: &PieceField, t: usize) -> Point {
    let tri = field.triangles[t];
    let p = tri.map(|i| field.vertices[i as usize]);
    let z = tri.map(|i| field.z[i as usize]);
    // α (z1 − z3) + β (z2 − z3) = −z3.
    let (a11, a12, a21, a22) = (z[0].x - z[2].x, z[1].x - z[2].x, z[0].y - z[2].y, z[1].y - z[2].y);
    let det = a11 * a22 - a12 * a21;
    let (mut al, mut be) = if det.abs() > 1e-300 {
        ((-z[2].x * a22 + a12 * z[2].y) / det, (-a11 * z[2].y + a21 * z[2].x) / det)
    } else {
        (1.0 / 3.0, 1.0 / 3.0)
    };
    al = al.clamp(0.0, 1.0);
    be = be.clamp(0.0, 1.0);
    if al + be > 1.0 {
        let s = al + be;
        al /= s;
        be /= s;
    }
    let ga = 1.0 - al - be;
    Point::new(al * p[0].x + be * p[1].x + ga * p[2].x, al * p[0].y + be * p[1].y + ga * p[2].y)
}

/// Every singularity of the field, corner triangles omitted and noise pairs cancelled.
/// `spacing_mm` is the field mesh's spacing (it scales the noise-pair radius).
pub fn find_singularities(
    field: &PieceField,
    corners: &[Corner],
    spacing_mm: f64,
) -> FoundSingularities {
    if !field.is_consistent() {
        return FoundSingularities {
            singularities: Vec::new(),
            cancelled_pairs: 0,
            corner_omitted: 0,
        };
    }
    let nb = field.boundary.len();
    // Boundary vertices at a corner (a joint with valence ≠ 0).
    let mut is_corner = vec![false; field.vertices.len()];
    for b in &field.boundary {
        if b.s <= 0.0 && corners.iter().any(|c| c.segment == b.segment) {
            if let Some(f) = is_corner.get_mut(b.vertex as usize) {
                *f = true;
            }
        }
    }
    let mut found = Vec::new();
    let mut corner_omitted = 0;
    for (t, tri) in field.triangles.iter().enumerate() {
        let q = triangle_index_quarters(field, t);
        if q == 0 {
            continue;
        }
        if tri.iter().any(|&i| (i as usize) < nb && is_corner[i as usize]) {
            corner_omitted += 1;
            continue;
        }
        found.push(Singularity {
            point: triangle_zero(field, t),
            triangle: t as u32,
            index_quarters: q,
        });
    }
    // Noise pairs: opposite indices, close, small |z| around both; closest pairs first.
    let small = |s: &Singularity| {
        field.triangles[s.triangle as usize]
            .iter()
            .all(|&i| field.z[i as usize].hypot() < NOISE_MAGNITUDE)
    };
    let radius = NOISE_PAIR_SPACINGS * spacing_mm;
    let mut pairs = Vec::new();
    for i in 0..found.len() {
        for j in i + 1..found.len() {
            let (a, b) = (&found[i], &found[j]);
            let d = a.point.distance(b.point);
            if a.index_quarters == -b.index_quarters && d < radius && small(a) && small(b) {
                pairs.push((d, i, j));
            }
        }
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut gone = vec![false; found.len()];
    let mut cancelled_pairs = 0;
    for (_, i, j) in pairs {
        if !gone[i] && !gone[j] {
            gone[i] = true;
            gone[j] = true;
            cancelled_pairs += 1;
        }
    }
    let singularities = found.into_iter().zip(gone).filter(|(_, g)| !g).map(|(s, _)| s).collect();
    FoundSingularities { singularities, cancelled_pairs, corner_omitted }
}

/// The Jacobian (a, b, c, d) of (F, G) in triangle `t` (eq. 6.5–6.6, constant per triangle).
pub fn triangle_jacobian(field: &PieceField, t: usize) -> Option<[f64; 4]> {
    let tri = field.triangles.get(t)?;
    if tri.iter().any(|&i| i as usize >= field.vertices.len() || i as usize >= field.z.len()) {
        return None;
    }
    let p = tri.map(|i| field.vertices[i as usize]);
    let z = tri.map(|i| field.z[i as usize]);
    let double_area = (p[1] - p[0]).cross(p[2] - p[0]);
    if double_area.abs() <= 0.0 {
        return None;
    }
    let b = [p[1].y - p[2].y, p[2].y - p[0].y, p[0].y - p[1].y];
    let c = [p[2].x - p[1].x, p[0].x - p[2].x, p[1].x - p[0].x];
    let mut j = [0.0; 4];
    for k in 0..3 {
        j[0] += b[k] * z[k].x;
        j[1] += c[k] * z[k].x;
        j[2] += b[k] * z[k].y;
        j[3] += c[k] * z[k].y;
    }
    Some(j.map(|v| v / double_area))
}

/// Separatrix directions (angles, radians in [0, 2π)) of a singularity, and whether they are the
/// even-spread fallback.
pub fn separatrix_directions(field: &PieceField, s: &Singularity) -> (Vec<f64>, bool) {
    let expected = (4 - s.index_quarters).max(1) as usize;
    let Some([a, b, c, d]) = triangle_jacobian(field, s.triangle as usize) else {
        return ((0..expected).map(|k| 2.0 * PI * k as f64 / expected as f64).collect(), true);
    };
    // cross(θ) = cos4θ·G − sin4θ·F of the linearised field (F, G); dot = cos4θ·F + sin4θ·G.
    let lin = |th: f64| (a * th.cos() + b * th.sin(), c * th.cos() + d * th.sin());
    let cross = |th: f64| {
        let (f, g) = lin(th);
        (4.0 * th).cos() * g - (4.0 * th).sin() * f
    };
    let dot = |th: f64| {
        let (f, g) = lin(th);
        (4.0 * th).cos() * f + (4.0 * th).sin() * g
    };
    let n = DIRECTION_SAMPLES;
    let step = 2.0 * PI / n as f64;
    let mut roots = Vec::new();
    for k in 0..n {
        let (mut lo, mut hi) = (k as f64 * step, (k + 1) as f64 * step);
        let (mut flo, fhi) = (cross(lo), cross(hi));
        if flo == 0.0 {
            if dot(lo) > 0.0 {
                roots.push(lo);
            }
            continue;
        }
        if flo * fhi >= 0.0 {
            continue;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            let fm = cross(mid);
            if fm * flo <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
                flo = fm;
            }
        }
        let r = 0.5 * (lo + hi);
        if dot(r) > 0.0 {
            roots.push(r.rem_euclid(2.0 * PI));
        }
    }
    if roots.len() == expected {
        return (roots, false);
    }
    // Fallback: the root (or sample) where the linearised field best points along 4θ.
    let score = |th: f64| {
        let (f, g) = lin(th);
        let r = (f * f + g * g).sqrt();
        if r > 0.0 { dot(th) / r } else { -1.0 }
    };
    let candidates: Vec<f64> =
        if roots.is_empty() { (0..n).map(|k| k as f64 * step).collect() } else { roots };
    let best = candidates.iter().copied().fold((f64::NEG_INFINITY, 0.0), |acc, th| {
        let sc = score(th);
        if sc > acc.0 { (sc, th) } else { acc }
    });
    let out = (0..expected)
        .map(|k| (best.1 + 2.0 * PI * k as f64 / expected as f64).rem_euclid(2.0 * PI))
        .collect();
    (out, true)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A square grid mesh of (n+1)² vertices at unit spacing with z = zf(position).
    fn grid(n: u32, zf: impl Fn(Point) -> Vec2) -> PieceField {
        let mut vertices = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                vertices.push(Point::new(f64::from(i), f64::from(j)));
            }
        }
        let id = |i: u32, j: u32| j * (n + 1) + i;
        let mut triangles = Vec::new();
        for j in 0..n {
            for i in 0..n {
                triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        let z = vertices.iter().map(|&p| zf(p)).collect();
        PieceField { vertices, triangles, boundary: Vec::new(), z }
    }

    fn mul(a: Vec2, b: Vec2) -> Vec2 {
        Vec2::new(a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x)
    }

    #[test]
    fn linear_fields_give_one_singularity_with_three_or_five_separatrices() {
        let c = Point::new(4.3, 5.6);
        for (sign, want) in [(1.0, 3usize), (-1.0, 5)] {
            let f = grid(10, |p| Vec2::new(p.x - c.x, sign * (p.y - c.y)));
            let found = find_singularities(&f, &[], 1.0);
            assert_eq!(found.singularities.len(), 1);
            let s = found.singularities[0];
            assert_eq!(s.index_quarters, sign as i32);
            assert!(s.point.distance(c) < 1e-9, "{:?}", s.point);
            let (dirs, fallback) = separatrix_directions(&f, &s);
            assert!(!fallback);
            assert_eq!(dirs.len(), want);
            // z = w: θ = 2πk/3; z = w̄: θ = 2πk/5.
            for (k, th) in dirs.iter().enumerate() {
                let expect = 2.0 * PI * k as f64 / want as f64;
                assert!((th - expect).abs() < 1e-9, "{th} vs {expect}");
            }
        }
    }

    #[test]
    fn close_pair_in_a_vanishing_field_is_cancelled_as_noise() {
        let (a, b) = (Point::new(4.5, 5.2), Point::new(6.4, 5.3));
        let pair = |scale: f64| {
            move |p: Point| {
                let u = Vec2::new(p.x - a.x, p.y - a.y);
                let v = Vec2::new(p.x - b.x, -(p.y - b.y));
                mul(u, v) * scale
            }
        };
        let weak = find_singularities(&grid(10, pair(0.002)), &[], 1.0);
        assert_eq!((weak.singularities.len(), weak.cancelled_pairs), (0, 1));
        let strong = find_singularities(&grid(10, pair(1.0)), &[], 1.0);
        assert_eq!(strong.cancelled_pairs, 0);
        let mut q: Vec<i32> = strong.singularities.iter().map(|s| s.index_quarters).collect();
        q.sort_unstable();
        assert_eq!(q, vec![-1, 1]);
    }
}
