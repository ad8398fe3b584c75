//! `unseam drape` (issue 9): the shared GarmentCode tshirt, pants and skirt_8_panels sewn and
//! settled on the body proxy — every seam closed to ≤ 1 mm (3D distance of every seam vertex
//! pair), no inverted triangle (signed area ratio ≤ 0, see `crates/drape/src/measure.rs`), the
//! numbers and wall time in `drape.json`, a 3D textured glb, three renders, the viewer page.
//! Each garment at the default 15 mm drape mesh takes 5–15 s in release on the 2-core machine.

use crate::util::{data, root, stderr, stdout, temp_dir, unseam};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A fast run of `garment` (naive method, 25 dpi, no marks) into a fresh folder.
fn run_folder(garment: &Path, name: &str) -> PathBuf {
    run_folder_with(garment, name, &[])
}

/// A fast naive run of `garment` into a fresh folder, with `extra` flags (e.g. `--drape`).
fn run_folder_with(garment: &Path, name: &str, extra: &[&str]) -> PathBuf {
    let dir = temp_dir(&format!("drape-{name}"));
    let mut args: Vec<std::ffi::OsString> = vec![
        "run".into(),
        garment.into(),
        "--pattern".into(),
        "builtin:p4g".into(),
        "--method".into(),
        "naive".into(),
        "--dpi".into(),
        "25".into(),
        "--marks".into(),
        "none".into(),
        "-q".into(),
    ];
    args.extend(extra.iter().map(|s| s.into()));
    args.extend(["-o".into(), dir.clone().into_os_string()]);
    let o = unseam(args);
    assert!(o.status.success(), "run {name}: {}", stderr(&o));
    dir
}

fn report(dir: &Path) -> Value {
    let text = std::fs::read_to_string(dir.join("drape.json"))
        .unwrap_or_else(|e| panic!("{}/drape.json: {e}", dir.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("drape.json: {e}"))
}

fn num(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("drape.json has no number {key}: {v}"))
}

/// Drape a GarmentCode garment and check the acceptance numbers and the files.
fn drape_garment(name: &str) -> Value {
    let dir = run_folder(&data(&format!("garmentcode/{name}.json")), name);
    let o = unseam(["drape".as_ref(), dir.as_os_str(), "-q".as_ref()]);
    assert!(o.status.success(), "drape {name}: {}", stderr(&o));
    assert!(stdout(&o).contains("seam gap max"), "{}", stdout(&o));
    let r = report(&dir);
    let gap = num(&r, "seam_gap_max_mm");
    let inverted = num(&r, "inverted_triangles");
    let stretch = num(&r, "stretch_p95");
    let wall = num(&r["wall_time_s"], "total");
    // A good drape has nothing to warn about; the simulated time is exactly frames × 1/60 s.
    assert_eq!(r["fell"], false, "{name}: {}", stdout(&o));
    assert_eq!(r["warnings"], serde_json::json!([]), "{name}: {}", stdout(&o));
    assert!(!stdout(&o).contains("WARNING"), "{}", stdout(&o));
    assert!(stdout(&o).contains("(max "), "the headline has stretch max: {}", stdout(&o));
    assert_eq!(num(&r, "simulated_s"), 4.0);
    assert!(num(&r, "top_m") > 0.9);
    eprintln!(
        "{name}: seam gap max {gap:.4} mm, inverted {inverted}, stretch p95 {:.2} %, {} \
         triangles, {} iterations, {wall:.2} s",
        100.0 * stretch,
        r["triangles"],
        r["iterations"]
    );
    assert_eq!(r["arrangement"], "garmentcode");
    assert!(gap <= 1.0, "{name}: a seam is {gap} mm open (worst {})", r["seam_gap_worst"]);
    assert_eq!(inverted, 0.0, "{name}: {inverted} inverted triangles");
    assert!(stretch < 0.12, "{name}: stretch p95 {stretch}");
    assert!(num(&r, "triangles") > 1000.0 && num(&r, "iterations") > 1000.0);
    assert!(wall > 0.0 && num(&r["wall_time_s"], "simulation") > 0.0);

    // The glb: one textured node per piece plus the body, really 3D, the pieces hanging where
    // a body wears them (above the floor, around the vertical axis).
    let (doc, buffers, images) = gltf::import(dir.join("garment3d.glb"))
        .unwrap_or_else(|e| panic!("{name}: garment3d.glb does not load: {e}"));
    let pieces = num(&r, "pieces") as usize;
    assert_eq!(doc.nodes().count(), pieces + 1);
    assert_eq!(images.len(), pieces);
    let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
    for mesh in doc.meshes().filter(|m| m.name() != Some("body_proxy")) {
        for prim in mesh.primitives() {
            let reader = prim.reader(|b| Some(&buffers[b.index()]));
            assert!(reader.read_tex_coords(0).is_some(), "{name}: a piece without uv");
            for p in reader.read_positions().into_iter().flatten() {
                for c in 0..3 {
                    lo[c] = lo[c].min(p[c]);
                    hi[c] = hi[c].max(p[c]);
                }
            }
        }
    }
    assert!(hi[2] - lo[2] > 0.15 && hi[0] - lo[0] > 0.25, "{name}: not wrapped: {lo:?} {hi:?}");
    assert!(lo[1] >= 0.0 && hi[1] < 1.6, "{name}: off the body: {lo:?} {hi:?}");
    // Still worn: the top stays at the waist or above (a waistband that slid over the hips, or a
    // shirt off the shoulders, would be below 0.9 m).
    assert!(hi[1] > 0.9, "{name}: fell off the body: top at {} m", hi[1]);

    // drape.png: three views side by side, with the print in them.
    let png = image::open(dir.join("drape.png")).unwrap_or_else(|e| panic!("drape.png: {e}"));
    assert_eq!((png.width(), png.height()), (3 * 480, 640));
    let html = std::fs::read_to_string(dir.join("drape.html")).unwrap_or_default();
    assert!(html.contains("<html") || html.contains("<!DOCTYPE"), "{name}: drape.html");
    r
}

#[test]
fn drape_tshirt_sews_every_seam() {
    drape_garment("tshirt");
}

#[test]
fn drape_pants_sews_every_seam() {
    drape_garment("pants");
}

#[test]
fn drape_skirt_8_panels_sews_every_seam() {
    drape_garment("skirt_8_panels");
}

/// A native garment without placements is arranged on the cylinder, and the same folder draped
/// twice gives byte-identical glb and png; `unseam run --drape` does the same as `unseam drape`.
#[test]
fn drape_is_deterministic_and_run_drape_matches() {
    let tube = root().join("examples/tube.unseam.json");
    let dir = run_folder(&tube, "tube");
    let args = ["drape".as_ref(), dir.as_os_str(), "-q".as_ref(), "--drape-spacing-mm".as_ref()];
    let o = unseam(args.iter().copied().chain(["30".as_ref()]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(report(&dir)["arrangement"], "cylinder");
    assert!(
        stdout(&o).contains("WARNING: 2 of 2 pieces have no GarmentCode 3D placement")
            && stdout(&o).contains("automatic"),
        "{}",
        stdout(&o)
    );
    let glb = std::fs::read(dir.join("garment3d.glb")).unwrap_or_default();
    let png = std::fs::read(dir.join("drape.png")).unwrap_or_default();
    assert!(glb.len() > 1000 && png.len() > 1000);
    let o = unseam(args.iter().copied().chain(["30".as_ref()]));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(std::fs::read(dir.join("garment3d.glb")).unwrap_or_default() == glb, "glb differs");
    assert!(std::fs::read(dir.join("drape.png")).unwrap_or_default() == png, "png differs");

    let again = run_folder_with(&tube, "tube-run", &["--drape"]);
    let o = unseam(["drape".as_ref(), dir.as_os_str(), "-q".as_ref()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::read(again.join("garment3d.glb")).unwrap_or_default()
            == std::fs::read(dir.join("garment3d.glb")).unwrap_or_default(),
        "run --drape and drape differ"
    );
}

#[test]
fn drape_of_a_folder_that_is_not_a_run_says_so() {
    let dir = temp_dir("drape-empty");
    let o = unseam(["drape".as_ref(), dir.as_os_str()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("garment.unseam.json") && e.contains("unseam run"), "{e}");
    let o =
        unseam(["drape".as_ref(), dir.as_os_str(), "--drape-spacing-mm".as_ref(), "0".as_ref()]);
    assert_eq!(o.status.code(), Some(2));
    let missing = dir.join("no-such-run");
    let o = unseam(["drape".as_ref(), missing.as_os_str()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no such folder"), "{}", stderr(&o));
}

/// Rewrite one run folder's garment.unseam.json: `edit` gets every piece's placement.
fn edit_placements(dir: &Path, edit: impl Fn(usize, &mut Value)) {
    let path = dir.join("garment.unseam.json");
    let text = std::fs::read_to_string(&path).unwrap_or_default();
    let mut g: Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let pieces = g["pieces"].as_array_mut().unwrap_or_else(|| panic!("no pieces"));
    for (i, p) in pieces.iter_mut().enumerate() {
        edit(i, &mut p["placement"]);
    }
    std::fs::write(&path, serde_json::to_string(&g).unwrap_or_default())
        .unwrap_or_else(|e| panic!("{e}"));
}

/// A piece placed 10 km away is refused at once, naming it (the old 5 mm step search took
/// minutes); one 9 m away is drawn in without delay. A garment started inside the body falls to
/// the floor: the drape succeeds but says so, in the headline and in drape.json. A damaged
/// parameterization.json is named once.
#[test]
fn drape_refuses_far_pieces_and_warns_when_the_garment_falls() {
    let dir = run_folder(&data("garmentcode/tshirt.json"), "tshirt-placement");
    let fast = [
        "drape".as_ref(),
        dir.as_os_str(),
        "-q".as_ref(),
        "--drape-spacing-mm".as_ref(),
        "30".as_ref(),
    ];
    edit_placements(&dir, |i, p| {
        if i == 2 {
            p["translation_mm"][0] = 1e7.into();
        }
    });
    let t = std::time::Instant::now();
    let o = unseam(fast);
    assert_eq!(o.status.code(), Some(2), "{}", stdout(&o));
    assert!(t.elapsed().as_secs_f64() < 5.0, "took {:?}", t.elapsed());
    let e = stderr(&o);
    assert!(e.contains("left_sleeve_b") && e.contains("10 m") && e.contains("translation"), "{e}");

    edit_placements(&dir, |i, p| {
        if i == 2 {
            p["translation_mm"][0] = 9000.0.into();
        }
    });
    let t = std::time::Instant::now();
    let o = unseam(fast);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(t.elapsed().as_secs_f64() < 20.0, "took {:?}", t.elapsed());

    // Every piece moved onto the body's mid-plane z = 0: inside the body, nothing holds it.
    edit_placements(&dir, |_, p| p["translation_mm"][2] = 0.0.into());
    let o = unseam(fast);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("WARNING: the garment fell") && out.contains("does not fit"), "{out}");
    let r = report(&dir);
    assert_eq!(r["fell"], true);
    assert!(num(&r, "top_m") < 0.9, "{}", r["top_m"]);
    assert!(r["warnings"][0].as_str().is_some_and(|w| w.contains("fell")), "{}", r["warnings"]);

    std::fs::write(dir.join("parameterization.json"), "{").unwrap_or_else(|e| panic!("{e}"));
    let o = unseam(fast);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert_eq!(e.matches("parameterization.json").count(), 1, "{e}");
}

/// A hand-written garment that is smaller than the body proxy (the dart example): automatic
/// arrangement and large stretch are both warned about.
#[test]
fn drape_warns_about_a_guessed_start_and_large_stretch() {
    let dir = run_folder(&root().join("examples/dart.unseam.json"), "dart");
    let o = unseam([
        "drape".as_ref(),
        dir.as_os_str(),
        "-q".as_ref(),
        "--drape-spacing-mm".as_ref(),
        "30".as_ref(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("automatic") && out.contains("smaller than the body proxy"), "{out}");
    let r = report(&dir);
    assert!(num(&r, "stretch_p95") > 0.2, "{}", r["stretch_p95"]);
    let warnings = r["warnings"].as_array().map_or(0, Vec::len);
    assert!(warnings >= 2, "{}", r["warnings"]);
}

/// The 12 mm drape mesh (32 substeps per frame): seams still close; deep folds may turn a few
/// triangles over (see the limitations in docs/drape.md). About 60 s:
/// `cargo test --release --test cli drape -- --ignored`.
#[test]
#[ignore = "heavier (12 mm meshes, ~60 s); run with --ignored"]
fn drape_at_12_mm_closes_every_seam() {
    for name in ["tshirt", "pants", "skirt_8_panels"] {
        let dir = run_folder(&data(&format!("garmentcode/{name}.json")), &format!("{name}-12"));
        let o = unseam([
            "drape".as_ref(),
            dir.as_os_str(),
            "-q".as_ref(),
            "--drape-spacing-mm".as_ref(),
            "12".as_ref(),
        ]);
        assert!(o.status.success(), "drape {name}: {}", stderr(&o));
        let r = report(&dir);
        eprintln!("{name} at 12 mm: {}", stdout(&o).lines().next().unwrap_or(""));
        assert!(num(&r, "seam_gap_max_mm") <= 1.0, "{name}: {}", r["seam_gap_max_mm"]);
        assert!(num(&r, "inverted_triangles") <= 5.0, "{name}: {}", r["inverted_triangles"]);
        assert!(num(&r, "stretch_p95") < 0.12, "{name}: {}", r["stretch_p95"]);
        assert!(num(&r, "substeps_per_frame") >= 32.0, "substeps scale with the mesh");
    }
}
