//! The built-in `grid` motif: a bold p4m grid — dark lines along the cell's edges (the mirror
//! lines through the 4-fold centres at the corners) and a ringed disc on the cell's centre (the
//! other 4-fold centre). Straight lines and round discs make any break or bend at a seam obvious,
//! which is what the README's drape pictures need.
//!
//! Invariant: the image is exactly p4m-symmetric, because each pixel's colour is a function of
//! its centre's distance to the nearest cell edge and to the cell centre, both invariant under
//! the square's eight symmetries; 4 × 4 samples per pixel, averaged in sRGB (anti-aliasing).

/// Half the width of a grid line, in cell units.
const LINE_HALF_WIDTH: f64 = 0.07;
/// Radius of the disc and of its dark centre, in cell units.
const DISC_RADIUS: f64 = 0.215;
const CENTRE_RADIUS: f64 = 0.08;
const LINE: [u8; 3] = [31, 58, 147];
const DISC: [u8; 3] = [232, 89, 12];
const GROUND: [u8; 3] = [255, 255, 255];

/// Colour of the cell point (x, y) ∈ [0, 1]².
fn colour(x: f64, y: f64) -> [u8; 3] {
    let edge = x.min(1.0 - x).min(y).min(1.0 - y);
    let r = ((x - 0.5).powi(2) + (y - 0.5).powi(2)).sqrt();
    if edge < LINE_HALF_WIDTH || r < CENTRE_RADIUS {
        LINE
    } else if r < DISC_RADIUS {
        DISC
    } else {
        GROUND
    }
}

/// The motif as `size` × `size` sRGB8 RGBA pixels, top row first.
pub fn grid_rgba(size: u32) -> Vec<[u8; 4]> {
    const SUB: u32 = 4;
    let n = size as f64;
    let mut out = Vec::with_capacity((size * size) as usize);
    for row in 0..size {
        for col in 0..size {
            let mut acc = [0u32; 3];
            for sy in 0..SUB {
                for sx in 0..SUB {
                    let x = (col as f64 + (sx as f64 + 0.5) / SUB as f64) / n;
                    let y = 1.0 - (row as f64 + (sy as f64 + 0.5) / SUB as f64) / n;
                    let c = colour(x, y);
                    for k in 0..3 {
                        acc[k] += c[k] as u32;
                    }
                }
            }
            let d = SUB * SUB;
            out.push([(acc[0] / d) as u8, (acc[1] / d) as u8, (acc[2] / d) as u8, 255]);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::{Group, GroupName, Tile, verify_tile};

    #[test]
    fn the_grid_is_p4m_symmetric_and_has_lines_and_discs() {
        let tile = match Tile::builtin("builtin:grid") {
            Ok(t) => t,
            Err(e) => panic!("{e}"),
        };
        assert_eq!(tile.group, Some(GroupName::P4m));
        assert!(verify_tile(&tile, &Group::new(GroupName::P4m)).is_ok());
        // Every pixel of the exact sample grid equals its mirror images.
        let n = tile.width as usize;
        let at = |r: usize, c: usize| tile.rgba[r * n + c];
        for r in 0..n {
            for c in 0..n {
                assert_eq!(at(r, c), at(c, r));
                assert_eq!(at(r, c), at(r, n - 1 - c));
            }
        }
        // Dark line at the edge, orange in the disc, white between.
        assert_eq!(at(n / 2, 2)[..3], super::LINE);
        assert_eq!(at(n / 2, n / 2 + n / 7)[..3], super::DISC);
        assert_eq!(at(n / 2, n / 2 + n / 3)[..3], super::GROUND);
    }
}
