//! The seam-aware Dirichlet solver on a GarmentCode T-shirt piece at h = 2 mm: assembly with the
//! symbolic analysis and factorisation (`factor`), a numeric refactorisation reusing the symbolic
//! analysis (`refactor`), and one solve of u and v on the kept factor (`solve`), in both layouts.
//! Run `cargo bench -p unseam-mesh --bench dirichlet` (`-- --test` for a smoke run).

use criterion::{Criterion, criterion_group, criterion_main};
use std::path::Path;
use unseam_geom::Point;
use unseam_mesh::{
    Components, CrossAt, DirichletSolver, EdgeWeights, MeshOptions, PiecePart, Role, mesh_garment,
};

/// The largest piece of the T-shirt: vertices, triangles, boundary length.
fn piece() -> (Vec<Point>, Vec<[u32; 3]>, usize) {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/garmentcode/tshirt.json");
    let g = match unseam_garment::load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("cannot load {}: {e}", path.display()),
    };
    let m = match mesh_garment(&g, &MeshOptions::with_spacing(2.0)) {
        Ok(m) => m,
        Err(e) => panic!("cannot mesh the tshirt: {e}"),
    };
    let p = m.pieces.into_iter().max_by_key(|p| p.vertices.len());
    let Some(p) = p else { panic!("the tshirt has no pieces") };
    let nb = p.boundary.len();
    (p.vertices, p.triangles, nb)
}

fn bench_solver(c: &mut Criterion) {
    let (v, t, nb) = piece();
    let roles: Vec<Role> =
        (0..v.len()).map(|i| if i < nb { Role::Fixed(i) } else { Role::Free(i - nb) }).collect();
    let weights = match EdgeWeights::per_corner(&v, &t, CrossAt::FirstCorner) {
        Ok(w) => w,
        Err(e) => panic!("{e}"),
    };
    let fixed: Vec<Point> = v[..nb].iter().map(|p| Point::new(p.x / 60.0, p.y / 60.0)).collect();
    let parts = [PiecePart { weights: &weights, roles: &roles, loads: &[] }];
    let mut group = c.benchmark_group(format!("dirichlet_{}_vertices", v.len()));
    group.sample_size(10);
    for (name, layout) in [("separate", Components::Separate), ("joint", Components::Joint)] {
        let make = || match DirichletSolver::new(&parts, v.len() - nb, nb, layout) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
        let solver = make();
        group.bench_function(format!("{name}_factor"), |b| b.iter(make));
        group.bench_function(format!("{name}_refactor"), |b| b.iter(|| solver.refactor(&parts)));
        group.bench_function(format!("{name}_solve"), |b| b.iter(|| solver.solve(&fixed)));
    }
    group.finish();
}

criterion_group!(benches, bench_solver);
criterion_main!(benches);
