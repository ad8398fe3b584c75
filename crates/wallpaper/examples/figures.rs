//! Regenerate the wallpaper figures of `docs/`: `docs/images/motifs.png` (the default built-in
//! motif of every group, labelled, each cell showing 2 × 2 pattern units so the repeat is
//! visible) and `docs/images/tile-convention.png` (where a tile image sits in pattern space).
//!
//! Run: `cargo run --release -p unseam-wallpaper --example figures [OUT_DIR]` (default
//! `docs/images` of the workspace).

use std::path::{Path, PathBuf};
use unseam_canvas::{Canvas, FONT_5X7};
use unseam_geom::{Point, Vec2};
use unseam_wallpaper::{Group, GroupName, Tile, encode_png};

/// Write `canvas` as a PNG to `path`, or exit with code 2.
fn save(canvas: &Canvas, path: &Path) {
    match encode_png(&canvas.rgba, canvas.width, canvas.height) {
        Ok(bytes) => {
            if let Err(e) = std::fs::write(path, bytes) {
                eprintln!("cannot write {}: {e}", path.display());
                std::process::exit(2);
            }
            println!("wrote {}", path.display());
        }
        Err(e) => {
            eprintln!("cannot encode {}: {e}", path.display());
            std::process::exit(2);
        }
    }
}

/// Set pixel (x, y) of `canvas`.
fn put(canvas: &mut Canvas, x: usize, y: usize, c: [u8; 4]) {
    canvas.put(x as i64, y as i64, c);
}

/// `blend` of the canvas at pixel (x, y).
fn blend(canvas: &mut Canvas, x: usize, y: usize, c: [u8; 3], a: f64) {
    canvas.blend(x as i64, y as i64, c, a);
}

/// A group name in the 5×7 font, 3 px per dot.
fn title(canvas: &mut Canvas, name: GroupName, x: usize, y: usize) {
    canvas.text(x as i64, y as i64, name.as_str(), &FONT_5X7, 3, [20, 20, 40, 255]);
}

fn tile_of(name: GroupName, size: u32) -> Tile {
    match Tile::from_motif(&Group::new(name), unseam_wallpaper::DEFAULT_SEED, size) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    }
}

fn motifs(out: &Path) {
    let (cell, label, cols) = (240usize, 30usize, 6usize);
    let rows = GroupName::ALL.len().div_ceil(cols);
    let mut canvas =
        Canvas::new((cols * cell) as u32, (rows * (cell + label)) as u32, [255, 255, 255, 255]);
    for (k, &name) in GroupName::ALL.iter().enumerate() {
        let tile = tile_of(name, 384);
        let (cx, cy) = ((k % cols) * cell, (k / cols) * (cell + label));
        title(&mut canvas, name, cx + 10, cy + 4);
        let span = 2.0; // pattern units across a cell
        let step = span / cell as f64;
        let d = Vec2::new(step, 0.0);
        for j in 0..cell {
            for i in 0..cell {
                let p = Point::new((i as f64 + 0.5) * step, (cell - j) as f64 * step - 0.5 * step);
                let c = tile.sample(p, d, d.turn_90());
                put(&mut canvas, cx + i, cy + label + j, c);
            }
        }
    }
    save(&canvas, &out.join("motifs.png"));
}

/// Distance from p to segment ab.
fn seg_dist(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.hypot2().max(1e-18)).clamp(0.0, 1.0);
    (p - (a + ab * t)).hypot()
}

fn convention(out: &Path) {
    let panels = [GroupName::P4, GroupName::P6];
    let (pw, margin) = (360usize, 0.3);
    let heights: Vec<usize> = panels
        .iter()
        .map(|g| {
            let r = Group::new(*g).repeat().map(|r| r.y).unwrap_or(1.0);
            ((r + 2.0 * margin) / (1.0 + 2.0 * margin) * pw as f64) as usize + 40
        })
        .collect();
    let h = heights.iter().copied().max().unwrap_or(400);
    let mut canvas = Canvas::new((pw * panels.len() + 20) as u32, h as u32, [255, 255, 255, 255]);
    for (k, &name) in panels.iter().enumerate() {
        let group = Group::new(name);
        let tile = tile_of(name, 256);
        let repeat = tile.repeat;
        let scale = pw as f64 / (1.0 + 2.0 * margin); // px per pattern unit
        let x0 = k * (pw + 20);
        title(&mut canvas, name, x0 + 8, 6);
        let top = 34usize;
        let ph = ((repeat.y + 2.0 * margin) * scale) as usize;
        let unit = 1.0 / scale;
        let d = Vec2::new(unit, 0.0);
        let [e1, e2] = group.lattice;
        let o = Point::ORIGIN;
        for j in 0..ph {
            for i in 0..pw {
                let p = Point::new(
                    (i as f64 + 0.5) * unit - margin,
                    repeat.y + margin - (j as f64 + 0.5) * unit,
                );
                let mut c = tile.sample(p, d, d.turn_90());
                let inside = p.x >= 0.0 && p.x <= repeat.x && p.y >= 0.0 && p.y <= repeat.y;
                if !inside {
                    for ch in c.iter_mut().take(3) {
                        *ch = (*ch as f64 * 0.35 + 255.0 * 0.65) as u8;
                    }
                }
                let (x, y) = (x0 + i, top + j);
                put(&mut canvas, x, y, c);
                // Tile rectangle outline.
                let corners = [
                    o,
                    Point::new(repeat.x, 0.0),
                    Point::new(repeat.x, repeat.y),
                    Point::new(0.0, repeat.y),
                ];
                let rect = (0..4)
                    .map(|q| seg_dist(p, corners[q], corners[(q + 1) % 4]))
                    .fold(f64::MAX, f64::min);
                blend(&mut canvas, x, y, [0, 0, 0], 1.5 - rect / unit);
                // Lattice vectors e1, e2 from the origin.
                for e in [e1, e2] {
                    let dd = seg_dist(p, o, o + e);
                    blend(&mut canvas, x, y, [255, 255, 255], 3.0 - dd / unit);
                    blend(&mut canvas, x, y, [200, 20, 40], 2.0 - dd / unit);
                }
                // Lattice points (white-ringed dark dots) and the origin (a big red ring).
                let jj = (p.y / e2.y).round();
                let ii = (p.x - jj * e2.x).round();
                let lp = Point::new(ii + jj * e2.x, jj * e2.y);
                let dlp = (p - lp).hypot() / unit;
                blend(&mut canvas, x, y, [255, 255, 255], 7.0 - dlp);
                blend(&mut canvas, x, y, [20, 20, 60], 5.0 - dlp);
                let dor = ((p - o).hypot() / unit - 10.0).abs();
                blend(&mut canvas, x, y, [200, 20, 40], 2.5 - dor);
            }
        }
    }
    save(&canvas, &out.join("tile-convention.png"));
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/images"));
    if let Err(e) = std::fs::create_dir_all(&out) {
        eprintln!("cannot create {}: {e}", out.display());
        std::process::exit(2);
    }
    motifs(&out);
    convention(&out);
}
