//! The fill rule: every pixel centre inside a mesh is covered by exactly one triangle, even where
//! edges and vertices fall exactly on pixel centres; on the real tshirt too.

use unseam_geom::Point;
use unseam_param::PieceParam;
use unseam_render::{RasterOptions, coverage_counts, prepare_piece, prepare_pieces};

/// A 10 × 10 grid of 4 mm cells, each split into 4 triangles about its centre; at 1 px/mm every
/// vertex is a pixel centre and every diagonal runs through pixel centres.
fn grid_piece() -> PieceParam {
    let n = 10;
    let mut vertices = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            vertices.push(Point::new(0.5 + 4.0 * i as f64, 0.5 + 4.0 * j as f64));
        }
    }
    let mut triangles = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let c = vertices.len() as u32;
            vertices.push(Point::new(2.5 + 4.0 * i as f64, 2.5 + 4.0 * j as f64));
            let v = |a: usize, b: usize| (b * (n + 1) + a) as u32;
            let (a, b, cc, d) = (v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
            for (p, q) in [(a, b), (b, cc), (cc, d), (d, a)] {
                triangles.push([p, q, c]);
            }
        }
    }
    let uv = triangles.iter().map(|t: &[u32; 3]| t.map(|i| vertices[i as usize])).collect();
    PieceParam::new("grid", vertices, triangles, uv).expect("a valid piece")
}

#[test]
fn centres_on_shared_edges_and_vertices_are_covered_exactly_once() {
    let piece = grid_piece();
    let opts = RasterOptions { dpi: 25.4, allowance_mm: 0.0, band_rows: 7 };
    let p = prepare_piece(&piece, (Point::new(0.0, 0.0), Point::new(41.0, 41.0)), &opts)
        .expect("prepared");
    assert_eq!((p.frame.width_px, p.frame.height_px), (41, 41));
    let counts = coverage_counts(&p);
    let w = p.frame.width_px as usize;
    for (k, &c) in counts.iter().enumerate() {
        let (i, j) = (k % w, k / w);
        // Pixel centre (i + ½, j + ½); the square spans 0.5 ..= 40.5 in both axes.
        let strictly_inside = (1..40).contains(&i) && (1..40).contains(&j);
        assert!(c <= 1, "pixel ({i}, {j}) covered {c} times");
        if strictly_inside {
            assert_eq!(c, 1, "pixel ({i}, {j}) inside the square is not covered");
        }
    }
}

#[test]
fn tshirt_pieces_have_no_double_cover_and_no_holes() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/garmentcode/tshirt.json");
    let g = unseam_garment::load_garment(&path).expect("tshirt loads").garment;
    let mesh = unseam_mesh::mesh_garment(&g, &unseam_mesh::MeshOptions::default()).expect("mesh");
    let group = unseam_wallpaper::Group::new(unseam_wallpaper::GroupName::P6m);
    let param = unseam_methods::stages::naive(&g, &mesh, &group, 60.0).expect("naive");
    let opts = RasterOptions { dpi: 100.0, ..RasterOptions::default() };
    for p in prepare_pieces(&g, &param, &opts).expect("prepared") {
        let counts = coverage_counts(&p);
        let w = p.frame.width_px as usize;
        let h = p.frame.height_px as usize;
        assert!(counts.iter().all(|&c| c <= 1), "{}: a pixel covered twice", p.name);
        // A hole is an uncovered pixel whose 8 neighbours are all covered.
        for j in 1..h - 1 {
            for i in 1..w - 1 {
                if counts[j * w + i] == 0 {
                    let ring = (0..9)
                        .filter(|&d| d != 4)
                        .all(|d| counts[(j + d / 3 - 1) * w + (i + d % 3 - 1)] == 1);
                    assert!(!ring, "{}: pixel ({i}, {j}) is a hole", p.name);
                }
            }
        }
        // Covered area = mesh area (to the boundary's pixel rounding).
        let covered = counts.iter().filter(|&&c| c == 1).count() as f64;
        let k = p.frame.px_per_mm;
        let mp = param.piece(&p.name).expect("piece");
        let area: f64 = (0..mp.triangles().len())
            .map(|t| {
                let [a, b, c] = mp.triangle_xy(t);
                0.5 * (b - a).cross(c - a)
            })
            .sum();
        let perimeter_px: f64 = p.boundary.edges.iter().map(|e| (e.b - e.a).hypot()).sum();
        assert!(
            (covered - area * k * k).abs() <= perimeter_px,
            "{}: covered {covered} px, mesh area {} px",
            p.name,
            area * k * k
        );
    }
}
