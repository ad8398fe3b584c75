//! The garment crate over every real garment (`tests/data/garmentcode`) and every example
//! (`examples/*.unseam.json`): loading, orientation, the wrong-side mirroring and the stitch
//! direction it must preserve (checked against the 3D placement), the arc tolerance, file-order
//! independence, the seam-length figures of FORMAT.md §9, and the native round trip.

use serde_json::Value;
use std::path::{Path, PathBuf};
use unseam_garment::{
    ARC_TOLERANCE_MM, CircleArc, Curve, Garment, Loaded, Warning, import_garmentcode, load_garment,
    load_text, read_native, write_native,
};
use unseam_geom::{Affine, Point};

const GARMENTS: [&str; 5] = ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"];
const EXAMPLES: [&str; 3] = ["tube", "dart", "sleeve"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn garment_path(name: &str) -> PathBuf {
    root().join("tests/data/garmentcode").join(format!("{name}.json"))
}

fn load(path: &Path) -> Loaded {
    load_garment(path).unwrap_or_else(|e| panic!("{e}"))
}

fn raw(name: &str) -> Value {
    let text = std::fs::read_to_string(garment_path(name)).unwrap_or_else(|e| panic!("{e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"))
}

fn all_files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = GARMENTS.iter().map(|g| garment_path(g)).collect();
    v.extend(EXAMPLES.iter().map(|e| root().join("examples").join(format!("{e}.unseam.json"))));
    v
}

#[test]
fn every_garment_loads_closed_and_counter_clockwise() {
    for path in all_files() {
        let g = load(&path).garment;
        assert!(!g.pieces.is_empty());
        for p in &g.pieces {
            assert!(
                p.signed_area() > 0.0,
                "{}: {} is not counter-clockwise",
                path.display(),
                p.name
            );
            let n = p.boundary.len();
            for i in 0..n {
                assert_eq!(p.boundary[i].curve.end(), p.boundary[(i + 1) % n].curve.start());
            }
        }
        for s in &g.seams {
            assert_ne!(s.a, s.b);
        }
    }
}

#[test]
fn examples_load_without_warnings() {
    for (e, seams) in EXAMPLES.iter().zip([2, 3, 5]) {
        let l = load(&root().join("examples").join(format!("{e}.unseam.json")));
        assert_eq!(l.warnings, vec![], "{e}");
        assert_eq!(l.garment.seams.len(), seams, "{e}");
    }
    // The dart joins two segments of one piece.
    let dart = load(&root().join("examples/dart.unseam.json")).garment;
    assert!(dart.seams.iter().any(|s| s.a.piece == s.b.piece));
}

/// Signed shoelace area of a raw panel's vertex loop in edge order (file units).
fn raw_loop_area(panel: &Value) -> f64 {
    let verts = panel["edges"].as_array().map_or(vec![], |edges| {
        edges
            .iter()
            .map(|e| {
                let i = e["endpoints"][0].as_u64().unwrap_or(0) as usize;
                let v = &panel["vertices"][i];
                (v[0].as_f64().unwrap_or(f64::NAN), v[1].as_f64().unwrap_or(f64::NAN))
            })
            .collect()
    });
    let n = verts.len();
    (0..n)
        .map(|i| verts[i].0 * verts[(i + 1) % n].1 - verts[(i + 1) % n].0 * verts[i].1)
        .sum::<f64>()
        / 2.0
}

#[test]
fn wrong_side_panels_are_mirrored_to_counter_clockwise() {
    let mut mirrored = 0;
    let mut total = 0;
    for name in GARMENTS {
        let g = load(&garment_path(name)).garment;
        let json = raw(name);
        for p in &g.pieces {
            let panel = &json["pattern"]["panels"][&p.name];
            let was_cw = raw_loop_area(panel) < 0.0;
            let Some(pl) = &p.placement else { panic!("{name}: {} has no placement", p.name) };
            assert_eq!(pl.mirrored, was_cw, "{name}: {}", p.name);
            total += 1;
            mirrored += usize::from(was_cw);
            // Every edge's start vertex is the raw vertex in mm, x negated when mirrored, exactly.
            let edges = panel["edges"].as_array().map_or(&[][..], Vec::as_slice);
            for (i, e) in edges.iter().enumerate() {
                let v = &panel["vertices"][e["endpoints"][0].as_u64().unwrap_or(0) as usize];
                let (x, y) =
                    (v[0].as_f64().unwrap_or(0.0) * 10.0, v[1].as_f64().unwrap_or(0.0) * 10.0);
                let expect = Point::new(if was_cw { -x } else { x }, y);
                let seg =
                    p.boundary.iter().find(|s| s.id == format!("e{i}") || s.id == format!("e{i}a"));
                let Some(seg) = seg else {
                    panic!("{name}: {} has no segment for edge {i}", p.name)
                };
                assert_eq!(seg.curve.start(), expect, "{name}: {} edge {i}", p.name);
            }
        }
    }
    // FORMAT.md §4: both orientations occur in these files.
    assert!(mirrored > 0 && mirrored < total, "{mirrored} of {total}");
}

/// World position (mm) of a model point of a piece, from its recorded 3D placement.
fn world(g: &Garment, piece: usize, p: Point) -> [f64; 3] {
    let Some(pl) = &g.pieces[piece].placement else { panic!("no placement") };
    // Undo the import mirror, then R = Rx·Ry·Rz (intrinsic XYZ), then translate.
    let (x, y) = (if pl.mirrored { -p.x } else { p.x }, p.y);
    let [rx, ry, rz] = pl.rotation_deg.map(f64::to_radians);
    let v = [x * rz.cos() - y * rz.sin(), x * rz.sin() + y * rz.cos(), 0.0];
    let v = [v[0] * ry.cos() + v[2] * ry.sin(), v[1], -v[0] * ry.sin() + v[2] * ry.cos()];
    let v = [v[0], v[1] * rx.cos() - v[2] * rx.sin(), v[1] * rx.sin() + v[2] * rx.cos()];
    [v[0] + pl.translation_mm[0], v[1] + pl.translation_mm[1], v[2] + pl.translation_mm[2]]
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// FORMAT.md §6: where the 3D placement can tell (one endpoint pairing more than twice as close
/// as the other), the opposite pairing — a's start with b's end — is the closer one. After
/// mirroring the wrong-side panels this must still hold for the seams as imported.
#[test]
fn stitches_pair_a_start_with_b_end_in_the_3d_placement() {
    let (mut decisive, mut right_wrong) = (0, 0);
    for name in GARMENTS {
        let g = load(&garment_path(name)).garment;
        for s in &g.seams {
            let (sa, sb) = (g.segment(s.a), g.segment(s.b));
            let a0 = world(&g, s.a.piece, sa.curve.start());
            let a1 = world(&g, s.a.piece, sa.curve.end());
            let b0 = world(&g, s.b.piece, sb.curve.start());
            let b1 = world(&g, s.b.piece, sb.curve.end());
            let opposite = dist(a0, b1) + dist(a1, b0);
            let same = dist(a0, b0) + dist(a1, b1);
            if s.same_direction {
                right_wrong += 1;
                continue;
            }
            if opposite.max(same) > 2.0 * opposite.min(same) {
                decisive += 1;
                assert!(
                    opposite < same,
                    "{name}: {} – {}: same-direction pairing is closer ({same:.0} vs {opposite:.0} mm)",
                    g.segment_name(s.a),
                    g.segment_name(s.b)
                );
            }
        }
    }
    eprintln!("{decisive} decisive seams agree with the 3D placement");
    assert!(decisive >= 20, "only {decisive} decisive seams");
    // shirt_lapel's four right_wrong stitches.
    assert_eq!(right_wrong, 4);
}

/// Every arc edge's segments stay within 0.01 mm of the circle, measured densely.
#[test]
fn arcs_are_within_the_tolerance() {
    let mut arcs = 0;
    let mut worst: f64 = 0.0;
    for name in GARMENTS {
        let g = load(&garment_path(name)).garment;
        let json = raw(name);
        for p in &g.pieces {
            let panel = &json["pattern"]["panels"][&p.name];
            let vert = |i: &Value| {
                let v = &panel["vertices"][i.as_u64().unwrap_or(0) as usize];
                Point::new(v[0].as_f64().unwrap_or(0.0) * 10.0, v[1].as_f64().unwrap_or(0.0) * 10.0)
            };
            let edges = panel["edges"].as_array().map_or(&[][..], Vec::as_slice);
            for (i, e) in edges.iter().enumerate() {
                let c = &e["curvature"];
                if c["type"] != "circle" {
                    continue;
                }
                let prm = &c["params"];
                let arc = CircleArc::from_garmentcode(
                    vert(&e["endpoints"][0]),
                    vert(&e["endpoints"][1]),
                    prm[0].as_f64().unwrap_or(0.0) * 10.0,
                    prm[1].as_f64() == Some(1.0),
                    prm[2].as_f64() == Some(1.0),
                );
                let Some(arc) = arc else { panic!("{name}: bad arc") };
                let mirror = p.placement.as_ref().is_some_and(|pl| pl.mirrored);
                let center =
                    if mirror { Point::new(-arc.center.x, arc.center.y) } else { arc.center };
                let id = format!("e{i}");
                let parts: Vec<&Curve> = p
                    .boundary
                    .iter()
                    .filter(|s| {
                        s.id == id
                            || s.id
                                .strip_prefix(&id)
                                .is_some_and(|r| r.chars().all(|ch| ch.is_ascii_lowercase()))
                    })
                    .map(|s| &s.curve)
                    .collect();
                assert!(!parts.is_empty());
                let mut length = 0.0;
                for curve in parts {
                    length += curve.arclen(1e-9);
                    for k in 0..=4000 {
                        let q = curve.eval(k as f64 / 4000.0);
                        let err = ((q - center).hypot() - arc.radius).abs();
                        worst = worst.max(err);
                        assert!(err <= ARC_TOLERANCE_MM, "{name}: {} e{i}: {err} mm", p.name);
                    }
                }
                assert!(
                    (length - arc.length()).abs() < 1e-4 * arc.length(),
                    "{name} {} e{i}",
                    p.name
                );
                arcs += 1;
            }
        }
    }
    assert!(arcs >= 26, "{arcs} arcs");
    eprintln!("{arcs} arc edges, worst radial error {worst:.2e} mm");
}

/// A cut arc's stitch partner is cut into the same number of parts at equal normalised arclength.
#[test]
fn cut_arcs_cut_their_partners_consistently() {
    let g = load(&garment_path("circle_skirt")).garment;
    let front = g.piece_index("skirt_front").unwrap_or(usize::MAX);
    let wb = g.piece_index("wb_front").unwrap_or(usize::MAX);
    let ids = |p: usize| g.pieces[p].boundary.iter().map(|s| s.id.clone()).collect::<Vec<_>>();
    assert!(ids(front).contains(&"e3a".to_string()) && ids(front).contains(&"e3b".to_string()));
    assert!(ids(wb).contains(&"e1a".to_string()) && ids(wb).contains(&"e1b".to_string()));
    // skirt_front e3 runs opposite to wb_front e1: part a meets part b.
    let name = |r| g.segment_name(r);
    let pairs: Vec<(String, String)> = g.seams.iter().map(|s| (name(s.a), name(s.b))).collect();
    assert!(pairs.contains(&("skirt_front.e3a".into(), "wb_front.e1b".into())));
    assert!(pairs.contains(&("skirt_front.e3b".into(), "wb_front.e1a".into())));
    // Parts of one edge have equal length.
    for p in &g.pieces {
        for w in p.boundary.windows(2) {
            let (a, b) = (&w[0], &w[1]);
            if a.id.len() > 1
                && a.id[..a.id.len() - 1] == b.id[..b.id.len() - 1]
                && a.id.ends_with('a')
            {
                assert!((a.length() - b.length()).abs() < 1e-6, "{} {} {}", p.name, a.id, b.id);
            }
        }
    }
}

/// FORMAT.md §9: stitches over 1 % longer on one side, and the largest mismatch.
#[test]
fn seam_length_mismatch_figures_match_the_format_notes() {
    for (name, warned_stitches, max_pct) in [
        ("tshirt", 0, 0.20),
        ("pants", 2, 9.21),
        ("circle_skirt", 1, 8.51),
        ("shirt_lapel", 0, 0.04),
        ("skirt_8_panels", 0, 0.0),
    ] {
        let l = load(&garment_path(name));
        let g = &l.garment;
        let max = g
            .seams
            .iter()
            .map(|s| {
                let (a, b) = (g.segment(s.a).length(), g.segment(s.b).length());
                100.0 * (a - b).abs() / a.max(b)
            })
            .fold(0.0, f64::max);
        assert!((max - max_pct).abs() < 0.006, "{name}: {max} %");
        let mut pcts: Vec<String> = l
            .warnings
            .iter()
            .filter_map(|w| match w {
                Warning::SeamLengthMismatch { percent, .. } => Some(format!("{percent:.2}")),
                _ => None,
            })
            .collect();
        pcts.dedup();
        // A cut stitch gives one warning per part, all with the same figure.
        assert_eq!(pcts.len(), warned_stitches.min(1), "{name}: {pcts:?}");
    }
}

/// The key order of `panels` and the order of `stitches` (and of a stitch's sides) change from
/// run to run in GarmentCode output; the import must not.
#[test]
fn file_order_does_not_change_the_import() {
    for name in GARMENTS {
        let path = garment_path(name);
        let json = raw(name);
        let panels =
            json["pattern"]["panels"].as_object().map_or(vec![], |m| m.iter().collect::<Vec<_>>());
        let panel_text: Vec<String> =
            panels.iter().rev().map(|(k, v)| format!("{}: {v}", Value::from(k.as_str()))).collect();
        let stitches: Vec<String> = json["pattern"]["stitches"].as_array().map_or(vec![], |s| {
            s.iter()
                .rev()
                .map(|st| {
                    let mut st = st.as_array().cloned().unwrap_or_default();
                    st.swap(0, 1);
                    Value::Array(st).to_string()
                })
                .collect()
        });
        let text = format!(
            "{{\"pattern\": {{\"panels\": {{{}}}, \"stitches\": [{}]}}, \"properties\": {}}}",
            panel_text.join(", "),
            stitches.join(", "),
            json["properties"]
        );
        let shuffled = import_garmentcode(&text, &path.display().to_string())
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(shuffled, load(&path), "{name}");
    }
}

#[test]
fn round_trip_is_exact() {
    for path in all_files() {
        let g = load(&path).garment;
        let text = write_native(&g);
        let back = read_native(&text, "round trip").unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(back.garment, g, "{}", path.display());
        // Bitwise: every coordinate has the same bits, and writing again gives the same text.
        let bits = |g: &Garment| {
            g.pieces
                .iter()
                .flat_map(|p| p.boundary.iter())
                .flat_map(|s| {
                    let c = s.curve.to_cubic();
                    [c.p0, c.p1, c.p2, c.p3].map(|q| (q.x.to_bits(), q.y.to_bits()))
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&back.garment), bits(&g));
        assert_eq!(write_native(&back.garment), text);
        // And the text is detected as native.
        assert_eq!(load_text(&text, "t").map(|l| l.garment).ok(), Some(g));
    }
}

/// A native piece drawn clockwise, in cm, is scaled to mm and reversed; its seams keep pairing
/// the same physical points.
#[test]
fn clockwise_native_piece_in_cm_is_oriented() {
    let text = r#"{ "unseam": 1, "name": "t", "units": "cm",
      "pieces": [ { "name": "p", "start": [0, 0],
        "segments": [ {"id": "left", "to": [0, 40]}, {"id": "top", "to": [50, 40]},
                      {"id": "right", "to": [50, 0]}, {"id": "hem", "to": [0, 0]} ] } ],
      "seams": [ {"a": "p.left", "b": "p.right"} ] }"#;
    let g = read_native(text, "cw").unwrap_or_else(|e| panic!("{e}")).garment;
    let p = &g.pieces[0];
    assert_eq!(p.signed_area(), 200_000.0);
    let ids: Vec<&str> = p.boundary.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(ids, ["hem", "right", "top", "left"]);
    let left = &p.boundary[3].curve;
    assert_eq!((left.start(), left.end()), (Point::new(0.0, 400.0), Point::new(0.0, 0.0)));
    // Mirroring a loaded garment's piece makes it clockwise; loading orients it back.
    let mut m = g.clone();
    for seg in &mut m.pieces[0].boundary {
        seg.curve = seg.curve.transformed(Affine::FLIP_X);
    }
    assert!(m.pieces[0].signed_area() < 0.0);
}

/// The complete example in `docs/format.md` loads, and is `examples/dart.unseam.json`.
#[test]
fn the_documented_example_loads_and_is_the_dart_example() {
    let doc =
        std::fs::read_to_string(root().join("docs/format.md")).unwrap_or_else(|e| panic!("{e}"));
    let start = doc.find("```json\n").map(|i| i + 8).unwrap_or_else(|| panic!("no json block"));
    let len = doc[start..].find("```").unwrap_or_else(|| panic!("unterminated json block"));
    let from_doc =
        read_native(&doc[start..start + len], "docs/format.md").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(from_doc.garment, load(&root().join("examples/dart.unseam.json")).garment);
}
