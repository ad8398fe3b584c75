//! The figure of issue #8's cross-field stages (like the thesis's Fig. 6.3): every piece of a
//! garment with its cross field as short glyphs on a 12 mm grid (arm length ∝ |z|, so magnitude
//! decay shows), interior singularities as dots (+1/4 blue, −1/4 red), separatrices as green
//! lines, corners as black squares (reflex corners orange, 45° ties ringed in magenta).
//!
//! `cargo run --release -p unseam-methods --example crossfield_field_figure [garment] [kind]`
//! writes docs/images/crossfield-field-<garment>[-<kind>].png (kind: harmonic, gl, angle); without
//! arguments it draws the tshirt, the pants (dart tips: valence −2, three separatrices each) and
//! the circle skirt with the default field, and the circle skirt's harmonic field (whose four
//! ±1/4 singularities the default angle-based field avoids).

use std::path::{Path, PathBuf};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};
use unseam_garment::{Garment, load_garment};
use unseam_geom::{Point, Vec2};
use unseam_methods::stages::crossfield::{PieceCrossField, garment_cross_fields};
use unseam_methods::{FieldKind, FieldOptions};

/// Finest grid of the cross glyphs (mm); wide garments get a coarser one (about
/// [`GLYPHS_ACROSS`] glyphs across the image).
const GLYPH_GRID_MM: f64 = 12.0;
/// Glyphs across the whole image at most.
const GLYPHS_ACROSS: f64 = 200.0;
/// Gap between pieces in the layout (mm).
const GAP_MM: f64 = 40.0;
/// Target image width (px).
const WIDTH_PX: f64 = 2400.0;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let jobs: Vec<(String, FieldKind, bool)> = match args.first() {
        Some(name) => {
            let kind = match args.get(1).map(String::as_str) {
                Some("harmonic") => FieldKind::Harmonic,
                Some("gl") => FieldKind::GinzburgLandau,
                Some("angle") => FieldKind::AngleBased,
                _ => FieldKind::Auto,
            };
            vec![(name.clone(), kind, args.get(1).is_some())]
        }
        None => vec![
            ("tshirt".into(), FieldKind::Auto, false),
            ("pants".into(), FieldKind::Auto, false),
            ("circle_skirt".into(), FieldKind::Auto, false),
            ("circle_skirt".into(), FieldKind::Harmonic, true),
        ],
    };
    for (name, kind, suffix) in jobs {
        if let Err(e) = figure(&name, kind, suffix) {
            eprintln!("{name}: {e}");
            std::process::exit(1);
        }
    }
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn figure(name: &str, kind: FieldKind, suffix: bool) -> Result<(), String> {
    let path = root().join("tests/data/garmentcode").join(format!("{name}.json"));
    let g = load_garment(&path).map_err(|e| format!("{}: {e}", path.display()))?.garment;
    let fields = garment_cross_fields(&g, &FieldOptions { kind, ..FieldOptions::default() })
        .map_err(|e| e.to_string())?;
    let offsets = layout(&g);
    let (w_mm, h_mm) = offsets.iter().zip(&g.pieces).fold((0.0f64, 0.0f64), |acc, (o, p)| {
        let (lo, hi) = p.bounding_box();
        (acc.0.max(o.x + hi.x - lo.x), acc.1.max(o.y + hi.y - lo.y))
    });
    let scale = WIDTH_PX / (w_mm + 2.0 * GAP_MM);
    let (w, h) = (WIDTH_PX.ceil() as u32, ((h_mm + 2.0 * GAP_MM) * scale).ceil() as u32);
    let mut pm = Pixmap::new(w, h).ok_or("image too large")?;
    pm.fill(Color::WHITE);
    for (pi, (piece, f)) in g.pieces.iter().zip(&fields).enumerate() {
        let (lo, hi) = piece.bounding_box();
        let o = offsets[pi];
        // Piece coordinates (y up) → pixels (y down).
        let to_px = |p: Point| {
            (
                ((p.x - lo.x + o.x + GAP_MM) * scale) as f32,
                ((hi.y - p.y + o.y + GAP_MM) * scale) as f32,
            )
        };
        let grid = GLYPH_GRID_MM.max(w_mm / GLYPHS_ACROSS);
        draw_piece(&mut pm, piece, f, &to_px, scale as f32, grid, (lo, hi));
    }
    let tag =
        if suffix { format!("-{}", format!("{kind:?}").to_lowercase()) } else { String::new() };
    let out = root().join("docs/images").join(format!("crossfield-field-{name}{tag}.png"));
    let bytes = pm.encode_png().map_err(|e| e.to_string())?;
    write_atomic(&out, &bytes)?;
    println!("wrote {}", out.display());
    Ok(())
}

/// Shelf layout in garment order: offsets (mm) of each piece's bounding box.
fn layout(g: &Garment) -> Vec<Point> {
    let widths: Vec<(f64, f64)> = g
        .pieces
        .iter()
        .map(|p| {
            let (lo, hi) = p.bounding_box();
            (hi.x - lo.x, hi.y - lo.y)
        })
        .collect();
    let area: f64 = widths.iter().map(|(w, h)| (w + GAP_MM) * (h + GAP_MM)).sum();
    let row_max = (1.8 * area.sqrt()).max(widths.iter().map(|w| w.0).fold(0.0, f64::max));
    let (mut x, mut y, mut row_h) = (0.0, 0.0, 0.0f64);
    let mut out = Vec::new();
    for (w, h) in widths {
        if x > 0.0 && x + w > row_max {
            x = 0.0;
            y += row_h + GAP_MM;
            row_h = 0.0;
        }
        out.push(Point::new(x, y));
        x += w + GAP_MM;
        row_h = row_h.max(h);
    }
    out
}

fn paint(r: u8, g: u8, b: u8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(r, g, b, 255);
    p.anti_alias = true;
    p
}

fn stroke(width: f32) -> Stroke {
    Stroke { width, ..Stroke::default() }
}

/// z at p by linear interpolation in the containing triangle.
fn field_at(f: &PieceCrossField, p: Point) -> Option<Vec2> {
    let v = &f.field.vertices;
    f.field.triangles.iter().find_map(|t| {
        let [a, b, c] = t.map(|i| v[i as usize]);
        let d = (b - a).cross(c - a);
        let l1 = (c - b).cross(p - b) / d;
        let l2 = (a - c).cross(p - c) / d;
        let l3 = 1.0 - l1 - l2;
        (l1 >= 0.0 && l2 >= 0.0 && l3 >= 0.0).then(|| {
            let z = t.map(|i| f.field.z[i as usize]);
            z[0] * l1 + z[1] * l2 + z[2] * l3
        })
    })
}

fn draw_piece(
    pm: &mut Pixmap,
    piece: &unseam_garment::Piece,
    f: &PieceCrossField,
    to_px: &dyn Fn(Point) -> (f32, f32),
    scale: f32,
    grid: f64,
    (lo, hi): (Point, Point),
) {
    let id = Transform::identity();
    // Outline from the exact curves.
    let mut pb = PathBuilder::new();
    for (k, seg) in piece.boundary.iter().enumerate() {
        for i in 0..=48 {
            let (x, y) = to_px(seg.curve.eval(i as f64 / 48.0));
            if k == 0 && i == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
    }
    pb.close();
    if let Some(path) = pb.finish() {
        pm.fill_path(&path, &paint(242, 242, 236), FillRule::Winding, id, None);
        pm.stroke_path(&path, &paint(0, 0, 0), &stroke(1.5), id, None);
    }
    // Cross glyphs.
    let half = 0.38 * grid;
    let mut pb = PathBuilder::new();
    let (nx, ny) = (((hi.x - lo.x) / grid) as i64, ((hi.y - lo.y) / grid) as i64);
    for j in 0..=ny {
        for i in 0..=nx {
            let p = Point::new(lo.x + (i as f64 + 0.5) * grid, lo.y + (j as f64 + 0.5) * grid);
            let Some(z) = field_at(f, p) else { continue };
            let r = half * z.hypot().min(1.0);
            let th = z.y.atan2(z.x) / 4.0;
            for a in [th, th + std::f64::consts::FRAC_PI_2] {
                let d = Vec2::new(a.cos(), a.sin()) * r;
                let (x0, y0) = to_px(p - d);
                let (x1, y1) = to_px(p + d);
                pb.move_to(x0, y0);
                pb.line_to(x1, y1);
            }
        }
    }
    if let Some(path) = pb.finish() {
        pm.stroke_path(&path, &paint(110, 110, 110), &stroke(1.0), id, None);
    }
    // Separatrices.
    for l in &f.separatrices {
        let mut pb = PathBuilder::new();
        for (k, p) in l.points.iter().enumerate() {
            let (x, y) = to_px(*p);
            if k == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
        if let Some(path) = pb.finish() {
            pm.stroke_path(&path, &paint(0, 150, 60), &stroke(2.5), id, None);
        }
    }
    // Corners.
    let r = (2.5 * scale).max(3.0);
    for c in &f.corners {
        let (x, y) = to_px(c.point);
        let color = if c.valence < 0 { paint(240, 140, 0) } else { paint(0, 0, 0) };
        if let Some(rect) = Rect::from_xywh(x - r, y - r, 2.0 * r, 2.0 * r) {
            pm.fill_rect(rect, &color, id, None);
        }
        if c.tie {
            if let Some(circle) = PathBuilder::from_circle(x, y, 2.2 * r) {
                pm.stroke_path(&circle, &paint(220, 0, 200), &stroke(2.0), id, None);
            }
        }
    }
    // Singularities.
    for s in &f.singularities {
        let (x, y) = to_px(s.point);
        let color = if s.index_quarters > 0 { paint(20, 60, 230) } else { paint(220, 20, 20) };
        if let Some(circle) = PathBuilder::from_circle(x, y, 1.6 * r) {
            pm.fill_path(&circle, &color, FillRule::Winding, id, None);
        }
    }
}

/// The workspace's one atomic write ([`unseam_io::write_atomic`]), its error as text.
fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    unseam_io::write_atomic(path, bytes).map_err(|e| e.to_string())
}
