//! Method `shape` (issue 7): the exact integer solvers against brute force, then the whole method
//! on the shared GarmentCode garments, judged by `unseam_metrics::evaluate`.

use proptest::prelude::*;
use std::path::PathBuf;
use unseam_garment::{Garment, load_garment};
use unseam_methods::shape::dense::SymMatrix;
use unseam_methods::shape::lattice_search::{
    SearchBudget, Solver, closest_lattice_point, objective,
};
use unseam_methods::shape::least_squares::{Row, evaluate, solve_mixed};
use unseam_methods::shape::rotation::{RotationEdge, sync_rotations};
use unseam_methods::shape::{SeamMode, ShapeOptions, shape};
use unseam_wallpaper::{Group, GroupName};

fn garment(name: &str) -> Garment {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/garmentcode")
        .join(format!("{name}.json"));
    match load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

const GARMENTS: [&str; 5] = ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"];

/// The tile size at which the garment spans about `tiles` tiles across (widest piece extent
/// summed over pieces laid side by side would overstate; the thesis scales the whole pattern, so
/// we use the largest piece width).
fn tile_for(g: &Garment, tiles: f64) -> f64 {
    let width = g
        .pieces
        .iter()
        .map(|p| {
            let (a, b) = p.bounding_box();
            (b.x - a.x).max(b.y - a.y)
        })
        .fold(0.0, f64::max);
    width / tiles
}

#[test]
#[ignore = "prints the measurement table of docs/shape.md"]
fn measurement_table() {
    for name in GARMENTS {
        let g = garment(name);
        for group in [GroupName::P4, GroupName::P4m, GroupName::P4g] {
            for tiles in [1.0, 5.0, 20.0] {
                for seams in [SeamMode::Transfer, SeamMode::Fixed] {
                    let grp = Group::new(group);
                    let tile = tile_for(&g, tiles);
                    let opts = ShapeOptions { seams, allow_folds: true, ..ShapeOptions::default() };
                    match shape(&g, &grp, tile, &opts) {
                        Ok(r) => {
                            let m = unseam_metrics::evaluate(&g, &r.parameterization, &grp);
                            let rep = &r.report;
                            println!(
                                "{name:15} {group:4} {tiles:3} {seams:?} c0={:.4} c1={:.3} flips={} folds1={} corners {}→{} conf_p95={:.3} rot={:?} {:.2}° {:.3}s trans={:?} int={} cones={} {:.3}s move={:.1}mm harm={} {:.3}s unmatched={}",
                                m.overall.c0_max_mm,
                                m.overall.c1_mean,
                                m.overall.flipped,
                                rep.folds_first_solve,
                                rep.corner_violations_boundary,
                                rep.corner_violations_final,
                                m.overall.conformal.as_ref().map_or(f64::NAN, |d| d.p95),
                                rep.rotation.solver,
                                rep.rotation.rms_residual_deg,
                                rep.rotation.seconds,
                                rep.translation.solver,
                                rep.translation.integers,
                                rep.translation.cones,
                                rep.translation.seconds,
                                rep.max_corner_move_mm,
                                rep.harmonic_unknowns,
                                rep.harmonic_seconds,
                                rep.unmatched_seams.len(),
                            );
                        }
                        Err(e) => println!("{name:15} {group:4} {tiles:3} {seams:?} ERROR {e}"),
                    }
                }
            }
        }
    }
}
