//! Reading a finished run's output folder (see `docs/output.md`): `garment.unseam.json` (the
//! garment as loaded, with GarmentCode placements), `parameterization.json` (its meshes fix the
//! piece images' frames), `job.toml` (dpi and seam allowance) and `pieces/<stem>.png`.
//!
//! The piece image's frame is recomputed exactly as the run made it: the bounding box of the
//! piece's exact curves and its parameterization mesh, grown by the allowance, at the dpi
//! (`unseam_param::PieceFrame::around`). The decoded PNG must have that size — otherwise the
//! folder's files do not belong together, and the error says so. Textures are kept at most
//! [`TEXTURE_MAX_PX`] on their long side (area-averaged), like `garment.glb`'s.

use crate::error::DrapeError;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use unseam_garment::Garment;
use unseam_param::Parameterization;
use unseam_param::PieceFrame;

/// Longest side of a texture kept for the glb and the renders, px.
pub const TEXTURE_MAX_PX: u32 = 1024;

/// An RGBA8 image (sRGB), rows top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// width × height × 4 bytes.
    pub rgba: Vec<u8>,
}

/// Everything the drape needs from a run folder.
#[derive(Debug, Clone)]
pub struct RunFolder {
    /// The folder.
    pub dir: PathBuf,
    /// The garment as the run loaded it.
    pub garment: Garment,
    /// Piece file stems (`pieces/<stem>.png`), in garment order.
    pub stems: Vec<String>,
    /// Frame of each piece image (print resolution), in garment order.
    pub frames: Vec<PieceFrame>,
    /// Each piece's print, reduced to at most [`TEXTURE_MAX_PX`], in garment order.
    pub textures: Vec<Texture>,
}

fn read_err(path: &Path, e: impl std::fmt::Display) -> DrapeError {
    DrapeError::Read { path: path.to_path_buf(), reason: e.to_string() }
}

fn content_err(path: &Path, reason: impl Into<String>) -> DrapeError {
    DrapeError::Content { path: path.to_path_buf(), reason: reason.into() }
}

/// The run's dpi and allowance from its `job.toml`.
fn job_settings(path: &Path) -> Result<(f64, f64), DrapeError> {
    let text = std::fs::read_to_string(path).map_err(|e| read_err(path, e))?;
    let table: toml::Table =
        text.parse().map_err(|e| content_err(path, format!("not TOML: {e}")))?;
    let number = |key: &str| -> Result<f64, DrapeError> {
        match table.get(key) {
            Some(toml::Value::Float(v)) if v.is_finite() && *v >= 0.0 => Ok(*v),
            Some(toml::Value::Integer(v)) if *v >= 0 => Ok(*v as f64),
            _ => Err(content_err(path, format!("needs a non-negative number `{key}`"))),
        }
    };
    let dpi = number("dpi")?;
    if dpi <= 0.0 {
        return Err(content_err(path, "dpi must be positive"));
    }
    Ok((dpi, number("allowance_mm")?))
}

/// Read a run folder.
pub fn read_run_folder(dir: &Path) -> Result<RunFolder, DrapeError> {
    if !dir.exists() {
        return Err(read_err(dir, "no such folder"));
    }
    if !dir.is_dir() {
        return Err(read_err(dir, "not a folder"));
    }
    let garment_path = dir.join("garment.unseam.json");
    if !garment_path.is_file() {
        return Err(read_err(&garment_path, "no such file"));
    }
    // The loaders' messages start with the file's path already.
    let garment = unseam_garment::load_garment(&garment_path)
        .map_err(|e| DrapeError::Load(e.to_string()))?
        .garment;
    let param_path = dir.join("parameterization.json");
    if !param_path.is_file() {
        return Err(read_err(&param_path, "no such file"));
    }
    let param: Parameterization = unseam_param::read_parameterization(&param_path)
        .map_err(|e| DrapeError::Load(e.to_string()))?;
    let (dpi, allowance) = job_settings(&dir.join("job.toml"))?;
    let stems = unseam_render::file_stems(garment.pieces.iter().map(|p| p.name.as_str()));
    let mut frames = Vec::with_capacity(garment.pieces.len());
    for piece in &garment.pieces {
        let mesh = param.piece(&piece.name).ok_or_else(|| {
            content_err(&param_path, format!("has no piece '{}' of the garment", piece.name))
        })?;
        let (mut lo, mut hi) = piece.bounding_box();
        for v in mesh.vertices() {
            lo = unseam_geom::Point::new(lo.x.min(v.x), lo.y.min(v.y));
            hi = unseam_geom::Point::new(hi.x.max(v.x), hi.y.max(v.y));
        }
        frames.push(PieceFrame::around(lo, hi, allowance, dpi).0);
    }
    let textures: Vec<Result<Texture, DrapeError>> = stems
        .par_iter()
        .zip(&frames)
        .map(|(stem, frame)| read_texture(&dir.join("pieces").join(format!("{stem}.png")), frame))
        .collect();
    let textures = textures.into_iter().collect::<Result<Vec<_>, _>>()?;
    Ok(RunFolder { dir: dir.to_path_buf(), garment, stems, frames, textures })
}

fn read_texture(path: &Path, frame: &PieceFrame) -> Result<Texture, DrapeError> {
    let bytes = std::fs::read(path).map_err(|e| read_err(path, e))?;
    let img = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .map_err(|e| content_err(path, format!("not a readable PNG: {e}")))?
        .to_rgba8();
    if img.width() != frame.width_px || img.height() != frame.height_px {
        return Err(content_err(
            path,
            format!(
                "is {}×{} px but the run's garment, parameterization and job.toml give {}×{} px; \
                 the folder's files are from different runs — run `unseam run` again",
                img.width(),
                img.height(),
                frame.width_px,
                frame.height_px
            ),
        ));
    }
    let longest = img.width().max(img.height());
    let img = if longest > TEXTURE_MAX_PX {
        let k = TEXTURE_MAX_PX as f64 / longest as f64;
        let w = ((img.width() as f64 * k).round() as u32).max(1);
        let h = ((img.height() as f64 * k).round() as u32).max(1);
        image::imageops::thumbnail(&img, w, h)
    } else {
        img
    };
    Ok(Texture { width: img.width(), height: img.height(), rgba: img.into_raw() })
}
