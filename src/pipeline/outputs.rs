//! Everything `unseam run` writes into OUTDIR, each file atomically:
//! `pieces/<name>.png` (print DPI, pHYs, sRGB, allowance, marks), `layout.pdf` + `layout.png`,
//! `garment.obj` + `garment.mtl`, `garment.glb`, `preview.png`, `parameterization.json`,
//! `garment.unseam.json`, `job.toml`, and the metrics engineer's `report.json` + `report.html`
//! (with strips and heat maps). Only these names are written; nothing is deleted, and a name that
//! resolves to one of the run's inputs is refused.

use super::job::Job;
use super::progress::Stages;
use crate::atomic::write_atomic;
use anyhow::{Context as _, Result, bail};
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use unseam_garment::Garment;
use unseam_param::Parameterization;
use unseam_render as render;
use unseam_wallpaper::{Group, Tile};

/// Gap between pieces on the roll, mm.
pub const LAYOUT_GAP_MM: f64 = 5.0;
/// Longest side of a glTF texture, px.
pub const TEXTURE_MAX_PX: f64 = 1024.0;

/// What the outputs stage needs.
pub struct Context<'a> {
    /// The job.
    pub job: &'a Job,
    /// The garment.
    pub garment: &'a Garment,
    /// Its parameterization.
    pub param: &'a Parameterization,
    /// The print's group.
    pub group: &'a Group,
    /// The print's tile.
    pub tile: &'a Tile,
    /// Marks overlay.
    pub marks: render::Marks,
    /// Output folder.
    pub out_dir: &'a Path,
    /// Canonical paths of the inputs (never overwritten).
    pub inputs: Vec<PathBuf>,
    /// Warnings so far.
    pub warnings: Vec<String>,
}

/// What was written.
pub struct Written {
    /// The fabric layout.
    pub layout: render::Layout,
    /// Files, relative to OUTDIR, in writing order.
    pub files: Vec<PathBuf>,
    /// Metrics headline.
    pub metrics_line: String,
}

struct Out<'a> {
    dir: &'a Path,
    inputs: &'a [PathBuf],
}

impl Out<'_> {
    fn check(&self, rel: &Path) -> Result<PathBuf> {
        let path = self.dir.join(rel);
        if let Ok(c) = std::fs::canonicalize(&path) {
            if self.inputs.contains(&c) {
                bail!(
                    "{} is one of this run's inputs; choose another output folder (-o)",
                    path.display()
                );
            }
        }
        Ok(path)
    }
    fn put(&self, rel: impl AsRef<Path>, bytes: &[u8]) -> Result<PathBuf> {
        let rel = rel.as_ref();
        write_atomic(&self.check(rel)?, bytes)?;
        Ok(rel.to_path_buf())
    }
}

/// Render, export, measure and write everything.
pub fn write_all(ctx: &Context, stages: &mut Stages) -> Result<Written> {
    let job = ctx.job;
    let out = Out { dir: ctx.out_dir, inputs: &ctx.inputs };
    let mut files = Vec::new();
    let opts = render::RasterOptions {
        dpi: job.dpi,
        allowance_mm: job.allowance_mm,
        ..render::RasterOptions::default()
    };
    let s = stages.start("layout", 0);
    let prepared = render::prepare_pieces(ctx.garment, ctx.param, &opts)?;
    let stems = render::file_stems(prepared.iter().map(|p| p.name.as_str()));
    let boxes: Vec<(String, f64, f64)> = prepared
        .iter()
        .map(|p| (p.name.clone(), p.frame.width_mm(), p.frame.height_mm()))
        .collect();
    let layout = render::pack(&boxes, job.fabric_width_mm, LAYOUT_GAP_MM)?;
    for rel in ["layout.pdf", "garment.unseam.json", "parameterization.json", "job.toml"] {
        out.check(Path::new(rel))?;
    }
    for stem in &stems {
        out.check(&Path::new("pieces").join(format!("{stem}.png")))?;
    }
    stages.finish(s);

    let s = stages.start("pieces", prepared.len() as u64);
    let printed: Vec<Result<(PathBuf, render::PdfImage)>> = prepared
        .par_iter()
        .enumerate()
        .map(|(i, p)| {
            let marks = (ctx.marks == render::Marks::Full)
                .then(|| render::PieceMarks::new(ctx.garment, i, p));
            let pr = render::render_print(p, ctx.tile, marks.as_ref(), true)?;
            let rel = out.put(Path::new("pieces").join(format!("{}.png", stems[i])), &pr.png)?;
            s.tick();
            let pdf = pr.pdf.context("the PDF image streams were not produced")?;
            Ok((rel, pdf))
        })
        .collect();
    let mut images = Vec::with_capacity(printed.len());
    for r in printed {
        let (rel, img) = r?;
        files.push(rel);
        images.push(img);
    }
    stages.finish(s);

    let s = stages.start("layout files", 0);
    let refs: Vec<&render::PdfImage> = images.iter().collect();
    files.push(out.put("layout.pdf", &render::layout_pdf(&layout, &refs))?);
    drop(images);
    let png = render::layout_png(ctx.garment, ctx.param, ctx.tile, &layout, job.allowance_mm)?;
    files.push(out.put("layout.png", &png)?);
    stages.finish(s);

    let s = stages.start("3d", 0);
    let mesh_of = |name: &str| ctx.param.pieces.iter().find(|p| p.name == name);
    let mut export = Vec::new();
    for (i, p) in prepared.iter().enumerate() {
        let mesh = mesh_of(&p.name).context("a piece without a mesh")?;
        export.push(render::ExportPiece {
            mesh,
            frame: p.frame,
            placed: &layout.placed[i],
            file_stem: &stems[i],
        });
    }
    let (obj, mtl) = render::garment_obj(&export, "garment.mtl");
    files.push(out.put("garment.obj", obj.as_bytes())?);
    files.push(out.put("garment.mtl", mtl.as_bytes())?);
    let textures: Vec<Result<(render::PieceFrame, Vec<u8>)>> = ctx
        .garment
        .pieces
        .par_iter()
        .enumerate()
        .map(|(i, gp)| {
            let f = prepared[i].frame;
            let longest_mm = f.width_mm().max(f.height_mm());
            let dpi = job.dpi.min(TEXTURE_MAX_PX * render::MM_PER_INCH / longest_mm);
            let o = render::RasterOptions { dpi, ..opts };
            let mesh = mesh_of(&gp.name).context("a piece without a mesh")?;
            let tp = render::prepare_piece(mesh, gp.bounding_box(), &o)?;
            let marks = (ctx.marks == render::Marks::Full)
                .then(|| render::PieceMarks::new(ctx.garment, i, &tp));
            let (rgba, _) = render::rasterize_to_rgba(&tp, ctx.tile, marks.as_ref())?;
            let png =
                render::encode_png(&rgba, tp.frame.width_px, tp.frame.height_px, dpi, &tp.name)?;
            Ok((tp.frame, png))
        })
        .collect();
    let textures: Vec<(render::PieceFrame, Vec<u8>)> =
        textures.into_iter().collect::<Result<_>>()?;
    let glb_pieces: Vec<render::GlbPiece> = export
        .iter()
        .zip(&textures)
        .map(|(e, (frame, png))| render::GlbPiece {
            piece: render::ExportPiece { frame: *frame, ..*e },
            png,
        })
        .collect();
    files.push(out.put("garment.glb", &render::garment_glb(&glb_pieces))?);
    stages.finish(s);

    let s = stages.start("preview", 0);
    let png = render::preview_png(ctx.garment, ctx.param, ctx.tile, job.allowance_mm)?;
    files.push(out.put("preview.png", &png)?);
    files.push(out.put(
        "parameterization.json",
        unseam_param::write_parameterization_json(ctx.param).as_bytes(),
    )?);
    files.push(
        out.put("garment.unseam.json", unseam_garment::write_native(ctx.garment).as_bytes())?,
    );
    files.push(out.put("job.toml", job.absolute().to_toml()?.as_bytes())?);
    stages.finish(s);

    let s = stages.start("metrics", 0);
    let metrics = unseam_metrics::evaluate(ctx.garment, ctx.param, ctx.group);
    let metrics_line = unseam_metrics::metrics_summary(&metrics);
    let timings = stages.timings().to_vec();
    let settings = serde_json::json!({
        "job": job,
        "layout": &layout,
    });
    let run =
        unseam_metrics::RunInfo { timings_s: timings, warnings: ctx.warnings.clone(), settings };
    for (rel, bytes) in
        unseam_metrics::report_files(ctx.garment, ctx.param, ctx.group, ctx.tile, &metrics, &run)
    {
        files.push(out.put(&rel, &bytes)?);
    }
    stages.finish(s);
    Ok(Written { layout, files, metrics_line })
}
