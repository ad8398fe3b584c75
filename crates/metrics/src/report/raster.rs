//! A plain RGBA pixel buffer for the report pictures: triangle fill, rectangles, a 3×5 digit
//! font for legend labels, PNG encoding.
//!
//! Hand-written because the pictures need exact, non-antialiased triangle coverage (adjacent
//! triangles of a heat map must not leave hairline gaps) and a handful of digits; pulling in a
//! font file and a text shaper for "1.25" would be more code than this.

use image::ImageEncoder;

/// An RGBA8 image, row-major from the top row.
#[derive(Debug, Clone)]
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Pixels.
    pub rgba: Vec<[u8; 4]>,
}

/// Glyphs of the 3×5 font: rows top to bottom, bit 2 = left column.
fn glyph(c: char) -> Option<[u8; 5]> {
    Some(match c {
        '0' => [7, 5, 5, 5, 7],
        '1' => [2, 6, 2, 2, 7],
        '2' => [7, 1, 7, 4, 7],
        '3' => [7, 1, 7, 1, 7],
        '4' => [5, 5, 7, 1, 1],
        '5' => [7, 4, 7, 1, 7],
        '6' => [7, 4, 7, 5, 7],
        '7' => [7, 1, 1, 1, 1],
        '8' => [7, 5, 7, 5, 7],
        '9' => [7, 5, 7, 1, 7],
        '.' => [0, 0, 0, 0, 2],
        '+' => [0, 2, 7, 2, 0],
        '-' => [0, 0, 7, 0, 0],
        ' ' => [0, 0, 0, 0, 0],
        _ => return None,
    })
}

impl Canvas {
    /// A canvas filled with one colour.
    pub fn new(width: u32, height: u32, fill: [u8; 4]) -> Canvas {
        Canvas { width, height, rgba: vec![fill; width as usize * height as usize] }
    }

    /// Set one pixel (ignored outside the canvas).
    pub fn put(&mut self, x: i64, y: i64, c: [u8; 4]) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            self.rgba[y as usize * self.width as usize + x as usize] = c;
        }
    }

    /// Fill the rectangle [x0, x1) × [y0, y1).
    pub fn rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: [u8; 4]) {
        for y in y0..y1 {
            for x in x0..x1 {
                self.put(x, y, c);
            }
        }
    }

    /// Fill a triangle given in pixel coordinates: every pixel whose centre lies inside, with
    /// the top-left rule on shared edges so adjacent triangles tile without gaps or overlap.
    pub fn triangle(&mut self, p: [(f64, f64); 3], c: [u8; 4]) {
        let [a, b, d] = p;
        let area = (b.0 - a.0) * (d.1 - a.1) - (b.1 - a.1) * (d.0 - a.0);
        if area == 0.0 || !area.is_finite() {
            return;
        }
        // Orient counter-clockwise in pixel space so all edge functions are ≥ 0 inside.
        let (b, d) = if area < 0.0 { (d, b) } else { (b, d) };
        let xs = [a.0, b.0, d.0];
        let ys = [a.1, b.1, d.1];
        let x0 = xs.iter().copied().fold(f64::INFINITY, f64::min).floor().max(0.0) as i64;
        let x1 = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max).ceil().min(self.width as f64)
            as i64;
        let y0 = ys.iter().copied().fold(f64::INFINITY, f64::min).floor().max(0.0) as i64;
        let y1 = ys.iter().copied().fold(f64::NEG_INFINITY, f64::max).ceil().min(self.height as f64)
            as i64;
        let edge = |p: (f64, f64), q: (f64, f64), x: f64, y: f64| {
            let e = (q.0 - p.0) * (y - p.1) - (q.1 - p.1) * (x - p.0);
            // Top-left rule: a pixel centre exactly on an edge belongs to one side only.
            let top_left = (q.1 - p.1) < 0.0 || ((q.1 - p.1) == 0.0 && (q.0 - p.0) > 0.0);
            e > 0.0 || (e == 0.0 && top_left)
        };
        for y in y0..y1 {
            for x in x0..x1 {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                if edge(a, b, px, py) && edge(b, d, px, py) && edge(d, a, px, py) {
                    self.put(x, y, c);
                }
            }
        }
    }

    /// Draw text in the 3×5 font at `scale` pixels per font pixel; unknown characters are
    /// skipped. Returns the width drawn.
    pub fn text(&mut self, x: i64, y: i64, s: &str, scale: i64, c: [u8; 4]) -> i64 {
        let mut cx = x;
        for ch in s.chars() {
            if let Some(g) = glyph(ch) {
                for (row, bits) in g.iter().enumerate() {
                    for col in 0..3 {
                        if bits & (4 >> col) != 0 {
                            let (px, py) = (cx + col * scale, y + row as i64 * scale);
                            self.rect(px, py, px + scale, py + scale, c);
                        }
                    }
                }
                cx += 4 * scale;
            }
        }
        cx - x
    }

    /// Encode as PNG, with the fast settings (these are previews, not print files): fdeflate's
    /// fast compression and adaptive row filters.
    pub fn png(&self) -> Vec<u8> {
        use image::codecs::png::{CompressionType, FilterType, PngEncoder};
        let mut out = Vec::new();
        let bytes: Vec<u8> = self.rgba.iter().flatten().copied().collect();
        let enc =
            PngEncoder::new_with_quality(&mut out, CompressionType::Fast, FilterType::Adaptive);
        // Encoding an in-memory buffer of the right size into a Vec cannot fail.
        match enc.write_image(&bytes, self.width, self.height, image::ExtendedColorType::Rgba8) {
            Ok(()) => out,
            Err(_) => Vec::new(),
        }
    }
}

/// Viridis-like colour for t ∈ [0, 1] (dark purple → yellow), perceptually ordered.
pub fn colormap(t: f64) -> [u8; 4] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 1.0 } * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let c = |k: usize| (STOPS[i][k] + (STOPS[i + 1][k] - STOPS[i][k]) * f).round() as u8;
    [c(0), c(1), c(2), 255]
}
