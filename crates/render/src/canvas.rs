//! An opaque RGBA8 canvas for the small overview images (`layout.png`, `preview.png`): pieces
//! composited over white, labels drawn with the built-in font. Kept opaque, so its bytes are both
//! straight and premultiplied and tiny-skia can draw on them directly.

use crate::font;
use tiny_skia::{FillRule, Paint, PathBuilder, PixmapMut, Rect, Transform};

/// An opaque image.
#[derive(Debug, Clone)]
pub struct Canvas {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// RGBA8 rows from the top.
    pub rgba: Vec<u8>,
}

impl Canvas {
    /// A white canvas.
    pub fn white(width: u32, height: u32) -> Canvas {
        Canvas { width, height, rgba: vec![255; width as usize * height as usize * 4] }
    }

    /// Composite a straight-alpha RGBA8 image with its top-left at (x, y).
    pub fn blit_over(&mut self, src: &[u8], sw: u32, sh: u32, x: i64, y: i64) {
        for r in 0..sh as i64 {
            let ty = y + r;
            if ty < 0 || ty >= self.height as i64 {
                continue;
            }
            for c in 0..sw as i64 {
                let tx = x + c;
                if tx < 0 || tx >= self.width as i64 {
                    continue;
                }
                let s = ((r * sw as i64 + c) * 4) as usize;
                let d = ((ty * self.width as i64 + tx) * 4) as usize;
                let a = src[s + 3] as u32;
                if a == 0 {
                    continue;
                }
                for k in 0..3 {
                    let v = (src[s + k] as u32 * a + self.rgba[d + k] as u32 * (255 - a)) / 255;
                    self.rgba[d + k] = v as u8;
                }
            }
        }
    }

    /// Draw `text` with its top-left at (x, y), `dot` px per font dot, on a white card.
    pub fn label(&mut self, text: &str, x: f32, y: f32, dot: f32, colour: [u8; 3]) {
        let (w, h) = (self.width, self.height);
        let Some(mut pm) = PixmapMut::from_bytes(&mut self.rgba, w, h) else {
            return;
        };
        let tw = font::text_width_dots(text) as f32 * dot;
        let th = font::GLYPH_H as f32 * dot;
        let mut paint = Paint::default();
        paint.set_color_rgba8(255, 255, 255, 230);
        if let Some(r) = Rect::from_xywh(x - dot, y - dot, tw + 2.0 * dot, th + 2.0 * dot) {
            pm.fill_path(
                &PathBuilder::from_rect(r),
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
        paint.set_color_rgba8(colour[0], colour[1], colour[2], 255);
        paint.anti_alias = false;
        if let Some(p) = font::text_path(text, x, y, dot) {
            pm.fill_path(&p, &paint, FillRule::Winding, Transform::identity(), None);
        }
    }

    /// Draw a rectangle outline (1 px) in `colour`.
    pub fn outline(&mut self, x: f32, y: f32, w: f32, h: f32, colour: [u8; 3]) {
        let (cw, ch) = (self.width, self.height);
        let Some(mut pm) = PixmapMut::from_bytes(&mut self.rgba, cw, ch) else {
            return;
        };
        let mut paint = Paint::default();
        paint.set_color_rgba8(colour[0], colour[1], colour[2], 255);
        if let Some(r) = Rect::from_xywh(x, y, w, h) {
            let stroke = tiny_skia::Stroke { width: 1.0, ..Default::default() };
            pm.stroke_path(
                &PathBuilder::from_rect(r),
                &paint,
                &stroke,
                Transform::identity(),
                None,
            );
        }
    }
}
