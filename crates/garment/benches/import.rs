//! Loading cost: GarmentCode import (parse, arcs to cubics, mirroring, validation including the
//! self-intersection sweep) of the t-shirt, and the native read of its normalised form.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use unseam_garment::{import_garmentcode, read_native, write_native};

fn bench_import(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/data/garmentcode/tshirt.json");
    let Ok(text) = std::fs::read_to_string(path) else {
        eprintln!("{path} is missing; nothing to measure");
        return;
    };
    let Ok(loaded) = import_garmentcode(&text, path) else {
        eprintln!("{path} does not import; nothing to measure");
        return;
    };
    let native = write_native(&loaded.garment);
    c.bench_function("import_garmentcode tshirt", |b| {
        b.iter(|| import_garmentcode(black_box(&text), path).map(|l| l.garment.pieces.len()))
    });
    c.bench_function("read_native tshirt", |b| {
        b.iter(|| read_native(black_box(&native), "tshirt").map(|l| l.garment.pieces.len()))
    });
    c.bench_function("write_native tshirt", |b| {
        b.iter(|| write_native(black_box(&loaded.garment)).len())
    });
}

criterion_group!(benches, bench_import);
criterion_main!(benches);
