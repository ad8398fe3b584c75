//! From the garment-wide field to what the parameterization follows, per piece: the field combed
//! into one continuous angle per face (ψ_f, the print's rotation on the fabric, one of the field's
//! n branches chosen face by face along a breadth-first tree from the piece's middle, each face
//! the branch nearest its parent's), each face's target frame F_f = R(−ψ_f) / tile_mm (the
//! Jacobian d(uv)/d(xy) of a print at its size, turned by ψ_f), and the loads of the Poisson
//! energy Σ_f A_f |∇u − F_f|² (Bommes, Zimmer & Kobbelt 2009, "Mixed-integer quadrangulation",
//! eq. 2, without the integer part):
//!
//!   g_i = Σ_{f ∋ i} A_f F_f ∇φ_i^f,   ∇φ_i^f = R₉₀(e_i) / (2 A_f),
//!
//! e_i the edge of f opposite vertex i, counter-clockwise. With a constant frame the loads vanish
//! at interior vertices, and on the boundary they are the natural boundary terms `shape` uses.
//! Each piece's own map u*_P, the minimiser of that energy with one vertex held, is where its
//! corners start.
//!
//! Invariants: ψ is continuous across every inside dual edge of the tree (|Δψ| ≤ π/n), so a
//! piece without a singularity inside gets a target with no branch cut; the root's branch is the
//! one nearest the piece's grain.

use super::rosy::RosyField;
use super::sewn::{SewnDual, Transport};
use std::collections::VecDeque;
use std::f64::consts::TAU;
use unseam_geom::{Point, Vec2};
use unseam_mesh::{
    Components, DirichletSolver, EdgeWeights, MeshError, PieceMesh, PiecePart, Role,
    cotan_laplacian,
};

/// ψ_f for every face, combed per piece.
pub(crate) fn comb(
    dual: &SewnDual,
    field: &RosyField,
    grain: &[f64],
    mesh_faces: &[usize],
) -> Vec<f64> {
    let nf = dual.faces();
    let period = TAU / field.n as f64;
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); nf];
    for e in &dual.edges {
        if e.transport == Transport::Identity {
            adj[e.a].push(e.b);
            adj[e.b].push(e.a);
        }
    }
    let near = |psi: f64, to: f64| psi + period * ((to - psi) / period).round();
    let mut psi = vec![f64::NAN; nf];
    for (p, &count) in mesh_faces.iter().enumerate() {
        let base = dual.base[p];
        if count == 0 {
            continue;
        }
        // The root: the face of largest area (deterministic: first of equals).
        let root = (base..base + count)
            .fold(base, |best, f| if dual.area[f] > dual.area[best] { f } else { best });
        psi[root] = near(field.psi(root), grain[root]);
        let mut queue = VecDeque::from([root]);
        while let Some(f) = queue.pop_front() {
            for &g in &adj[f] {
                if psi[g].is_nan() {
                    psi[g] = near(field.psi(g), psi[f]);
                    queue.push_back(g);
                }
            }
        }
        for f in base..base + count {
            if psi[f].is_nan() {
                psi[f] = near(field.psi(f), grain[f]);
            }
        }
    }
    psi
}

/// The target frame of a print turned by ψ on the fabric, at its size: uv = R(−ψ)·xy / tile.
fn frame(psi: f64, tile_mm: f64) -> [[f64; 2]; 2] {
    let (s, c) = (-psi).sin_cos();
    [[c / tile_mm, -s / tile_mm], [s / tile_mm, c / tile_mm]]
}

/// The Poisson loads g_i of one piece (one per vertex).
pub(crate) fn loads(mesh: &PieceMesh, psi: &[f64], tile_mm: f64) -> Vec<Vec2> {
    let mut g = vec![Vec2::ZERO; mesh.vertices.len()];
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let m = frame(psi[t], tile_mm);
        let p = tri.map(|i| mesh.vertices[i as usize]);
        for k in 0..3 {
            let e = p[(k + 2) % 3] - p[(k + 1) % 3];
            // A_f ∇φ_k = R₉₀(e_k) / 2.
            let grad = Vec2::new(-e.y, e.x) * 0.5;
            g[tri[k] as usize] +=
                Vec2::new(m[0][0] * grad.x + m[0][1] * grad.y, m[1][0] * grad.x + m[1][1] * grad.y);
        }
    }
    g
}

/// The piece's own map following its frames, u*_P, with vertex 0 held at F·x₀.
pub(crate) fn own_map(
    mesh: &PieceMesh,
    psi: &[f64],
    tile_mm: f64,
) -> Result<Vec<Point>, MeshError> {
    let nv = mesh.vertices.len();
    if nv == 0 || mesh.triangles.is_empty() {
        return Ok(mesh.vertices.iter().map(|p| (p.to_vec2() / tile_mm).to_point()).collect());
    }
    let lap = cotan_laplacian(&mesh.vertices, &mesh.triangles)?;
    let weights = EdgeWeights::from_laplacian(&lap);
    let roles: Vec<Role> =
        (0..nv).map(|v| if v == 0 { Role::Fixed(0) } else { Role::Free(v - 1) }).collect();
    let g = loads(mesh, psi, tile_mm);
    let load_list: Vec<(u32, Vec2)> = (1..nv).map(|v| (v as u32, g[v])).collect();
    let part = PiecePart { weights: &weights, roles: &roles, loads: &load_list };
    let solver = DirichletSolver::new(&[part], nv - 1, 1, Components::Joint)?;
    // Vertex 0 at its own frame's image (the frame of a triangle holding it).
    let t0 = mesh.triangles.iter().position(|t| t.contains(&0)).unwrap_or(0);
    let m = frame(psi[t0], tile_mm);
    let x0 = mesh.vertices[0];
    let at0 = Point::new(m[0][0] * x0.x + m[0][1] * x0.y, m[1][0] * x0.x + m[1][1] * x0.y);
    let x = solver.solve(&[at0])?;
    let mut out = Vec::with_capacity(nv);
    out.push(at0);
    out.extend(x);
    Ok(out)
}
