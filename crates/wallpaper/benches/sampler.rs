//! Sampler throughput: samples per second on one core, for magnification (bilinear, level 0)
//! and for the 150 DPI / 20 mm tile case (minification, trilinear), per point and as rows.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use unseam_geom::{Point, Vec2};
use unseam_wallpaper::Tile;

const N: usize = 1 << 16;

fn bench(c: &mut Criterion) {
    let tile = match Tile::builtin("builtin:p6m") {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    };
    // A pixel of a 150 DPI print is 25.4/150 mm; with a 20 mm tile that is 0.00847 pattern
    // units, about 4.3 texels of a 512 px tile: minification by ~2 mip levels.
    let px = 25.4 / 150.0 / 20.0;
    let dir = Vec2::new(0.8, 0.6);
    let points: Vec<Point> = (0..N)
        .map(|k| {
            let t = k as f64 * px;
            Point::new(0.1 + t * dir.x, -3.0 + t * dir.y + (k % 7) as f64 * 0.013)
        })
        .collect();
    let mut g = c.benchmark_group("sampler");
    g.throughput(Throughput::Elements(N as u64));
    for (name, scale) in [("trilinear_150dpi_20mm", 1.0), ("bilinear_magnified", 0.05)] {
        let (dx, dy) = (Vec2::new(px * scale, 0.0), Vec2::new(0.0, px * scale));
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut acc = 0u32;
                for p in &points {
                    let s = tile.sample(black_box(*p), dx, dy);
                    acc = acc.wrapping_add(s[0] as u32 + s[3] as u32);
                }
                black_box(acc)
            })
        });
    }
    // The batch API over the same points as runs of 256 pixels (a rasterizer's row spans).
    let (dx, dy) = (Vec2::new(px, 0.0), Vec2::new(0.0, px));
    let step = dir * px;
    let mut row = vec![[0u8; 4]; 256];
    g.bench_function("sample_row_trilinear_150dpi_20mm", |b| {
        b.iter(|| {
            let mut acc = 0u32;
            for run in 0..N / 256 {
                let p0 = Point::new(
                    0.1 + (run * 256) as f64 * step.x,
                    -3.0 + (run * 256) as f64 * step.y,
                );
                tile.sample_row(black_box(p0), step, dx, dy, &mut row);
                acc = row.iter().fold(acc, |a, s| a.wrapping_add(s[0] as u32 + s[3] as u32));
            }
            black_box(acc)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
