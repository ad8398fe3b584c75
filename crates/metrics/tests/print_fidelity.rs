//! Known-answer tests of the print-fidelity metrics on synthetic parameterizations: the print's
//! rotation against the grain (modulo the group's rotations, mirrored maps), its scale, mirror
//! pairs, pattern angle sums at vertices (irregular vertices, cones) and C0 on the exact seam
//! curves. Each expected number follows from the construction.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::f64::consts::PI;
use unseam_garment::{Curve, Garment, Piece, Seam, Segment, SegmentRef};
use unseam_geom::{CubicBez, Line, Linear2, Point, Vec2};
use unseam_metrics::{FidelityLimits, Metrics, evaluate, rotation_angle, vertex_angles};
use unseam_param::{MethodName, Parameterization, PieceParam};
use unseam_wallpaper::{Group, GroupName};

const TILE_MM: f64 = 40.0;
const W: f64 = 100.0;
const H: f64 = 60.0;

fn deg(x: f64) -> f64 {
    x * PI / 180.0
}

fn line(id: &str, a: (f64, f64), b: (f64, f64)) -> Segment {
    Segment { id: id.into(), curve: Curve::Line(Line::new(a, b)) }
}

/// A W × H rectangle with origin at `x0`, grain at `grain_deg` counter-clockwise from +y.
fn rect_piece(name: &str, x0: f64, grain_deg: f64) -> Piece {
    let mut p = Piece::new(
        name,
        vec![
            line("bottom", (x0, 0.0), (x0 + W, 0.0)),
            line("right", (x0 + W, 0.0), (x0 + W, H)),
            line("top", (x0 + W, H), (x0, H)),
            line("left", (x0, H), (x0, 0.0)),
        ],
    );
    let g = deg(grain_deg);
    p.grain = Vec2::new(-g.sin(), g.cos());
    p
}

/// A regular grid mesh of [x0, x0 + W] × [0, H], CCW triangles, uv per corner from `uv(xy)`.
fn grid_mesh(name: &str, x0: f64, uv: impl Fn(Point) -> Point) -> PieceParam {
    let (nx, ny) = (10, 6);
    let mut vertices = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            vertices.push(Point::new(x0 + W * i as f64 / nx as f64, H * j as f64 / ny as f64));
        }
    }
    let id = |i: usize, j: usize| (j * (nx + 1) + i) as u32;
    let mut triangles = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let uvs = triangles.iter().map(|t| t.map(|k| uv(vertices[k as usize]))).collect();
    PieceParam::new(name, vertices, triangles, uvs).unwrap()
}

/// The linear map uv = L·xy / tile with L = [[a, b], [c, d]].
fn linear(l: Linear2) -> impl Fn(Point) -> Point {
    move |p| (l.apply(p.to_vec2()) / TILE_MM).to_point()
}

/// R(−φ): the print's up turned φ counter-clockwise in the fabric.
fn print_turned(phi_deg: f64) -> Linear2 {
    let a = deg(-phi_deg);
    Linear2::new(a.cos(), -a.sin(), a.sin(), a.cos())
}

/// diag(−1, 1)·L.
fn mirrored(l: Linear2) -> Linear2 {
    Linear2::new(-l.col_x.x, -l.col_y.x, l.col_x.y, l.col_y.y)
}

fn measure(garment: &Garment, group: GroupName, pieces: Vec<PieceParam>) -> Metrics {
    let group = Group::new(group);
    let param =
        Parameterization::new(MethodName::Shape, group.name, group.lattice, TILE_MM, pieces)
            .unwrap();
    let m = evaluate(garment, &param, &group);
    assert!(m.problems.is_empty(), "{:?}", m.problems);
    m
}

/// One rectangle on grain `grain_deg`, printed by `l`, measured modulo `group`.
fn one_piece(group: GroupName, grain_deg: f64, l: Linear2) -> Metrics {
    let g = Garment {
        name: "one".into(),
        pieces: vec![rect_piece("p", 0.0, grain_deg)],
        seams: vec![],
    };
    measure(&g, group, vec![grid_mesh("p", 0.0, linear(l))])
}

#[test]
fn a_print_turned_ten_degrees_reports_ten() {
    let m = one_piece(GroupName::P1, 0.0, print_turned(10.0));
    let p = &m.print.pieces[0].print;
    assert!((p.rotation_deg - 10.0).abs() < 0.01, "{p:?}");
    assert!(p.spread_deg < 1e-9 && !p.mirrored);
    assert!((p.scale_p05 - 1.0).abs() < 1e-9 && p.scale_outside == 0.0);
    assert_eq!(m.print.rotation_order, 1);
    assert!((m.print.rotation_max_abs_deg - 10.0).abs() < 0.01);
    // θ of the module doc on the matrix itself.
    assert!((rotation_angle(&print_turned(10.0)).to_degrees() - 10.0).abs() < 1e-9);
}

#[test]
fn the_grain_shifts_the_rotation() {
    // Grain 30°, print turned 10°: 20° clockwise of the grain.
    let m = one_piece(GroupName::P1, 30.0, print_turned(10.0));
    let p = &m.print.pieces[0].print;
    assert!((p.grain_deg - 30.0).abs() < 1e-9);
    assert!((p.rotation_deg + 20.0).abs() < 0.01, "{p:?}");
    // Printed along the grain: 0.
    let m = one_piece(GroupName::P1, 30.0, print_turned(30.0));
    assert!(m.print.pieces[0].print.rotation_deg.abs() < 0.01);
}

#[test]
fn rotations_wrap_modulo_the_groups_rotations() {
    // p4: 95° is 5°; p6: 95° is −25°; p2: 95° is −85°.
    for (group, want) in [(GroupName::P4, 5.0), (GroupName::P6, -25.0), (GroupName::P2, -85.0)] {
        let m = one_piece(group, 0.0, print_turned(95.0));
        let r = m.print.pieces[0].print.rotation_deg;
        assert!((r - want).abs() < 0.01, "{group:?}: {r}");
    }
    // The upper end of the interval is kept: +45° under p4, not −45°.
    let m = one_piece(GroupName::P4, 0.0, print_turned(45.0));
    assert!((m.print.pieces[0].print.rotation_deg - 45.0).abs() < 0.01);
}

#[test]
fn a_mirrored_print_reports_the_direction_of_its_up() {
    // The print mirrored left–right, its up 10° counter-clockwise of +y.
    let m = one_piece(GroupName::P1, 0.0, mirrored(print_turned(10.0)));
    let p = &m.print.pieces[0].print;
    assert!(p.mirrored, "{p:?}");
    assert_eq!(m.pieces[0].orientation, -1);
    assert!((p.rotation_deg - 10.0).abs() < 0.01, "{p:?}");
    // With a 30° grain and the up at 40°: +10°, which is −(θ(J·diag(−1, 1)) + grain), the
    // comparison of the mirrored piece with the mirrored grain turned back into the piece's sense.
    let l = mirrored(print_turned(40.0));
    let m = one_piece(GroupName::P1, 30.0, l);
    let r = m.print.pieces[0].print.rotation_deg;
    assert!((r - 10.0).abs() < 0.01, "{r}");
    let jm = Linear2::new(-l.col_x.x, l.col_y.x, -l.col_x.y, l.col_y.y); // J·diag(−1, 1)
    assert!((-(rotation_angle(&jm).to_degrees() + 30.0) - r).abs() < 0.01);
    // The same up direction upside down and mirrored (diag(1, −1)): 180° off under p1, 0 under p2.
    let flip_y = Linear2::new(1.0, 0.0, 0.0, -1.0);
    let m = one_piece(GroupName::P1, 0.0, flip_y);
    assert!((m.print.pieces[0].print.rotation_deg.abs() - 180.0).abs() < 0.01);
    let m = one_piece(GroupName::P2, 0.0, flip_y);
    assert!(m.print.pieces[0].print.rotation_deg.abs() < 0.01);
}

#[test]
fn a_print_at_half_scale_reports_half() {
    let half = Linear2::new(0.5, 0.0, 0.0, 0.5);
    let m = one_piece(GroupName::P4, 0.0, half);
    let p = &m.print.pieces[0].print;
    for s in [p.scale_p05, p.scale_p50, p.scale_min, m.print.scale_p05_min] {
        assert!((s - 0.5).abs() < 1e-9, "{p:?}");
    }
    assert!((p.scale_outside - 1.0).abs() < 1e-12 && (m.print.scale_outside - 1.0).abs() < 1e-12);
    // The default limit (p05 ≥ 0.5) lets it pass, a stricter one names the piece.
    assert!(FidelityLimits::default().failures(&m).is_empty());
    let strict = FidelityLimits { min_scale: Some(0.6), ..FidelityLimits::default() };
    let f = strict.failures(&m);
    assert_eq!(f.len(), 1, "{f:?}");
    assert!(f[0].contains("p (0.500)"), "{f:?}");
}

/// Two rectangles side by side, `b` naming `a` as its mirror, printed by `la` and `lb`.
fn pair(la: Linear2, lb: Linear2) -> Metrics {
    let mut b = rect_piece("b", W + 20.0, 0.0);
    b.mirror_of = Some("a".into());
    let g =
        Garment { name: "pair".into(), pieces: vec![rect_piece("a", 0.0, 0.0), b], seams: vec![] };
    measure(
        &g,
        GroupName::P1,
        vec![grid_mesh("a", 0.0, linear(la)), grid_mesh("b", W + 20.0, linear(lb))],
    )
}

#[test]
fn a_mirror_pair_turned_opposite_ways_is_symmetric_and_the_same_way_is_not() {
    let m = pair(print_turned(7.0), print_turned(-7.0));
    assert_eq!(m.print.pairs.len(), 1);
    let q = &m.print.pairs[0];
    assert_eq!((q.piece.as_str(), q.mirror_of.as_str()), ("b", "a"));
    assert!(q.rotation_asymmetry_deg < 0.01, "{q:?}");
    assert!(q.scale_difference_pct < 1e-9);
    let m = pair(print_turned(7.0), print_turned(7.0));
    let q = &m.print.pairs[0];
    assert!((q.rotation_asymmetry_deg - 14.0).abs() < 0.01, "{q:?}");
    assert!((m.print.pair_asymmetry_max_deg - 14.0).abs() < 0.01);
    // 10 % larger motif on one side: scale medians 1 and 1/1.1 differ by 9.5 % of their mean.
    let m = pair(print_turned(7.0), Linear2::new(1.0 / 1.1, 0.0, 0.0, 1.0 / 1.1));
    let want = 100.0 * (1.0 - 1.0 / 1.1) / (0.5 * (1.0 + 1.0 / 1.1));
    assert!((m.print.pairs[0].scale_difference_pct - want).abs() < 1e-9);
    let limits = FidelityLimits { max_pair_asymmetry_deg: Some(5.0), ..FidelityLimits::default() };
    assert!(limits.failures(&pair(print_turned(7.0), print_turned(-7.0))).is_empty());
    assert_eq!(limits.failures(&pair(print_turned(7.0), print_turned(7.0))).len(), 1);
}

#[test]
fn a_piece_printed_as_the_exact_mirror_image_of_its_partner_is_symmetric() {
    // b is a mirrored across x = 0 (triangles re-ordered to stay counter-clockwise) and printed
    // with a's print composed with that mirror: det < 0, the mirror image of a's fabric.
    let la = print_turned(7.0);
    let a = grid_mesh("a", 0.0, linear(la));
    let flip = |p: Point| Point::new(-p.x, p.y);
    let vertices: Vec<Point> = a.vertices().iter().map(|&p| flip(p)).collect();
    let triangles: Vec<[u32; 3]> = a.triangles().iter().map(|t| [t[0], t[2], t[1]]).collect();
    let uv = triangles.iter().map(|t| t.map(|k| linear(la)(flip(vertices[k as usize])))).collect();
    let b = PieceParam::new("b", vertices, triangles, uv).unwrap();
    let mut pb = rect_piece("b", -W, 0.0);
    pb.mirror_of = Some("a".into());
    let g = Garment {
        name: "mirror".into(),
        pieces: vec![rect_piece("a", 0.0, 0.0), pb],
        seams: vec![],
    };
    let m = measure(&g, GroupName::P1, vec![a, b]);
    let (pa, pb) = (&m.print.pieces[0].print, &m.print.pieces[1].print);
    assert!(!pa.mirrored && pb.mirrored);
    assert!((pa.rotation_deg - 7.0).abs() < 0.01 && (pb.rotation_deg + 7.0).abs() < 0.01);
    assert!(m.print.pairs[0].rotation_asymmetry_deg < 0.01, "{:?}", m.print.pairs);
}

/// A fan of `k` triangles around (0, 0) in mm, each printed as the same equilateral tile
/// triangle with its 60° corner at the centre (per-corner pattern points).
fn rosette(k: usize) -> PieceParam {
    let mut vertices = vec![Point::new(0.0, 0.0)];
    for i in 0..k {
        let a = 2.0 * PI * i as f64 / k as f64;
        vertices.push(Point::new(50.0 * a.cos(), 50.0 * a.sin()));
    }
    let triangles: Vec<[u32; 3]> =
        (0..k).map(|i| [0, 1 + i as u32, 1 + ((i + 1) % k) as u32]).collect();
    let tile = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(0.5, 3f64.sqrt() / 2.0)];
    let uv = vec![tile; k];
    PieceParam::new("rosette", vertices, triangles, uv).unwrap()
}

#[test]
fn a_five_petal_rosette_is_an_irregular_vertex_and_a_cone_under_p6() {
    let r5 = rosette(5);
    let v = vertex_angles(&r5, 1, 6);
    assert_eq!((v.interior, v.irregular, v.cones.len()), (1, 1, 1), "{v:?}");
    let c = &v.cones[0];
    assert!((c.angle_sum_deg - 300.0).abs() < 1e-9 && (c.index - 1.0 / 6.0).abs() < 1e-12);
    assert_eq!(c.at_mm, [0.0, 0.0]);
    // 300° is off 360° but no multiple of 90°: irregular, not a cone, under p4.
    let v = vertex_angles(&r5, 1, 4);
    assert_eq!((v.irregular, v.cones.len()), (1, 0));
    // Seven petals: −1/6; six: regular.
    let v = vertex_angles(&rosette(7), 1, 6);
    assert!((v.cones[0].index + 1.0 / 6.0).abs() < 1e-12 && v.cones[0].angle_sum_deg > 419.9);
    let v = vertex_angles(&rosette(6), 1, 6);
    assert_eq!((v.interior, v.irregular, v.cones.len()), (1, 0, 0));
}

#[test]
fn a_continuous_grid_has_no_irregular_vertices_and_the_metrics_count_them() {
    let m = one_piece(GroupName::P4, 0.0, print_turned(10.0));
    // The 10 × 6 grid has 9 × 5 interior vertices.
    assert_eq!((m.print.interior_vertices, m.print.irregular_vertices), (45, 0));
    assert_eq!(m.print.pieces[0].interior_vertices, 45);
    assert!(m.print.cones.is_empty() && m.print.irregular_share == 0.0);
}

/// Two pieces sewn along one cubic: a is [0, 100] × [0, 100] with its right side bulging to
/// x ≈ 122, b lies right of the same curve up to x = 200. Both in one coordinate system.
fn curved_pair() -> Garment {
    let bulge = CubicBez::new((100.0, 0.0), (130.0, 30.0), (130.0, 70.0), (100.0, 100.0));
    let back = CubicBez::new((100.0, 100.0), (130.0, 70.0), (130.0, 30.0), (100.0, 0.0));
    let a = Piece::new(
        "a",
        vec![
            line("bottom", (0.0, 0.0), (100.0, 0.0)),
            Segment { id: "curve".into(), curve: Curve::Cubic(bulge) },
            line("top", (100.0, 100.0), (0.0, 100.0)),
            line("left", (0.0, 100.0), (0.0, 0.0)),
        ],
    );
    let b = Piece::new(
        "b",
        vec![
            line("bottom", (100.0, 0.0), (200.0, 0.0)),
            line("right", (200.0, 0.0), (200.0, 100.0)),
            line("top", (200.0, 100.0), (100.0, 100.0)),
            Segment { id: "curve".into(), curve: Curve::Cubic(back) },
        ],
    );
    Garment {
        name: "curved".into(),
        pieces: vec![a, b],
        seams: vec![Seam {
            a: SegmentRef { piece: 0, segment: 1 },
            b: SegmentRef { piece: 1, segment: 3 },
            same_direction: false,
            matching: Default::default(),
        }],
    }
}

/// The curved pair meshed coarsely (20 mm chords: a sagitta of ~0.5 mm), printed by `fa`, `fb`.
fn curved(fa: impl Fn(Point) -> Point, fb: impl Fn(Point) -> Point) -> Metrics {
    let g = curved_pair();
    let mesh =
        unseam_mesh::mesh_garment(&g, &unseam_mesh::MeshOptions::with_spacing(20.0)).unwrap();
    let pieces = mesh
        .pieces
        .iter()
        .zip(&g.pieces)
        .zip([&fa as &dyn Fn(Point) -> Point, &fb])
        .map(|((pm, gp), f)| {
            let uv = pm.triangles.iter().map(|t| t.map(|k| f(pm.vertices[k as usize]))).collect();
            PieceParam::new(&gp.name, pm.vertices.clone(), pm.triangles.clone(), uv).unwrap()
        })
        .collect();
    measure(&g, GroupName::P1, pieces)
}

#[test]
fn a_linear_map_across_a_curved_seam_is_continuous_on_the_exact_curve() {
    let l = linear(Linear2::new(0.9, -0.3, 0.3, 0.9));
    let m = curved(&l, &l);
    let s = &m.seams[0];
    // The chords are coarse (the boundary strays ≥ 0.3 mm from the curve) but the map is one
    // linear map, so extrapolating each side's triangle to the curve point is exact.
    assert!(s.boundary_max_mm > 0.3, "{s:?}");
    assert!(s.curve_c0_max_mm <= 1e-6, "{s:?}");
    assert_eq!(s.curve_unmeasured, 0);
    assert!(s.curve_c0_p95_mm <= s.curve_c0_max_mm);
}

#[test]
fn a_known_offset_across_a_curved_seam_is_measured_as_that_offset() {
    // Side b shifted by 0.1 tile: 4 mm everywhere on the curve (no lattice vector is nearer).
    let l = linear(Linear2::new(1.0, 0.0, 0.0, 1.0));
    let shifted = |p: Point| l(p) + Vec2::new(0.1, 0.0);
    let m = curved(&l, shifted);
    let s = &m.seams[0];
    assert!((s.curve_c0_max_mm - 4.0).abs() < 1e-6, "{s:?}");
    assert!((s.curve_c0_p95_mm - 4.0).abs() < 1e-6, "{s:?}");
    assert!((m.overall.curve_c0_max_mm - 4.0).abs() < 1e-6);
    let limits = FidelityLimits { max_curve_seam_mm: Some(1.0), ..FidelityLimits::default() };
    let f = limits.failures(&m);
    assert!(f.len() == 1 && f[0].contains("a.curve~b.curve (4.000 mm)"), "{f:?}");
}

#[test]
fn a_report_without_the_print_section_still_reads() {
    // report.json of an earlier version: no `print`, no curve fields.
    let m = one_piece(GroupName::P4, 0.0, print_turned(10.0));
    let mut v = serde_json::to_value(&m).unwrap();
    v.as_object_mut().unwrap().remove("print");
    v["overall"].as_object_mut().unwrap().remove("curve_c0_max_mm");
    let back: Metrics = serde_json::from_value(v).unwrap();
    assert_eq!(back.print, Default::default());
    // And the fields are where docs/output.md says.
    let v = serde_json::to_value(&m).unwrap();
    for key in
        ["rotation_deg", "spread_deg", "scale_p05", "scale_min", "scale_outside", "irregular_share"]
    {
        assert!(v["print"]["pieces"][0].get(key).is_some(), "{key}");
    }
    for key in ["pairs", "cones", "cones_total", "irregular_share", "rotation_order"] {
        assert!(v["print"].get(key).is_some(), "{key}");
    }
}
