//! A piece made ready for rasterizing: its triangles in pixel coordinates, each with the affine map
//! pixel → pattern point, binned into row bands; its boundary edges for the seam allowance.
//!
//! Within a triangle, barycentric interpolation of the corner pattern points *is* an affine map
//! u(x) = o + x·∂u/∂x + y·∂u/∂y (an [`Affine`](unseam_geom::Affine), summed in that order); precomputing it once per triangle makes a pixel cost two
//! multiply-adds, and its two columns are exactly the sampler's footprint (pattern step of one
//! pixel to the right and one pixel down).
//!
//! Stages of [`prepare_piece`]: the frame (bounding box + allowance at the DPI), the triangles in
//! pixels with their maps (`raster_triangles`), the boundary edges of the piece's
//! [`Topology`](unseam_param::Topology) for the allowance ([`BoundaryEdges::new`]), and the row
//! bands (`band_bins`).

use crate::allowance::BoundaryEdges;
use crate::error::RenderError;
use crate::uv_map::{RasterTriangle, triangle_map};
use unseam_geom::Point;
use unseam_param::{PieceFrame, PieceParam};

/// Largest piece image side accepted, in pixels (PNG allows 2³¹; beyond this a print is surely a
/// units mistake, and 300 DPI over 4 m is 47 000 px).
pub const MAX_SIDE_PX: u64 = 60_000;

/// Options of the rasterizer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RasterOptions {
    /// Resolution, dots per inch (print services use 150).
    pub dpi: f64,
    /// Seam allowance: distance from the stitch line out to the cut line, mm (default 10).
    pub allowance_mm: f64,
    /// Rows per band: the unit of parallel work and of memory (default 32).
    pub band_rows: u32,
}

impl Default for RasterOptions {
    fn default() -> Self {
        RasterOptions { dpi: 150.0, allowance_mm: 10.0, band_rows: 32 }
    }
}

impl RasterOptions {
    /// Check the ranges: dpi in (0, 2400], allowance in [0, 100] mm, band_rows ≥ 1.
    pub fn check(&self) -> Result<(), RenderError> {
        if !(self.dpi > 0.0 && self.dpi <= 2400.0) {
            return Err(RenderError::BadSetting {
                setting: "dpi",
                value: self.dpi,
                why: "must be in (0, 2400]",
            });
        }
        if !(self.allowance_mm >= 0.0 && self.allowance_mm <= 100.0) {
            return Err(RenderError::BadSetting {
                setting: "allowance_mm",
                value: self.allowance_mm,
                why: "must be in [0, 100] mm",
            });
        }
        if self.band_rows == 0 {
            return Err(RenderError::BadSetting {
                setting: "band_rows",
                value: 0.0,
                why: "must be at least 1",
            });
        }
        Ok(())
    }
}

/// A piece ready to rasterize.
#[derive(Debug, Clone)]
pub struct PreparedPiece {
    /// Piece name.
    pub name: String,
    /// The image's pixel grid.
    pub frame: PieceFrame,
    /// Triangles with positive area in pixels.
    pub triangles: Vec<RasterTriangle>,
    /// Boundary edges (the stitch line as the mesh draws it) with their spatial grid.
    pub boundary: BoundaryEdges,
    /// Seam allowance, pixels.
    pub allowance_px: f64,
    /// Rows per band.
    pub band_rows: u32,
    /// Per band, the triangles whose rows reach into it.
    pub bins: Vec<Vec<u32>>,
}

/// Prepare `piece` for rasterizing. `bbox_mm` is the stitch-line bounding box (the exact curves'
/// box from the garment, so the image size does not depend on the mesh).
pub fn prepare_piece(
    piece: &PieceParam,
    bbox_mm: (Point, Point),
    options: &RasterOptions,
) -> Result<PreparedPiece, RenderError> {
    options.check()?;
    let (mut lo, mut hi) = bbox_mm;
    for v in piece.vertices() {
        lo = Point::new(lo.x.min(v.x), lo.y.min(v.y));
        hi = Point::new(hi.x.max(v.x), hi.y.max(v.y));
    }
    let (frame, w, h) = PieceFrame::around(lo, hi, options.allowance_mm, options.dpi);
    if w > MAX_SIDE_PX || h > MAX_SIDE_PX {
        return Err(RenderError::TooLarge {
            piece: piece.name().to_string(),
            width_px: w,
            height_px: h,
        });
    }
    let px: Vec<Point> = piece.vertices().iter().map(|&v| frame.to_px(v)).collect();
    let (triangles, tri_of_mesh) = raster_triangles(piece, &px);
    let allowance_px = options.allowance_mm * frame.px_per_mm;
    let boundary = BoundaryEdges::new(piece, &px, &tri_of_mesh, &triangles, allowance_px, &frame);
    let bins = band_bins(&triangles, &frame, options.band_rows);
    Ok(PreparedPiece {
        name: piece.name().to_string(),
        frame,
        triangles,
        boundary,
        allowance_px,
        band_rows: options.band_rows,
        bins,
    })
}

/// The piece's triangles in pixel coordinates (vertices `px`) with positive pixel area, corners
/// reordered to (c1 − c0) × (c2 − c0) > 0, each with its map; and per mesh triangle its index
/// among them (`u32::MAX` for one too thin to have a map).
fn raster_triangles(piece: &PieceParam, px: &[Point]) -> (Vec<RasterTriangle>, Vec<u32>) {
    let mut triangles = Vec::with_capacity(piece.triangles().len());
    let mut tri_of_mesh = vec![u32::MAX; piece.triangles().len()];
    for (t, tri) in piece.triangles().iter().enumerate() {
        let mut c = tri.map(|i| px[i as usize]);
        let mut uv = piece.uv()[t];
        let cross = (c[1] - c[0]).cross(c[2] - c[0]);
        if cross < 0.0 {
            c.swap(1, 2);
            uv.swap(1, 2);
        }
        if let Some(map) = triangle_map(c, uv) {
            tri_of_mesh[t] = triangles.len() as u32;
            triangles.push(RasterTriangle { corners: c, map });
        }
    }
    (triangles, tri_of_mesh)
}

/// Per band of `band_rows` rows, the triangles whose rows reach into it.
fn band_bins(triangles: &[RasterTriangle], frame: &PieceFrame, band_rows: u32) -> Vec<Vec<u32>> {
    let n_bands = frame.height_px.div_ceil(band_rows) as usize;
    let mut bins = vec![Vec::new(); n_bands];
    for (t, tri) in triangles.iter().enumerate() {
        let (y_lo, y_hi) = tri
            .corners
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| (a.min(c.y), b.max(c.y)));
        // Rows whose centre j + ½ lies in [y_lo, y_hi].
        let j0 = (y_lo - 0.5).ceil().max(0.0);
        let j1 = (y_hi - 0.5).floor().min(frame.height_px as f64 - 1.0);
        if j1 < j0 {
            continue;
        }
        for b in (j0 as u32 / band_rows)..=(j1 as u32 / band_rows) {
            bins[b as usize].push(t as u32);
        }
    }
    bins
}
