//! Benchmarks of method `shape`: each stage on the tshirt and on the largest shared garment
//! (shirt_lapel), and the harmonic solve in unknowns per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;
use unseam_garment::{Garment, load_garment};
use unseam_mesh::{MeshOptions, mesh_garment};
use unseam_methods::shape::{ShapeOptions, shape_on_mesh};
use unseam_wallpaper::{Group, GroupName};

fn garment(name: &str) -> Option<Garment> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/garmentcode")
        .join(format!("{name}.json"));
    load_garment(&path).ok().map(|l| l.garment)
}

fn bench(c: &mut Criterion) {
    let group = Group::new(GroupName::P4g);
    for name in ["tshirt", "shirt_lapel"] {
        let Some(g) = garment(name) else { continue };
        let Ok(mesh) = mesh_garment(&g, &MeshOptions::default()) else { continue };
        let tile = 100.0;
        let opts = ShapeOptions { allow_folds: true, ..ShapeOptions::default() };
        let Ok(first) = shape_on_mesh(&g, &mesh, &group, tile, &opts) else { continue };
        let mut grp = c.benchmark_group(format!("shape/{name}"));
        grp.sample_size(10);
        grp.bench_function("mesh", |b| {
            b.iter(|| black_box(mesh_garment(&g, &MeshOptions::default()).is_ok()))
        });
        grp.throughput(Throughput::Elements(first.report.harmonic_unknowns as u64));
        grp.bench_function("method_on_mesh (unknowns/s)", |b| {
            b.iter(|| black_box(shape_on_mesh(&g, &mesh, &group, tile, &opts).is_ok()))
        });
        grp.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
