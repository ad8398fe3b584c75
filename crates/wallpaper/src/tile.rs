//! Tile images and the sampler. (Skeleton: the issue-3 work replaces this file.)

use kurbo::{Point, Vec2};

/// One rectangular repeat cell as an sRGB image, origin at the lower-left corner.
#[derive(Debug, Clone)]
pub struct Tile {
    /// Pixels, row-major from the top row, RGBA8 sRGB.
    pub rgba: Vec<[u8; 4]>,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Size of the repeat rectangle in pattern units (1 × 1 square, 1 × √3 hexagonal).
    pub repeat: Vec2,
}

impl Tile {
    /// Colour at pattern point `p`; `dp_dx`, `dp_dy` are the pattern-space steps of one output
    /// pixel (the footprint).
    pub fn sample(&self, p: Point, _dp_dx: Vec2, _dp_dy: Vec2) -> [u8; 4] {
        let u = (p.x / self.repeat.x).rem_euclid(1.0);
        let v = (p.y / self.repeat.y).rem_euclid(1.0);
        let x = ((u * self.width as f64) as u32).min(self.width - 1);
        let y = (((1.0 - v) * self.height as f64) as u32).min(self.height - 1);
        self.rgba[(y * self.width + x) as usize]
    }
}
