//! The README's "See it sewn" images, from two finished, draped run folders (the built-in motif
//! `grid` is a bold p4m grid with a disc per cell, so a broken seam shows):
//!
//! ```sh
//! unseam run builtin:tshirt --pattern builtin:grid --method naive \
//!     --tile-mm 80 --marks none -o /tmp/drape-naive
//! unseam drape /tmp/drape-naive --drape-view-px 560
//! unseam run builtin:tshirt --pattern builtin:grid --method shape \
//!     --tile-mm 80 --marks none -o /tmp/drape-shape
//! unseam drape /tmp/drape-shape --drape-view-px 560
//! cargo run --release -p unseam-drape --example readme_images -- /tmp/drape-naive /tmp/drape-shape docs/images
//! ```
//!
//! writes `drape-naive.png` and `drape-shape.png` (each folder's `drape.png`, as is) and
//! `drape-naive-flat.png` and `drape-shape-flat.png` (each folder's `preview.png`, the flat pieces,
//! reduced to [`FLAT_WIDTH_PX`] wide).

use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Width of the flat-pieces images, px.
const FLAT_WIDTH_PX: u32 = 1100;

fn copy_images(run: &Path, name: &str, out: &Path) -> Result<(), String> {
    let drape = run.join("drape.png");
    std::fs::copy(&drape, out.join(format!("drape-{name}.png")))
        .map_err(|e| format!("{}: {e}", drape.display()))?;
    let preview = run.join("preview.png");
    let img = image::open(&preview).map_err(|e| format!("{}: {e}", preview.display()))?.to_rgba8();
    let h = ((img.height() as f64 * FLAT_WIDTH_PX as f64 / img.width().max(1) as f64).round()
        as u32)
        .max(1);
    let small =
        image::imageops::resize(&img, FLAT_WIDTH_PX, h, image::imageops::FilterType::Triangle);
    let png = unseam_render::encode_png(small.as_raw(), small.width(), small.height(), 96.0, name)
        .map_err(|e| e.to_string())?;
    let flat = out.join(format!("drape-{name}-flat.png"));
    std::fs::write(&flat, png).map_err(|e| format!("{}: {e}", flat.display()))
}

fn main() -> ExitCode {
    let args: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    let [naive, shape, out] = args.as_slice() else {
        eprintln!("usage: readme_images NAIVE_RUN SHAPE_RUN OUT_DIR");
        return ExitCode::from(2);
    };
    for (run, name) in [(naive, "naive"), (shape, "shape")] {
        if let Err(e) = copy_images(run, name, out) {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    }
    ExitCode::SUCCESS
}
