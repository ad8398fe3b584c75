//! Group invariants over all 17 groups: exact distance modulo the group, reduction into the
//! fundamental domain, generators and subgroups.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use unseam_geom::{Affine, AffineColumns, Point, Vec2};
use unseam_wallpaper::{Group, GroupName, Isometry, LatticeParams};

fn groups() -> Vec<Group> {
    let mut out: Vec<Group> = GroupName::ALL.iter().map(|&g| Group::new(g)).collect();
    for (g, p) in [
        (GroupName::P1, LatticeParams::Oblique { e2: Vec2::new(0.31, 0.77) }),
        (GroupName::P2, LatticeParams::Oblique { e2: Vec2::new(-0.4, 1.3) }),
        (GroupName::Pgg, LatticeParams::Rectangular { height: 0.6 }),
        (GroupName::Pmg, LatticeParams::Rectangular { height: 1.7 }),
        (GroupName::Cmm, LatticeParams::Centred { height: 3f64.sqrt() }),
        (GroupName::Cm, LatticeParams::Centred { height: 0.8 }),
    ] {
        out.push(Group::with_lattice(g, p).unwrap_or_else(|e| panic!("{e}")));
    }
    out
}

fn random_point(rng: &mut ChaCha8Rng, r: f64) -> Point {
    Point::new(rng.random_range(-r..r), rng.random_range(-r..r))
}

/// A random element: a random coset composed with a random lattice translation.
fn random_element(g: &Group, rng: &mut ChaCha8Rng) -> Isometry {
    let c = g.cosets()[rng.random_range(0..g.cosets().len())];
    let (i, j) = (rng.random_range(-4..=4) as f64, rng.random_range(-4..=4) as f64);
    c.with_translation(c.translation() + g.lattice[0] * i + g.lattice[1] * j)
}

#[test]
fn distance_is_zero_between_x_and_its_images() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for g in groups() {
        for _ in 0..400 {
            let x = random_point(&mut rng, 5.0);
            let e = random_element(&g, &mut rng);
            let d = g.distance(x, e.apply(x));
            assert!(d < 1e-9, "{}: d(x, g x) = {d}", g.name);
            assert!(g.is_symmetry(&e), "{}: random element not recognised", g.name);
        }
    }
}

#[test]
fn nearest_element_is_exact_against_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for g in groups() {
        for _ in 0..200 {
            let a = random_point(&mut rng, 3.0);
            let b = random_point(&mut rng, 3.0);
            let (e, d) = g.nearest_element(a, b);
            assert!(((a - e.apply(b)).hypot() - d).abs() < 1e-12);
            assert!(g.is_symmetry(&e));
            // Brute force over a generous window of lattice translations.
            let mut brute = f64::INFINITY;
            for c in g.cosets() {
                for i in -30..=30 {
                    for j in -30..=30 {
                        let t = c.translation() + g.lattice[0] * i as f64 + g.lattice[1] * j as f64;
                        let img = c.with_translation(t).apply(b);
                        brute = brute.min((a - img).hypot());
                    }
                }
            }
            assert!((brute - d).abs() < 1e-12, "{}: exact {d} vs brute {brute}", g.name);
        }
    }
}

#[test]
fn reduce_is_idempotent_and_lands_in_the_domain() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for g in groups() {
        let domain = g.fundamental_domain();
        let area = unseam_geom::polygon_signed_area(&domain).abs();
        let expected = g.cell_area() / g.cosets().len() as f64;
        assert!(
            (area - expected).abs() < 1e-9,
            "{}: domain area {area} vs cell/|P| {expected}",
            g.name
        );
        for _ in 0..400 {
            let x = random_point(&mut rng, 6.0);
            let r = g.reduce(x);
            assert!(g.in_fundamental_domain(r, 1e-9), "{}: reduce left the domain", g.name);
            assert!(g.distance(x, r) < 1e-9, "{}: reduce left the orbit", g.name);
            let rr = g.reduce(r);
            assert!((rr - r).hypot() < 1e-9, "{}: reduce not idempotent", g.name);
            // Inside the polygon too (up to the boundary).
            let inside = unseam_geom::point_in_polygon(&domain, r)
                || domain.iter().any(|p| (*p - r).hypot() < 1e-6)
                || edge_distance(&domain, r) < 1e-9;
            assert!(inside, "{}: {r:?} outside the domain polygon", g.name);
        }
    }
}

fn edge_distance(poly: &[Point], p: Point) -> f64 {
    (0..poly.len())
        .map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
            let ab = b - a;
            let t = ((p - a).dot(ab) / ab.hypot2()).clamp(0.0, 1.0);
            (p - (a + ab * t)).hypot()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn generators_are_symmetries_and_elements_near_is_complete() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for g in groups() {
        for gn in g.generators() {
            assert!(g.is_symmetry(&gn.isometry), "{}: {}", g.name, gn.label);
        }
        assert_eq!(g.point_group().len() as u32, g.name.point_group_order());
        let p = random_point(&mut rng, 2.0);
        let near = g.elements_near(p, 1.5);
        assert!(near.iter().all(|e| (e.apply(p) - p).hypot() <= 1.5 + 1e-12));
        // Every random element moving p by ≤ 1.5 is listed.
        for _ in 0..200 {
            let e = random_element(&g, &mut rng);
            if (e.apply(p) - p).hypot() <= 1.4 {
                assert!(
                    near.iter().any(|n| n.same_linear(&e, 1e-9)
                        && (n.translation() - e.translation()).hypot() < 1e-9),
                    "{}: element missing from elements_near",
                    g.name
                );
            }
        }
        let sub = g.rotation_subgroup();
        assert!(sub.cosets().iter().all(|c| c.det() > 0.0 && g.is_symmetry(c)));
        assert_eq!(sub.cosets().len() as u32, g.name.rotation_order());
    }
}

#[test]
fn conventions_of_the_thesis_hold() {
    // Eq. 5.1: quarter-turns about the origin plus integer translations are in p4, p4m, p4g.
    for name in [GroupName::P4, GroupName::P4m, GroupName::P4g] {
        let g = Group::new(name);
        let q =
            Isometry::rotation(std::f64::consts::FRAC_PI_2).with_translation(Vec2::new(3.0, -2.0));
        assert!(g.is_symmetry(&q));
    }
    // p4g: the diagonal mirror x + y = ½ is an element, the mirror x = 0 is not.
    let p4g = Group::new(GroupName::P4g);
    let diag = Isometry::from_affine(Affine::from_columns(
        Vec2::new(0.0, -1.0),
        Vec2::new(-1.0, 0.0),
        Vec2::new(0.5, 0.5),
    ))
    .expect("a mirror is an isometry");
    assert!(p4g.is_symmetry(&diag));
    assert!(!p4g.is_symmetry(&Isometry::reflection(std::f64::consts::FRAC_PI_2)));
    // Hexagonal: the sixfold rotation about the origin, and the rotation about the triangle
    // centre (½, √3/6) by 120° for p3.
    let p3 = Group::new(GroupName::P3);
    let r = Isometry::rotation(2.0 * std::f64::consts::PI / 3.0);
    let c = Point::new(0.5, 3f64.sqrt() / 6.0);
    let about_c = r.with_translation(c.to_vec2() - r.apply_linear(c.to_vec2()));
    assert!(p3.is_symmetry(&about_c));
    assert!(
        Group::with_lattice(GroupName::P4, LatticeParams::Rectangular { height: 2.0 }).is_err()
    );
}
