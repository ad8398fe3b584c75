//! The garment-wide n-direction field (n-RoSy: n = 4 for p4/p4m/p4g prints, 6 for p6/p6m): one
//! representation vector per face, u_f = e^{i n ψ_f} with ψ_f the print's rotation on that face,
//! minimising
//!
//!   E(u) = Σ_dual edges w_e |u_a − M_e u_b|² + λ Σ_faces A_f |u_f − e^{i n γ_f}|²
//!
//! with M_e the dual edge's transport raised to the n-th power (a rotation by nα across a seam, a
//! reflection for a right-to-wrong seam) and γ_f the grain angle of the face's piece (Knöppel,
//! Crane, Pinkall & Schröder 2013, "Globally optimal direction fields", eq. 9 with the alignment
//! term of §6; Ray, Vallet, Li & Lévy 2008 for the n-symmetry representation). The energy is
//! quadratic in (Re u, Im u), so it is one sparse symmetric positive definite solve, done by the
//! workspace's one Dirichlet solver: faces are its unknowns, dual edges its edges (a seam edge
//! sees its far face through M_e, a [`Role::Shared`]), and the alignment term an edge to one
//! fixed slot at 0 plus a load λ A_f e^{i n γ_f}.
//!
//! With λ = 0 (no grain term) the minimiser is 0; the field is then the smoothest unit field,
//! the smallest eigenvector of the connection Laplacian, found by inverse iteration (§5 of the
//! same paper) on a tiny regularisation.
//!
//! Invariants: the result has one unit vector per face; it is a deterministic function of the
//! mesh, the grain and λ (assembly in dual-edge order); a mirror-symmetric garment with mirrored
//! grains gets a mirror-symmetric field, since the minimiser is unique.

use super::sewn::{SewnDual, Transport};
use unseam_geom::{Affine, Point, Vec2};
use unseam_mesh::{Components, DirichletSolver, EdgeWeights, MeshError, PiecePart, Role};

/// Rounds of inverse iteration when there is no grain term.
const INVERSE_ITERATIONS: usize = 12;

/// One unit representation vector per face, and the energy's parts.
#[derive(Debug, Clone)]
pub(crate) struct RosyField {
    /// The symmetry order n.
    pub n: u32,
    /// u_f = e^{i n ψ_f}, unit.
    pub u: Vec<Vec2>,
}

impl RosyField {
    /// One of the n angles of the print's rotation on face f, radians, in (−π/n, π/n].
    pub fn psi(&self, f: usize) -> f64 {
        self.u[f].y.atan2(self.u[f].x) / self.n as f64
    }
}

/// The 2×2 map (on (Re u, Im u)) of a transport raised to the n-th power, as an affine map.
pub(crate) fn power_map(t: Transport, n: u32) -> Affine {
    let n = n as f64;
    match t {
        Transport::Identity => Affine::IDENTITY,
        Transport::Rotate(a) => {
            let (s, c) = (n * a).sin_cos();
            Affine::new([c, s, -s, c, 0.0, 0.0])
        }
        Transport::Reflect(cc) => {
            // z ↦ e^{i n c} · conj(z): columns (cos, sin) and (sin, −cos).
            let (s, c) = (n * cc).sin_cos();
            Affine::new([c, s, s, -c, 0.0, 0.0])
        }
    }
}

/// The system's two parts: faces with their inside edges and alignment, and the seam edges.
struct Parts {
    inside: EdgeWeights,
    inside_roles: Vec<Role>,
    seam: EdgeWeights,
    seam_roles: Vec<Role>,
}

fn parts(dual: &SewnDual, n: u32, mass: f64) -> Parts {
    let nf = dual.faces();
    let mut inside = Vec::new();
    let mut seam = Vec::new();
    let mut seam_roles = Vec::new();
    for e in &dual.edges {
        if e.transport == Transport::Identity {
            inside.push((e.a as u32, e.b as u32, e.weight));
        } else {
            let k = seam_roles.len() as u32;
            seam_roles.push(Role::Free(e.a));
            seam_roles.push(Role::Shared { unknown: e.b, transfer: power_map(e.transport, n) });
            seam.push((k, k + 1, e.weight));
        }
    }
    // The alignment (or regularising mass) edges: every face to the fixed slot at 0.
    for f in 0..nf {
        inside.push((f as u32, nf as u32, mass * dual.area[f]));
    }
    let mut inside_roles: Vec<Role> = (0..nf).map(Role::Free).collect();
    inside_roles.push(Role::Fixed(0));
    Parts {
        inside: EdgeWeights { edges: inside },
        inside_roles,
        seam: EdgeWeights { edges: seam },
        seam_roles,
    }
}

fn solve_once(
    p: &Parts,
    loads: &[(u32, Vec2)],
    nf: usize,
    previous: Option<&DirichletSolver>,
) -> Result<(DirichletSolver, Vec<Point>), MeshError> {
    let list = [
        PiecePart { weights: &p.inside, roles: &p.inside_roles, loads },
        PiecePart { weights: &p.seam, roles: &p.seam_roles, loads: &[] },
    ];
    let solver = match previous {
        Some(s) => s.refactor(&list)?,
        None => DirichletSolver::new(&list, nf, 1, Components::Joint)?,
    };
    let x = solver.solve(&[Point::ZERO])?;
    Ok((solver, x))
}

fn unit(v: Vec2) -> Vec2 {
    let l = v.hypot();
    if l > 1e-300 { v / l } else { Vec2::new(1.0, 0.0) }
}

/// Solve the field. `grain[f]` is face f's grain angle (radians); `lambda` the alignment weight
/// per mm² (0 = no grain term).
pub(crate) fn solve_field(
    dual: &SewnDual,
    n: u32,
    grain: &[f64],
    lambda: f64,
) -> Result<RosyField, MeshError> {
    let nf = dual.faces();
    if nf == 0 {
        return Ok(RosyField { n, u: Vec::new() });
    }
    let target: Vec<Vec2> = grain
        .iter()
        .map(|&g| {
            let (s, c) = (n as f64 * g).sin_cos();
            Vec2::new(c, s)
        })
        .collect();
    if lambda > 0.0 {
        let p = parts(dual, n, lambda);
        let loads: Vec<(u32, Vec2)> =
            (0..nf).map(|f| (f as u32, target[f] * (lambda * dual.area[f]))).collect();
        let (_, x) = solve_once(&p, &loads, nf, None)?;
        return Ok(RosyField { n, u: x.iter().map(|q| unit(q.to_vec2())).collect() });
    }
    // Inverse iteration: (L + εM) u_{k+1} = M u_k, from the grain as the start.
    let total: f64 = dual.area.iter().sum();
    let eps = 1e-6 / total.max(1e-12);
    let p = parts(dual, n, eps);
    let mut u = target;
    let mut solver: Option<DirichletSolver> = None;
    for _ in 0..INVERSE_ITERATIONS {
        let loads: Vec<(u32, Vec2)> =
            (0..nf).map(|f| (f as u32, u[f] * (eps * dual.area[f]))).collect();
        let (s, x) = solve_once(&p, &loads, nf, solver.as_ref())?;
        solver = Some(s);
        u = x.iter().map(|q| unit(q.to_vec2())).collect();
    }
    Ok(RosyField { n, u })
}
