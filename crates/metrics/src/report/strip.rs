//! The seam strip: both sides of one seam rendered into one image and glued along the seam
//! line, so the eye sees the print continue — or break — where the sewn seam will be.
//!
//! Column x ↔ normalised arclength s = (x + ½)/W on side a (left to right) and partner(s) on
//! side b. The upper half shows side a: the row at height d above the seam line samples the
//! point a(s) + d·n_a(s) (n the inward normal). The lower half shows side b: d below the seam
//! line samples b(partner(s)) + d·n_b. That is the garment as sewn, seen from the printed side:
//! sewing maps (t_a, n_a) to (−t_b, −n_b), so b's interior lies below and b runs right to left
//! (for a `same_direction` seam b's wrong side shows, mirrored, as it would on the garment).
//! Each point is located in its piece's mesh ([`TriangleLocator`]) and coloured by
//! `Tile::sample` with the pixel's footprint in pattern space. Points outside a piece (a band
//! wider than a narrow piece, the concave side of a curve) are drawn as a grey checker.
//!
//! Columns are independent and rendered in parallel (rayon); each pixel depends only on its
//! column and row, so the image does not depend on the number of threads. [`seam_strip_with`]
//! takes locators built once per piece, so a report over many seams bins each piece's
//! triangles once.

use super::raster::Canvas;
use crate::arclen::ArcCurve;
use crate::boundary::MeshBoundary;
use crate::locate::TriangleLocator;
use rayon::prelude::*;
use unseam_garment::{Garment, Seam};
use unseam_param::PieceParam;
use unseam_wallpaper::Tile;

/// Width of the margins that carry the seam-line ticks, px.
const MARGIN_PX: u32 = 8;

/// One side of a strip.
pub struct StripSide<'a> {
    /// The piece's parameterization.
    pub param: &'a PieceParam,
    /// Its boundary.
    pub boundary: &'a MeshBoundary,
}

/// Render the strip of one seam.
pub fn seam_strip(
    garment: &Garment,
    seam: &Seam,
    a: StripSide,
    b: StripSide,
    tile: &Tile,
    tile_mm: f64,
) -> Canvas {
    let loc_a = TriangleLocator::new(a.param, a.boundary);
    let loc_b = TriangleLocator::new(b.param, b.boundary);
    seam_strip_with(garment, seam, &loc_a, &loc_b, tile, tile_mm)
}

/// [`seam_strip`] with the two sides' point locators given (built once per piece).
pub fn seam_strip_with(
    garment: &Garment,
    seam: &Seam,
    loc_a: &TriangleLocator,
    loc_b: &TriangleLocator,
    tile: &Tile,
    tile_mm: f64,
) -> Canvas {
    let ca = ArcCurve::new(garment.segment(seam.a).curve);
    let cb = ArcCurve::new(garment.segment(seam.b).curve);
    let len = ca.len().max(1e-6);
    // About 1200 px along the seam, between ½ and 4 px per mm.
    let px_per_mm = (1200.0 / len).clamp(0.5, 4.0);
    let w = ((len * px_per_mm).round() as u32).clamp(64, 4000);
    let band_mm = (1.5 * tile_mm).clamp(10.0, 80.0);
    let rows = ((band_mm * px_per_mm).ceil() as u32).max(24);
    let mut canvas = Canvas::new(w + 2 * MARGIN_PX, 2 * rows, [255, 255, 255, 255]);
    let mm_per_px = 1.0 / px_per_mm;
    let reach = 2.0 * mm_per_px;
    let sigma = if seam.same_direction { 1.0 } else { -1.0 };
    // Column x: 2·rows pixels, side a's rows top to bottom (row rows−1−r holds distance r),
    // then side b's.
    let column = |x: u32| -> Vec<[u8; 4]> {
        let s = (x as f64 + 0.5) / w as f64;
        let fa = ca.frame(s);
        let fb = cb.frame(seam.partner_param(s));
        let mut out = vec![[0u8; 4]; 2 * rows as usize];
        for r in 0..rows {
            let d = (r as f64 + 0.5) * mm_per_px;
            // Side a: row rows−1−r (just above the seam line for r = 0), image down = −n_a.
            let colour = loc_a.locate(fa.point + fa.inward * d, reach).map(|l| {
                let dx = l.jacobian.apply(fa.tangent * mm_per_px);
                let dy = l.jacobian.apply(-fa.inward * mm_per_px);
                tile.sample(l.uv, dx, dy)
            });
            out[(rows - 1 - r) as usize] = colour.unwrap_or_else(|| checker(x, r));
            // Side b: row rows + r, image right = σ·t_b, image down = n_b.
            let colour = loc_b.locate(fb.point + fb.inward * d, reach).map(|l| {
                let dx = l.jacobian.apply(fb.tangent * (sigma * mm_per_px));
                let dy = l.jacobian.apply(fb.inward * mm_per_px);
                tile.sample(l.uv, dx, dy)
            });
            out[(rows + r) as usize] = colour.unwrap_or_else(|| checker(x, r));
        }
        out
    };
    let columns: Vec<Vec<[u8; 4]>> = (0..w).into_par_iter().map(column).collect();
    for (x, col) in columns.iter().enumerate() {
        for (y, c) in col.iter().enumerate() {
            canvas.put(x as i64 + MARGIN_PX as i64, y as i64, *c);
        }
    }
    // Ticks in the margins mark the seam line without covering the print.
    let black = [0, 0, 0, 255];
    let y = rows as i64;
    canvas.rect(0, y - 1, MARGIN_PX as i64 - 2, y + 1, black);
    let right = (w + MARGIN_PX) as i64;
    canvas.rect(right + 2, y - 1, right + MARGIN_PX as i64, y + 1, black);
    canvas
}

fn checker(x: u32, r: u32) -> [u8; 4] {
    if ((x / 6) + (r / 6)) % 2 == 0 { [200, 200, 200, 255] } else { [228, 228, 228, 255] }
}
