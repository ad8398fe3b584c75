//! Sampling + triangulation of the GarmentCode T-shirt at h = 2 mm (issue 2: aim ≥ 1 M
//! triangles per second). Run `cargo bench -p unseam-mesh`; criterion's throughput line is in
//! triangles per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::path::Path;
use unseam_mesh::{MeshOptions, mesh_garment};

fn tshirt() -> unseam_garment::Garment {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/garmentcode/tshirt.json");
    match unseam_garment::load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("cannot load {}: {e}", path.display()),
    }
}

fn bench_tshirt(c: &mut Criterion) {
    let g = tshirt();
    let opts = MeshOptions::with_spacing(2.0);
    let triangles = match mesh_garment(&g, &opts) {
        Ok(m) => m.stats.triangles,
        Err(e) => panic!("cannot mesh the tshirt: {e}"),
    };
    let mut group = c.benchmark_group("mesh");
    group.sample_size(10);
    group.throughput(Throughput::Elements(triangles as u64));
    group.bench_function("tshirt_h2mm", |b| b.iter(|| mesh_garment(&g, &opts)));
    group.finish();
}

criterion_group!(benches, bench_tshirt);
criterion_main!(benches);
