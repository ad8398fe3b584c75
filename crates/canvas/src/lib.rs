//! Pixels: the one RGBA8 [`Canvas`] and the one [`BitmapFont`] every picture of unseam is drawn
//! with (the run's `layout.png` and `preview.png`, the report's seam strips and heat maps, the
//! documentation figures), and the pixel-centre rounding the rasterizers share.
//!
//! Why a crate of its own: its users sit on both sides of the crate graph — `unseam-render` and
//! `unseam-metrics` (which must not depend on each other) and the wallpaper crate's figure
//! example — so it has to sit below all of them. It depends on nothing of unseam and on
//! tiny-skia only (for anti-aliased rectangles and text paths); `unseam-geom` is geometry
//! (kurbo and exact predicates) and should not carry a drawing library, and `unseam-wallpaper`
//! is the print, not a place for report pictures.
//!
//! Invariants: a canvas is `width × height` straight-alpha RGBA8 pixels, row-major from the top,
//! `rgba.len() == 4·width·height`; every drawing call clips to the canvas and never panics on
//! coordinates outside it. Drawing is deterministic (no threads, no time, no randomness).

mod canvas;
mod font;
mod pixel;

pub use canvas::Canvas;
pub use font::{BitmapFont, DIGITS_3X5, FONT_5X7};
pub use pixel::{ceil_i64, floor_i64};
