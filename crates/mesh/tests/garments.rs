//! The meshing stage's properties over every real garment (tests/data/garmentcode) and every
//! hand-written example (examples/*.unseam.json): seam sides correspond exactly, boundary vertices
//! lie on the input curves, the mesh covers the piece, angles meet the limit away from sharp input
//! corners, and the output is deterministic.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use unseam_garment::{Curve, Garment};
use unseam_geom::{ParamCurveNearest, Point};
use unseam_mesh::{GarmentMesh, MeshOptions, PieceMesh, mesh_garment};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every garment file of the corpus.
fn corpus() -> Vec<PathBuf> {
    let mut files = Vec::new();
    for (dir, suffix) in [("tests/data/garmentcode", ".json"), ("examples", ".unseam.json")] {
        let Ok(entries) = std::fs::read_dir(root().join(dir)) else { continue };
        for e in entries.flatten() {
            let p = e.path();
            if p.to_string_lossy().ends_with(suffix) {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(files.len() >= 5, "the GarmentCode corpus is missing: {files:?}");
    files
}

fn load(path: &Path) -> Garment {
    match unseam_garment::load_garment(path) {
        Ok(l) => l.garment,
        Err(e) => panic!("{e}"),
    }
}

fn mesh(g: &Garment, h: f64) -> GarmentMesh {
    match mesh_garment(g, &MeshOptions::with_spacing(h)) {
        Ok(m) => m,
        Err(e) => panic!("{}: {e}", g.name),
    }
}

/// (distance to the curve, true normalised arclength) of a point near a curve.
fn locate(curve: &Curve, p: Point) -> (f64, f64) {
    match curve {
        Curve::Line(l) => {
            let n = l.nearest(p, 1e-12);
            (n.distance_sq.sqrt(), n.t)
        }
        Curve::Cubic(c) => {
            let n = c.nearest(p, 1e-13);
            let len = curve.arclen(1e-13);
            (n.distance_sq.sqrt(), curve.arclen_to(n.t, 1e-13) / len)
        }
    }
}

/// Boundary vertices of one segment, in order, as (s, point).
fn side(m: &PieceMesh, segment: usize) -> Vec<(f64, Point)> {
    m.boundary
        .iter()
        .filter(|b| b.segment == segment)
        .map(|b| (b.s, m.vertices[b.vertex as usize]))
        .collect()
}

#[test]
fn seam_sides_have_equal_counts_at_equal_normalised_arclength() {
    for path in corpus() {
        let g = load(&path);
        let m = mesh(&g, 5.0);
        for seam in &g.seams {
            let a = side(&m.pieces[seam.a.piece], seam.a.segment);
            let b = side(&m.pieces[seam.b.piece], seam.b.segment);
            let name = format!(
                "{}: {} / {}",
                path.display(),
                g.segment_name(seam.a),
                g.segment_name(seam.b)
            );
            assert_eq!(a.len(), b.len(), "{name}");
            let n = a.len();
            for (j, &(sb, pb)) in b.iter().enumerate() {
                // b's j-th sample meets a at 1 − s_b (or s_b for a same-direction seam).
                let expect = seam.partner_param(sb);
                let k = if seam.same_direction { j } else { (n - j) % n };
                let sa = if !seam.same_direction && j == 0 { 1.0 } else { a[k].0 };
                assert!((expect - sa).abs() < 1e-9, "{name}: sample {j}: {expect} vs {sa}");
                // And the positions really are at those normalised arclengths.
                let (_, true_b) = locate(&g.segment(seam.b).curve, pb);
                assert!(
                    (true_b - sb).abs() < 1e-9,
                    "{name}: b sample {j} is at s = {true_b}, recorded {sb}"
                );
            }
        }
    }
}

#[test]
fn boundary_vertices_lie_on_the_input_curves_at_their_recorded_arclength() {
    for path in corpus() {
        let g = load(&path);
        let m = mesh(&g, 5.0);
        for (piece, pm) in g.pieces.iter().zip(&m.pieces) {
            let mut first_of_segment = HashMap::new();
            for (i, b) in pm.boundary.iter().enumerate() {
                assert_eq!(b.vertex as usize, i);
                first_of_segment.entry(b.segment).or_insert(b.s);
                let p = pm.vertices[i];
                let (d, s) = locate(&piece.boundary[b.segment].curve, p);
                assert!(
                    d < 1e-6,
                    "{}: {}.{} vertex {i} is {d} mm off the curve",
                    path.display(),
                    piece.name,
                    piece.boundary[b.segment].id
                );
                assert!(
                    (s - b.s).abs() < 1e-9,
                    "{}: {}: vertex {i} s {} vs {s}",
                    path.display(),
                    piece.name,
                    b.s
                );
            }
            // Every segment starts with a vertex at s = 0 exactly on its start point.
            assert_eq!(first_of_segment.len(), piece.boundary.len());
            assert!(first_of_segment.values().all(|&s| s == 0.0));
        }
    }
}

/// Twice the signed area of a triangle.
fn cross(p: [Point; 3]) -> f64 {
    (p[1] - p[0]).cross(p[2] - p[0])
}

#[test]
fn meshes_cover_their_pieces_with_good_triangles() {
    for path in corpus() {
        let g = load(&path);
        let m = mesh(&g, 5.0);
        for ((piece, pm), st) in g.pieces.iter().zip(&m.pieces).zip(&m.stats.per_piece) {
            let name = format!("{}: {}", path.display(), piece.name);
            let n = pm.boundary.len();
            let outline = &pm.vertices[..n];
            // Counter-clockwise triangles, each inside the sampled outline.
            let mut area = 0.0;
            for t in &pm.triangles {
                let p = t.map(|i| pm.vertices[i as usize]);
                let a2 = cross(p);
                assert!(a2 > 0.0, "{name}: triangle {t:?} is not counter-clockwise");
                area += 0.5 * a2;
                let c =
                    Point::new((p[0].x + p[1].x + p[2].x) / 3.0, (p[0].y + p[1].y + p[2].y) / 3.0);
                assert!(
                    unseam_geom::point_in_polygon(outline, c),
                    "{name}: triangle {t:?} is outside the piece"
                );
            }
            // Triangles tile the outline exactly ...
            let outline_area = unseam_geom::polygon_signed_area(outline);
            assert!(
                (area - outline_area).abs() < 1e-9 * outline_area,
                "{name}: {area} vs {outline_area}"
            );
            // ... and the outline's area is the exact piece's within 0.5 % at h = 5 mm.
            let exact = piece.area();
            assert!(
                (area - exact).abs() < 0.005 * exact,
                "{name}: mesh area {area} vs exact {exact}"
            );
            // Angles: at least 25° away from sharp input corners.
            assert!(
                st.min_angle_away_from_sharp_corners_deg >= 25.0,
                "{name}: min angle {} away from sharp corners {:?}",
                st.min_angle_away_from_sharp_corners_deg,
                st.sharp_corners
            );
            // Every used vertex is referenced, boundary edges each belong to one triangle.
            let mut used = vec![false; pm.vertices.len()];
            let mut edges = HashMap::new();
            for t in &pm.triangles {
                for k in 0..3 {
                    used[t[k] as usize] = true;
                    *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
                }
            }
            assert!(used.iter().all(|&u| u), "{name}: unused vertex");
            for i in 0..n as u32 {
                let e = (i, (i + 1) % n as u32);
                assert_eq!(edges.get(&e), Some(&1), "{name}: boundary edge {e:?}");
            }
        }
    }
}

#[test]
fn meshing_is_deterministic() {
    for name in ["tshirt", "skirt_8_panels"] {
        let g = load(&root().join(format!("tests/data/garmentcode/{name}.json")));
        let a = mesh(&g, 5.0);
        let b = mesh(&g, 5.0);
        assert_eq!(a, b, "{name}");
    }
}

/// FNV-1a over every vertex coordinate's bits and every triangle index of every piece.
fn mesh_digest(m: &GarmentMesh) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: u64| {
        for b in x.to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for p in &m.pieces {
        eat(p.vertices.len() as u64);
        for v in &p.vertices {
            eat(v.x.to_bits());
            eat(v.y.to_bits());
        }
        for t in &p.triangles {
            t.iter().for_each(|&i| eat(u64::from(i)));
        }
    }
    h
}

const CHILD_ENV: &str = "UNSEAM_MESH_DIGEST_CHILD";

/// Hash tables are seeded per process, so a dependence on their iteration order shows up between
/// processes even where one process happens to repeat itself: mesh skirt_8_panels (whose straight
/// panel sides once made spade's bulk loading order-dependent) in two child processes of this
/// test binary and compare the meshes' digests with this process's.
#[test]
fn meshing_is_deterministic_across_processes() {
    let g = load(&root().join("tests/data/garmentcode/skirt_8_panels.json"));
    let digest = mesh_digest(&mesh(&g, 5.0));
    if std::env::var_os(CHILD_ENV).is_some() {
        println!("mesh digest {digest:016x}");
        return;
    }
    let exe = match std::env::current_exe() {
        Ok(e) => e,
        Err(e) => panic!("{e}"),
    };
    for child in 0..2 {
        let out = std::process::Command::new(&exe)
            .args(["--exact", "meshing_is_deterministic_across_processes", "--nocapture"])
            .env(CHILD_ENV, "1")
            .output();
        let out = match out {
            Ok(o) => o,
            Err(e) => panic!("cannot run {}: {e}", exe.display()),
        };
        assert!(out.status.success(), "child {child} failed");
        let text = String::from_utf8_lossy(&out.stdout);
        let want = format!("mesh digest {digest:016x}");
        assert!(text.contains(&want), "child {child} meshed differently: {text}");
    }
}

#[test]
fn triangles_are_about_as_long_as_the_spacing() {
    let g = load(&root().join("tests/data/garmentcode/pants.json"));
    for h in [5.0, 10.0] {
        let m = mesh(&g, h);
        let (mut sum, mut count) = (0.0, 0usize);
        for pm in &m.pieces {
            for t in &pm.triangles {
                for k in 0..3 {
                    sum +=
                        (pm.vertices[t[k] as usize] - pm.vertices[t[(k + 1) % 3] as usize]).hypot();
                    count += 1;
                }
            }
        }
        let mean = sum / count as f64;
        assert!(mean > 0.7 * h && mean < 1.3 * h, "mean edge {mean} mm at h = {h} mm");
    }
}

/// The lattice interior on every GarmentCode garment at 30 mm, boundary ungraded: seam
/// sides still correspond, every triangle is counter-clockwise, the mesh covers the sampled piece,
/// and triangles with no boundary vertex are (up to refinement near the band) equilateral of side
/// h — over 40 % of the area of triangles without boundary vertices is exact lattice triangles
/// (the rest touches the boundary row or the refinement between row and lattice).
#[test]
fn lattice_interior_is_equilateral_and_seam_matched() {
    use unseam_mesh::Interior;
    for name in ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"] {
        let g = load(&root().join("tests/data/garmentcode").join(format!("{name}.json")));
        for h in [30.0] {
            let opts = MeshOptions {
                spacing_mm: h,
                min_samples_per_segment: 0,
                grade_joints: false,
                interior: Interior::Lattice { clearance: 1.4, boundary_row: true },
                ..MeshOptions::default()
            };
            let m = match mesh_garment(&g, &opts) {
                Ok(m) => m,
                Err(e) => panic!("{name} {h}: {e}"),
            };
            for seam in &g.seams {
                let a = side(&m.pieces[seam.a.piece], seam.a.segment);
                let b = side(&m.pieces[seam.b.piece], seam.b.segment);
                assert_eq!(a.len(), b.len(), "{name} {h}: seam counts");
            }
            let (mut inner, mut regular) = (0.0, 0.0);
            for (pi, pm) in m.pieces.iter().enumerate() {
                let nb = pm.boundary.len();
                let mut area = 0.0;
                for t in &pm.triangles {
                    let p = t.map(|i| pm.vertices[i as usize]);
                    let a = 0.5 * cross(p);
                    assert!(a > 0.0, "{name} {h}: clockwise triangle");
                    area += a;
                    if t.iter().all(|&i| i as usize >= nb) {
                        inner += a;
                        let s: f64 = (0..3).map(|k| (p[k] - p[(k + 1) % 3]).hypot2()).sum();
                        // MIPS = (σ1/σ2 + σ2/σ1)/2 onto the equilateral triangle.
                        let mips = s / (4.0 * 3f64.sqrt() * a);
                        let side_ok = (s / 3.0).sqrt() / h;
                        if mips < 1.0002 && (side_ok - 1.0).abs() < 0.02 {
                            regular += a;
                        }
                    }
                }
                let exact = m.stats.per_piece[pi].mesh_area_mm2;
                assert!((area - exact).abs() < 1e-6 * exact, "{name} {h}: area");
            }
            println!("{name} {h}: {:.3} of the free-vertex area is lattice", regular / inner);
            assert!(regular > 0.4 * inner, "{name} {h}: {regular} of {inner} mm² regular");
        }
    }
}

/// Re-meshing one piece's interior at another spacing (what sixfold's per-piece scale fit does)
/// keeps that piece's boundary samples and records exactly, so its seams still match the other
/// pieces; the new mesh is counter-clockwise and covers the same sampled area.
#[test]
fn remeshing_a_piece_interior_keeps_its_boundary() {
    use unseam_mesh::{Interior, remesh_piece_interior};
    let g = load(&root().join("tests/data/garmentcode/tshirt.json"));
    let opts = MeshOptions {
        spacing_mm: 60.0,
        min_samples_per_segment: 0,
        grade_joints: false,
        interior: Interior::Lattice { clearance: 1.4, boundary_row: true },
        ..MeshOptions::default()
    };
    let m = match mesh_garment(&g, &opts) {
        Ok(m) => m,
        Err(e) => panic!("tshirt: {e}"),
    };
    for (pi, pm) in m.pieces.iter().enumerate() {
        let n = pm.boundary.len();
        for f in [0.8, 1.25] {
            let o = MeshOptions { spacing_mm: opts.spacing_mm * f, ..opts };
            let r = match remesh_piece_interior(&g, pi, pm, &o) {
                Ok(r) => r,
                Err(e) => panic!("tshirt piece {pi} at {f}: {e}"),
            };
            assert_eq!(r.boundary, pm.boundary);
            assert_eq!(r.vertices[..n], pm.vertices[..n]);
            let area: f64 = r
                .triangles
                .iter()
                .map(|t| {
                    let a = 0.5 * cross(t.map(|i| r.vertices[i as usize]));
                    assert!(a > 0.0, "piece {pi} at {f}: clockwise triangle");
                    a
                })
                .sum();
            let exact = m.stats.per_piece[pi].mesh_area_mm2;
            assert!(
                (area - exact).abs() < 1e-6 * exact,
                "piece {pi} at {f}: area {area} vs {exact}"
            );
        }
    }
}
