//! Timing of the whole sixfold method (meshing included) on the GarmentCode tshirt at tile sizes
//! 30, 60 and 120 mm, through `Method::run` as the command line calls it.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;
use unseam_garment::load_garment;
use unseam_methods::{Method, Options, Print};
use unseam_wallpaper::{Group, GroupName};

fn tshirt(c: &mut Criterion) {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/data/garmentcode/tshirt.json");
    let garment = match load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("{e}"),
    };
    let group = Group::new(GroupName::P6m);
    let mut g = c.benchmark_group("sixfold_tshirt");
    g.sample_size(10);
    for tile in [30.0, 60.0, 120.0] {
        g.bench_function(format!("tile_{tile}mm"), |b| {
            b.iter(|| {
                let print = Print { group: group.clone(), tile_mm: tile };
                let r = Method::Sixfold.run(black_box(&garment), &print, &Options::default());
                black_box(r.map(|o| o.parameterization.pieces().len()).unwrap_or(0))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, tshirt);
criterion_main!(benches);
