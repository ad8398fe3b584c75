//! The pixel grid of one piece image: where its top-left corner sits in millimetres, how many
//! pixels it has, and the mm ↔ pixel maps.
//!
//! The image covers the piece's bounding box grown by the seam allowance on every side; its size
//! is that box times the DPI, rounded up to whole pixels (so the physical size is exact to one
//! pixel). Pixel (i, j) is the square [i, i+1) × [j, j+1) with j counted down from the top; its
//! centre is (i + ½, j + ½). Millimetres have y up, pixels y down.
//!
//! The frame is part of a run folder's layout: the renderer writes each piece image on it, and
//! the drape (which reads the images back as textures) recomputes it from the garment and the
//! run's settings, so it lives with the parameterization that both of them consume.

use unseam_geom::Point;

/// Millimetres per inch.
pub const MM_PER_INCH: f64 = 25.4;

/// Pixel grid of one piece image.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PieceFrame {
    /// x of the image's left edge, mm.
    pub left_mm: f64,
    /// y of the image's top edge, mm (y up).
    pub top_mm: f64,
    /// Pixels per millimetre (dpi / 25.4).
    pub px_per_mm: f64,
    /// Width, pixels.
    pub width_px: u32,
    /// Height, pixels.
    pub height_px: u32,
}

impl PieceFrame {
    /// The frame of the box `min..max` (mm) grown by `margin_mm`, at `dpi`. Returns the pixel size
    /// as u64 so a caller can refuse absurd sizes before allocating.
    pub fn around(min: Point, max: Point, margin_mm: f64, dpi: f64) -> (PieceFrame, u64, u64) {
        let k = dpi / MM_PER_INCH;
        let w = ((max.x - min.x + 2.0 * margin_mm) * k).ceil().max(1.0);
        let h = ((max.y - min.y + 2.0 * margin_mm) * k).ceil().max(1.0);
        let frame = PieceFrame {
            left_mm: min.x - margin_mm,
            top_mm: max.y + margin_mm,
            px_per_mm: k,
            width_px: w.min(u32::MAX as f64) as u32,
            height_px: h.min(u32::MAX as f64) as u32,
        };
        (frame, w as u64, h as u64)
    }

    /// A millimetre point in pixel coordinates (continuous; y down).
    pub fn to_px(&self, p: Point) -> Point {
        Point::new((p.x - self.left_mm) * self.px_per_mm, (self.top_mm - p.y) * self.px_per_mm)
    }

    /// A pixel-coordinate point in millimetres.
    pub fn to_mm(&self, p: Point) -> Point {
        Point::new(self.left_mm + p.x / self.px_per_mm, self.top_mm - p.y / self.px_per_mm)
    }

    /// Physical width of the image, mm.
    pub fn width_mm(&self) -> f64 {
        self.width_px as f64 / self.px_per_mm
    }

    /// Physical height of the image, mm.
    pub fn height_mm(&self) -> f64 {
        self.height_px as f64 / self.px_per_mm
    }

    /// Dots per inch.
    pub fn dpi(&self) -> f64 {
        self.px_per_mm * MM_PER_INCH
    }

    /// Texture coordinate (0..1, v down from the top as in OBJ/glTF images flipped by the caller)
    /// of a millimetre point: (u, v) with u to the right and v up from the image's bottom edge.
    pub fn texcoord(&self, p: Point) -> [f64; 2] {
        let q = self.to_px(p);
        [q.x / self.width_px as f64, 1.0 - q.y / self.height_px as f64]
    }
}
