//! The seam-aware Dirichlet solver on known answers: linear functions are reproduced exactly on
//! any mesh with a fixed boundary (both layouts), a seam transfer turning the print by 90° between
//! two squares gives one continuous field, reusing the symbolic factorisation gives the same
//! solution as a fresh one, and misuse is a typed error.

use unseam_geom::{Affine, Point, Vec2};
use unseam_mesh::{
    Components, CrossAt, DirichletSolver, EdgeWeights, MeshError, MeshOptions, PiecePart, Role,
    cotan_laplacian, triangulate_polygon,
};

/// The closed loop of the rectangle [x0, x0 + w] × [0, h], `k` samples per side, from (x0, 0)
/// counter-clockwise.
fn rectangle(x0: f64, w: f64, h: f64, k: usize) -> Vec<Point> {
    let c =
        [Point::new(x0, 0.0), Point::new(x0 + w, 0.0), Point::new(x0 + w, h), Point::new(x0, h)];
    (0..4 * k).map(|i| c[i / k].lerp(c[(i / k + 1) % 4], (i % k) as f64 / k as f64)).collect()
}

fn ok<T, E: std::fmt::Display>(r: Result<T, E>) -> T {
    match r {
        Ok(x) => x,
        Err(e) => panic!("{e}"),
    }
}

fn mesh(boundary: &[Point]) -> (Vec<Point>, Vec<[u32; 3]>) {
    match triangulate_polygon(boundary, &MeshOptions::with_spacing(4.0)) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    }
}

fn solver(
    parts: &[PiecePart<'_>],
    unknowns: usize,
    fixed: usize,
    c: Components,
) -> DirichletSolver {
    match DirichletSolver::new(parts, unknowns, fixed, c) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    }
}

fn solve(s: &DirichletSolver, fixed: &[Point]) -> Vec<Point> {
    match s.solve(fixed) {
        Ok(x) => x,
        Err(e) => panic!("{e}"),
    }
}

/// Roles of a mesh whose first `nb` vertices are fixed (slots 0..nb) and the rest free.
fn boundary_fixed(n: usize, nb: usize) -> Vec<Role> {
    (0..n).map(|i| if i < nb { Role::Fixed(i) } else { Role::Free(i - nb) }).collect()
}

fn linear(p: Point) -> Point {
    Point::new(0.3 * p.x - 1.7 * p.y + 5.0, 2.1 * p.x + 0.4 * p.y - 3.0)
}

#[test]
fn linear_functions_are_reproduced_exactly_in_both_layouts() {
    // A non-convex polygon: an L-shape, refined.
    let l = [(0.0, 0.0), (60.0, 0.0), (60.0, 25.0), (25.0, 25.0), (25.0, 50.0), (0.0, 50.0)];
    let mut boundary = Vec::new();
    for i in 0..l.len() {
        let (a, b) = (Point::from(l[i]), Point::from(l[(i + 1) % l.len()]));
        let k = ((b - a).hypot() / 4.0).ceil() as usize;
        boundary.extend((0..k).map(|j| a.lerp(b, j as f64 / k as f64)));
    }
    let (v, t) = mesh(&boundary);
    let nb = boundary.len();
    assert!(v.len() > 2 * nb, "refinement adds interior vertices: {}", v.len());
    let roles = boundary_fixed(v.len(), nb);
    let fixed: Vec<Point> = v[..nb].iter().map(|&p| linear(p)).collect();
    let per_corner = ok(EdgeWeights::per_corner(&v, &t, CrossAt::FirstCorner));
    let per_edge = EdgeWeights::from_laplacian(&ok(cotan_laplacian(&v, &t)));
    for (weights, layout) in [
        (&per_corner, Components::Separate),
        (&per_corner, Components::Joint),
        (&per_edge, Components::Joint),
    ] {
        let part = PiecePart { weights, roles: &roles, loads: &[] };
        let x = solve(&solver(&[part], v.len() - nb, nb, layout), &fixed);
        let worst =
            x.iter().zip(&v[nb..]).map(|(&u, &p)| (u - linear(p)).hypot()).fold(0.0, f64::max);
        // Pattern values of about 100 units: a few ulps.
        assert!(worst < 1e-10, "{layout:?}: linear function off by {worst}");
    }
}

/// Square A = [0, 40]² and square B = [40, 80] × [0, 40], meshed on their own with the same
/// samples on the shared side x = 40. B sees the print turned by 90° about (40, 0): its vertices on
/// the seam are A's unknowns through T⁻¹, so the print continues across the seam exactly.
#[test]
fn a_quarter_turn_across_a_seam_gives_one_continuous_field() {
    let k = 10;
    let (va, ta) = mesh(&rectangle(0.0, 40.0, 40.0, k));
    let (vb, tb) = mesh(&rectangle(40.0, 40.0, 40.0, k));
    let nb = 4 * k;
    // T: quarter turn about (40, 0); u_A = T(u_B) along the seam.
    let t = Affine::translate(Vec2::new(40.0, 0.0))
        * Affine::rotate(std::f64::consts::FRAC_PI_2)
        * Affine::translate(Vec2::new(-40.0, 0.0));
    let t = Affine::new(t.as_coeffs().map(|c| c.round()));
    let t_inv = t.inverse();
    // A's seam side is its vertices k..=2k (x = 40), B's is 3k..4k and 0 (x = 40), reversed.
    let seam_a: Vec<usize> = (k + 1..2 * k).collect();
    let partner = |ia: usize| -> usize {
        let p = va[ia];
        match (0..nb).find(|&ib| (vb[ib] - p).hypot() < 1e-12) {
            Some(ib) => ib,
            None => panic!("no partner for A's vertex {ia}"),
        }
    };
    let mut fixed = Vec::new();
    let mut unknowns = 0;
    let mut fresh = || {
        unknowns += 1;
        unknowns - 1
    };
    let mut roles_a = Vec::new();
    for (i, &p) in va.iter().enumerate() {
        if i < nb && !seam_a.contains(&i) {
            fixed.push(p);
            roles_a.push(Role::Fixed(fixed.len() - 1));
        } else {
            roles_a.push(Role::Free(fresh()));
        }
    }
    let mut roles_b: Vec<Option<Role>> = vec![None; vb.len()];
    for &ia in &seam_a {
        let Role::Free(x) = roles_a[ia] else { unreachable!() };
        roles_b[partner(ia)] = Some(Role::Shared { unknown: x, transfer: t_inv });
    }
    let roles_b: Vec<Role> = roles_b
        .into_iter()
        .enumerate()
        .map(|(i, r)| match r {
            Some(r) => r,
            None if i < nb => {
                fixed.push(t_inv * vb[i]);
                Role::Fixed(fixed.len() - 1)
            }
            None => Role::Free(fresh()),
        })
        .collect();
    let wa = ok(EdgeWeights::per_corner(&va, &ta, CrossAt::FirstCorner));
    let wb = ok(EdgeWeights::per_corner(&vb, &tb, CrossAt::FirstCorner));
    let parts = [
        PiecePart { weights: &wa, roles: &roles_a, loads: &[] },
        PiecePart { weights: &wb, roles: &roles_b, loads: &[] },
    ];
    let s = solver(&parts, unknowns, fixed.len(), Components::Joint);
    let x = solve(&s, &fixed);
    let uv = |roles: &[Role], i: usize| match roles[i] {
        Role::Fixed(slot) => fixed[slot],
        Role::Free(u) => x[u],
        Role::Shared { unknown, transfer } => transfer * x[unknown],
    };
    // The exact answer: u = p on A, u = T⁻¹(p) on B (both linear, hence harmonic).
    for (i, &p) in va.iter().enumerate() {
        assert!((uv(&roles_a, i) - p).hypot() < 1e-10, "A vertex {i}");
    }
    for (i, &p) in vb.iter().enumerate() {
        assert!((uv(&roles_b, i) - t_inv * p).hypot() < 1e-10, "B vertex {i}");
    }
    // Continuity across the seam: A's value is T of B's at every seam vertex.
    for &ia in &seam_a {
        let gap = (uv(&roles_a, ia) - t * uv(&roles_b, partner(ia))).hypot();
        assert!(gap < 1e-12, "seam vertex {ia}: gap {gap}");
    }
    // The separate layout cannot carry a turn; a shear is no isometry.
    assert!(matches!(
        DirichletSolver::new(&parts, unknowns, fixed.len(), Components::Separate),
        Err(MeshError::NeedsJoint(_))
    ));
    let shear =
        [Role::Shared { unknown: 0, transfer: Affine::new([1.0, 0.0, 0.5, 1.0, 0.0, 0.0]) }];
    let w = EdgeWeights { edges: Vec::new() };
    let part = PiecePart { weights: &w, roles: &shear, loads: &[] };
    assert!(matches!(
        DirichletSolver::new(&[part], 1, 0, Components::Joint),
        Err(MeshError::TransferNotIsometry(_))
    ));
}

#[test]
fn reusing_the_symbolic_factorisation_matches_a_fresh_one() {
    let boundary = rectangle(0.0, 50.0, 30.0, 12);
    let (v, t) = mesh(&boundary);
    let nb = boundary.len();
    let roles = boundary_fixed(v.len(), nb);
    let fixed: Vec<Point> = v[..nb].iter().map(|p| Point::new(p.x * p.x / 50.0, p.y)).collect();
    // Other weights on the same pattern: the interior vertices moved a little.
    let moved: Vec<Point> = v
        .iter()
        .enumerate()
        .map(|(i, &p)| if i < nb { p } else { p + Vec2::new(0.3 * (p.y / 30.0), 0.0) })
        .collect();
    let w0 = ok(EdgeWeights::per_corner(&v, &t, CrossAt::FirstCorner));
    let w1 = ok(EdgeWeights::per_corner(&moved, &t, CrossAt::FirstCorner));
    for layout in [Components::Separate, Components::Joint] {
        let first = solver(
            &[PiecePart { weights: &w0, roles: &roles, loads: &[] }],
            v.len() - nb,
            nb,
            layout,
        );
        let part1 = PiecePart { weights: &w1, roles: &roles, loads: &[] };
        let reused = match first.refactor(&[part1]) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        let fresh = solver(&[part1], v.len() - nb, nb, layout);
        let (a, b) = (solve(&reused, &fixed), solve(&fresh, &fixed));
        assert_eq!(a, b, "{layout:?}: reuse and fresh factorisation differ");
        // And the moved mesh really is another system.
        assert_ne!(a, solve(&first, &fixed));
    }
}

#[test]
fn misuse_is_a_typed_error() {
    let boundary = rectangle(0.0, 20.0, 20.0, 5);
    let (v, t) = mesh(&boundary);
    let w = ok(EdgeWeights::per_corner(&v, &t, CrossAt::FirstCorner));
    let nb = boundary.len();
    let roles = boundary_fixed(v.len(), nb);
    let part = PiecePart { weights: &w, roles: &roles, loads: &[] };
    assert!(matches!(
        DirichletSolver::new(&[part], 1, nb, Components::Joint),
        Err(MeshError::UnknownOutOfRange { .. })
    ));
    // Nothing fixed: the free group touches no fixed vertex.
    let free: Vec<Role> = (0..v.len()).map(Role::Free).collect();
    let part = PiecePart { weights: &w, roles: &free, loads: &[] };
    assert!(matches!(
        DirichletSolver::new(&[part], v.len(), 0, Components::Joint),
        Err(MeshError::Singular(_))
    ));
    let part = PiecePart { weights: &w, roles: &roles, loads: &[(0, Vec2::new(1.0, 0.0))] };
    assert!(matches!(
        DirichletSolver::new(&[part], v.len() - nb, nb, Components::Joint),
        Err(MeshError::LoadOnFixed(0))
    ));
    let part = PiecePart { weights: &w, roles: &roles, loads: &[] };
    let s = solver(&[part], v.len() - nb, nb, Components::Joint);
    assert!(matches!(s.solve(&[Point::ZERO]), Err(MeshError::FixedValueCount { .. })));
}
