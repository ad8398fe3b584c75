//! Method `crossfield` (issue 8) on the shared GarmentCode garments, judged by
//! `unseam_metrics::evaluate` (seam and in-piece continuity modulo the group, flips), plus the
//! layout's own invariants (every face four-sided, every seam's streamline ends paired).
//!
//! The tables of docs/crossfield.md (per piece singularities, patches, quads; distortion beside
//! `shape` and `naive`; size rules) are made by `cargo tables` (crates/tables).

use std::path::PathBuf;
use unseam_garment::{Garment, load_garment};
use unseam_methods::CrossfieldOptions;
use unseam_methods::stages::crossfield::crossfield;
use unseam_metrics::{Metrics, evaluate};
use unseam_wallpaper::{Group, GroupName};

fn garment(name: &str) -> Garment {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    // GarmentCode garments by name; the hand-written examples as `examples/<name>`.
    let path = match name.strip_prefix("examples/") {
        Some(e) => root.join("examples").join(format!("{e}.unseam.json")),
        None => root.join("tests/data/garmentcode").join(format!("{name}.json")),
    };
    match load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

const TILE_MM: f64 = 60.0;
const GROUPS: [GroupName; 3] = [GroupName::P4, GroupName::P4m, GroupName::P4g];

/// The properties every p4-family run must have, on a garment whose layout is all quads.
fn assert_continuous(name: &str, group: GroupName) -> Metrics {
    let g = garment(name);
    let grp = Group::new(group);
    let r = match crossfield(&g, &grp, TILE_MM, &CrossfieldOptions::default()) {
        Ok(r) => r,
        Err(e) => panic!("{name} {group}: {e}"),
    };
    for p in &r.report.pieces {
        assert!(
            p.not_quads.is_empty(),
            "{name}: piece {} has faces that are not four-sided: {:?}",
            p.name,
            p.not_quads
        );
        assert!(p.patches > 0 && p.quads > 0, "{name}: piece {} has no patch", p.name);
    }
    assert!(
        r.report.alignment.unmatched.is_empty(),
        "{name}: unpaired seam ends {:?}",
        r.report.alignment.unmatched
    );
    let m = evaluate(&g, &r.parameterization, &grp);
    assert!(m.problems.is_empty(), "{name} {group}: {:?}", m.problems);
    assert!(m.overall.c0_max_mm <= 0.01, "{name} {group}: seam C0 {} mm", m.overall.c0_max_mm);
    assert!(
        m.overall.cut_c0_max_mm <= 0.01,
        "{name} {group}: in-piece C0 {} mm",
        m.overall.cut_c0_max_mm
    );
    assert_eq!(m.overall.flipped, 0, "{name} {group}: flipped triangles");
    assert!(m.overall.coverage > 0.999, "{name} {group}: coverage {}", m.overall.coverage);
    let folded: Vec<&str> =
        m.seams.iter().filter(|s| s.folded()).map(|s| s.name.as_str()).collect();
    assert!(folded.is_empty(), "{name} {group}: folded seams {folded:?}");
    m
}

#[test]
fn tshirt_is_continuous_under_p4_p4m_p4g() {
    for group in GROUPS {
        assert_continuous("tshirt", group);
    }
}

#[test]
fn pants_are_continuous_under_p4_p4m_p4g() {
    for group in GROUPS {
        assert_continuous("pants", group);
    }
}

#[test]
fn skirts_are_continuous_under_p4_p4m_p4g() {
    for name in ["skirt_8_panels", "circle_skirt"] {
        for group in GROUPS {
            assert_continuous(name, group);
        }
    }
}

/// The hand-written examples: a tube (one piece sewn to itself), a dart, and a sleeve whose
/// underarm seam joins the sleeve to itself (a streamline end 1.2 mm from a joint used to leave
/// that seam unpaired).
#[test]
fn hand_written_examples_are_continuous() {
    for name in ["examples/tube", "examples/dart", "examples/sleeve"] {
        let m = assert_continuous(name, GroupName::P4);
        assert!(
            m.overall.degenerate_area_fraction < 0.03,
            "{name}: {}",
            m.overall.degenerate_area_fraction
        );
    }
}

/// A tile larger than the pieces: collapsing may smear at most 3 % of any piece.
#[test]
fn a_huge_tile_smears_little() {
    let g = garment("tshirt");
    let grp = Group::new(GroupName::P4);
    let r = crossfield(&g, &grp, 300.0, &CrossfieldOptions::default()).expect("layout");
    let m = evaluate(&g, &r.parameterization, &grp);
    assert!(m.overall.c0_max_mm <= 0.01, "{}", m.overall.c0_max_mm);
    for p in &m.pieces {
        assert!(
            p.degenerate_area_mm2 <= 0.0301 * p.piece_area_mm2,
            "{}: {} of {}",
            p.name,
            p.degenerate_area_mm2,
            p.piece_area_mm2
        );
    }
}

/// shirt_lapel: its collar fronts are triangles with a 28° tip (a double corner: a patch with a
/// degenerate side), and four right-to-wrong collar seams. Under p4m (mirror in the seam's grid
/// line) and p4g (collar printed mirrored) everything is continuous; under p4 (no reflections)
/// exactly those four seams are reported and measured as folded, the rest continuous.
#[test]
fn shirt_lapel_is_continuous_under_p4m_p4g_and_names_its_right_to_wrong_seams_under_p4() {
    assert_continuous("shirt_lapel", GroupName::P4m);
    let m = assert_continuous_but_right_to_wrong("shirt_lapel", GroupName::P4g);
    assert_eq!(m, 0);
    assert_eq!(assert_continuous_but_right_to_wrong("shirt_lapel", GroupName::P4), 4);
}

/// Like [`assert_continuous`] except on right-to-wrong seams; returns how many of those fold.
fn assert_continuous_but_right_to_wrong(name: &str, group: GroupName) -> usize {
    let g = garment(name);
    let grp = Group::new(group);
    let r = crossfield(&g, &grp, TILE_MM, &CrossfieldOptions::default()).expect("layout");
    assert!(
        r.report.pieces.iter().all(|p| p.not_quads.is_empty()),
        "{name} {group}: not four-sided"
    );
    let right_to_wrong: Vec<String> = g
        .seams
        .iter()
        .filter(|s| s.same_direction)
        .map(|s| format!("{}~{}", g.segment_name(s.a), g.segment_name(s.b)))
        .collect();
    assert_eq!(right_to_wrong.len(), 4);
    let expected: Vec<String> =
        if group == GroupName::P4 { right_to_wrong.clone() } else { Vec::new() };
    assert_eq!(r.report.folded_seams, expected, "{group}");
    let m = evaluate(&g, &r.parameterization, &grp);
    assert!(m.problems.is_empty(), "{:?}", m.problems);
    assert_eq!(m.overall.flipped, 0);
    assert!(m.overall.cut_c0_max_mm <= 0.01);
    assert!(m.overall.coverage > 0.999);
    for s in m.seams.iter().filter(|s| !right_to_wrong.contains(&s.name)) {
        assert!(s.c0_max_mm <= 0.01 && !s.folded(), "{group}: {} {} mm", s.name, s.c0_max_mm);
    }
    m.seams.iter().filter(|s| s.folded()).count()
}

/// Collapsing sliver line groups (beyond thesis ch. 7) raises the smallest quad on the tshirt
/// while keeping everything continuous.
#[test]
fn collapsing_slivers_raises_the_smallest_quad() {
    let g = garment("tshirt");
    let grp = Group::new(GroupName::P4);
    let on = crossfield(&g, &grp, TILE_MM, &CrossfieldOptions::default()).expect("layout");
    let off = crossfield(
        &g,
        &grp,
        TILE_MM,
        &CrossfieldOptions { collapse_slivers: false, ..Default::default() },
    )
    .expect("layout");
    assert!(on.report.collapsed_groups > 0);
    assert_eq!(off.report.collapsed_groups, 0);
    assert_eq!(on.report.quad_side_thesis_mm, off.report.quad_side_mm);
    assert!(
        on.report.quad_side_mm.0 > 2.0 * off.report.quad_side_mm.0,
        "{:?} vs {:?}",
        on.report.quad_side_mm,
        off.report.quad_side_mm
    );
}
