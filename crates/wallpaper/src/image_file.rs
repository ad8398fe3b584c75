//! Reading a tile image file within bounds that hold for the whole run, not only for the decoder.
//!
//! A tile costs the pipeline far more than its decoded bytes: the decoder's buffer, its RGBA copy,
//! the `[u8; 4]` pixels the [`Tile`](crate::Tile) keeps and the mip chain (linear colour, a third
//! more again) — about [`BYTES_PER_TILE_PIXEL`] bytes per pixel at the peak. So the limits are on
//! the file before reading it and on the pixel count before decoding it:
//!
//! * only a regular file is opened (a FIFO would block forever, a device never ends), of at most
//!   [`MAX_TILE_FILE_BYTES`], and the read stops there even if the file grows;
//! * the header's size must be at most [`MAX_SIDE_PX`](crate::MAX_SIDE_PX) a side and
//!   [`MAX_TILE_PIXELS`] in all — a 275 KB PNG can declare 16000 × 16000 px — and the decoder gets
//!   the same bound as its allocation limit;
//! * a palette PNG whose pixels name entries its palette does not have is refused (decoders fill
//!   such pixels with black silently);
//! * the pixel buffer is reserved fallibly, so even within the limits a full memory is an error.

use crate::TileError;
use crate::tile::MAX_SIDE_PX;
use std::io::{Cursor, Read as _};
use std::path::Path;

/// Largest tile image file read, bytes.
pub const MAX_TILE_FILE_BYTES: u64 = 64 << 20;

/// Most pixels a tile image may have (4096 × 4096).
pub const MAX_TILE_PIXELS: u64 = 4096 * 4096;

/// Bytes the pipeline holds per tile pixel at its peak (decoded image, RGBA copy, tile pixels,
/// mip chain in linear colour); the budget uses it.
pub const BYTES_PER_TILE_PIXEL: u64 = 40;

/// The pixels of a tile image file (sRGB8 RGBA, top row first), its width and height.
pub fn read_image_file(path: &Path) -> Result<(Vec<[u8; 4]>, u32, u32), TileError> {
    let shown = path.display().to_string();
    let err = |reason: String| TileError::Read { path: shown.clone(), reason };
    let bytes = read_bounded(path).map_err(err)?;
    if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        check_png_palette(&bytes).map_err(err)?;
    }
    let reader = || image::ImageReader::new(Cursor::new(&bytes)).with_guessed_format();
    let (width, height) = reader()
        .map_err(|e| err(e.to_string()))?
        .into_dimensions()
        .map_err(|e| err(e.to_string()))?;
    check_size(width, height).map_err(err)?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_SIDE_PX);
    limits.max_image_height = Some(MAX_SIDE_PX);
    limits.max_alloc = Some(MAX_TILE_PIXELS * 16);
    let mut decoder = reader().map_err(|e| err(e.to_string()))?;
    decoder.limits(limits);
    let img = decoder.decode().map_err(|e| err(e.to_string()))?.into_rgba8();
    let mut rgba: Vec<[u8; 4]> = Vec::new();
    rgba.try_reserve_exact(width as usize * height as usize)
        .map_err(|e| err(format!("no memory for {width}×{height} px ({e})")))?;
    rgba.extend(img.pixels().map(|p| p.0));
    Ok((rgba, width, height))
}

/// The file's bytes, refused before reading when it is not a regular file or too large.
fn read_bounded(path: &Path) -> Result<Vec<u8>, String> {
    let meta = std::fs::metadata(path).map_err(|e| e.to_string())?;
    if !meta.is_file() {
        let kind =
            if meta.is_dir() { "a folder" } else { "not a regular file (a pipe or a device)" };
        return Err(format!("this is {kind}"));
    }
    let too_big = || format!("the file is larger than {} MB", MAX_TILE_FILE_BYTES >> 20);
    if meta.len() > MAX_TILE_FILE_BYTES {
        return Err(too_big());
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_TILE_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > MAX_TILE_FILE_BYTES {
        return Err(too_big());
    }
    Ok(bytes)
}

/// Sides within [`MAX_SIDE_PX`] and pixels within [`MAX_TILE_PIXELS`].
fn check_size(width: u32, height: u32) -> Result<(), String> {
    let pixels = u64::from(width) * u64::from(height);
    if width == 0 || height == 0 || width > MAX_SIDE_PX || height > MAX_SIDE_PX {
        return Err(format!("{width}×{height} px; each side must be 1 to {MAX_SIDE_PX} px"));
    }
    if pixels > MAX_TILE_PIXELS {
        return Err(format!(
            "{width}×{height} px is {:.1} Mpx, more than the {:.1} Mpx a tile may have (a tile is \
             one repeat: 1000–2000 px across is plenty at print resolution); scale it down",
            pixels as f64 / 1e6,
            MAX_TILE_PIXELS as f64 / 1e6
        ));
    }
    Ok(())
}

/// For a palette PNG: every pixel's index names an entry of the palette.
fn check_png_palette(bytes: &[u8]) -> Result<(), String> {
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| e.to_string())?;
    let info = reader.info();
    if info.color_type != png::ColorType::Indexed {
        return Ok(());
    }
    let (width, height) = (info.width, info.height);
    check_size(width, height)?;
    let entries = info.palette.as_ref().map_or(0, |p| p.len() / 3);
    let bits = info.bit_depth as usize;
    let size = reader.output_buffer_size().ok_or("the image is too large to decode")?;
    let mut buf: Vec<u8> = Vec::new();
    buf.try_reserve_exact(size).map_err(|e| format!("no memory for the image ({e})"))?;
    buf.resize(size, 0);
    let frame = reader.next_frame(&mut buf).map_err(|e| e.to_string())?;
    let per_byte = 8 / bits.max(1);
    for (row, line) in buf.chunks(frame.line_size).take(height as usize).enumerate() {
        for x in 0..width as usize {
            let byte = line.get(x / per_byte).copied().unwrap_or(0);
            let shift = 8 - bits * (x % per_byte + 1);
            let index = (byte >> shift) as usize & ((1 << bits) - 1);
            if index >= entries {
                return Err(format!(
                    "pixel ({x}, {row}) uses palette entry {index}, but the palette has {entries} \
                     entries; the file is damaged"
                ));
            }
        }
    }
    Ok(())
}
