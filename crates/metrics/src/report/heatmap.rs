//! The per-piece distortion heat map: every triangle filled with a colour for its conformal
//! ratio σ1/σ2 on a log scale from 1 (dark purple, a perfectly similar print) to 2 and beyond
//! (yellow); flipped triangles magenta, degenerate ones black. A legend bar with labels runs
//! along the bottom. The piece is drawn as seen from the printed side (y up).

use super::raster::{Canvas, colormap};
use crate::distortion::{TriangleDistortion, count_flips};
use unseam_canvas::DIGITS_3X5;
use unseam_geom::Orientation;
use unseam_param::PieceParam;

/// Conformal ratio shown as the top colour.
pub const CONFORMAL_TOP: f64 = 2.0;

/// The colour of a conformal ratio.
pub fn conformal_colour(c: f64) -> [u8; 4] {
    colormap(c.max(1.0).log2() / CONFORMAL_TOP.log2())
}

/// Render one piece's heat map from its per-triangle distortion.
pub fn heat_map(piece: &PieceParam, tris: &[TriangleDistortion]) -> Canvas {
    let fold = |f: fn(f64, f64) -> f64, init: f64| {
        piece.vertices().iter().fold((init, init), |(x, y), v| (f(x, v.x), f(y, v.y)))
    };
    let (lo, hi) = (fold(f64::min, f64::INFINITY), fold(f64::max, f64::NEG_INFINITY));
    let (lo, hi) = if lo.0.is_finite() && hi.0.is_finite() {
        (unseam_geom::Point::new(lo.0, lo.1), unseam_geom::Point::new(hi.0, hi.1))
    } else {
        (unseam_geom::Point::ZERO, unseam_geom::Point::new(1.0, 1.0))
    };
    let size = (hi.x - lo.x).max(hi.y - lo.y).max(1e-6);
    let px_per_mm = (900.0 / size).min(2.0);
    let margin = 12.0;
    let legend_h = 44;
    let w = (((hi.x - lo.x) * px_per_mm + 2.0 * margin).ceil() as u32).max(320);
    let h = ((hi.y - lo.y) * px_per_mm + 2.0 * margin).ceil() as u32 + legend_h;
    let mut canvas = Canvas::new(w, h, [255, 255, 255, 255]);
    let to_px = |p: unseam_geom::Point| {
        (margin + (p.x - lo.x) * px_per_mm, margin + (hi.y - p.y) * px_per_mm)
    };
    let (_, _, majority) = count_flips(tris);
    for (t, d) in tris.iter().enumerate() {
        let flipped = match d.orientation {
            Orientation::On => None,
            Orientation::Left => Some(majority < 0),
            Orientation::Right => Some(majority > 0),
        };
        let colour = match flipped {
            None => [0, 0, 0, 255],
            Some(true) => [255, 0, 255, 255],
            Some(false) => conformal_colour(d.conformal),
        };
        canvas.triangle(piece.triangle_xy(t).map(to_px), colour);
    }
    // Legend: a bar from ratio 1 to CONFORMAL_TOP with labelled ticks.
    let (x0, x1) = (12_i64, w as i64 - 24);
    let y0 = h as i64 - legend_h as i64 + 6;
    for x in x0..x1 {
        let t = (x - x0) as f64 / (x1 - x0 - 1).max(1) as f64;
        let c = CONFORMAL_TOP.powf(t);
        canvas.rect(x, y0, x + 1, y0 + 12, conformal_colour(c));
    }
    for (c, label) in [(1.0, "1"), (1.25, "1.25"), (1.5, "1.5"), (2.0, "2+")] {
        let t = f64::log2(c) / CONFORMAL_TOP.log2();
        let x = x0 + (t * (x1 - x0 - 1) as f64).round() as i64;
        canvas.rect(x, y0 + 12, x + 1, y0 + 17, [0, 0, 0, 255]);
        let tx = (x - 6).clamp(0, w as i64 - 30);
        canvas.text(tx, y0 + 20, label, &DIGITS_3X5, 3, [0, 0, 0, 255]);
    }
    canvas
}
