//! The figure of issue #8's patch layout: every piece of a garment after the `crossfield` method,
//! each quad (one tile) drawn as a checkerboard cell of its patch's integer grid — read off the
//! parameterization itself, so it shows what will be printed — with the patch boundaries (cuts
//! inside pieces, where the grid changes orientation) in red and collapsed slivers in yellow.
//!
//! `cargo run --release -p unseam-methods --example crossfield_layout_figure [garment] [tile_mm]`
//! writes docs/images/crossfield-layout-<garment>.png (default: tshirt, 60 mm, p4).

use std::path::PathBuf;
use tiny_skia::{Color, Paint, PathBuilder, Pixmap, Stroke, Transform};
use unseam_garment::load_garment;
use unseam_geom::Point;
use unseam_methods::CrossfieldOptions;
use unseam_methods::stages::crossfield::crossfield;
use unseam_param::PieceParam;
use unseam_wallpaper::{Group, GroupName};

/// Gap between pieces in the layout (mm).
const GAP_MM: f64 = 40.0;
/// Target image width (px).
const WIDTH_PX: f64 = 2400.0;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().cloned().unwrap_or_else(|| "tshirt".into());
    let tile_mm: f64 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(60.0);
    if let Err(e) = figure(&name, tile_mm) {
        eprintln!("{name}: {e}");
        std::process::exit(1);
    }
}

fn figure(name: &str, tile_mm: f64) -> Result<(), String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let path = root.join("tests/data/garmentcode").join(format!("{name}.json"));
    let g = load_garment(&path).map_err(|e| format!("{}: {e}", path.display()))?.garment;
    let group = Group::new(GroupName::P4);
    let r = crossfield(&g, &group, tile_mm, &CrossfieldOptions::default())
        .map_err(|e| e.to_string())?;
    // Pieces side by side in rows, like the preview.
    let boxes: Vec<(Point, Point)> = g.pieces.iter().map(|p| p.bounding_box()).collect();
    let total: f64 = boxes.iter().map(|(a, b)| b.x - a.x + GAP_MM).sum();
    let row_width = (total / 2.0).max(boxes.iter().map(|(a, b)| b.x - a.x).fold(0.0, f64::max));
    let mut offsets = Vec::new();
    let (mut x, mut y, mut row_h, mut width) = (GAP_MM, GAP_MM, 0.0f64, 0.0f64);
    for (a, b) in &boxes {
        if x + (b.x - a.x) > row_width + GAP_MM && x > GAP_MM {
            x = GAP_MM;
            y += row_h + GAP_MM;
            row_h = 0.0;
        }
        offsets.push(Point::new(x - a.x, y + b.y)); // y flipped: mm y up, image y down
        x += b.x - a.x + GAP_MM;
        row_h = row_h.max(b.y - a.y);
        width = width.max(x);
    }
    let height = y + row_h + GAP_MM;
    let px_per_mm = WIDTH_PX / width;
    let (w, h) = ((width * px_per_mm).ceil() as u32, (height * px_per_mm).ceil() as u32);
    let mut pix = Pixmap::new(w, h).ok_or("image too large")?;
    pix.fill(Color::WHITE);
    let to_px = |pi: usize, p: Point| -> Point {
        let o = offsets[pi];
        Point::new((o.x + p.x) * px_per_mm, (o.y - p.y) * px_per_mm)
    };
    for (pi, pp) in r.parameterization.pieces().iter().enumerate() {
        fill_checker(&mut pix, pp, &|p| to_px(pi, p));
        draw_cuts(&mut pix, pp, &|p| to_px(pi, p));
    }
    let out = root.join("docs/images").join(format!("crossfield-layout-{name}.png"));
    pix.save_png(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}

/// Each pixel inside a triangle coloured by the parity of its quad: floor(u) + floor(v).
fn fill_checker(pix: &mut Pixmap, pp: &PieceParam, to_px: &dyn Fn(Point) -> Point) {
    let (w, h) = (pix.width() as i64, pix.height() as i64);
    let data = pix.data_mut();
    for (t, tri) in pp.triangles().iter().enumerate() {
        let p = tri.map(|i| to_px(pp.vertices()[i as usize]));
        let uv = pp.uv()[t];
        let area = (p[1] - p[0]).cross(p[2] - p[0]);
        if area.abs() < 1e-12 {
            continue;
        }
        let degenerate = ((uv[1] - uv[0]).cross(uv[2] - uv[0])).abs() < 1e-12;
        let (x0, x1) = (
            p.iter().map(|q| q.x).fold(f64::MAX, f64::min),
            p.iter().map(|q| q.x).fold(f64::MIN, f64::max),
        );
        let (y0, y1) = (
            p.iter().map(|q| q.y).fold(f64::MAX, f64::min),
            p.iter().map(|q| q.y).fold(f64::MIN, f64::max),
        );
        for py in (y0.floor() as i64).max(0)..=(y1.ceil() as i64).min(h - 1) {
            for px in (x0.floor() as i64).max(0)..=(x1.ceil() as i64).min(w - 1) {
                let q = Point::new(px as f64 + 0.5, py as f64 + 0.5);
                let b1 = (q - p[0]).cross(p[2] - p[0]) / area;
                let b2 = (p[1] - p[0]).cross(q - p[0]) / area;
                let b0 = 1.0 - b1 - b2;
                if b0 < -1e-9 || b1 < -1e-9 || b2 < -1e-9 {
                    continue;
                }
                let u = uv[0].x * b0 + uv[1].x * b1 + uv[2].x * b2;
                let v = uv[0].y * b0 + uv[1].y * b1 + uv[2].y * b2;
                let rgb = if degenerate {
                    [250, 210, 40]
                } else if (u.floor() as i64 + v.floor() as i64).rem_euclid(2) == 0 {
                    [70, 110, 170]
                } else {
                    [200, 215, 235]
                };
                let k = ((py * w + px) * 4) as usize;
                data[k..k + 4].copy_from_slice(&[rgb[0], rgb[1], rgb[2], 255]);
            }
        }
    }
}

/// Interior edges whose two triangles disagree on the shared vertices' pattern points.
fn draw_cuts(pix: &mut Pixmap, pp: &PieceParam, to_px: &dyn Fn(Point) -> Point) {
    let mut edges: Vec<(u32, u32, usize, usize, usize)> = Vec::new();
    for (t, tri) in pp.triangles().iter().enumerate() {
        for c in 0..3 {
            let (a, b) = (tri[c], tri[(c + 1) % 3]);
            if a < b {
                edges.push((a, b, t, c, (c + 1) % 3))
            } else {
                edges.push((b, a, t, (c + 1) % 3, c))
            }
        }
    }
    edges.sort_unstable();
    let mut pb = PathBuilder::new();
    let mut boundary = PathBuilder::new();
    let mut i = 0;
    while i < edges.len() {
        let e = edges[i];
        let paired = i + 1 < edges.len() && (edges[i + 1].0, edges[i + 1].1) == (e.0, e.1);
        let (a, b) = (to_px(pp.vertices()[e.0 as usize]), to_px(pp.vertices()[e.1 as usize]));
        if paired {
            let f = edges[i + 1];
            let same = (pp.uv()[e.2][e.3] - pp.uv()[f.2][f.3]).hypot() < 1e-9
                && (pp.uv()[e.2][e.4] - pp.uv()[f.2][f.4]).hypot() < 1e-9;
            if !same {
                pb.move_to(a.x as f32, a.y as f32);
                pb.line_to(b.x as f32, b.y as f32);
            }
            i += 2;
        } else {
            boundary.move_to(a.x as f32, a.y as f32);
            boundary.line_to(b.x as f32, b.y as f32);
            i += 1;
        }
    }
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    for (path, rgb, width) in [(pb, [200u8, 30, 30], 3.0f32), (boundary, [20, 20, 20], 2.0)] {
        if let Some(path) = path.finish() {
            paint.set_color_rgba8(rgb[0], rgb[1], rgb[2], 255);
            pix.stroke_path(
                &path,
                &paint,
                &Stroke { width, ..Stroke::default() },
                Transform::identity(),
                None,
            );
        }
    }
}
