//! Cross-field stages of method `crossfield` (thesis 6.1–6.3) on every GarmentCode garment
//! (tests/data/garmentcode): corners, singularities (Poincaré–Hopf per piece), separatrices
//! (ends on the exact boundary or at a singularity, field-aligned), mesh independence.
//! The per-piece table of docs/crossfield.md (harmonic, Ginzburg–Landau and the default field) is
//! made by `cargo tables` (crates/tables).

use std::path::PathBuf;
use std::sync::OnceLock;
use unseam_garment::{ARCLEN_ACCURACY_MM, Garment, load_garment};
use unseam_methods::stages::crossfield::{
    PieceCrossField, StreamEnd, garment_cross_fields, trace_streamline,
};
use unseam_methods::{FieldKind, FieldOptions};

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

fn fields(g: &Garment, kind: FieldKind, spacing_mm: f64) -> Vec<PieceCrossField> {
    match garment_cross_fields(g, &FieldOptions { spacing_mm, kind }) {
        Ok(f) => f,
        Err(e) => panic!("{}: {e}", g.name),
    }
}

/// Distance from p to the piece's sampled boundary polygon (mm).
fn boundary_distance(f: &PieceCrossField, p: unseam_geom::Point) -> f64 {
    let v = &f.field.vertices;
    let nb = f.field.boundary.len();
    (0..nb)
        .map(|k| {
            let a = v[k];
            let b = v[(k + 1) % nb];
            let e = b - a;
            let u = ((p - a).dot(e) / e.hypot2()).clamp(0.0, 1.0);
            (a + e * u).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The default (Auto) fields of every garment at 5 mm, computed once.
fn auto_fields() -> &'static Vec<(Garment, Vec<PieceCrossField>)> {
    static CELL: OnceLock<Vec<(Garment, Vec<PieceCrossField>)>> = OnceLock::new();
    CELL.get_or_init(|| {
        GARMENTS
            .iter()
            .map(|name| {
                let g = garment(name);
                let f = fields(&g, FieldKind::Auto, 5.0);
                (g, f)
            })
            .collect()
    })
}

fn poincare_hopf(g: &Garment, fs: &[PieceCrossField], kind: FieldKind) {
    assert_eq!(fs.len(), g.pieces.len());
    for (pi, f) in fs.iter().enumerate() {
        let name = &g.pieces[pi].name;
        let valence: i32 = f.corners.iter().map(|c| c.valence).sum();
        let index: i32 = f.singularities.iter().map(|s| s.index_quarters).sum();
        assert_eq!(f.diagnostics.boundary_winding, 4 - valence, "{} {name} {kind:?}", g.name);
        assert_eq!(index, 4 - valence, "{} {name} {kind:?}: Poincaré–Hopf", g.name);
        assert_eq!(f.diagnostics.corner_singularities_omitted, 0, "{} {name}", g.name);
        assert_eq!(f.diagnostics.cancelled_pairs, 0, "{} {name}", g.name);
        assert!(f.singularities.iter().all(|s| s.index_quarters.abs() == 1), "{} {name}", g.name);
    }
}

#[test]
fn poincare_hopf_on_every_piece_default_field() {
    for (g, fs) in auto_fields() {
        poincare_hopf(g, fs, FieldKind::Auto);
    }
}

#[test]
fn poincare_hopf_on_every_piece_harmonic_and_ginzburg_landau() {
    for name in GARMENTS {
        let g = garment(name);
        for kind in [FieldKind::Harmonic, FieldKind::GinzburgLandau] {
            poincare_hopf(&g, &fields(&g, kind, 5.0), kind);
        }
    }
}

fn is_torso(name: &str) -> bool {
    name.ends_with("torso")
}

#[test]
fn tshirt_torso_pieces_have_two_negative_quarter_singularities_and_sleeves_none() {
    let (g, fs) = &auto_fields()[0];
    assert_eq!(g.pieces.len(), 8, "the tshirt has 8 pieces");
    for (pi, f) in fs.iter().enumerate() {
        let name = &g.pieces[pi].name;
        let q: Vec<i32> = f.singularities.iter().map(|s| s.index_quarters).collect();
        if is_torso(name) {
            assert_eq!(q, vec![-1, -1], "{name}");
            assert_eq!(f.separatrices.len(), 10, "{name}");
            for s in &f.singularities {
                assert!(
                    boundary_distance(f, s.point) > 20.0,
                    "{name}: singularity at {:?}",
                    s.point
                );
            }
        } else {
            assert!(q.is_empty(), "{name}: {q:?}");
        }
    }
}

#[test]
fn circle_skirt_default_field_needs_no_singularity() {
    let (g, fs) = &auto_fields()[2];
    for (pi, f) in fs.iter().enumerate() {
        assert_eq!(f.diagnostics.kind, Some(FieldKind::AngleBased), "{}", g.pieces[pi].name);
        assert!(f.singularities.is_empty(), "{}", g.pieces[pi].name);
        // Angle-based: unit crosses everywhere, no magnitude decay.
        assert!(f.field.z.iter().all(|z| (z.hypot() - 1.0).abs() < 1e-9));
    }
}

#[test]
fn every_separatrix_ends_on_the_exact_boundary_or_a_singularity() {
    for (g, fs) in auto_fields() {
        for (pi, f) in fs.iter().enumerate() {
            let piece = &g.pieces[pi];
            assert_eq!(f.diagnostics.unfinished_separatrices, 0, "{}", piece.name);
            for l in &f.separatrices {
                let first = l.points[0];
                let last = l.points[l.points.len() - 1];
                match l.start {
                    StreamEnd::Singularity(i) => assert_eq!(first, f.singularities[i].point),
                    StreamEnd::Corner(i) => assert_eq!(first, f.corners[i].point),
                    StreamEnd::Boundary { .. } => {
                        panic!("{}: separatrix from the boundary", piece.name)
                    }
                }
                match l.end {
                    StreamEnd::Boundary { segment, s } => {
                        assert!((0.0..=1.0).contains(&s));
                        let exact = piece.boundary[segment]
                            .curve
                            .point_at_normalized_arclen(s, ARCLEN_ACCURACY_MM);
                        let d = exact.distance(last);
                        assert!(d < 1e-6, "{} {}: end {d} mm off the curve", g.name, piece.name);
                    }
                    StreamEnd::Singularity(i) => assert_eq!(last, f.singularities[i].point),
                    StreamEnd::Corner(i) => assert_eq!(last, f.corners[i].point),
                }
            }
        }
    }
}

#[test]
fn separatrix_count_per_singularity_is_four_minus_index() {
    for (g, fs) in auto_fields() {
        for (pi, f) in fs.iter().enumerate() {
            for (i, s) in f.singularities.iter().enumerate() {
                let me = StreamEnd::Singularity(i);
                let n = f.separatrices.iter().filter(|l| l.start == me).count()
                    + f.separatrices.iter().filter(|l| l.end == me).count();
                assert_eq!(n as i32, 4 - s.index_quarters, "{} {}", g.name, g.pieces[pi].name);
            }
            assert!(f.diagnostics.fallback_directions.is_empty(), "{}", g.pieces[pi].name);
            // Reflex corners emit 1 − valence each (minus those kept from the singularity that
            // the same line reaches); nothing else starts on a corner.
            for (i, c) in f.corners.iter().enumerate() {
                let starts =
                    f.separatrices.iter().filter(|l| l.start == StreamEnd::Corner(i)).count();
                let ends = f.separatrices.iter().filter(|l| l.end == StreamEnd::Corner(i)).count();
                let want = if c.valence < 0 { (1 - c.valence) as usize } else { 0 };
                assert!(starts <= want, "{} {} corner {i}", g.name, g.pieces[pi].name);
                assert!(starts + ends >= want, "{} {} corner {i}", g.name, g.pieces[pi].name);
            }
        }
    }
}

/// Angle (degrees) between direction d and the nearest arm of the cross z.
fn arm_angle_deg(z: unseam_geom::Vec2, d: unseam_geom::Vec2) -> f64 {
    let arm = z.y.atan2(z.x) / 4.0;
    let a = d.y.atan2(d.x) - arm;
    let q = std::f64::consts::FRAC_PI_2;
    let r = a.rem_euclid(q);
    r.min(q - r).to_degrees()
}

/// z at p by linear interpolation in the containing triangle.
fn field_at(f: &PieceCrossField, p: unseam_geom::Point) -> Option<unseam_geom::Vec2> {
    let v = &f.field.vertices;
    f.field.triangles.iter().find_map(|t| {
        let [a, b, c] = t.map(|i| v[i as usize]);
        let d = (b - a).cross(c - a);
        let l1 = (c - b).cross(p - b) / d;
        let l2 = (a - c).cross(p - c) / d;
        let l3 = 1.0 - l1 - l2;
        (l1 >= 0.0 && l2 >= 0.0 && l3 >= 0.0).then(|| {
            let z = t.map(|i| f.field.z[i as usize]);
            z[0] * l1 + z[1] * l2 + z[2] * l3
        })
    })
}

#[test]
fn separatrices_follow_the_cross_field() {
    let mut checked = 0;
    let mut worst: f64 = 0.0;
    for (g, fs) in auto_fields() {
        for (pi, f) in fs.iter().enumerate() {
            for l in &f.separatrices {
                for w in l.points.windows(2).step_by(20) {
                    let mid = w[0].midpoint(w[1]);
                    let away = f.singularities.iter().all(|s| s.point.distance(mid) > 5.0)
                        && f.corners.iter().all(|c| c.point.distance(mid) > 5.0)
                        && boundary_distance(f, mid) > 1.0;
                    if !away {
                        continue;
                    }
                    let Some(z) = field_at(f, mid) else { continue };
                    let a = arm_angle_deg(z, w[1] - w[0]);
                    worst = worst.max(a);
                    assert!(
                        a < 2.0,
                        "{} {}: {a}° off the field at {mid:?}",
                        g.name,
                        g.pieces[pi].name
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 100, "only {checked} samples");
    println!("field alignment: worst {worst:.3}° over {checked} samples");
}

#[test]
fn singularity_positions_do_not_depend_on_the_mesh() {
    let g = garment("tshirt");
    let fine = fields(&g, FieldKind::Auto, 3.0);
    let (_, coarse) = &auto_fields()[0];
    for (pi, piece) in g.pieces.iter().enumerate() {
        if !is_torso(&piece.name) {
            continue;
        }
        assert_eq!(fine[pi].singularities.len(), coarse[pi].singularities.len(), "{}", piece.name);
        for s in &coarse[pi].singularities {
            let d = fine[pi]
                .singularities
                .iter()
                .filter(|t| t.index_quarters == s.index_quarters)
                .map(|t| t.point.distance(s.point))
                .fold(f64::INFINITY, f64::min);
            println!("{}: singularity moves {d:.3} mm between 5 and 3 mm spacing", piece.name);
            assert!(d < 0.5, "{}: singularity moves {d} mm between 5 and 3 mm spacing", piece.name);
        }
    }
}

#[test]
fn harmonic_keeps_singularities_further_from_the_boundary_than_ginzburg_landau() {
    let g = garment("tshirt");
    let h = fields(&g, FieldKind::Harmonic, 5.0);
    let gl = fields(&g, FieldKind::GinzburgLandau, 5.0);
    for (pi, piece) in g.pieces.iter().enumerate() {
        let min_d = |f: &PieceCrossField| {
            f.singularities
                .iter()
                .map(|s| boundary_distance(f, s.point))
                .fold(f64::INFINITY, f64::min)
        };
        if is_torso(&piece.name) {
            assert!(min_d(&h[pi]) > min_d(&gl[pi]) + 5.0, "{}", piece.name);
        }
    }
}

#[test]
fn trace_streamline_from_a_seam_point_crosses_the_sleeve_to_the_exact_boundary() {
    let (g, fs) = &auto_fields()[0];
    let pi = g.pieces.iter().position(|p| p.name == "left_sleeve_f").unwrap_or(2);
    let piece = &g.pieces[pi];
    let f = &fs[pi];
    let mut traced = 0;
    for (segment, seg) in piece.boundary.iter().enumerate() {
        for s in [0.3, 0.5, 0.7] {
            let t = seg.curve.param_at_arclen(s * seg.length(), ARCLEN_ACCURACY_MM);
            let start = seg.curve.eval(t);
            let tangent = seg.curve.deriv(t);
            let inward = unseam_geom::Vec2::new(-tangent.y, tangent.x);
            let start_end = StreamEnd::Boundary { segment, s };
            let Some(l) = trace_streamline(g, pi, f, start, start_end, inward) else {
                panic!("{}: no streamline from segment {segment} at s = {s}", piece.name);
            };
            assert_eq!(l.start, start_end);
            assert_eq!(l.points[0], start);
            let last = l.points[l.points.len() - 1];
            match l.end {
                StreamEnd::Boundary { segment: e, s: se } => {
                    let exact =
                        piece.boundary[e].curve.point_at_normalized_arclen(se, ARCLEN_ACCURACY_MM);
                    assert!(exact.distance(last) < 1e-6, "{}", piece.name);
                    assert!(last.distance(start) > 20.0, "{}: ended next to its start", piece.name);
                }
                StreamEnd::Corner(c) => assert_eq!(last, f.corners[c].point),
                StreamEnd::Singularity(_) => panic!("{}: a sleeve has no singularity", piece.name),
            }
            traced += 1;
        }
    }
    assert!(traced >= 12);
}

#[test]
fn trace_streamline_rejects_a_zero_direction_and_a_bad_piece() {
    let (g, fs) = &auto_fields()[0];
    let f = &fs[0];
    let p = f.field.vertices[f.field.vertices.len() - 1];
    let end = StreamEnd::Boundary { segment: 0, s: 0.5 };
    assert!(trace_streamline(g, 0, f, p, end, unseam_geom::Vec2::ZERO).is_none());
    assert!(trace_streamline(g, 99, f, p, end, unseam_geom::Vec2::new(1.0, 0.0)).is_none());
}

/// An L-shaped piece: five convex corners and one reflex corner at (100, 100).
fn l_shape() -> Garment {
    use unseam_garment::{Curve, Piece, Segment};
    use unseam_geom::{Line, Point};
    let p =
        [(0.0, 0.0), (200.0, 0.0), (200.0, 100.0), (100.0, 100.0), (100.0, 200.0), (0.0, 200.0)]
            .map(Point::from);
    let boundary = (0..6)
        .map(|i| Segment {
            id: format!("s{i}"),
            curve: Curve::Line(Line::new(p[i], p[(i + 1) % 6])),
        })
        .collect();
    Garment { name: "l_shape".into(), pieces: vec![Piece::new("l", boundary)], seams: Vec::new() }
}

#[test]
fn reflex_corner_emits_two_separatrices_continuing_its_segments() {
    let g = l_shape();
    let fs = fields(&g, FieldKind::Auto, 5.0);
    let f = &fs[0];
    let valences: Vec<i32> = f.corners.iter().map(|c| c.valence).collect();
    assert_eq!(valences, vec![1, 1, 1, -1, 1, 1]);
    assert!(f.singularities.is_empty());
    assert_eq!(f.separatrices.len(), 2);
    let mut ends: Vec<(usize, f64)> = f
        .separatrices
        .iter()
        .map(|l| {
            assert_eq!(l.start, StreamEnd::Corner(3));
            match l.end {
                StreamEnd::Boundary { segment, s } => (segment, s),
                e => panic!("separatrix ends at {e:?}"),
            }
        })
        .collect();
    ends.sort_by_key(|e| e.0);
    // Straight on along s2 (leftwards) to the left edge s5 at y = 100 (s = 0.5), and back along
    // s3 (downwards) to the bottom edge s0 at x = 100 (s = 0.5).
    assert_eq!(ends.iter().map(|e| e.0).collect::<Vec<_>>(), vec![0, 5]);
    for (_, s) in ends {
        assert!((s - 0.5).abs() * 200.0 < 0.05, "end {} mm off", (s - 0.5).abs() * 200.0);
    }
}
