//! One piece at print resolution in one pass: the PNG file and, from the same rows, the two
//! deflate streams (RGB and alpha) that embed it in `layout.pdf`. Rows are streamed from the
//! rasterizer into the three compressors, so peak memory is a few bands plus the compressed
//! output, never the raw image (a 300 DPI full-length dress piece is ~1 GB raw, tens of MB
//! compressed).

use crate::error::RenderError;
use crate::frame::PieceFrame;
use crate::marks::PieceMarks;
use crate::png_out::PngRows;
use crate::prepared::PreparedPiece;
use crate::rasterize::{RasterStats, rasterize_piece};
use unseam_wallpaper::Tile;

/// Deflate-compressed image streams for a PDF image XObject with a soft mask.
#[derive(Debug, Clone)]
pub struct PdfImage {
    /// Pixel grid (physical size = pixels / px_per_mm).
    pub frame: PieceFrame,
    /// zlib stream of the RGB8 samples, rows from the top, each row PNG-predicted (Up).
    pub rgb_zlib: Vec<u8>,
    /// zlib stream of the alpha samples, PNG-predicted (Up) likewise.
    pub alpha_zlib: Vec<u8>,
}

/// A piece rendered at print resolution.
#[derive(Debug, Clone)]
pub struct PrintedPiece {
    /// Piece name.
    pub name: String,
    /// The PNG file's bytes.
    pub png: Vec<u8>,
    /// The same pixels for the PDF, when asked for.
    pub pdf: Option<PdfImage>,
    /// Pixel counts.
    pub stats: RasterStats,
}

fn io(name: &str) -> impl Fn(std::io::Error) -> RenderError + '_ {
    move |source| RenderError::Io { what: format!("piece '{name}' PDF image"), source }
}

/// Render `piece` at its frame's DPI into a PNG and (if `with_pdf`) PDF streams.
pub fn render_print(
    piece: &PreparedPiece,
    tile: &Tile,
    marks: Option<&PieceMarks>,
    with_pdf: bool,
) -> Result<PrintedPiece, RenderError> {
    let f = piece.frame;
    let name = piece.name.as_str();
    let mut rows = PngRows::new(f.width_px, f.height_px, f.dpi(), name)?;
    let mut rgb_z = if with_pdf {
        Some(fdeflate::Compressor::new(Vec::new()).map_err(io(name))?)
    } else {
        None
    };
    let mut alpha_z = if with_pdf {
        Some(fdeflate::Compressor::new(Vec::new()).map_err(io(name))?)
    } else {
        None
    };
    let w = f.width_px as usize;
    let (mut rgb, mut alpha) = (Vec::new(), Vec::new());
    let (mut prev_rgb, mut prev_alpha) = (vec![0u8; 3 * w], vec![0u8; w]);
    let stats = rasterize_piece(piece, tile, marks, |_, _, bytes| {
        rows.write_rows(bytes)?;
        if let (Some(cz), Some(az)) = (rgb_z.as_mut(), alpha_z.as_mut()) {
            rgb.clear();
            alpha.clear();
            // PNG "Up" prediction per row (tag byte 2, then the difference to the row above):
            // print rows are strongly correlated vertically, and deflate alone compresses raw
            // samples poorly.
            for row in bytes.chunks_exact(4 * w) {
                rgb.push(2);
                alpha.push(2);
                for (i, px) in row.chunks_exact(4).enumerate() {
                    for c in 0..3 {
                        rgb.push(px[c].wrapping_sub(prev_rgb[3 * i + c]));
                        prev_rgb[3 * i + c] = px[c];
                    }
                    alpha.push(px[3].wrapping_sub(prev_alpha[i]));
                    prev_alpha[i] = px[3];
                }
            }
            cz.write_data(&rgb).map_err(io(name))?;
            az.write_data(&alpha).map_err(io(name))?;
        }
        Ok(())
    })?;
    let png = rows.finish()?;
    let pdf = match (rgb_z, alpha_z) {
        (Some(cz), Some(az)) => Some(PdfImage {
            frame: f,
            rgb_zlib: cz.finish().map_err(io(name))?,
            alpha_zlib: az.finish().map_err(io(name))?,
        }),
        _ => None,
    };
    Ok(PrintedPiece { name: piece.name.clone(), png, pdf, stats })
}
