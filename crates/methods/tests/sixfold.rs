//! Method `sixfold` on every GarmentCode garment (tests/data/garmentcode), judged by the
//! independent metrics crate: seam C0 ≤ 0.01 mm, no flips, coverage ≥ 99.9 % of the exact piece
//! area, scale median within 10 % of 1, for p6 and p6m at 60 mm. The must-show table of
//! docs/sixfold.md (tiles 30, 60 and 120 mm) and its naive baseline are made by `cargo tables`
//! (crates/tables), whose fast rows `cargo test` compares with the docs.

use std::path::PathBuf;
use unseam_garment::{Garment, load_garment};
use unseam_methods::stages::sixfold::sixfold;
use unseam_methods::{SixfoldError, SixfoldOptions};
use unseam_metrics::evaluate;
use unseam_wallpaper::{Group, GroupName};

const GARMENTS: [&str; 5] = ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"];

fn garment(name: &str) -> Garment {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/garmentcode")
        .join(format!("{name}.json"));
    match load_garment(&path) {
        Ok(loaded) => loaded.garment,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

/// Run the method and the metrics; every must-show target missed.
fn measure(name: &str, group: GroupName, tile_mm: f64) -> Vec<String> {
    let g = garment(name);
    let group = Group::new(group);
    let result = match sixfold(&g, &group, tile_mm, &SixfoldOptions::default()) {
        Ok(r) => r,
        Err(e) => panic!("{name} {} {tile_mm}: {e}", group.name),
    };
    let m = evaluate(&g, &result.parameterization, &group);
    let label = format!("{name} {} {tile_mm} mm", group.name);
    let mut failures = Vec::new();
    if !m.problems.is_empty() {
        failures.push(format!("{label}: {:?}", m.problems));
    }
    let o = &m.overall;
    if o.c0_max_mm > 0.01 {
        failures.push(format!("{label}: seam C0 {} mm", o.c0_max_mm));
    }
    if o.flipped != 0 || o.degenerate != 0 {
        failures.push(format!("{label}: {} flipped, {} degenerate", o.flipped, o.degenerate));
    }
    for p in &m.pieces {
        if p.coverage < 0.999 {
            failures.push(format!("{label}: piece {} coverage {}", p.name, p.coverage));
        }
    }
    let scale = o.scale.as_ref().map_or(f64::NAN, |d| d.median);
    if scale.is_nan() || (scale - 1.0).abs() > 0.1 {
        failures.push(format!("{label}: scale median {scale}"));
    }
    let conformal = o.conformal.as_ref().map_or(f64::NAN, |d| d.p95);
    if !conformal.is_finite() {
        failures.push(format!("{label}: conformal p95 {conformal}"));
    }
    failures
}

/// Measure every (garment, group, tile) and fail with every missed target at once.
fn assert_all(runs: &[(&str, GroupName, f64)]) {
    let failures: Vec<String> =
        runs.iter().flat_map(|&(name, group, tile)| measure(name, group, tile)).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Every garment with p6 and p6m at the mid tile size (the default suite).
#[test]
fn every_garment_p6_and_p6m_at_60_mm() {
    let runs: Vec<(&str, GroupName, f64)> = GARMENTS
        .iter()
        .flat_map(|&n| [(n, GroupName::P6, 60.0), (n, GroupName::P6m, 60.0)])
        .collect();
    assert_all(&runs);
}

#[test]
fn groups_without_the_triangle_tile_are_refused_with_alternatives() {
    let g = garment("tshirt");
    for (name, alternative) in [
        (GroupName::P3, "naive"),
        (GroupName::P31m, "naive"),
        (GroupName::P3m1, "naive"),
        (GroupName::P4, "shape"),
        (GroupName::P4m, "shape"),
        (GroupName::P4g, "shape"),
        (GroupName::Pmm, "naive"),
    ] {
        let err = match sixfold(&g, &Group::new(name), 60.0, &SixfoldOptions::default()) {
            Err(e) => e,
            Ok(_) => panic!("{name} accepted"),
        };
        assert!(matches!(err, SixfoldError::Group { .. }));
        let text = err.to_string();
        assert!(!text.contains('\n'), "one line: {text}");
        assert!(text.contains(alternative) && text.contains(name.as_str()), "{text}");
    }
}

#[test]
fn output_is_deterministic_and_seam_grading_reduces_alignment() {
    let g = garment("tshirt");
    let group = Group::new(GroupName::P6m);
    let opts = SixfoldOptions::default();
    let a = sixfold(&g, &group, 60.0, &opts).map_err(|e| e.to_string());
    let b = sixfold(&g, &group, 60.0, &opts).map_err(|e| e.to_string());
    let (a, b) = (a.expect("runs"), b.expect("runs"));
    assert_eq!(a.parameterization, b.parameterization);
    assert!(
        a.stats.seam_alignment_after < a.stats.seam_alignment_before,
        "alignment {} → {}",
        a.stats.seam_alignment_before,
        a.stats.seam_alignment_after
    );
    assert!(a.stats.curved_triangles_refined > 0);
    // Smoothing improves the triangles the quality mesh made.
    assert!(a.stats.conformal_p95_smoothed < a.stats.conformal_p95_meshed);
}

#[test]
fn the_thesis_scale_control_min_samples_per_segment() {
    let g = garment("tshirt");
    let group = Group::new(GroupName::P6);
    let mut counts = Vec::new();
    for n in [4, 8, 16] {
        let opts = SixfoldOptions {
            min_samples_per_segment: Some(n),
            spacing_factor: 10.0,
            calibrate_scale: false,
            ..SixfoldOptions::default()
        };
        let r = match sixfold(&g, &group, 60.0, &opts) {
            Ok(r) => r,
            Err(e) => panic!("{n}: {e}"),
        };
        let m = evaluate(&g, &r.parameterization, &group);
        assert!(m.overall.c0_max_mm <= 0.01, "{n}: C0 {}", m.overall.c0_max_mm);
        assert_eq!(m.overall.flipped, 0);
        counts.push(r.stats.triangles);
    }
    assert!(counts[0] < counts[1] && counts[1] < counts[2], "{counts:?}");
}

/// The before/after figures of docs/sixfold.md: the tshirt's left back torso at 60 mm, output
/// triangles (fine harmonic patches along curves included) with seam staggering off and at the
/// default, with the measured alignment, written as SVG into target/sixfold-figures (converted to PNG for the docs with
/// `convert -density 150 x.svg x.png`).
#[test]
#[ignore = "writes figures; run with --ignored"]
fn seam_grading_figures() {
    let g = garment("tshirt");
    let group = Group::new(GroupName::P6m);
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/sixfold-figures");
    std::fs::create_dir_all(&dir).expect("figure folder");
    for (label, stagger) in [("before", 0.0), ("after", SixfoldOptions::default().seam_stagger)] {
        let opts = SixfoldOptions { seam_stagger: stagger, ..SixfoldOptions::default() };
        let r = sixfold(&g, &group, 60.0, &opts).map_err(|e| e.to_string()).expect("runs");
        let pi = g.pieces.iter().position(|p| p.name == "left_btorso").expect("piece");
        let pp = &r.parameterization.pieces()[pi];
        let (mut lo, mut hi) = (pp.vertices()[0], pp.vertices()[0]);
        for p in pp.vertices() {
            lo = unseam_geom::Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = unseam_geom::Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        let (w, h) = (hi.x - lo.x + 20.0, hi.y - lo.y + 20.0);
        let mut svg = format!(
            "<svg xmlns='http://www.w3.org/2000/svg' width='{w:.0}' height='{h:.0}' viewBox='0 0 {w:.1} {h:.1}'>\
             <rect width='100%' height='100%' fill='white'/>"
        );
        let xy = |p: unseam_geom::Point| (p.x - lo.x + 10.0, hi.y - p.y + 10.0);
        for t in pp.triangles() {
            let pts: Vec<String> = t
                .iter()
                .map(|&i| {
                    let (x, y) = xy(pp.vertices()[i as usize]);
                    format!("{x:.2},{y:.2}")
                })
                .collect();
            svg += &format!(
                "<polygon points='{}' fill='#f4eefc' stroke='#5b3f99' stroke-width='0.6'/>",
                pts.join(" ")
            );
        }
        svg += &format!(
            "<text x='12' y='22' font-family='sans-serif' font-size='12'>stagger {stagger}: \
             alignment {:.3}</text></svg>",
            r.stats.seam_alignment_after
        );
        std::fs::write(dir.join(format!("sixfold-seam-{label}.svg")), svg).expect("write svg");
    }
}

/// No seam folds the print back (the metrics crate's fold test, which C0 cannot see: a mirror of
/// p6m lying on the seam gives C0 = 0 even when the print is reflected there). The tshirt's
/// 5.6 mm armpit segments folded before short boundary edges got their equilateral apex.
#[test]
fn no_seam_folds_the_print_back_p6m_at_60_mm() {
    let group = Group::new(GroupName::P6m);
    let folded: Vec<String> = GARMENTS
        .iter()
        .flat_map(|&name| {
            let g = garment(name);
            let r = match sixfold(&g, &group, 60.0, &SixfoldOptions::default()) {
                Ok(r) => r,
                Err(e) => panic!("{name}: {e}"),
            };
            let m = evaluate(&g, &r.parameterization, &group);
            assert!(!m.seams.is_empty(), "{name}: no seams measured");
            m.seams
                .iter()
                .filter(|s| s.folded())
                .map(|s| format!("{name} {}: folded fraction {:.3}", s.name, s.folded_fraction))
                .collect::<Vec<_>>()
        })
        .collect();
    assert!(folded.is_empty(), "{}", folded.join("\n"));
}
