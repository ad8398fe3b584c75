//! One piece at print resolution in one pass: the PNG file and, from the same rows, the two
//! deflate streams (RGB and alpha) that embed it in `layout.pdf`. Rows are streamed from the
//! rasterizer into the three compressors, so peak memory is a few bands plus the compressed
//! output, never the raw image (a 300 DPI full-length dress piece is ~1 GB raw, tens of MB
//! compressed).

use crate::error::RenderError;
use crate::marks::PieceMarks;
use crate::png_out::PngRows;
use crate::prepared::PreparedPiece;
use crate::rasterize::{RasterStats, rasterize_piece};
use unseam_param::PieceFrame;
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
    let mut up = UpPredictor::new(w);
    let stats = rasterize_piece(piece, tile, marks, |_, _, bytes| {
        rows.write_rows(bytes)?;
        if let (Some(cz), Some(az)) = (rgb_z.as_mut(), alpha_z.as_mut()) {
            up.predict(bytes);
            cz.write_data(&up.rgb).map_err(io(name))?;
            az.write_data(&up.alpha).map_err(io(name))?;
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

/// PNG "Up" prediction of RGBA8 rows into the PDF's two sample streams (tag byte 2 per row, then
/// each sample minus the one above it): print rows are strongly correlated vertically, and
/// deflate alone compresses raw samples poorly. Rows arrive in bands; the last row of a band is
/// kept as the row above the next band's first.
struct UpPredictor {
    w: usize,
    /// The row above the next one (RGBA8; zero above the image).
    above: Vec<u8>,
    /// Predicted RGB rows of the last band.
    rgb: Vec<u8>,
    /// Predicted alpha rows of the last band.
    alpha: Vec<u8>,
}

impl UpPredictor {
    fn new(w: usize) -> UpPredictor {
        UpPredictor { w, above: vec![0; 4 * w], rgb: Vec::new(), alpha: Vec::new() }
    }

    /// Predict whole RGBA8 rows `bytes` into `rgb` and `alpha`.
    fn predict(&mut self, bytes: &[u8]) {
        let w = self.w;
        if w == 0 {
            return;
        }
        let rows = bytes.len() / (4 * w);
        self.rgb.resize(rows * (3 * w + 1), 0);
        self.alpha.resize(rows * (w + 1), 0);
        let rgb_rows = self.rgb.chunks_exact_mut(3 * w + 1);
        let alpha_rows = self.alpha.chunks_exact_mut(w + 1);
        for (r, (row, (rgb, alpha))) in
            bytes.chunks_exact(4 * w).zip(rgb_rows.zip(alpha_rows)).enumerate()
        {
            let above = if r == 0 { &self.above[..] } else { &bytes[(r - 1) * 4 * w..r * 4 * w] };
            rgb[0] = 2;
            alpha[0] = 2;
            let px = row.chunks_exact(4).zip(above.chunks_exact(4));
            for ((p, q), (o, a)) in px.zip(rgb[1..].chunks_exact_mut(3).zip(&mut alpha[1..])) {
                o[0] = p[0].wrapping_sub(q[0]);
                o[1] = p[1].wrapping_sub(q[1]);
                o[2] = p[2].wrapping_sub(q[2]);
                *a = p[3].wrapping_sub(q[3]);
            }
        }
        if rows > 0 {
            self.above.copy_from_slice(&bytes[(rows - 1) * 4 * w..rows * 4 * w]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prepared::{RasterOptions, prepare_piece};
    use crate::rasterize::rasterize_to_rgba;

    /// Undo the per-row Up prediction of a PDF sample stream with `n` samples per row.
    fn unpredict(stream: &[u8], n: usize) -> Vec<u8> {
        let mut out: Vec<u8> = Vec::with_capacity(stream.len());
        for (r, row) in stream.chunks_exact(n + 1).enumerate() {
            assert_eq!(row[0], 2, "row {r} is not Up-predicted");
            for (i, &d) in row[1..].iter().enumerate() {
                let above = if r == 0 { 0 } else { out[(r - 1) * n + i] };
                out.push(d.wrapping_add(above));
            }
        }
        out
    }

    /// On a tshirt piece with bands of 7 rows: the PNG, the PDF's RGB and alpha streams and the
    /// in-memory raster are the same pixels, and the bytes do not depend on the thread count.
    #[test]
    fn png_and_pdf_streams_hold_the_raster_whatever_the_thread_count() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/data/garmentcode/tshirt.json");
        let g = unseam_garment::load_garment(&path).expect("tshirt loads").garment;
        let mesh =
            unseam_mesh::mesh_garment(&g, &unseam_mesh::MeshOptions::default()).expect("mesh");
        let group = unseam_wallpaper::Group::new(unseam_wallpaper::GroupName::P6m);
        let param = unseam_methods::stages::naive(&g, &mesh, &group, 60.0).expect("naive");
        let tile = Tile::builtin("builtin:p6m").expect("builtin tile");
        let opts = RasterOptions { dpi: 40.0, band_rows: 7, ..RasterOptions::default() };
        let piece =
            prepare_piece(&param.pieces()[0], g.pieces[0].bounding_box(), &opts).expect("prepared");
        let marks = PieceMarks::new(&g, 0, &piece);
        let render = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("pool");
            pool.install(|| render_print(&piece, &tile, Some(&marks), true)).expect("rendered")
        };
        let one = render(1);
        let three = render(3);
        let (w, h) = (piece.frame.width_px as usize, piece.frame.height_px as usize);
        let (raster, stats) = rasterize_to_rgba(&piece, &tile, Some(&marks)).expect("raster");
        assert_eq!(raster.len(), 4 * w * h);
        assert!(stats.inside_px > 10_000 && stats.allowance_px > 1_000, "{stats:?}");
        for p in [&one, &three] {
            assert_eq!(p.png, one.png);
            let pdf = p.pdf.as_ref().expect("pdf streams");
            let png = image::load_from_memory(&p.png).expect("png decodes").to_rgba8();
            assert_eq!(png.as_raw(), &raster);
            let rgb = unpredict(&fdeflate::decompress_to_vec(&pdf.rgb_zlib).expect("rgb"), 3 * w);
            let alpha = unpredict(&fdeflate::decompress_to_vec(&pdf.alpha_zlib).expect("alpha"), w);
            assert_eq!((rgb.len(), alpha.len()), (3 * w * h, w * h));
            for (k, px) in raster.chunks_exact(4).enumerate() {
                assert_eq!(&rgb[3 * k..3 * k + 3], &px[..3], "rgb of pixel {k}");
                assert_eq!(alpha[k], px[3], "alpha of pixel {k}");
            }
        }
        let (one_pdf, three_pdf) = (one.pdf.expect("pdf"), three.pdf.expect("pdf"));
        assert_eq!(one_pdf.rgb_zlib, three_pdf.rgb_zlib);
        assert_eq!(one_pdf.alpha_zlib, three_pdf.alpha_zlib);
    }
}
