//! Benchmarks of method `crossfield` on the tshirt and the largest shared garment
//! (skirt_8_panels), 60 mm tile, p4: the cross-field stage alone (meshing at 5 mm, solves,
//! singularities, separatrix tracing) and the whole method (plus seam alignment, patches, line
//! groups and the patch maps). Per-stage wall times of one run are also in
//! `CrossfieldReport::timings_s` (docs/crossfield.md). The whole method runs through
//! `Method::run`, as the command line calls it.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::path::PathBuf;
use unseam_garment::{Garment, load_garment};
use unseam_methods::stages::crossfield::garment_cross_fields;
use unseam_methods::{FieldOptions, Method, MethodReport, Options, Print};
use unseam_wallpaper::{Group, GroupName};

fn garment(name: &str) -> Option<Garment> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/garmentcode")
        .join(format!("{name}.json"));
    load_garment(&path).ok().map(|l| l.garment)
}

fn bench(c: &mut Criterion) {
    let print = Print { group: Group::new(GroupName::P4), tile_mm: 60.0 };
    for name in ["tshirt", "skirt_8_panels"] {
        let Some(g) = garment(name) else { continue };
        let mut b = c.benchmark_group(format!("crossfield/{name}"));
        b.sample_size(10);
        b.bench_function("field", |bench| {
            bench.iter(|| {
                black_box(garment_cross_fields(&g, &FieldOptions::default()).map(|f| f.len()))
            })
        });
        b.bench_function("whole method", |bench| {
            bench.iter(|| {
                let outcome = Method::Crossfield.run(&g, &print, &Options::default());
                black_box(outcome.map(|o| match o.report {
                    MethodReport::Crossfield(r) => r.line_groups,
                    _ => 0,
                }))
            })
        });
        b.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
