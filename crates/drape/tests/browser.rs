//! `drape.html` in headless Chromium: the page loads with software WebGL, the model is visible and
//! framed, its textures show, nothing is fetched from the network and nothing is logged as an
//! error; a page with a broken model shows its error and logs it. And the committed bundle
//! `assets/viewer.min.js` is exactly what `viewer/` builds from `viewer/src/main.js`.
//!
//! The models are the GarmentCode T-shirt (meshed at 20 mm, every piece textured with a red and
//! blue 50 mm checkerboard PNG) twice: its eight flat pieces as the run's `garment.glb`
//! (`unseam_render::garment_glb`), and the pieces at their 3D GarmentCode start around the body
//! proxy as `garment3d.glb` (`unseam_drape::glb::garment3d_glb`). `viewer/shot.mjs` (Node,
//! playwright-core) opens the three pages in one Chromium and writes the screenshots to
//! `$CARGO_TARGET_TMPDIR/drape-browser/`.
//!
//! Needs Node (Debian: `nodejs`), `viewer/node_modules` (`cd viewer && npm ci`) and Chromium
//! (Debian: `chromium`, at `/usr/bin/chromium` or `$CHROMIUM`). A missing one fails the test with
//! the package to install; only `UNSEAM_SKIP_SYSTEM_TESTS=1` turns that into a skip, which is then
//! printed (a skipped test must never look like a passed one by accident).

use image::RgbaImage;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use unseam_drape::assembly::seam_pairs;
use unseam_drape::body::Body;
use unseam_drape::body_mesh::body_mesh;
use unseam_drape::glb::garment3d_glb;
use unseam_drape::placement::start_positions;
use unseam_drape::viewer::{BACKGROUND_RGB, drape_html};
use unseam_drape::{SewnGarment, SewnPiece};
use unseam_geom::Point;
use unseam_param::PieceFrame;
use unseam_param::PieceParam;
use unseam_render::{ExportPiece, GlbPiece, encode_png, garment_glb, pack};

/// Rows at the top (title) and bottom (status line) of the 800 × 600 screenshot that hold text.
const TEXT_ROWS: u32 = 44;
/// A channel this far from the background colour counts as the model.
const MODEL_DELTA: i32 = 12;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Whether the user asked to skip tests whose system tools are missing
/// (`UNSEAM_SKIP_SYSTEM_TESTS=1`); without it a missing tool fails the test.
fn skip_allowed() -> bool {
    std::env::var("UNSEAM_SKIP_SYSTEM_TESTS").is_ok_and(|v| v == "1")
}

/// Why the browser test cannot run here, if it cannot.
fn missing_tool(viewer: &Path, chromium: &Path) -> Option<String> {
    if !chromium.is_file() {
        return Some(format!(
            "no Chromium at {} (Debian package `chromium`: apt-get install chromium, or set \
             $CHROMIUM)",
            chromium.display()
        ));
    }
    match Command::new("node").arg("--version").output() {
        Ok(o) if o.status.success() => {}
        _ => return Some("no `node` on PATH (Debian package `nodejs`, Node 20 or newer)".into()),
    }
    if !viewer.join("node_modules/playwright-core/package.json").is_file() {
        return Some(format!(
            "no {}/node_modules/playwright-core (run `cd viewer && npm ci`)",
            viewer.display()
        ));
    }
    None
}

/// The T-shirt meshed at 20 mm, each piece with a red and blue 50 mm checkerboard texture.
struct Tshirt {
    garment: unseam_garment::Garment,
    mesh: unseam_mesh::GarmentMesh,
    frames: Vec<PieceFrame>,
    pngs: Vec<Vec<u8>>,
}

fn tshirt() -> Tshirt {
    let path = repo_root().join("tests/data/garmentcode/tshirt.json");
    let garment = unseam_garment::load_garment(&path).expect("tshirt loads").garment;
    let opts = unseam_mesh::MeshOptions { spacing_mm: 20.0, ..Default::default() };
    let mesh = unseam_mesh::mesh_garment(&garment, &opts).expect("tshirt meshes");
    let dpi = 10.0;
    let mut frames = Vec::new();
    let mut pngs = Vec::new();
    for piece in &garment.pieces {
        let (lo, hi) = piece.bounding_box();
        let (frame, w, h) = PieceFrame::around(lo, hi, 10.0, dpi);
        let mut rgba = Vec::with_capacity((w * h * 4) as usize);
        for j in 0..frame.height_px {
            for i in 0..frame.width_px {
                let p = frame.to_mm(Point::new(i as f64 + 0.5, j as f64 + 0.5));
                let cell = (p.x / 50.0).floor() as i64 + (p.y / 50.0).floor() as i64;
                rgba.extend_from_slice(if cell % 2 == 0 {
                    &[200, 40, 40, 255]
                } else {
                    &[40, 70, 210, 255]
                });
            }
        }
        pngs.push(
            encode_png(&rgba, frame.width_px, frame.height_px, dpi, &piece.name).expect("png"),
        );
        frames.push(frame);
    }
    Tshirt { garment, mesh, frames, pngs }
}

/// The flat pieces as the run's `garment.glb` (`unseam_render::garment_glb`), laid out as on the
/// fabric.
fn flat_glb(t: &Tshirt) -> Vec<u8> {
    let params: Vec<PieceParam> = t
        .garment
        .pieces
        .iter()
        .zip(&t.mesh.pieces)
        .map(|(piece, m)| {
            let uv = m.triangles.iter().map(|tri| tri.map(|i| m.vertices[i as usize])).collect();
            PieceParam::new(piece.name.clone(), m.vertices.clone(), m.triangles.clone(), uv)
                .expect("a valid piece")
        })
        .collect();
    let boxes: Vec<(String, f64, f64)> = t
        .garment
        .pieces
        .iter()
        .zip(&t.frames)
        .map(|(p, f)| (p.name.clone(), f.width_mm(), f.height_mm()))
        .collect();
    let layout = pack(&boxes, 1500.0, 20.0).expect("layout");
    let pieces: Vec<GlbPiece> = (0..t.garment.pieces.len())
        .map(|k| GlbPiece {
            piece: ExportPiece {
                mesh: &params[k],
                frame: t.frames[k],
                placed: &layout.placed[k],
                file_stem: &t.garment.pieces[k].name,
            },
            png: &t.pngs[k],
        })
        .collect();
    garment_glb(&pieces)
}

/// The pieces at their 3D GarmentCode start (unsimulated) around the body proxy, as
/// `garment3d.glb` (`unseam_drape::glb::garment3d_glb`, with the `body_proxy` node).
fn sewn_glb(t: &Tshirt) -> Vec<u8> {
    let rest: Vec<Vec<[f64; 2]>> =
        t.mesh.pieces.iter().map(|m| m.vertices.iter().map(|p| [p.x, p.y]).collect()).collect();
    let (start, _) = start_positions(&t.garment, &rest);
    let pieces = (0..t.garment.pieces.len())
        .map(|k| {
            let m = &t.mesh.pieces[k];
            SewnPiece {
                name: t.garment.pieces[k].name.clone(),
                texture_png: format!("pieces/{}.png", t.garment.pieces[k].name),
                rest: rest[k].clone(),
                position: start[k].iter().map(|q| q.map(|c| c * 1e-3)).collect(),
                uv: m
                    .vertices
                    .iter()
                    .map(|&v| {
                        let [u, w] = t.frames[k].texcoord(v);
                        [u as f32, (1.0 - w) as f32]
                    })
                    .collect(),
                triangles: m.triangles.clone(),
            }
        })
        .collect();
    let seams = seam_pairs(&t.garment, &t.mesh.pieces).expect("seam pairs");
    let garment = SewnGarment { pieces, seams };
    garment3d_glb(&garment, &t.pngs, Some(&body_mesh(&Body::standard())))
}

/// What the screenshot shows, measured over the rows between the title and the status line.
struct Shot {
    /// Fraction of pixels that are the model (not background).
    model: f64,
    /// Fractions of pixels that are clearly red / clearly blue (the two checker colours, lit).
    red: f64,
    blue: f64,
    /// Bounding box of the red and blue (garment) pixels, as fractions of the measured region
    /// (x0, y0, x1, y1); the grey body proxy and the text are not in it.
    bbox: [f64; 4],
}

fn measure(img: &RgbaImage) -> Shot {
    let (w, h) = img.dimensions();
    let (y0, y1) = (TEXT_ROWS, h.saturating_sub(TEXT_ROWS));
    let (mut model, mut red, mut blue) = (0u64, 0u64, 0u64);
    let (mut lo, mut hi) = ([u32::MAX; 2], [0u32; 2]);
    for y in y0..y1 {
        for x in 0..w {
            let [r, g, b, _] = img.get_pixel(x, y).0.map(i32::from);
            let bg = BACKGROUND_RGB.map(i32::from);
            if (r - bg[0]).abs().max((g - bg[1]).abs()).max((b - bg[2]).abs()) <= MODEL_DELTA {
                continue;
            }
            model += 1;
            let (is_red, is_blue) = (r > g + 60 && r > b + 60, b > r + 60 && b > g + 40);
            red += u64::from(is_red);
            blue += u64::from(is_blue);
            if is_red || is_blue {
                lo = [lo[0].min(x), lo[1].min(y - y0)];
                hi = [hi[0].max(x + 1), hi[1].max(y + 1 - y0)];
            }
        }
    }
    let n = f64::from(w) * f64::from(y1 - y0);
    let (fw, fh) = (f64::from(w), f64::from(y1 - y0));
    Shot {
        model: model as f64 / n,
        red: red as f64 / n,
        blue: blue as f64 / n,
        bbox: [
            f64::from(lo[0]) / fw,
            f64::from(lo[1]) / fh,
            f64::from(hi[0]) / fw,
            f64::from(hi[1]) / fh,
        ],
    }
}

/// A page that must have loaded its model: ready, silent, offline, the status line starting with
/// `status`, and a screenshot where the textured model fills and centres the view.
fn assert_shows_model(r: &Value, png: &Path, status: &str, min_extent: f64) {
    assert_eq!(r["error"], Value::Null, "viewer error: {r}");
    assert_eq!(r["ready"], true, "window.__unseamReady never set: {r}");
    assert_eq!(r["state"], "ready", "{r}");
    assert_eq!(r["consoleErrors"].as_array().map(Vec::len), Some(0), "console errors: {r}");
    assert_eq!(r["pageErrors"].as_array().map(Vec::len), Some(0), "page errors: {r}");
    assert_eq!(r["externalRequests"].as_array().map(Vec::len), Some(0), "network: {r}");
    let shown = r["status"].as_str().unwrap_or_default();
    assert!(shown.starts_with(status), "status line {shown:?} should start with {status:?}");

    // The model fills the view, both checker colours show (the embedded PNG textures decoded and
    // mapped), and the garment is centred and large (the camera is framed on its bounding box).
    let img = image::open(png).expect("screenshot PNG").to_rgba8();
    assert_eq!(img.dimensions(), (800, 600));
    let s = measure(&img);
    eprintln!(
        "{}: model {:.1} %, red {:.1} %, blue {:.1} %, bbox {:.2?}; WebGL: {}",
        png.display(),
        100.0 * s.model,
        100.0 * s.red,
        100.0 * s.blue,
        s.bbox,
        r["webgl"]
    );
    assert!(s.model > 0.15, "only {:.1} % of the view shows the model", 100.0 * s.model);
    assert!(
        s.red > 0.03 && s.blue > 0.03,
        "checker texture not visible: red {:.3}, blue {:.3}",
        s.red,
        s.blue
    );
    let centre = [(s.bbox[0] + s.bbox[2]) / 2.0, (s.bbox[1] + s.bbox[3]) / 2.0];
    assert!(
        (centre[0] - 0.5).abs() < 0.1 && (centre[1] - 0.5).abs() < 0.1,
        "garment not centred: its box {:.2?}",
        s.bbox
    );
    let extent = (s.bbox[2] - s.bbox[0]).max(s.bbox[3] - s.bbox[1]);
    assert!(
        extent > min_extent,
        "garment not framed: it spans {:.0} % of the view",
        100.0 * extent
    );
}

#[test]
fn drape_html_shows_the_model_in_headless_chromium() {
    let viewer = repo_root().join("viewer");
    let chromium = PathBuf::from(std::env::var("CHROMIUM").unwrap_or("/usr/bin/chromium".into()));
    if let Some(why) = missing_tool(&viewer, &chromium) {
        assert!(skip_allowed(), "the drape.html browser test cannot run: {why}");
        eprintln!("SKIPPED the drape.html browser test (UNSEAM_SKIP_SYSTEM_TESTS=1): {why}");
        return;
    }
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("drape-browser");
    std::fs::create_dir_all(&dir).expect("test output dir");
    let t = tshirt();
    let pages = [
        ("flat", drape_html(&flat_glb(&t), "tshirt <flat> & laid out")),
        ("sewn", drape_html(&sewn_glb(&t), "tshirt, placed on the body")),
        ("broken", drape_html(b"glTF\x02\0\0\0 not a model", "broken")),
    ];
    let mut args = Vec::new();
    for (name, html) in &pages {
        let page = dir.join(format!("{name}.html"));
        std::fs::write(&page, html).expect("write page");
        args.push(page);
        args.push(dir.join(format!("{name}.png")));
    }

    let out = Command::new("node")
        .arg("shot.mjs")
        .args(&args)
        .current_dir(&viewer)
        .env("CHROMIUM", &chromium)
        .output()
        .expect("node runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let results: Value = serde_json::from_str(stdout.trim()).unwrap_or_else(|e| {
        panic!(
            "shot.mjs printed no JSON ({e}); exit {:?}\nstdout: {stdout}\nstderr: {}",
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        )
    });
    assert_ne!(out.status.code(), Some(2), "Chromium did not start: {results}");

    // The run's flat garment.glb: eight pieces, no body.
    assert_shows_model(&results[0], &args[1], "8 pieces, ", 0.6);
    // garment3d.glb: eight pieces framed, the body proxy shown around them.
    assert_shows_model(&results[1], &args[3], "8 pieces on the body proxy, ", 0.6);

    // The broken page: a visible error, logged with console.error, never ready.
    let broken = &results[2];
    assert_eq!(broken["ready"], false, "{broken}");
    assert_eq!(broken["state"], "error", "{broken}");
    let msg = broken["error"].as_str().unwrap_or_default();
    assert!(msg.starts_with("Could not show the model"), "{broken}");
    assert_eq!(broken["status"].as_str(), Some(msg), "error shown on the page: {broken}");
    let logged = broken["consoleErrors"].as_array().cloned().unwrap_or_default();
    assert!(logged.iter().any(|e| e.as_str() == Some(msg)), "console.error: {broken}");
    assert_eq!(broken["pageErrors"].as_array().map(Vec::len), Some(0), "{broken}");
    assert_eq!(broken["externalRequests"].as_array().map(Vec::len), Some(0), "{broken}");
}

#[test]
fn committed_bundle_is_the_build_of_its_source() {
    let viewer = repo_root().join("viewer");
    if !viewer.join("node_modules/esbuild/package.json").is_file() {
        let why = "no viewer/node_modules/esbuild (run `cd viewer && npm ci`)";
        assert!(skip_allowed(), "the viewer bundle check cannot run: {why}");
        eprintln!("SKIPPED the viewer bundle check (UNSEAM_SKIP_SYSTEM_TESTS=1): {why}");
        return;
    }
    let out = Command::new("node")
        .args(["build.mjs", "--check"])
        .current_dir(&viewer)
        .output()
        .expect("node runs");
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
