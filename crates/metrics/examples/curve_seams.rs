//! C0 on the exact seam curves against the boundary chords' sagitta: meshes each garment given
//! on the command line at the default spacing with no sagitta bound and with a few bounds
//! (`unseam_mesh::mesh_garment_within_sagitta`), runs method `shape` (p4g, 60 mm tiles) on each
//! mesh, and prints vertex counts, times, the boundary fidelity and the worst curve C0.
//!
//! `cargo run --release -p unseam-metrics --example curve_seams -- GARMENT.json…`
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::Instant;
use unseam_mesh::{MeshOptions, mesh_garment_within_sagitta};
use unseam_methods::ShapeOptions;
use unseam_metrics::evaluate;
use unseam_wallpaper::{Group, GroupName};

fn main() {
    let group = Group::new(GroupName::P4g);
    println!(
        "garment | sagitta mm | boundary vertices | vertices | triangles | mesh s | shape s | boundary max mm | seam C0 max mm | curve C0 max mm | worst seam"
    );
    for path in std::env::args().skip(1) {
        let garment =
            unseam_garment::load_garment(std::path::Path::new(&path)).expect("garment").garment;
        for bound in [None, Some(0.05), Some(0.025), Some(0.0125)] {
            let opts = MeshOptions::default();
            let t0 = Instant::now();
            let mesh = mesh_garment_within_sagitta(&garment, &opts, bound).expect("mesh");
            let mesh_s = t0.elapsed().as_secs_f64();
            let t1 = Instant::now();
            let shape = unseam_methods::stages::shape::shape_on_mesh(
                &garment,
                &mesh,
                &group,
                60.0,
                &ShapeOptions::default(),
            );
            let shape_s = t1.elapsed().as_secs_f64();
            let Ok(result) = shape else {
                println!("{} | {bound:?} | shape failed", garment.name);
                continue;
            };
            let m = evaluate(&garment, &result.parameterization, &group);
            let boundary: usize = mesh.pieces.iter().map(|p| p.boundary.len()).sum();
            let vertices: usize = mesh.pieces.iter().map(|p| p.vertices.len()).sum();
            let triangles: usize = mesh.pieces.iter().map(|p| p.triangles.len()).sum();
            let worst =
                m.seams.iter().max_by(|a, b| a.curve_c0_max_mm.total_cmp(&b.curve_c0_max_mm));
            println!(
                "{} | {} | {boundary} | {vertices} | {triangles} | {mesh_s:.2} | {shape_s:.2} | {:.4} | {:.4} | {:.4} | {}",
                garment.name,
                bound.map_or("none".to_string(), |b| b.to_string()),
                m.overall.boundary_max_mm,
                m.overall.c0_max_mm,
                m.overall.curve_c0_max_mm,
                worst.map_or("-".into(), |w| w.name.clone()),
            );
        }
    }
}
