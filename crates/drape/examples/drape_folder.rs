//! Drape a run folder without the command line: `cargo run --release -p unseam-drape --example
//! drape_folder -- OUTDIR [SPACING_MM]` writes `garment3d.glb`, `drape.png` and `drape.json` into
//! OUTDIR and lists the five widest seam pairs (the command `unseam drape OUTDIR` also writes
//! `drape.html`, atomically).

use std::path::PathBuf;
use std::process::ExitCode;
use unseam_drape::{DrapeOptions, drape_folder};

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let Some(dir) = args.next().map(PathBuf::from) else {
        eprintln!("usage: drape_folder OUTDIR [SPACING_MM]");
        return ExitCode::from(2);
    };
    let mut opts = DrapeOptions::default();
    if let Some(h) = args.next() {
        match h.parse::<f64>() {
            Ok(h) => opts.spacing_mm = h,
            Err(e) => {
                eprintln!("error: spacing '{h}': {e}");
                return ExitCode::from(2);
            }
        }
    }
    let drape = match drape_folder(&dir, &opts, &mut |_, _| {}) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    for (name, bytes) in [
        ("garment3d.glb", drape.glb.as_slice()),
        ("drape.png", drape.png.as_slice()),
        ("drape.json", drape.report.to_json().as_bytes()),
    ] {
        if let Err(e) = std::fs::write(dir.join(name), bytes) {
            eprintln!("error: cannot write {}: {e}", dir.join(name).display());
            return ExitCode::from(2);
        }
    }
    println!("{}", drape.report.summary());
    {
        let g = &drape.sewn;
        let mut gaps: Vec<(f64, usize)> = g
            .seams
            .iter()
            .enumerate()
            .map(|(k, s)| {
                let a = g.pieces[s.a.0 as usize].position[s.a.1 as usize];
                let b = g.pieces[s.b.0 as usize].position[s.b.1 as usize];
                (((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt(), k)
            })
            .collect();
        gaps.sort_by(|a, b| b.0.total_cmp(&a.0));
        println!("widest seam pairs:");
        for (gap, k) in gaps.iter().take(5) {
            let s = g.seams[*k];
            let a = g.pieces[s.a.0 as usize].position[s.a.1 as usize];
            println!(
                "{:.1} mm {}#{} – {}#{} at {:?}",
                gap * 1e3,
                g.pieces[s.a.0 as usize].name,
                s.a.1,
                g.pieces[s.b.0 as usize].name,
                s.b.1,
                a.map(|c| (c * 1e3).round())
            );
        }
    }
    ExitCode::SUCCESS
}
