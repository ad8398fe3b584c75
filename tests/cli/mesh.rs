//! Command-line tests: `unseam mesh` on every GarmentCode garment — the figure labels each seam's
//! two sides with one letter, the statistics meet the angle limit away from sharp corners, the
//! outputs are byte-for-byte deterministic, and bad input exits 2 with a clear message.

use crate::util::{GARMENTS, data, stderr, stdout, temp_dir, unseam};
use serde_json::Value;

fn read_json(path: &std::path::Path) -> Value {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn mesh_every_garment_draws_lettered_seams_and_reports_good_angles() {
    for name in GARMENTS {
        let dir = temp_dir(&format!("mesh-{name}"));
        let garment = data(&format!("garmentcode/{name}.json"));
        let out = unseam([
            "mesh".as_ref(),
            garment.as_os_str(),
            "--spacing-mm".as_ref(),
            "10".as_ref(),
            "-o".as_ref(),
            dir.as_os_str(),
        ]);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", stderr(&out));
        let text = stdout(&out);
        assert!(text.contains("triangles") && text.contains("min angle"), "{name}: {text}");

        let stats = read_json(&dir.join("mesh.json"));
        let seams = stats["seams"].as_array().map_or(0, Vec::len);
        let pieces = stats["per_piece"].as_array().map_or(0, Vec::len);
        assert!(seams > 0 && pieces > 0, "{name}: {stats}");
        assert_eq!(stats["pieces"].as_u64(), Some(pieces as u64));
        assert!(stats["triangles"].as_u64().unwrap_or(0) > 100, "{name}");
        let away = stats["min_angle_away_from_sharp_corners_deg"].as_f64().unwrap_or(0.0);
        assert!(away >= 25.0, "{name}: min angle away from sharp corners {away}");
        for p in stats["per_piece"].as_array().into_iter().flatten() {
            let (mesh, exact) = (p["mesh_area_mm2"].as_f64(), p["exact_area_mm2"].as_f64());
            let (mesh, exact) = (mesh.unwrap_or(0.0), exact.unwrap_or(1.0));
            // At 10 mm the chords cut curved boundaries a little; still within 1 %.
            assert!((mesh - exact).abs() < 0.01 * exact, "{name}: {p}");
        }

        // Each seam's letter labels exactly its two sides.
        let svg = std::fs::read_to_string(dir.join("mesh.svg")).unwrap_or_default();
        for s in stats["seams"].as_array().into_iter().flatten() {
            let label = s["label"].as_str().unwrap_or("?");
            let count = svg.matches(&format!(">{label}</text>")).count();
            assert_eq!(
                count, 2,
                "{name}: seam {label} ({} / {}) labelled {count} times",
                s["a"], s["b"]
            );
        }
        let png = std::fs::read(dir.join("mesh.png")).unwrap_or_default();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "{name}: mesh.png is not a PNG");
    }
}

#[test]
fn mesh_output_is_deterministic() {
    let garment = data("garmentcode/shirt_lapel.json");
    let run = |tag: &str| {
        let dir = temp_dir(tag);
        let out = unseam([
            "mesh".as_ref(),
            garment.as_os_str(),
            "--spacing-mm".as_ref(),
            "8".as_ref(),
            "-o".as_ref(),
            dir.as_os_str(),
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        ["mesh.json", "mesh.svg", "mesh.png"]
            .map(|f| std::fs::read(dir.join(f)).unwrap_or_default())
    };
    assert_eq!(run("mesh-det-1"), run("mesh-det-2"));
}

#[test]
fn mesh_rejects_a_bad_spacing_with_exit_code_2() {
    let dir = temp_dir("mesh-bad-spacing");
    let garment = data("garmentcode/tshirt.json");
    let out = unseam([
        "mesh".as_ref(),
        garment.as_os_str(),
        "--spacing-mm".as_ref(),
        "0".as_ref(),
        "-o".as_ref(),
        dir.as_os_str(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.contains("invalid mesh options: spacing must be a positive number of mm, got 0"),
        "{err}"
    );
    assert!(!dir.join("mesh.json").exists());
}

#[test]
fn mesh_of_a_missing_file_exits_2() {
    let dir = temp_dir("mesh-missing");
    let out =
        unseam(["mesh".as_ref(), "no/such/garment.json".as_ref(), "-o".as_ref(), dir.as_os_str()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).starts_with("error: "), "{}", stderr(&out));
    assert!(stderr(&out).contains("no/such/garment.json"), "{}", stderr(&out));
}
