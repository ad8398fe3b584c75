//! Assembly and measurement on the shared GarmentCode garments: the seam vertex pairs really are
//! the points sewing joins (equal normalised arclength, b reversed), and the measures see a seam
//! gap, stretch (and its most stretched edge) and an inverted triangle where there is one.

use std::path::PathBuf;
use unseam_drape::assembly::seam_pairs;
use unseam_drape::measure::measure;
use unseam_drape::{SeamPair, SewnGarment, SewnPiece};
use unseam_mesh::{MeshOptions, mesh_garment};

fn garment(name: &str) -> unseam_garment::Garment {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/data/garmentcode")
        .join(format!("{name}.json"));
    match unseam_garment::load_garment(&path) {
        Ok(l) => l.garment,
        Err(e) => panic!("{}: {e}", path.display()),
    }
}

/// Normalised arclength of a boundary vertex on `segment`: its s, or 1 when it is the next
/// segment's first vertex.
fn s_on(mesh: &unseam_mesh::PieceMesh, v: u32, segment: usize) -> Option<f64> {
    let b = mesh.boundary[v as usize];
    if b.segment == segment {
        Some(b.s)
    } else if b.s == 0.0 && (b.segment == segment + 1 || segment + 1 == count_segments(mesh)) {
        Some(1.0)
    } else {
        None
    }
}

fn count_segments(mesh: &unseam_mesh::PieceMesh) -> usize {
    mesh.boundary.iter().map(|b| b.segment).max().map_or(0, |m| m + 1)
}

#[test]
fn seam_pairs_join_equal_arclength() {
    for name in ["tshirt", "pants", "skirt_8_panels"] {
        let g = garment(name);
        let mesh = match mesh_garment(&g, &MeshOptions::with_spacing(15.0)) {
            Ok(m) => m,
            Err(e) => panic!("{name}: {e}"),
        };
        let pairs = match seam_pairs(&g, &mesh.pieces) {
            Ok(p) => p,
            Err(e) => panic!("{name}: {e}"),
        };
        assert!(pairs.windows(2).all(|w| (w[0].a, w[0].b) < (w[1].a, w[1].b)), "sorted, unique");
        for seam in &g.seams {
            let (ma, mb) = (&mesh.pieces[seam.a.piece], &mesh.pieces[seam.b.piece]);
            let mut found = 0;
            for p in &pairs {
                for (x, y) in [(p.a, p.b), (p.b, p.a)] {
                    if x.0 as usize != seam.a.piece || y.0 as usize != seam.b.piece {
                        continue;
                    }
                    let (Some(sa), Some(sb)) =
                        (s_on(ma, x.1, seam.a.segment), s_on(mb, y.1, seam.b.segment))
                    else {
                        continue;
                    };
                    let want = seam.partner_param(sa);
                    if (sb - want).abs() < 1e-12 {
                        found += 1;
                    }
                }
            }
            let n = ma.boundary.iter().filter(|b| b.segment == seam.a.segment).count();
            // n + 1 pairs (both ends included); a dart's tip, the end of both sides, is not a pair.
            let want = if seam.a.piece == seam.b.piece { n } else { n + 1 };
            assert!(
                found >= want,
                "{name}: seam {} – {} has {found} matching pairs for {n} edges",
                g.segment_name(seam.a),
                g.segment_name(seam.b)
            );
        }
    }
}

fn square_piece(name: &str, z: f64) -> SewnPiece {
    SewnPiece {
        name: name.into(),
        texture_png: format!("pieces/{name}.png"),
        rest: vec![[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]],
        position: vec![[0.0, 0.0, z], [0.1, 0.0, z], [0.1, 0.1, z], [0.0, 0.1, z]],
        uv: vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
        triangles: vec![[0, 1, 2], [0, 2, 3]],
    }
}

#[test]
fn measures_see_gaps_stretch_and_inversion() {
    let mut g = SewnGarment {
        pieces: vec![square_piece("a", 0.0), square_piece("b", 0.002)],
        seams: vec![SeamPair { a: (0, 1), b: (1, 0) }],
    };
    let m = measure(&g);
    // (0.1, 0, 0) to (0, 0, 0.002): √(100² + 2²) mm.
    assert!((m.seam_gap_max_mm - (100f64.powi(2) + 4.0).sqrt()).abs() < 1e-9);
    assert_eq!((m.inverted_triangles, m.triangles), (0, 4));
    assert!(m.stretch_max < 1e-12);
    // Fold triangle [0, 2, 3] of piece a over its diagonal (vertex 3 onto vertex 1): in a
    // two-triangle piece each then faces against its only neighbour, so both count.
    g.pieces[0].position[3] = [0.1, 0.0, 0.0];
    let m = measure(&g);
    assert_eq!(m.inverted_triangles, 2, "{m:?}");
    assert_eq!(
        measure(&SewnGarment { pieces: vec![g.pieces[1].clone()], seams: vec![] })
            .inverted_triangles,
        0
    );
    assert!(m.min_area_ratio < 0.0);
    assert!(m.stretch_max < 1e-12, "the fold is isometric: {m:?}");
    // Pull vertex 2 of piece b out to twice its distance from vertex 0.
    g.pieces[1].position[2] = [0.2, 0.2, 0.002];
    let m = measure(&g);
    // Edge 0–2 doubles; edges 1–2 and 2–3 go from 100 mm to √5 · 100 mm, the largest.
    assert!((m.stretch_max - (5f64.sqrt() - 1.0)).abs() < 1e-9, "{m:?}");
    // The first of the two (edge 1–2 in sorted order) is named, off every seam.
    let at = m.stretch_max_at.clone().unwrap_or_else(|| panic!("no stretched edge named: {m:?}"));
    assert_eq!(
        (at.piece.as_str(), at.vertices, at.rest_mm, at.seam_pairs),
        ("b", [1, 2], 100.0, 0)
    );
    assert_eq!(at.at_mm, [150.0, 100.0, 2.0]);
}
