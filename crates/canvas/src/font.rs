//! The bitmap font: glyphs as rows of dots, drawn as filled squares (tiny-skia draws no text, and
//! a label needs only letters, digits and a few signs — a font file and a shaper would be more
//! code than this).
//!
//! One type, two faces of the same design: [`FONT_5X7`] (letters, digits, `- _ . : + ?`; piece
//! names, seam labels, the scale bar, group names) and [`DIGITS_3X5`] (digits and `. + -`, for
//! the numbers under the legend bar of a report heat map, where a 5 × 7 glyph at the same
//! advance would be taller than the space under the ticks is laid out for). A glyph is `glyph_h`
//! rows of `glyph_w` bits, the most significant of the `glyph_w` bits leftmost; the horizontal
//! advance is `advance` dots (one dot of spacing); a character the face lacks is drawn as the
//! face's replacement glyph ('?'), never skipped, so a text's width is a function of its length
//! only.

use tiny_skia::{Path, PathBuilder, Rect};

/// A bitmap font face.
#[derive(Debug, Clone, Copy)]
pub struct BitmapFont {
    /// Dots per glyph row.
    pub glyph_w: u32,
    /// Rows per glyph.
    pub glyph_h: u32,
    /// Horizontal advance per character, dots.
    pub advance: u32,
    lookup: fn(char) -> Option<&'static [u8]>,
    replacement: &'static [u8],
}

/// The 5 × 7 face: upper and lower case letters, digits and `- _ . : + ?`, advance 6.
pub const FONT_5X7: BitmapFont = BitmapFont {
    glyph_w: 5,
    glyph_h: 7,
    advance: 6,
    lookup: glyph_5x7,
    replacement: &[14, 17, 1, 2, 4, 0, 4],
};

/// The 3 × 5 face: digits and `. + -` (and space), advance 4.
pub const DIGITS_3X5: BitmapFont = BitmapFont {
    glyph_w: 3,
    glyph_h: 5,
    advance: 4,
    lookup: glyph_3x5,
    replacement: &[7, 1, 2, 0, 2],
};

impl BitmapFont {
    /// The rows of `c`'s glyph (the replacement glyph for a character the face lacks).
    pub fn glyph(&self, c: char) -> &'static [u8] {
        (self.lookup)(c).unwrap_or(self.replacement)
    }

    /// Width of `text` in dots (no trailing gap).
    pub fn text_width(&self, text: &str) -> u32 {
        (text.chars().count() as u32 * self.advance).saturating_sub(self.advance - self.glyph_w)
    }

    /// Every dot of `text` as (column, row) in dots from the text's top-left corner, character by
    /// character, row by row, left to right.
    pub fn dots<'a>(&self, text: &'a str) -> impl Iterator<Item = (u32, u32)> + 'a {
        let face = *self;
        text.chars().enumerate().flat_map(move |(k, c)| {
            let x0 = k as u32 * face.advance;
            let w = face.glyph_w;
            face.glyph(c).iter().enumerate().flat_map(move |(r, &bits)| {
                (0..w)
                    .filter(move |col| bits & (1 << (w - 1 - col)) != 0)
                    .map(move |col| (x0 + col, r as u32))
            })
        })
    }

    /// The dots of `text` as filled squares, top-left corner at (x, y), `dot` units per dot
    /// (whatever units the caller's transform uses). None for text without a dot.
    pub fn path(&self, text: &str, x: f32, y: f32, dot: f32) -> Option<Path> {
        let mut pb = PathBuilder::new();
        for (col, row) in self.dots(text) {
            if let Some(r) = Rect::from_xywh(x + col as f32 * dot, y + row as f32 * dot, dot, dot) {
                pb.push_rect(r);
            }
        }
        pb.finish()
    }
}

fn glyph_5x7(c: char) -> Option<&'static [u8]> {
    Some(match c {
        'A' => &[14, 17, 17, 31, 17, 17, 17],
        'B' => &[30, 17, 17, 30, 17, 17, 30],
        'C' => &[14, 17, 16, 16, 16, 17, 14],
        'D' => &[30, 17, 17, 17, 17, 17, 30],
        'E' => &[31, 16, 16, 30, 16, 16, 31],
        'F' => &[31, 16, 16, 30, 16, 16, 16],
        'G' => &[14, 17, 16, 23, 17, 17, 15],
        'H' => &[17, 17, 17, 31, 17, 17, 17],
        'I' => &[14, 4, 4, 4, 4, 4, 14],
        'J' => &[7, 2, 2, 2, 2, 18, 12],
        'K' => &[17, 18, 20, 24, 20, 18, 17],
        'L' => &[16, 16, 16, 16, 16, 16, 31],
        'M' => &[17, 27, 21, 21, 17, 17, 17],
        'N' => &[17, 17, 25, 21, 19, 17, 17],
        'O' => &[14, 17, 17, 17, 17, 17, 14],
        'P' => &[30, 17, 17, 30, 16, 16, 16],
        'Q' => &[14, 17, 17, 17, 21, 18, 13],
        'R' => &[30, 17, 17, 30, 20, 18, 17],
        'S' => &[15, 16, 16, 14, 1, 1, 30],
        'T' => &[31, 4, 4, 4, 4, 4, 4],
        'U' => &[17, 17, 17, 17, 17, 17, 14],
        'V' => &[17, 17, 17, 17, 17, 10, 4],
        'W' => &[17, 17, 17, 21, 21, 21, 10],
        'X' => &[17, 17, 10, 4, 10, 17, 17],
        'Y' => &[17, 17, 10, 4, 4, 4, 4],
        'Z' => &[31, 1, 2, 4, 8, 16, 31],
        'a' => &[0, 0, 14, 1, 15, 17, 15],
        'b' => &[16, 16, 22, 25, 17, 17, 30],
        'c' => &[0, 0, 14, 16, 16, 16, 14],
        'd' => &[1, 1, 13, 19, 17, 17, 15],
        'e' => &[0, 0, 14, 17, 31, 16, 14],
        'f' => &[6, 9, 8, 28, 8, 8, 8],
        'g' => &[0, 15, 17, 17, 15, 1, 30],
        'h' => &[16, 16, 22, 25, 17, 17, 17],
        'i' => &[4, 0, 12, 4, 4, 4, 14],
        'j' => &[2, 0, 6, 2, 2, 18, 12],
        'k' => &[16, 16, 18, 20, 24, 20, 18],
        'l' => &[12, 4, 4, 4, 4, 4, 14],
        'm' => &[0, 0, 26, 21, 21, 21, 21],
        'n' => &[0, 0, 22, 25, 17, 17, 17],
        'o' => &[0, 0, 14, 17, 17, 17, 14],
        'p' => &[0, 30, 17, 17, 30, 16, 16],
        'q' => &[0, 15, 17, 17, 15, 1, 1],
        'r' => &[0, 0, 22, 25, 16, 16, 16],
        's' => &[0, 0, 15, 16, 14, 1, 30],
        't' => &[8, 8, 28, 8, 8, 9, 6],
        'u' => &[0, 0, 17, 17, 17, 19, 13],
        'v' => &[0, 0, 17, 17, 17, 10, 4],
        'w' => &[0, 0, 17, 17, 21, 21, 10],
        'x' => &[0, 0, 17, 10, 4, 10, 17],
        'y' => &[0, 17, 17, 17, 15, 1, 14],
        'z' => &[0, 0, 31, 2, 4, 8, 31],
        '0' => &[14, 17, 19, 21, 25, 17, 14],
        '1' => &[4, 12, 4, 4, 4, 4, 14],
        '2' => &[14, 17, 1, 2, 4, 8, 31],
        '3' => &[31, 2, 4, 2, 1, 17, 14],
        '4' => &[2, 6, 10, 18, 31, 2, 2],
        '5' => &[31, 16, 30, 1, 1, 17, 14],
        '6' => &[6, 8, 16, 30, 17, 17, 14],
        '7' => &[31, 1, 2, 4, 8, 8, 8],
        '8' => &[14, 17, 17, 14, 17, 17, 14],
        '9' => &[14, 17, 17, 15, 1, 2, 12],
        '-' => &[0, 0, 0, 31, 0, 0, 0],
        '_' => &[0, 0, 0, 0, 0, 0, 31],
        '.' => &[0, 0, 0, 0, 0, 12, 12],
        ':' => &[0, 12, 12, 0, 12, 12, 0],
        '+' => &[0, 4, 4, 31, 4, 4, 0],
        ' ' => &[0; 7],
        _ => return None,
    })
}

fn glyph_3x5(c: char) -> Option<&'static [u8]> {
    Some(match c {
        '0' => &[7, 5, 5, 5, 7],
        '1' => &[2, 6, 2, 2, 7],
        '2' => &[7, 1, 7, 4, 7],
        '3' => &[7, 1, 7, 1, 7],
        '4' => &[5, 5, 7, 1, 1],
        '5' => &[7, 4, 7, 1, 7],
        '6' => &[7, 4, 7, 5, 7],
        '7' => &[7, 1, 1, 1, 1],
        '8' => &[7, 5, 7, 5, 7],
        '9' => &[7, 5, 7, 1, 7],
        '.' => &[0, 0, 0, 0, 2],
        '+' => &[0, 2, 7, 2, 0],
        '-' => &[0, 0, 7, 0, 0],
        ' ' => &[0; 5],
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_glyph_fits_its_face() {
        for face in [FONT_5X7, DIGITS_3X5] {
            let chars = (' '..='~').filter(|&c| (face.lookup)(c).is_some());
            for c in chars.chain(['\u{e9}']) {
                let g = face.glyph(c);
                assert_eq!(g.len(), face.glyph_h as usize, "{c:?}");
                assert!(g.iter().all(|&b| u32::from(b) < 1 << face.glyph_w), "{c:?}");
            }
        }
        let letters = ('a'..='z').chain('A'..='Z');
        assert!(letters.clone().all(|c| glyph_5x7(c).is_some()));
        // Lower and upper case are distinct glyphs.
        assert!(
            letters
                .filter(|c| c.is_lowercase())
                .all(|c| { glyph_5x7(c) != glyph_5x7(c.to_ascii_uppercase()) })
        );
    }

    #[test]
    fn widths_and_dots() {
        assert_eq!(FONT_5X7.text_width("S12"), 17);
        assert_eq!(FONT_5X7.text_width(""), 0);
        assert_eq!(DIGITS_3X5.text_width("1.25"), 15);
        // '1' of the 3×5 face: 1 + 2 + 1 + 1 + 3 dots; '-' of the 5×7 face: one row of 5.
        assert_eq!(DIGITS_3X5.dots("1").count(), 8);
        let minus: Vec<(u32, u32)> = FONT_5X7.dots("a-").filter(|d| d.0 >= 6).collect();
        assert_eq!(minus, (6..11).map(|x| (x, 3)).collect::<Vec<_>>());
        // An unknown character is the replacement glyph, not nothing.
        assert_eq!(DIGITS_3X5.dots("x").count(), 6);
        assert!(FONT_5X7.path(" ", 0.0, 0.0, 1.0).is_none());
    }
}
