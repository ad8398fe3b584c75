//! The cotangent Laplacian and the harmonic solver on real piece meshes (a GarmentCode sleeve and
//! a polygon from `triangulate_polygon`), at unit scale and at ×1e±8: constants are in the null
//! space, linear functions are reproduced exactly (linear precision), one factorisation serves
//! several right-hand sides, and bad input is a typed error.

use std::path::Path;
use unseam_geom::Point;
use unseam_mesh::{
    HarmonicSolver, MeshError, MeshOptions, cotan_laplacian, harmonic_map, mesh_garment,
    triangulate_polygon,
};

/// A real piece mesh: the first piece of the GarmentCode pants at h = 10 mm.
fn pants_piece() -> (Vec<Point>, Vec<[u32; 3]>, usize) {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/garmentcode/pants.json");
    let g = match unseam_garment::load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("{e}"),
    };
    let m = match mesh_garment(&g, &MeshOptions::with_spacing(10.0)) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    let p = &m.pieces[0];
    (p.vertices.clone(), p.triangles.clone(), p.boundary.len())
}

fn affine(p: Point) -> Point {
    Point::new(0.3 * p.x - 1.7 * p.y + 5.0, 2.1 * p.x + 0.4 * p.y - 3.0)
}

#[test]
fn constants_are_in_the_null_space_at_every_scale() {
    let (v, t, _) = pants_piece();
    for scale in [1.0, 1e8, 1e-8] {
        let vs: Vec<Point> = v.iter().map(|p| Point::new(p.x * scale, p.y * scale)).collect();
        let l = match cotan_laplacian(&vs, &t) {
            Ok(l) => l,
            Err(e) => panic!("{e}"),
        };
        let mut row_sum = vec![0.0; vs.len()];
        let mut row_abs = vec![0.0; vs.len()];
        for (j, col) in (0..vs.len()).map(|j| (j, l.as_ref().col_range(j))) {
            let rows = &l.as_ref().symbolic().row_idx()[col.clone()];
            let vals = &l.as_ref().val()[col];
            for (&i, &x) in rows.iter().zip(vals) {
                let _ = j;
                row_sum[i] += x;
                row_abs[i] += x.abs();
            }
        }
        for i in 0..vs.len() {
            assert!(
                row_sum[i].abs() <= 1e-12 * row_abs[i],
                "scale {scale}: row {i} sums to {}",
                row_sum[i]
            );
        }
    }
}

#[test]
fn linear_maps_are_reproduced_exactly_at_every_scale() {
    let (v, t, n) = pants_piece();
    for scale in [1.0, 1e8, 1e-8] {
        let vs: Vec<Point> = v.iter().map(|p| Point::new(p.x * scale, p.y * scale)).collect();
        let fixed: Vec<(u32, Point)> = (0..n as u32).map(|i| (i, affine(vs[i as usize]))).collect();
        let out = match harmonic_map(&vs, &t, &fixed) {
            Ok(o) => o,
            Err(e) => panic!("{e}"),
        };
        for (i, (&p, &q)) in vs.iter().zip(&out).enumerate() {
            let want = affine(p);
            let size = want.to_vec2().hypot().max(5.0);
            assert!(
                (q - want).hypot() < 1e-9 * size,
                "scale {scale}: vertex {i}: {q:?} vs {want:?}"
            );
        }
    }
}

#[test]
fn one_factorisation_solves_several_right_hand_sides() {
    // A 40 mm square sampled every 4 mm (the boundary spacing must suit the triangle size).
    let corners = [
        Point::new(0.0, 0.0),
        Point::new(40.0, 0.0),
        Point::new(40.0, 40.0),
        Point::new(0.0, 40.0),
    ];
    let square: Vec<Point> = (0..40)
        .map(|k| corners[k / 10].lerp(corners[(k / 10 + 1) % 4], (k % 10) as f64 / 10.0))
        .collect();
    let (v, t) = match triangulate_polygon(&square, &MeshOptions::with_spacing(4.0)) {
        Ok(m) => m,
        Err(e) => panic!("{e}"),
    };
    assert_eq!(&v[..40], &square[..]);
    assert!(v.len() > 100, "refinement adds interior vertices: {}", v.len());
    let ids: Vec<u32> = (0..40).collect();
    let solver = match HarmonicSolver::new(&v, &t, &ids) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    // A constant, and x (linear on the boundary, so reproduced everywhere).
    let x: Vec<f64> = square.iter().map(|p| p.x).collect();
    let out = match solver.solve_columns(&[&[7.5; 40], &x]) {
        Ok(o) => o,
        Err(e) => panic!("{e}"),
    };
    for (i, p) in v.iter().enumerate() {
        assert!((out[0][i] - 7.5).abs() < 1e-12);
        assert!((out[1][i] - p.x).abs() < 1e-9, "{} vs {}", out[1][i], p.x);
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let (v, t, _) = pants_piece();
    assert!(matches!(HarmonicSolver::new(&v, &t, &[]), Err(MeshError::Singular(_))));
    assert!(matches!(
        HarmonicSolver::new(&v, &t, &[v.len() as u32]),
        Err(MeshError::VertexOutOfRange { .. })
    ));
    assert!(matches!(HarmonicSolver::new(&v, &t, &[0, 0]), Err(MeshError::FixedTwice(0))));
    let flat = [[0u32, 1, 1]];
    assert!(matches!(cotan_laplacian(&v, &flat), Err(MeshError::DegenerateTriangle { .. })));
    let solver = match HarmonicSolver::new(&v, &t, &[0, 1, 2]) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    assert!(matches!(
        solver.solve_scalar(&[1.0]),
        Err(MeshError::FixedValueCount { expected: 3, got: 1 })
    ));
    assert!(matches!(
        solver.solve_scalar(&[1.0, f64::NAN, 0.0]),
        Err(MeshError::NonFiniteValue(1))
    ));
}
