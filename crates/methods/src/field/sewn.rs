//! The sewn garment as one surface for a direction field: its faces are the triangles of every
//! piece, and its dual edges join two triangles across a mesh edge inside a piece or across a
//! seam (the two boundary edges sewn together, paired by the seam's sample correspondence). Each
//! dual edge carries the map that reads a direction of one face in the other face's piece
//! coordinates — the discrete Levi-Civita connection of the sewn garment (Crane, Desbrun &
//! Schröder 2010, "Trivial connections on discrete surfaces"): the identity inside a piece (a
//! piece is flat), and across a seam the rotation taking side b's edge onto side a's, or the
//! reflection for a right-to-wrong seam.
//!
//! Dual-edge weights are the dual cotangent form l_e / d_e (edge length over the distance between
//! the two triangle centroids through the edge's midpoint), which discretises ∫|∇u|² for a field
//! stored per face (Knöppel, Crane, Pinkall & Schröder 2013, §5).
//!
//! Invariants: every face has one global index (pieces in garment order, triangles in mesh
//! order); every seam sample pair contributes exactly one dual edge; a boundary edge that is on
//! no seam has no dual edge (it is on the sewn garment's boundary).

use std::collections::HashMap;
use unseam_garment::Garment;
use unseam_geom::{Point, Vec2};
use unseam_mesh::GarmentMesh;

/// How a direction in face `b`'s piece coordinates reads in face `a`'s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Transport {
    /// Same piece: unchanged.
    Identity,
    /// Across an ordinary seam: a direction at angle φ in b is at φ + α in a.
    Rotate(f64),
    /// Across a right-to-wrong seam: a direction at angle φ in b is at c − φ in a.
    Reflect(f64),
}

/// One dual edge: faces `a` and `b` are neighbours on the sewn garment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DualEdge {
    pub a: usize,
    pub b: usize,
    /// l_e / d_e.
    pub weight: f64,
    pub transport: Transport,
    /// The seam it crosses (index into `Garment::seams`), if any.
    pub seam: Option<usize>,
}

/// The faces and dual edges of the sewn garment.
pub(crate) struct SewnDual {
    /// Global index of each piece's first face.
    pub base: Vec<usize>,
    /// Piece of every face.
    pub piece_of: Vec<usize>,
    /// Area of every face, mm².
    pub area: Vec<f64>,
    /// Every dual edge: inside pieces first (piece by piece), then across seams (seam by seam).
    pub edges: Vec<DualEdge>,
    /// For a face's directed edge (piece, from, to): the dual edge that crosses it and whether
    /// the face is that edge's `a` side. Used to walk round a vertex.
    pub crossing: HashMap<(usize, u32, u32), (usize, bool)>,
}

impl SewnDual {
    /// Number of faces.
    pub fn faces(&self) -> usize {
        self.piece_of.len()
    }
}

fn centroid(v: &[Point], t: [u32; 3]) -> Point {
    let [a, b, c] = t.map(|i| v[i as usize].to_vec2());
    ((a + b + c) / 3.0).to_point()
}

fn angle(v: Vec2) -> f64 {
    v.y.atan2(v.x)
}

/// Build the sewn garment's dual graph from the mesh (seam sides sampled alike).
pub(crate) fn sew(garment: &Garment, mesh: &GarmentMesh) -> SewnDual {
    let mut base = Vec::with_capacity(mesh.pieces.len());
    let mut piece_of = Vec::new();
    let mut area = Vec::new();
    let mut edges = Vec::new();
    let mut crossing = HashMap::new();
    // Directed edge → (face) per piece, for interior adjacency and for seam edges.
    let mut owner: Vec<HashMap<(u32, u32), usize>> = Vec::with_capacity(mesh.pieces.len());
    for (p, pm) in mesh.pieces.iter().enumerate() {
        base.push(piece_of.len());
        let mut own = HashMap::with_capacity(3 * pm.triangles.len());
        for &t in &pm.triangles {
            let f = piece_of.len();
            piece_of.push(p);
            let [a, b, c] = t.map(|i| pm.vertices[i as usize]);
            area.push(0.5 * ((b - a).cross(c - a)).abs());
            for e in 0..3 {
                own.insert((t[e], t[(e + 1) % 3]), f);
            }
        }
        // Interior dual edges, in triangle order, each once (from the face on its i < j side).
        for &t in &pm.triangles {
            for e in 0..3 {
                let (i, j) = (t[e], t[(e + 1) % 3]);
                if i > j {
                    continue;
                }
                let (Some(&fa), Some(&fb)) = (own.get(&(i, j)), own.get(&(j, i))) else {
                    continue;
                };
                let (pi, pj) = (pm.vertices[i as usize], pm.vertices[j as usize]);
                let mid = pi.midpoint(pj);
                let (ca, cb) = (
                    centroid(&pm.vertices, pm.triangles[fa - base[p]]),
                    centroid(&pm.vertices, pm.triangles[fb - base[p]]),
                );
                let d = (ca - mid).hypot() + (cb - mid).hypot();
                let weight = (pj - pi).hypot() / d.max(1e-12);
                crossing.insert((p, i, j), (edges.len(), true));
                crossing.insert((p, j, i), (edges.len(), false));
                edges.push(DualEdge {
                    a: fa,
                    b: fb,
                    weight,
                    transport: Transport::Identity,
                    seam: None,
                });
            }
        }
        owner.push(own);
    }
    seam_edges(garment, mesh, &base, &owner, &mut edges, &mut crossing);
    SewnDual { base, piece_of, area, edges, crossing }
}

/// Boundary index of every segment's first sample and its edge count, per piece.
fn segment_runs(mesh: &GarmentMesh, garment: &Garment) -> Vec<Vec<(usize, usize)>> {
    mesh.pieces
        .iter()
        .zip(&garment.pieces)
        .map(|(pm, piece)| {
            let mut runs = vec![(0usize, 0usize); piece.boundary.len()];
            for (i, b) in pm.boundary.iter().enumerate() {
                if b.segment < runs.len() {
                    if b.s == 0.0 {
                        runs[b.segment].0 = i;
                    }
                    runs[b.segment].1 += 1;
                }
            }
            runs
        })
        .collect()
}

/// One dual edge per sewn pair of boundary edges.
fn seam_edges(
    garment: &Garment,
    mesh: &GarmentMesh,
    base: &[usize],
    owner: &[HashMap<(u32, u32), usize>],
    edges: &mut Vec<DualEdge>,
    crossing: &mut HashMap<(usize, u32, u32), (usize, bool)>,
) {
    let runs = segment_runs(mesh, garment);
    for (si, seam) in garment.seams.iter().enumerate() {
        let (pa, pb) = (seam.a.piece, seam.b.piece);
        let (ra, rb) = (runs[pa][seam.a.segment], runs[pb][seam.b.segment]);
        if ra.1 != rb.1 || ra.1 == 0 {
            continue;
        }
        let (na, nb) = (mesh.pieces[pa].boundary.len(), mesh.pieces[pb].boundary.len());
        let ne = ra.1;
        for k in 0..ne {
            let (a0, a1) = ((ra.0 + k) % na, (ra.0 + k + 1) % na);
            // The partner edge on b, in b's loop direction (b0 → b1).
            let kb = if seam.same_direction { k } else { ne - 1 - k };
            let (b0, b1) = ((rb.0 + kb) % nb, (rb.0 + kb + 1) % nb);
            let (va, vb) = (&mesh.pieces[pa].vertices, &mesh.pieces[pb].vertices);
            let (ea, eb) = ((a0 as u32, a1 as u32), (b0 as u32, b1 as u32));
            let (Some(&fa), Some(&fb)) = (owner[pa].get(&ea), owner[pb].get(&eb)) else {
                continue;
            };
            let da = va[a1] - va[a0];
            let db = vb[b1] - vb[b0];
            let transport = if seam.same_direction {
                Transport::Reflect(angle(da) + angle(db))
            } else {
                Transport::Rotate(angle(da) - angle(-db))
            };
            let (ma, mb) = (va[a0].midpoint(va[a1]), vb[b0].midpoint(vb[b1]));
            let ca = centroid(va, mesh.pieces[pa].triangles[fa - base[pa]]);
            let cb = centroid(vb, mesh.pieces[pb].triangles[fb - base[pb]]);
            let d = (ca - ma).hypot() + (cb - mb).hypot();
            let weight = 0.5 * (da.hypot() + db.hypot()) / d.max(1e-12);
            crossing.insert((pa, ea.0, ea.1), (edges.len(), true));
            crossing.insert((pb, eb.0, eb.1), (edges.len(), false));
            edges.push(DualEdge { a: fa, b: fb, weight, transport, seam: Some(si) });
        }
    }
}
