//! Drawing a piece clockwise changes nothing: every shared garment and every example, each of its
//! pieces redrawn clockwise in the native text (segment order reversed, each segment's `to` and
//! control points swapped accordingly), loads into the very same garment — the same segments,
//! bit for bit, and the same seams by segment name. Since every method is a function of the
//! garment, the parameterization is the same too (`tests/cli/garment.rs` checks a run end to end).

use serde_json::{Value, json};
use std::path::PathBuf;
use unseam_garment::{Garment, load_garment, load_text, write_native};

const GARMENTS: [&str; 5] = ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"];
const EXAMPLES: [&str; 3] = ["tube", "dart", "sleeve"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn files() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = GARMENTS
        .iter()
        .map(|g| root().join("tests/data/garmentcode").join(format!("{g}.json")))
        .collect();
    v.extend(EXAMPLES.iter().map(|e| root().join("examples").join(format!("{e}.unseam.json"))));
    v
}

/// The native text with every piece's loop drawn the other way round. Segment k runs from P_k to
/// P_{k+1} (P_0 = `start` = P_n); the reversed loop starts at P_0 and visits segments n−1 … 0,
/// segment k now running to P_k with its control points swapped.
fn redraw_reversed(native: &str) -> String {
    let mut v: Value = serde_json::from_str(native).unwrap_or_else(|e| panic!("{e}"));
    let Some(pieces) = v["pieces"].as_array_mut() else { panic!("no pieces") };
    for piece in pieces {
        let start = piece["start"].clone();
        let segs = piece["segments"].as_array().cloned().unwrap_or_default();
        let n = segs.len();
        let point = |k: usize| if k == 0 { start.clone() } else { segs[k - 1]["to"].clone() };
        let reversed: Vec<Value> = (0..n)
            .rev()
            .map(|k| {
                let s = &segs[k];
                let mut out = json!({"id": s["id"], "to": point(k)});
                if s.get("c1").is_some() {
                    out["c1"] = s["c2"].clone();
                    out["c2"] = s["c1"].clone();
                }
                out
            })
            .collect();
        piece["segments"] = Value::Array(reversed);
    }
    serde_json::to_string_pretty(&v).unwrap_or_else(|e| panic!("{e}"))
}

fn seam_names(g: &Garment) -> Vec<(String, String, bool)> {
    g.seams.iter().map(|s| (g.segment_name(s.a), g.segment_name(s.b), s.same_direction)).collect()
}

#[test]
fn every_garment_drawn_clockwise_loads_into_the_same_garment() {
    for path in files() {
        let loaded = load_garment(&path).unwrap_or_else(|e| panic!("{e}"));
        let native = write_native(&loaded.garment);
        let cw_text = redraw_reversed(&native);
        let cw = load_text(&cw_text, "cw").unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        // The normalised text reads back to the loaded garment (so the comparison is fair).
        let raw = load_text(&native, "cw").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(raw.garment, loaded.garment);
        assert_eq!(
            seam_names(&cw.garment),
            seam_names(&loaded.garment),
            "{}: seams moved to other segments",
            path.display()
        );
        assert_eq!(cw.garment, loaded.garment, "{}: geometry differs", path.display());
        assert_eq!(cw.warnings, raw.warnings, "{}", path.display());
    }
}

/// The issue's reproduction: the tube with its front drawn clockwise keeps
/// `front.side_r ~ back.side_l` (it used to become `front.top ~ back.side_l`).
#[test]
fn tube_with_a_clockwise_front_keeps_its_seams() {
    let text = r#"{ "unseam": 1, "name": "tube", "units": "mm",
      "pieces": [
        { "name": "front", "start": [0, 0],
          "segments": [ {"id": "side_l", "to": [0, 600]}, {"id": "top", "to": [500, 600]},
                        {"id": "side_r", "to": [500, 0]}, {"id": "hem", "to": [0, 0]} ] },
        { "name": "back", "start": [0, 0],
          "segments": [ {"id": "hem", "to": [500, 0]}, {"id": "side_r", "to": [500, 600]},
                        {"id": "top", "to": [0, 600]}, {"id": "side_l", "to": [0, 0]} ] } ],
      "seams": [ {"a": "front.side_r", "b": "back.side_l"},
                 {"a": "back.side_r", "b": "front.side_l"} ] }"#;
    let g = load_text(text, "t").unwrap_or_else(|e| panic!("{e}")).garment;
    let names = seam_names(&g);
    assert_eq!(names[0], ("front.side_r".into(), "back.side_l".into(), false));
    assert_eq!(names[1], ("back.side_r".into(), "front.side_l".into(), false));
    // The seam rule in the counter-clockwise orientation: a's start meets b's end, i.e. the
    // front's right side, run upwards, meets the back's left side run downwards.
    let (a, b) = (g.segment(g.seams[0].a), g.segment(g.seams[0].b));
    assert_eq!(a.curve.start(), unseam_geom::Point::new(500.0, 0.0));
    assert_eq!(b.curve.end(), unseam_geom::Point::new(0.0, 0.0));
    let example = root().join("examples/tube.unseam.json");
    let tube = load_garment(&example).unwrap_or_else(|e| panic!("{e}")).garment;
    assert_eq!(g, tube);
}
