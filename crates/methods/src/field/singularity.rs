//! The field's singularities: the index of every vertex inside the sewn garment (not on its
//! open boundary), from the field's turning round the vertex's one-ring and the vertex's angle
//! defect (Crane, Desbrun & Schröder 2010, §3; Knöppel et al. 2013, eq. 4):
//!
//!   m_v = (n·K_v + Σ_ring δ_e) / 2π,   δ_e = wrap(arg u_next − arg(M_e u_prev)) ∈ (−π, π],
//!
//! K_v = 2π − Σ corner angles at v (over every piece the vertex is on; 0 inside a piece), the
//! ring walked counter-clockwise. m_v is an integer by construction; the vertex's index is m_v/n
//! (±¼ at a cross field's cones). A seam vertex is one vertex of the sewn garment: its corners in
//! every piece are gathered by the seam's sample correspondence.
//!
//! Invariants: every reported m_v is within 1e-6 of an integer, or the ring is reported as not
//! closed (a bookkeeping error, never expected); vertices on the sewn garment's boundary and at
//! right-to-wrong seams (no orientation round them) get no index.

use super::rosy::{RosyField, power_map};
use super::sewn::{SewnDual, Transport};
use crate::union_find::UnionFind;
use std::f64::consts::{PI, TAU};
use unseam_garment::Garment;
use unseam_geom::Point;
use unseam_mesh::GarmentMesh;

/// One singular vertex.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Singularity {
    /// Piece of the first corner found.
    pub piece: String,
    /// Its position in that piece, mm.
    pub at_mm: [f64; 2],
    /// m_v: the index is m_v / n.
    pub m: i64,
    /// True when the vertex is on a seam.
    pub on_seam: bool,
}

fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(TAU);
    if r > PI { r - TAU } else { r }
}

fn arg(p: unseam_geom::Vec2) -> f64 {
    p.y.atan2(p.x)
}

fn corner_angle(a: Point, b: Point, c: Point) -> f64 {
    let (u, v) = (b - a, c - a);
    u.cross(v).atan2(u.dot(v)).abs()
}

/// The index sum checked against the sewn garment's topology (discrete Poincaré–Hopf with
/// boundary): Σ_v (n·(2π − gaps_v·π − A_v) + Σ δ)/2π over every vertex — its integer index inside,
/// its boundary term on the open boundary (gaps_v = boundary edges at v) — equals n·χ with
/// χ = V − E + F, because every inside dual edge is crossed once from each end (its δ cancel)
/// and the angle terms are discrete Gauss–Bonnet.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct IndexSumCheck {
    /// χ = V − E + F of the sewn garment (seam samples welded).
    pub euler_characteristic: i64,
    /// Σ_v of the vertex terms, in units of 2π/n (interior indices m_v plus boundary terms).
    pub total: f64,
    /// |total − n·χ| ≤ 1e-6.
    pub holds: bool,
}

/// The singularities and the index sum check (absent when a right-to-wrong seam makes the sewn
/// garment non-orientable round some vertex).
pub(crate) struct Indices {
    pub singularities: Vec<Singularity>,
    pub check: Option<IndexSumCheck>,
}

/// Every vertex of the sewn garment with a non-zero index, in vertex order of the first piece
/// holding it, and the index sum check.
pub(crate) fn singularities(
    garment: &Garment,
    mesh: &GarmentMesh,
    dual: &SewnDual,
    field: &RosyField,
) -> Indices {
    let mut vbase = Vec::with_capacity(mesh.pieces.len());
    let mut total = 0usize;
    for pm in &mesh.pieces {
        vbase.push(total);
        total += pm.vertices.len();
    }
    let mut classes = UnionFind::new(total);
    // Seam samples are one vertex: sample k of side a meets sample ne − k of side b.
    for seam in &garment.seams {
        let ends = |p: usize, seg: usize| -> Vec<usize> {
            let pm = &mesh.pieces[p];
            let nb = pm.boundary.len();
            let first = pm.boundary.iter().position(|b| b.segment == seg && b.s == 0.0);
            let count = pm.boundary.iter().filter(|b| b.segment == seg).count();
            first.map_or(Vec::new(), |f| (0..=count).map(|k| vbase[p] + (f + k) % nb).collect())
        };
        let (a, b) = (ends(seam.a.piece, seam.a.segment), ends(seam.b.piece, seam.b.segment));
        if a.len() != b.len() {
            continue;
        }
        let m = a.len();
        for k in 0..m {
            let kb = if seam.same_direction { k } else { m - 1 - k };
            classes.union(a[k], b[kb]);
        }
    }
    // Per class: Σ δ over its corners, Σ corner angles, open or not.
    let mut delta = vec![0.0f64; total];
    let mut gaps = vec![0usize; total];
    let mut reflected = false;
    let mut angles = vec![0.0f64; total];
    let mut open = vec![false; total];
    let mut on_seam = vec![false; total];
    let n = field.n as f64;
    for (p, pm) in mesh.pieces.iter().enumerate() {
        for (k, &t) in pm.triangles.iter().enumerate() {
            let f = dual.base[p] + k;
            for c in 0..3 {
                let (v, next, prev) = (t[c], t[(c + 1) % 3], t[(c + 2) % 3]);
                let root = classes.find(vbase[p] + v as usize);
                let [a, b, cc] = [v, next, prev].map(|i| pm.vertices[i as usize]);
                angles[root] += corner_angle(a, b, cc);
                match dual.crossing.get(&(p, prev, v)) {
                    None => {
                        open[root] = true;
                        gaps[root] += 1;
                    }
                    Some(&(e, f_is_a)) => {
                        let edge = dual.edges[e];
                        if matches!(edge.transport, Transport::Reflect(_)) {
                            open[root] = true;
                            reflected = true;
                            continue;
                        }
                        if edge.seam.is_some() {
                            on_seam[root] = true;
                        }
                        let g = if f_is_a { edge.b } else { edge.a };
                        // u_g read in f's piece: M u_g when f is side a, M⁻¹ u_g otherwise.
                        let m = power_map(edge.transport, field.n);
                        let seen = if f_is_a {
                            m * field.u[g].to_point()
                        } else {
                            m.inverse() * field.u[g].to_point()
                        };
                        delta[root] += wrap(arg(seen.to_vec2()) - arg(field.u[f]));
                    }
                }
            }
        }
    }
    let check = (!reflected).then(|| {
        let mut sum = 0.0;
        let mut vertices = 0i64;
        for slot in 0..total {
            if classes.find(slot) != slot {
                continue;
            }
            vertices += 1;
            let gap = gaps[slot] as f64 * PI;
            sum += (n * (TAU - gap - angles[slot]) + delta[slot]) / TAU;
        }
        let boundary_edges: usize = gaps.iter().sum();
        let edges = (dual.edges.len() + boundary_edges) as i64;
        let chi = vertices - edges + dual.faces() as i64;
        IndexSumCheck {
            euler_characteristic: chi,
            total: sum,
            holds: (sum - n * chi as f64).abs() <= 1e-6,
        }
    });
    let mut out = Vec::new();
    for (p, pm) in mesh.pieces.iter().enumerate() {
        for (v, at) in pm.vertices.iter().enumerate() {
            let slot = vbase[p] + v;
            if classes.find(slot) != slot || open[slot] {
                continue;
            }
            let m = (n * (TAU - angles[slot]) + delta[slot]) / TAU;
            let mi = m.round() as i64;
            if mi != 0 {
                out.push(Singularity {
                    piece: garment.pieces[p].name.clone(),
                    at_mm: [at.x, at.y],
                    m: mi,
                    on_seam: on_seam[slot],
                });
            }
        }
    }
    Indices { singularities: out, check }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::field::{rosy, sewn};
    use unseam_garment::{Curve, Piece, Seam, SeamMatch, Segment, SegmentRef};
    use unseam_geom::Line;
    use unseam_mesh::{MeshOptions, mesh_garment};

    /// A 100 mm square whose bottom and left edges are sewn together: a cone whose apex, the
    /// corner at the origin, has one 90° corner, so K = 270°.
    fn cone() -> Garment {
        let p = [(0.0, 0.0), (100.0, 0.0), (100.0, 100.0), (0.0, 100.0)];
        let boundary = (0..4)
            .map(|i| Segment {
                id: format!("s{i}"),
                curve: Curve::Line(Line::new(p[i], p[(i + 1) % 4])),
            })
            .collect();
        Garment {
            name: "cone".into(),
            pieces: vec![Piece::new("sq", boundary)],
            seams: vec![Seam {
                a: SegmentRef { piece: 0, segment: 0 },
                b: SegmentRef { piece: 0, segment: 3 },
                same_direction: false,
                matching: SeamMatch::Must,
            }],
        }
    }

    #[test]
    fn a_cone_of_270_degrees_holds_one_singularity_of_index_three_quarters() {
        let g = cone();
        let mesh = mesh_garment(&g, &MeshOptions::with_spacing(10.0)).expect("mesh");
        let dual = sewn::sew(&g, &mesh);
        let nf = dual.faces();
        let field = rosy::solve_field(&dual, 4, &vec![0.0; nf], 1e-4).expect("field");
        let found = singularities(&g, &mesh, &dual, &field);
        let s = &found.singularities;
        assert_eq!(s.len(), 1, "{s:?}");
        assert_eq!(s[0].m, 3, "{s:?}");
        assert!(s[0].at_mm[0].abs() < 1e-9 && s[0].at_mm[1].abs() < 1e-9, "{s:?}");
        assert!(s[0].on_seam);
        // A square with two edges sewn is a disk: Σ = n·χ = 4.
        let check = found.check.expect("orientable");
        assert_eq!(check.euler_characteristic, 1);
        assert!(check.holds && (check.total - 4.0).abs() < 1e-6, "{check:?}");
    }

    #[test]
    fn transport_powers_rotate_and_reflect_the_representation_vector() {
        let r = rosy::power_map(Transport::Rotate(std::f64::consts::FRAC_PI_8), 4);
        // nα = 90°: (1, 0) ↦ (0, 1).
        let q = r * Point::new(1.0, 0.0);
        assert!((q.x).abs() < 1e-12 && (q.y - 1.0).abs() < 1e-12, "{q:?}");
        // Reflection with c = 0: conjugation.
        let m = rosy::power_map(Transport::Reflect(0.0), 4);
        let q = m * Point::new(0.6, 0.8);
        assert!((q.x - 0.6).abs() < 1e-12 && (q.y + 0.8).abs() < 1e-12, "{q:?}");
    }
}
