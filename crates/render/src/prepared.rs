//! A piece made ready for rasterizing: its triangles in pixel coordinates, each with the affine map
//! pixel → pattern point, binned into row bands; its boundary edges for the seam allowance.
//!
//! Within a triangle, barycentric interpolation of the corner pattern points *is* an affine map
//! u(x) = o + x·∂u/∂x + y·∂u/∂y (an [`Affine`], summed in that order); precomputing it once per
//! triangle makes a pixel cost two multiply-adds, and its two columns are exactly the sampler's
//! footprint (pattern step of one pixel to the right and one pixel down).

use crate::allowance::BoundaryEdges;
use crate::error::RenderError;
use crate::frame::PieceFrame;
use kurbo::Point;
use unseam_geom::{Affine, AffineColumns};
use unseam_param::PieceParam;

/// Largest piece image side accepted, in pixels (PNG allows 2³¹; beyond this a print is surely a
/// units mistake, and 300 DPI over 4 m is 47 000 px).
pub const MAX_SIDE_PX: u64 = 60_000;

/// The pixel → pattern map interpolating pattern points `uv` at pixel corners `c` (columns: the
/// pattern step of one pixel to the right and one pixel down; translation: the pattern point of
/// pixel coordinate (0, 0)), or None when the triangle has no area in pixels.
pub fn triangle_map(c: [Point; 3], uv: [Point; 3]) -> Option<Affine> {
    // Solve L·(c1 − c0) = uv1 − uv0, L·(c2 − c0) = uv2 − uv0 for the 2×2 map L = U·M⁻¹,
    // M = [c1 − c0 | c2 − c0]; then origin = uv0 − L·c0.
    let (e1, e2) = (c[1] - c[0], c[2] - c[0]);
    let det = e1.x * e2.y - e2.x * e1.y;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let (f1, f2) = (uv[1] - uv[0], uv[2] - uv[0]);
    // M⁻¹ = [[e2.y, −e2.x], [−e1.y, e1.x]] / det; L's columns are L·(1,0) and L·(0,1).
    let dx = (f1 * e2.y - f2 * e1.y) / det;
    let dy = (f2 * e1.x - f1 * e2.x) / det;
    let origin = uv[0] - dx * c[0].x - dy * c[0].y;
    Some(Affine::from_columns(dx, dy, origin.to_vec2()))
}

/// One triangle in pixel coordinates, corners ordered so that (c1 − c0) × (c2 − c0) > 0.
#[derive(Debug, Clone, Copy)]
pub struct RasterTriangle {
    /// Corners, pixels.
    pub corners: [Point; 3],
    /// Pixel → pattern map ([`triangle_map`]; evaluated as
    /// [`AffineColumns::apply_translation_first`]).
    pub map: Affine,
}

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
    for v in &piece.vertices {
        lo = Point::new(lo.x.min(v.x), lo.y.min(v.y));
        hi = Point::new(hi.x.max(v.x), hi.y.max(v.y));
    }
    let (frame, w, h) = PieceFrame::around(lo, hi, options.allowance_mm, options.dpi);
    if w > MAX_SIDE_PX || h > MAX_SIDE_PX {
        return Err(RenderError::TooLarge { piece: piece.name.clone(), width_px: w, height_px: h });
    }
    let px: Vec<Point> = piece.vertices.iter().map(|&v| frame.to_px(v)).collect();
    let mut triangles = Vec::with_capacity(piece.triangles.len());
    let mut tri_of_mesh = vec![u32::MAX; piece.triangles.len()];
    for (t, tri) in piece.triangles.iter().enumerate() {
        let mut c = tri.map(|i| px[i as usize]);
        let mut uv = piece.uv[t];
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
    let allowance_px = options.allowance_mm * frame.px_per_mm;
    let boundary = BoundaryEdges::new(piece, &px, &tri_of_mesh, &triangles, allowance_px, &frame);
    let band_rows = options.band_rows;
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
    Ok(PreparedPiece {
        name: piece.name.clone(),
        frame,
        triangles,
        boundary,
        allowance_px,
        band_rows,
        bins,
    })
}
