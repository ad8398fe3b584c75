//! What the settled garment is measured by (the numbers in `drape.json`):
//!
//! * **seam gap**: for every seam vertex pair, the 3D distance between its two vertices (mm);
//!   max and 95th percentile. Sewn means 0.
//! * **stretch**: for every mesh edge, max(0, ℓ/ℓ₀ − 1) with ℓ its 3D length and ℓ₀ its flat
//!   rest length; 95th percentile and max (0.01 = 1 %). **Compression** likewise
//!   max(0, 1 − ℓ/ℓ₀) (eased seams and folds shorten edges).
//! * **inverted triangles**: a triangle's *signed area ratio* is its 3D area over its rest area,
//!   with the sign of n·m, where n is its normal (from its counter-clockwise rest order, so the
//!   printed side) and m the sum of the unit normals of the triangles sharing an edge with it in
//!   the same piece. A triangle is inverted when that ratio is ≤ 0 — it faces against its
//!   neighbours (turned inside out) or has collapsed to no area. A triangle with no neighbour
//!   counts by its area alone.
//!
//! The most stretched edge is named with its piece, 3D midpoint, rest length and how many seam
//! pairs its vertices are in. The first inverted triangles are listed with their piece and 3D
//! position.
//!
//! Percentiles are nearest-rank on the sorted values (deterministic).

use crate::sewn::{SewnGarment, SewnPiece};
use crate::vec3::{add, cross, dot, norm, normalize, scale, sub};
use serde::Serialize;

/// The settled garment's measurements.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Measures {
    /// Seam vertex pairs measured.
    pub seam_pairs: usize,
    /// Largest seam gap, mm.
    pub seam_gap_max_mm: f64,
    /// 95th percentile of the seam gaps, mm.
    pub seam_gap_p95_mm: f64,
    /// The two pieces of the pair with the largest gap (`piece – piece`; empty without seams).
    pub seam_gap_worst: String,
    /// Edges measured.
    pub edges: usize,
    /// 95th percentile of max(0, ℓ/ℓ₀ − 1) over the edges.
    pub stretch_p95: f64,
    /// Largest max(0, ℓ/ℓ₀ − 1).
    pub stretch_max: f64,
    /// Where the largest stretch is (`None` without edges).
    pub stretch_max_at: Option<StretchedEdge>,
    /// 95th percentile of max(0, 1 − ℓ/ℓ₀) over the edges.
    pub compression_p95: f64,
    /// Triangles.
    pub triangles: usize,
    /// Triangles with signed area ratio ≤ 0.
    pub inverted_triangles: usize,
    /// Smallest signed area ratio.
    pub min_area_ratio: f64,
    /// Where the inverted triangles are: the first [`MAX_LISTED`] in piece and triangle order.
    pub inverted_at: Vec<InvertedTriangle>,
}

/// How many inverted triangles [`Measures::inverted_at`] lists.
pub const MAX_LISTED: usize = 20;

/// The most stretched edge.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StretchedEdge {
    /// Its piece.
    pub piece: String,
    /// Its two vertices (indices into the piece's mesh).
    pub vertices: [u32; 2],
    /// Its midpoint in 3D, mm.
    pub at_mm: [f64; 3],
    /// Its rest length, mm.
    pub rest_mm: f64,
    /// Seam pairs its two vertices are in, in all: 0 inside a piece, 1–2 along a seam, more at a
    /// seam corner (where several seams meet, e.g. an underarm).
    pub seam_pairs: usize,
}

/// One inverted triangle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InvertedTriangle {
    /// Its piece.
    pub piece: String,
    /// Its index in the piece's triangles.
    pub triangle: usize,
    /// Its centroid in 3D, mm.
    pub at_mm: [f64; 3],
    /// Its signed area ratio.
    pub area_ratio: f64,
}

/// Nearest-rank percentile of unsorted values (0 for none).
pub fn percentile(values: &mut [f64], q: f64) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.sort_by(f64::total_cmp);
    let rank = ((q * values.len() as f64).ceil() as usize).clamp(1, values.len());
    values[rank - 1]
}

/// 3D area vector (½·(b − a) × (c − a)) of a triangle.
pub fn area_vector(p: &[[f64; 3]], t: [u32; 3]) -> [f64; 3] {
    let [a, b, c] = t.map(|i| p[i as usize]);
    crate::vec3::scale(cross(sub(b, a), sub(c, a)), 0.5)
}

/// Measure a garment.
pub fn measure(g: &SewnGarment) -> Measures {
    let (seam_gap_max_mm, seam_gap_p95_mm, seam_gap_worst) = seam_gaps(g);
    let in_pairs = seam_pair_counts(g);
    let mut acc = Accumulated { min_ratio: f64::INFINITY, ..Accumulated::default() };
    for (pi, p) in g.pieces.iter().enumerate() {
        let (normals, around) = measure_edges(pi, p, &in_pairs, &mut acc);
        measure_triangles(p, &normals, &around, &mut acc);
    }
    let Accumulated {
        mut strain,
        mut squeeze,
        stretch_max_at,
        triangles,
        inverted,
        min_ratio,
        inverted_at,
    } = acc;
    let edges = strain.len();
    let stretch_max = strain.iter().copied().fold(0.0, f64::max);
    let stretch_p95 = percentile(&mut strain, 0.95);
    let compression_p95 = percentile(&mut squeeze, 0.95);
    Measures {
        seam_pairs: g.seams.len(),
        seam_gap_max_mm,
        seam_gap_p95_mm,
        seam_gap_worst,
        edges,
        stretch_p95,
        stretch_max,
        stretch_max_at: stretch_max_at.map(|(_, e)| e),
        compression_p95,
        triangles,
        inverted_triangles: inverted,
        min_area_ratio: if min_ratio.is_finite() { min_ratio } else { 0.0 },
        inverted_at,
    }
}

/// What the per-piece stages add up over the garment.
#[derive(Default)]
struct Accumulated {
    strain: Vec<f64>,
    squeeze: Vec<f64>,
    stretch_max_at: Option<(f64, StretchedEdge)>,
    triangles: usize,
    inverted: usize,
    min_ratio: f64,
    inverted_at: Vec<InvertedTriangle>,
}

/// The largest seam gap (mm), the p95 gap and the pieces of the worst seam.
fn seam_gaps(g: &SewnGarment) -> (f64, f64, String) {
    let mut gaps: Vec<f64> = g
        .seams
        .iter()
        .map(|s| {
            let a = g.pieces[s.a.0 as usize].position[s.a.1 as usize];
            let b = g.pieces[s.b.0 as usize].position[s.b.1 as usize];
            norm(sub(a, b)) * 1e3
        })
        .collect();
    let mut seam_gap_max_mm = 0.0;
    let mut seam_gap_worst = String::new();
    for (s, &gap) in g.seams.iter().zip(&gaps) {
        if gap > seam_gap_max_mm || seam_gap_worst.is_empty() {
            seam_gap_max_mm = gap;
            seam_gap_worst =
                format!("{} – {}", g.pieces[s.a.0 as usize].name, g.pieces[s.b.0 as usize].name);
        }
    }
    let seam_gap_p95_mm = percentile(&mut gaps, 0.95);
    (seam_gap_max_mm, seam_gap_p95_mm, seam_gap_worst)
}

/// How many seam pairs each (piece, vertex) is in.
fn seam_pair_counts(g: &SewnGarment) -> std::collections::BTreeMap<(u32, u32), usize> {
    let mut in_pairs: std::collections::BTreeMap<(u32, u32), usize> = Default::default();
    for s in &g.seams {
        *in_pairs.entry(s.a).or_default() += 1;
        *in_pairs.entry(s.b).or_default() += 1;
    }
    in_pairs
}

/// Stretch and compression of every edge of piece `pi` (into `acc`); returns each triangle's
/// area vector and the sum of its neighbours' unit normals (for the inversion test).
fn measure_edges(
    pi: usize,
    p: &SewnPiece,
    in_pairs: &std::collections::BTreeMap<(u32, u32), usize>,
    acc: &mut Accumulated,
) -> (Vec<[f64; 3]>, Vec<[f64; 3]>) {
    let mut edges: Vec<(u32, u32, usize)> = Vec::with_capacity(p.triangles.len() * 3);
    for (ti, t) in p.triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.push((a.min(b), a.max(b), ti));
        }
    }
    edges.sort_unstable();
    let normals: Vec<[f64; 3]> = p.triangles.iter().map(|&t| area_vector(&p.position, t)).collect();
    let mut around = vec![[0.0; 3]; p.triangles.len()];
    let mut k = 0;
    while k < edges.len() {
        let (a, b, t0) = edges[k];
        let (r0, r1) = (p.rest[a as usize], p.rest[b as usize]);
        let l0 = ((r0[0] - r1[0]).powi(2) + (r0[1] - r1[1]).powi(2)).sqrt() * 1e-3;
        let l = norm(sub(p.position[a as usize], p.position[b as usize]));
        if l0 > 0.0 {
            let e = (l / l0 - 1.0).max(0.0);
            acc.strain.push(e);
            acc.squeeze.push((1.0 - l / l0).max(0.0));
            if e > 0.0 && acc.stretch_max_at.as_ref().is_none_or(|(m, _)| e > *m) {
                let (pa, pb) = (p.position[a as usize], p.position[b as usize]);
                let mid = scale(add(pa, pb), 0.5e3);
                let pairs = |v: u32| in_pairs.get(&(pi as u32, v)).copied().unwrap_or(0);
                acc.stretch_max_at = Some((
                    e,
                    StretchedEdge {
                        piece: p.name.clone(),
                        vertices: [a, b],
                        at_mm: mid.map(|v| (v * 10.0).round() / 10.0),
                        rest_mm: (l0 * 1e4).round() / 10.0,
                        seam_pairs: pairs(a) + pairs(b),
                    },
                ));
            }
        }
        let mut m = k + 1;
        while m < edges.len() && edges[m].0 == a && edges[m].1 == b {
            let t1 = edges[m].2;
            around[t0] = add(around[t0], normalize(normals[t1]));
            around[t1] = add(around[t1], normalize(normals[t0]));
            m += 1;
        }
        k = m;
    }
    (normals, around)
}

/// Area ratio against the rest shape of every triangle of `p`, inverted ones listed (into `acc`).
fn measure_triangles(
    p: &SewnPiece,
    normals: &[[f64; 3]],
    around: &[[f64; 3]],
    acc: &mut Accumulated,
) {
    for (ti, &t) in p.triangles.iter().enumerate() {
        let [a, b, c] = t.map(|i| p.rest[i as usize]);
        let rest = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])) * 1e-6;
        let area = norm(normals[ti]);
        let facing = dot(normals[ti], around[ti]);
        let sign = if around[ti] == [0.0; 3] || facing > 0.0 { 1.0 } else { -1.0 };
        let ratio = if rest > 0.0 { sign * area / rest } else { 0.0 };
        acc.min_ratio = acc.min_ratio.min(ratio);
        if ratio <= 0.0 {
            acc.inverted += 1;
            if acc.inverted_at.len() < MAX_LISTED {
                let c = t.map(|i| p.position[i as usize]);
                let centroid = scale(add(add(c[0], c[1]), c[2]), 1e3 / 3.0);
                acc.inverted_at.push(InvertedTriangle {
                    piece: p.name.clone(),
                    triangle: ti,
                    at_mm: centroid.map(|v| (v * 10.0).round() / 10.0),
                    area_ratio: ratio,
                });
            }
        }
        acc.triangles += 1;
    }
}
