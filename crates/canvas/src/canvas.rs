//! The RGBA8 canvas: straight-alpha pixels, row-major from the top row, with the handful of
//! drawing operations the pictures need.
//!
//! - exact, integer operations: [`Canvas::put`], [`Canvas::rect`], [`Canvas::blend`],
//!   [`Canvas::triangle`] (every pixel whose centre is inside, top-left rule on shared edges, so
//!   the triangles of a heat map tile without hairline gaps or overlap), [`Canvas::text`]
//!   (bitmap glyphs at an integer scale), [`Canvas::blit_over`] (alpha compositing of an image);
//! - anti-aliased ones through tiny-skia: [`Canvas::label`] (a name tag on a white card) and
//!   [`Canvas::outline`]. tiny-skia reads and writes premultiplied pixels; on an opaque canvas
//!   straight and premultiplied bytes coincide, which is what these two are for (the canvases of
//!   `layout.png` and `preview.png` are white).

use crate::font::{BitmapFont, FONT_5X7};
use tiny_skia::{FillRule, Paint, PathBuilder, PixmapMut, Rect, Stroke, Transform};

/// An RGBA8 image.
#[derive(Debug, Clone, PartialEq)]
pub struct Canvas {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Pixels, row-major from the top row, `width · height` of them.
    pub rgba: Vec<[u8; 4]>,
}

impl Canvas {
    /// A canvas filled with one colour.
    pub fn new(width: u32, height: u32, fill: [u8; 4]) -> Canvas {
        Canvas { width, height, rgba: vec![fill; width as usize * height as usize] }
    }

    /// An opaque white canvas.
    pub fn white(width: u32, height: u32) -> Canvas {
        Canvas::new(width, height, [255; 4])
    }

    /// Index of pixel (x, y) in `rgba`, or None outside the canvas.
    fn index(&self, x: i64, y: i64) -> Option<usize> {
        let inside = x >= 0 && y >= 0 && x < self.width as i64 && y < self.height as i64;
        inside.then(|| y as usize * self.width as usize + x as usize)
    }

    /// The pixel at (x, y), or None outside the canvas.
    pub fn pixel(&self, x: i64, y: i64) -> Option<[u8; 4]> {
        self.index(x, y).map(|i| self.rgba[i])
    }

    /// The pixels as bytes (RGBA8 rows from the top), as image encoders take them.
    pub fn bytes(&self) -> &[u8] {
        self.rgba.as_flattened()
    }

    /// Set one pixel (ignored outside the canvas).
    pub fn put(&mut self, x: i64, y: i64, c: [u8; 4]) {
        if let Some(i) = self.index(x, y) {
            self.rgba[i] = c;
        }
    }

    /// Move pixel (x, y)'s colour a fraction `a` (clamped to at most 1; nothing for a ≤ 0) of the
    /// way to `c`, rounding to the nearest level; alpha is kept. Ignored outside the canvas.
    pub fn blend(&mut self, x: i64, y: i64, c: [u8; 3], a: f64) {
        let Some(i) = self.index(x, y) else { return };
        if a > 0.0 {
            let p = &mut self.rgba[i];
            for k in 0..3 {
                p[k] = (p[k] as f64 + (c[k] as f64 - p[k] as f64) * a.min(1.0)).round() as u8;
            }
        }
    }

    /// Fill the rectangle [x0, x1) × [y0, y1) (clipped).
    pub fn rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: [u8; 4]) {
        for y in y0..y1 {
            for x in x0..x1 {
                self.put(x, y, c);
            }
        }
    }

    /// Fill a triangle given in pixel coordinates: every pixel whose centre lies inside, with
    /// the top-left rule on shared edges so adjacent triangles tile without gaps or overlap.
    /// Degenerate or non-finite triangles draw nothing.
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

    /// Draw `text` in `font` with its top-left at (x, y), `scale` pixels per dot, in colour `c`
    /// (set, not blended). Returns the width drawn, px.
    pub fn text(
        &mut self,
        x: i64,
        y: i64,
        text: &str,
        font: &BitmapFont,
        scale: i64,
        c: [u8; 4],
    ) -> i64 {
        for (col, row) in font.dots(text) {
            let (px, py) = (x + col as i64 * scale, y + row as i64 * scale);
            self.rect(px, py, px + scale, py + scale, c);
        }
        font.text_width(text) as i64 * scale
    }

    /// Composite a straight-alpha RGBA8 image (`sw × sh`) with its top-left at (x, y): colour
    /// channels `(s·a + d·(255 − a)) / 255`, truncated; alpha of the canvas kept. Pixels of
    /// `src` beyond its `4·sw·sh` bytes are not read.
    pub fn blit_over(&mut self, src: &[u8], sw: u32, sh: u32, x: i64, y: i64) {
        for r in 0..sh as i64 {
            for c in 0..sw as i64 {
                let s = ((r * sw as i64 + c) * 4) as usize;
                let (Some(d), Some(px)) = (self.index(x + c, y + r), src.get(s..s + 4)) else {
                    continue;
                };
                let a = px[3] as u32;
                if a == 0 {
                    continue;
                }
                let dst = &mut self.rgba[d];
                for k in 0..3 {
                    dst[k] = ((px[k] as u32 * a + dst[k] as u32 * (255 - a)) / 255) as u8;
                }
            }
        }
    }

    /// Draw `text` in capitals of [`FONT_5X7`] with its top-left at (x, y), `dot` px per font
    /// dot, on a white card (one dot of margin, alpha 230, anti-aliased); the dots are not
    /// anti-aliased. For opaque canvases (see the module doc).
    pub fn label(&mut self, text: &str, x: f32, y: f32, dot: f32, colour: [u8; 3]) {
        let text = text.to_ascii_uppercase();
        let font = &FONT_5X7;
        let tw = font.text_width(&text) as f32 * dot;
        let th = font.glyph_h as f32 * dot;
        let Some(mut pm) = self.pixmap() else { return };
        let mut paint = Paint::default();
        paint.set_color_rgba8(255, 255, 255, 230);
        if let Some(r) = Rect::from_xywh(x - dot, y - dot, tw + 2.0 * dot, th + 2.0 * dot) {
            let card = PathBuilder::from_rect(r);
            pm.fill_path(&card, &paint, FillRule::Winding, Transform::identity(), None);
        }
        paint.set_color_rgba8(colour[0], colour[1], colour[2], 255);
        paint.anti_alias = false;
        if let Some(p) = font.path(&text, x, y, dot) {
            pm.fill_path(&p, &paint, FillRule::Winding, Transform::identity(), None);
        }
    }

    /// Draw a rectangle outline (1 px, anti-aliased) in `colour`. For opaque canvases.
    pub fn outline(&mut self, x: f32, y: f32, w: f32, h: f32, colour: [u8; 3]) {
        let Some(mut pm) = self.pixmap() else { return };
        let mut paint = Paint::default();
        paint.set_color_rgba8(colour[0], colour[1], colour[2], 255);
        if let Some(r) = Rect::from_xywh(x, y, w, h) {
            let stroke = Stroke { width: 1.0, ..Default::default() };
            let path = PathBuilder::from_rect(r);
            pm.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }

    /// The canvas as a tiny-skia pixmap (None when it is empty).
    fn pixmap(&mut self) -> Option<PixmapMut<'_>> {
        PixmapMut::from_bytes(self.rgba.as_flattened_mut(), self.width, self.height)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::font::DIGITS_3X5;

    #[test]
    fn two_triangles_of_a_square_cover_it_once() {
        let mut c = Canvas::white(10, 10);
        let (p, q, r, s) = ((1.0, 1.0), (9.0, 1.0), (9.0, 9.0), (1.0, 9.0));
        c.triangle([p, q, r], [255, 0, 0, 255]);
        c.triangle([p, r, s], [0, 0, 255, 255]);
        let inside = |x: i64, y: i64| (1..9).contains(&x) && (1..9).contains(&y);
        for y in 0..10 {
            for x in 0..10 {
                let px = c.pixel(x, y).expect("inside the canvas");
                assert_eq!(px == [255; 4], !inside(x, y), "pixel ({x}, {y}) = {px:?}");
            }
        }
        // The diagonal's centres (x = y) go to exactly one of the two triangles.
        assert!((1..9).all(|k| c.pixel(k, k) != Some([255; 4])));
    }

    #[test]
    fn text_sets_the_dots_of_its_glyphs() {
        let mut c = Canvas::new(20, 12, [255, 255, 255, 255]);
        let w = c.text(1, 1, "1-", &DIGITS_3X5, 2, [0, 0, 0, 255]);
        assert_eq!(w, 14);
        let black = c.rgba.iter().filter(|p| p[0] == 0).count();
        // '1' has 8 dots and '-' 3, each 2 × 2 px.
        assert_eq!(black, 4 * 11);
        assert_eq!(c.pixel(3, 1), Some([0, 0, 0, 255]), "top dot of '1'");
    }

    #[test]
    fn blending_compositing_and_clipping() {
        let mut c = Canvas::white(4, 4);
        c.blend(0, 0, [0, 0, 0], 0.5);
        assert_eq!(c.pixel(0, 0), Some([128, 128, 128, 255]));
        c.blend(1, 0, [10, 20, 30], 3.0);
        assert_eq!(c.pixel(1, 0), Some([10, 20, 30, 255]));
        let src = [[0, 0, 0, 255], [0, 0, 0, 0], [255, 0, 0, 51], [0, 0, 0, 255]].concat();
        c.blit_over(&src, 2, 2, 2, 2);
        assert_eq!(c.pixel(2, 2), Some([0, 0, 0, 255]));
        assert_eq!(c.pixel(3, 2), Some([255; 4]));
        assert_eq!(c.pixel(2, 3), Some([255, 204, 204, 255]));
        // Outside: ignored, never a panic.
        c.put(-1, 0, [0; 4]);
        c.rect(-5, -5, 100, 0, [0; 4]);
        c.blit_over(&src, 2, 2, 3, 3);
        c.triangle([(-10.0, -10.0), (100.0, -10.0), (-10.0, f64::NAN)], [0; 4]);
        assert_eq!(c.pixel(4, 0), None);
        assert_eq!(c.pixel(3, 3), Some([0, 0, 0, 255]));
    }

    #[test]
    fn a_label_is_drawn_in_capitals() {
        let mut lower = Canvas::white(40, 12);
        lower.label("ab", 2.0, 2.0, 1.0, [0, 0, 0]);
        let mut upper = Canvas::white(40, 12);
        upper.label("AB", 2.0, 2.0, 1.0, [0, 0, 0]);
        assert_eq!(lower, upper);
        let black = upper.rgba.iter().filter(|p| p[..3] == [0, 0, 0]).count();
        // 'A' has 18 dots, 'B' 20.
        assert_eq!(black, 38);
        let mut empty = Canvas::white(0, 0);
        empty.label("AB", 2.0, 2.0, 1.0, [255, 0, 0]);
        empty.outline(1.0, 1.0, 10.0, 5.0, [255, 0, 0]);
        assert!(empty.rgba.is_empty());
    }
}
