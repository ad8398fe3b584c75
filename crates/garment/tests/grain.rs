//! The grain, mirror pairs and seam roles the GarmentCode import derives, over every garment in
//! `tests/data/garmentcode`, checked against each piece's own geometry (not against the rule
//! that produced them): body panels' grain is their drawing's vertical and perpendicular to a
//! straight hem; a sleeve's grain runs from cuff to cap; mirror pairs are mirror images with
//! mirror-image grains; the seams between body panels are body seams, the rest are not.

use std::path::PathBuf;
use unseam_garment::limb::world_direction;
use unseam_garment::{
    Garment, Loaded, MatchMode, PieceRole, SeamMatch, SeamRole, Warning, import_garmentcode,
    load_garment, mirror_fit, piece_roles, read_native, seam_matches, seam_roles, write_native,
};
use unseam_geom::{Point, Vec2};

const GARMENTS: [&str; 5] = ["tshirt", "pants", "circle_skirt", "skirt_8_panels", "shirt_lapel"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn load(name: &str) -> Loaded {
    let path = root().join("tests/data/garmentcode").join(format!("{name}.json"));
    load_garment(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Angle between two directions, degrees, 0…180.
fn angle_deg(a: Vec2, b: Vec2) -> f64 {
    a.cross(b).atan2(a.dot(b)).abs().to_degrees()
}

/// Angle between two lines (directions up to sign), degrees, 0…90.
fn line_angle_deg(a: Vec2, b: Vec2) -> f64 {
    let d = angle_deg(a, b);
    d.min(180.0 - d)
}

/// Midpoint of a chain of segments: the mean of the two endpoints no other segment of the chain
/// shares (its two ends).
fn chain_midpoint(g: &Garment, piece: usize, segments: &[usize]) -> Point {
    let p = &g.pieces[piece];
    let ends: Vec<Point> = segments
        .iter()
        .flat_map(|&i| [p.boundary[i].curve.start(), p.boundary[i].curve.end()])
        .collect();
    let lone: Vec<Point> = ends
        .iter()
        .filter(|e| ends.iter().filter(|f| (**e - **f).hypot() < 1e-6).count() == 1)
        .copied()
        .collect();
    assert_eq!(lone.len(), 2, "{}: {segments:?} is not one chain", p.name);
    lone[0].midpoint(lone[1])
}

/// The pieces each segment of piece `pi` is sewn to (None: an opening).
fn sewn_to(g: &Garment, pi: usize) -> Vec<Option<usize>> {
    (0..g.pieces[pi].boundary.len())
        .map(|si| {
            let r = unseam_garment::SegmentRef { piece: pi, segment: si };
            g.seam_of(r).map(|(k, is_b)| {
                let s = &g.seams[k];
                if is_b { s.a.piece } else { s.b.piece }
            })
        })
        .collect()
}

#[test]
fn body_panels_grain_is_their_vertical_and_points_up_in_the_world() {
    for name in GARMENTS {
        let l = load(name);
        let g = &l.garment;
        let roles = piece_roles(g);
        for (p, role) in g.pieces.iter().zip(&roles) {
            assert!((p.grain.hypot() - 1.0).abs() < 1e-12, "{name}/{}: not a unit", p.name);
            // The print's up points up in the world on every piece.
            let pl = p.placement.as_ref().unwrap_or_else(|| panic!("{name}: no placement"));
            let up = world_direction(pl, p.grain);
            assert!(up[1] > 0.0, "{name}/{}: grain points down in the world: {up:?}", p.name);
            if *role == PieceRole::Body {
                let off = angle_deg(p.grain, Vec2::new(0.0, 1.0));
                println!("{name}/{}: body grain {off:.3}° from the drawing's +y", p.name);
                assert!(off < 3.0, "{name}/{}: {off}° from vertical", p.name);
            }
        }
    }
}

#[test]
fn torso_grain_follows_the_centre_seam_and_legs_stand_on_their_hem() {
    // The centre front/back seam (sewn to the mirror partner) is the torso's vertical.
    for name in ["tshirt", "shirt_lapel"] {
        let l = load(name);
        let g = &l.garment;
        for (pi, p) in g.pieces.iter().enumerate().filter(|(_, p)| p.name.contains("torso")) {
            let other = match p.name.strip_prefix("left_") {
                Some(rest) => format!("right_{rest}"),
                None => p.name.replacen("right_", "left_", 1),
            };
            let oi = g.piece_index(&other).unwrap_or_else(|| panic!("{other}"));
            let centre: Vec<usize> = sewn_to(g, pi)
                .iter()
                .enumerate()
                .filter(|(_, q)| **q == Some(oi))
                .map(|(i, _)| i)
                .collect();
            assert_eq!(centre.len(), 1, "{name}/{}", p.name);
            let c = &p.boundary[centre[0]].curve;
            let off = line_angle_deg(p.grain, c.end() - c.start());
            println!("{name}/{}: grain {off:.3}° from the centre seam", p.name);
            assert!(off < 1.0, "{name}/{}: {off}°", p.name);
        }
    }
    // A trouser leg's grain is perpendicular to its straight hem (the lowest opening) and runs
    // along the leg: within 3° of its longest straight seam with the same leg's other panel.
    let l = load("pants");
    let g = &l.garment;
    for (pi, p) in g.pieces.iter().enumerate().filter(|(_, p)| p.name.starts_with("pant_")) {
        let sewn = sewn_to(g, pi);
        let hem = (0..p.boundary.len())
            .filter(|&i| sewn[i].is_none() && p.boundary[i].curve.is_line())
            .min_by(|&a, &b| {
                let y = |i: usize| p.boundary[i].curve.eval(0.5).y;
                y(a).total_cmp(&y(b))
            })
            .unwrap_or_else(|| panic!("{}: no hem", p.name));
        let h = &p.boundary[hem].curve;
        let perp = 90.0 - line_angle_deg(p.grain, h.end() - h.start());
        let other_panel = |q: usize| {
            let n = &g.pieces[q].name;
            n.starts_with("pant_") && n != &p.name && n.ends_with(&p.name[p.name.len() - 2..])
        };
        let lengthwise = (0..p.boundary.len())
            .filter(|&i| sewn[i].is_some_and(other_panel) && p.boundary[i].curve.is_line())
            .max_by(|&a, &b| p.boundary[a].length().total_cmp(&p.boundary[b].length()))
            .unwrap_or_else(|| panic!("{}: no lengthwise seam", p.name));
        let s = &p.boundary[lengthwise].curve;
        let along = line_angle_deg(p.grain, s.end() - s.start());
        println!(
            "pants/{}: grain {perp:.3}° off the hem's normal, {along:.3}° off the leg seam",
            p.name
        );
        assert!(perp < 1.0 && along < 3.0, "pants/{}: {perp}° / {along}°", p.name);
    }
}

/// Every sleeve of `g` is a limb whose grain runs from the cuff (its opening) to the cap (the
/// segments sewn to body pieces) within 3°, and differs from the projected vertical by about the
/// arm's angle; returns how many sleeves there are.
fn check_sleeves(name: &str, g: &Garment) -> usize {
    let roles = piece_roles(g);
    let mut sleeves = 0;
    for (pi, p) in g.pieces.iter().enumerate().filter(|(_, p)| p.name.contains("sleeve")) {
        assert_eq!(roles[pi], PieceRole::Limb, "{name}/{}", p.name);
        let sewn = sewn_to(g, pi);
        let pick = |f: &dyn Fn(Option<usize>) -> bool| -> Vec<usize> {
            (0..sewn.len()).filter(|&i| f(sewn[i])).collect()
        };
        let cap = pick(&|q| q.is_some_and(|q| roles[q] == PieceRole::Body));
        let cuff = pick(&|q| q.is_none());
        let axis = chain_midpoint(g, pi, &cap) - chain_midpoint(g, pi, &cuff);
        let off = angle_deg(p.grain, axis);
        let v = unseam_garment::limb::vertical_in_piece(p).unwrap_or_else(|| panic!("flat"));
        let tilt = angle_deg(p.grain, v);
        println!("{name}/{}: grain {tilt:.2}° from the vertical, {off:.3}° from cuff→cap", p.name);
        assert!(off < 3.0, "{name}/{}: {off}° from the cuff→cap line", p.name);
        sleeves += 1;
    }
    sleeves
}

#[test]
fn sleeves_grain_runs_from_cuff_to_cap() {
    for name in ["tshirt", "shirt_lapel"] {
        let l = load(name);
        assert_eq!(check_sleeves(name, &l.garment), 4, "{name}");
        // GarmentCode holds these arms 45.48° below the horizontal: the grain is 44.52° from the
        // world vertical, not on it.
        for p in l.garment.pieces.iter().filter(|p| p.name.contains("sleeve")) {
            let v = unseam_garment::limb::vertical_in_piece(p).unwrap_or_else(|| panic!("flat"));
            let tilt = angle_deg(p.grain, v);
            assert!((tilt - 44.52).abs() < 0.01, "{name}/{}: {tilt}° from the vertical", p.name);
        }
    }
}

/// The t-shirt with both arms at `down` degrees below the horizontal (GarmentCode turns the
/// sleeve panels about z: +down on the right, −down on the left).
fn tshirt_with_arms_at(down: f64) -> String {
    let path = root().join("tests/data/garmentcode/tshirt.json");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{e}"));
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let panels = json["pattern"]["panels"].as_object_mut().unwrap_or_else(|| panic!("panels"));
    for (name, panel) in panels.iter_mut().filter(|(n, _)| n.contains("sleeve")) {
        let sign = if name.starts_with("right") { 1.0 } else { -1.0 };
        panel["rotation"][2] = serde_json::json!(sign * down);
    }
    json.to_string()
}

#[test]
fn sleeves_follow_the_arm_in_any_pose() {
    // Level (straight out: "up" is towards the shoulder), raised a little, held at 60°, and
    // hanging 10° from the body (not held out, but named a sleeve: the name is the hint).
    for down in [0.0, 5.0, 30.0, 60.0, 80.0] {
        let label = format!("tshirt, arms {down}° down");
        let l = import_garmentcode(&tshirt_with_arms_at(down), "pose.json")
            .unwrap_or_else(|e| panic!("{label}: {e}"));
        assert_eq!(check_sleeves(&label, &l.garment), 4, "{label}");
    }
}

#[test]
fn left_and_right_pieces_pair_up_with_mirror_image_grains() {
    let expected: [(&str, &[&str]); 5] = [
        ("tshirt", &["btorso", "ftorso", "sleeve_b", "sleeve_f"]),
        (
            "shirt_lapel",
            &["btorso", "collar_back", "collar_front", "ftorso", "sleeve_b", "sleeve_f"],
        ),
        ("pants", &["pant_b", "pant_f"]),
        ("circle_skirt", &[]),
        ("skirt_8_panels", &[]),
    ];
    for (name, stems) in expected {
        let l = load(name);
        let g = &l.garment;
        let mut pairs: Vec<(String, String)> = g
            .pieces
            .iter()
            .filter_map(|p| p.mirror_of.clone().map(|m| (p.name.clone(), m)))
            .collect();
        pairs.sort();
        let want: Vec<(String, String)> = stems
            .iter()
            .map(|s| {
                if s.starts_with("pant") {
                    (format!("{s}_l"), format!("{s}_r"))
                } else {
                    (format!("left_{s}"), format!("right_{s}"))
                }
            })
            .collect();
        assert_eq!(pairs, want, "{name}");
        for (left, right) in &pairs {
            let (a, b) = (
                &g.pieces[g.piece_index(left).unwrap_or(0)],
                &g.pieces[g.piece_index(right).unwrap_or(0)],
            );
            let fit = mirror_fit(a, b).unwrap_or_else(|e| panic!("{name}: {left}/{right}: {e}"));
            let off = angle_deg(a.grain, fit.map_direction(b.grain));
            println!(
                "{name}: {left} = mirror of {right}: fit {:.2e} mm, rotation {:.3}°, grains {off:.4}° apart",
                fit.max_deviation_mm,
                fit.rotation.to_degrees()
            );
            assert!(fit.max_deviation_mm < 1e-6, "{name}: {left}: {} mm", fit.max_deviation_mm);
            assert!(off < 0.5, "{name}: {left}/{right}: grains {off}° apart after mirroring");
        }
        assert!(
            !l.warnings.iter().any(|w| matches!(w, Warning::MirrorPairRejected { .. })),
            "{name}: {:?}",
            l.warnings
        );
    }
}

/// The t-shirt with one vertex of `left_sleeve_f` moved by `dx` cm.
fn tshirt_with_moved_left_sleeve(dx: f64) -> String {
    let path = root().join("tests/data/garmentcode/tshirt.json");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{e}"));
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let v = &mut json["pattern"]["panels"]["left_sleeve_f"]["vertices"][2][0];
    *v = serde_json::json!(v.as_f64().unwrap_or(0.0) + dx);
    json.to_string()
}

#[test]
fn a_name_pair_whose_shapes_differ_is_no_pair_and_says_so() {
    // 2 cm off: not a mirror image. The other pairs stand.
    let l = import_garmentcode(&tshirt_with_moved_left_sleeve(2.0), "moved.json")
        .unwrap_or_else(|e| panic!("{e}"));
    let g = &l.garment;
    let left = &g.pieces[g.piece_index("left_sleeve_f").unwrap_or(0)];
    assert_eq!(left.mirror_of, None);
    let said: Vec<String> = l
        .warnings
        .iter()
        .filter(|w| matches!(w, Warning::MirrorPairRejected { .. }))
        .map(|w| w.to_string())
        .collect();
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(
        said[0].starts_with(
            "moved.json: pieces 'left_sleeve_f' and 'right_sleeve_f' are named as a left/right \
             pair, but their segment lengths differ by more than 1 mm"
        ),
        "{}",
        said[0]
    );
    assert_eq!(g.pieces.iter().filter(|p| p.mirror_of.is_some()).count(), 3);
    // 0.05 mm off (0.005 cm) is within the 1 mm tolerance: still a pair.
    let l = import_garmentcode(&tshirt_with_moved_left_sleeve(0.005), "nudged.json")
        .unwrap_or_else(|e| panic!("{e}"));
    let g = &l.garment;
    let left = &g.pieces[g.piece_index("left_sleeve_f").unwrap_or(0)];
    assert_eq!(left.mirror_of.as_deref(), Some("right_sleeve_f"));
}

#[test]
fn body_seams_must_match_limb_and_attachment_seams_prefer() {
    for name in GARMENTS {
        let l = load(name);
        let g = &l.garment;
        let roles = piece_roles(g);
        let seams = seam_roles(g);
        for (s, role) in g.seams.iter().zip(&seams) {
            let (a, b) = (&g.pieces[s.a.piece].name, &g.pieces[s.b.piece].name);
            let has = |w: &str| a.contains(w) || b.contains(w);
            let want = if has("wb") || has("collar") {
                SeamRole::Attachment
            } else if has("sleeve") {
                SeamRole::Limb
            } else {
                SeamRole::Body
            };
            assert_eq!(*role, want, "{name}: {} ~ {}", g.segment_name(s.a), g.segment_name(s.b));
        }
        // Under `body` exactly the body seams must match; under `all`, every seam.
        let body = seam_matches(g, MatchMode::Body);
        for (m, r) in body.iter().zip(&seams) {
            assert_eq!(*m == SeamMatch::Must, *r == SeamRole::Body);
            assert!(matches!(m, SeamMatch::Must | SeamMatch::Prefer));
        }
        assert!(seam_matches(g, MatchMode::All).iter().all(|m| *m == SeamMatch::Must));
        let count = |r: PieceRole| roles.iter().filter(|x| **x == r).count();
        println!(
            "{name}: {} body, {} limb, {} attachment pieces; {} of {} seams are body seams",
            count(PieceRole::Body),
            count(PieceRole::Limb),
            count(PieceRole::Attachment),
            seams.iter().filter(|r| **r == SeamRole::Body).count(),
            seams.len()
        );
    }
    // Trousers: every seam between trouser panels — inseams, outseams, crotch, centre front and
    // back, darts — is a body seam.
    let l = load("pants");
    let g = &l.garment;
    let pant_seams = g
        .seams
        .iter()
        .zip(seam_roles(g))
        .filter(|(s, _)| {
            g.pieces[s.a.piece].name.starts_with("pant")
                && g.pieces[s.b.piece].name.starts_with("pant")
        })
        .inspect(|(_, r)| assert_eq!(*r, SeamRole::Body))
        .count();
    assert_eq!(pant_seams, 14);
}

#[test]
fn grain_and_mirror_partners_survive_the_native_format_bit_for_bit() {
    for name in GARMENTS {
        let g = load(name).garment;
        let text = write_native(&g);
        let back =
            read_native(&text, "again.unseam.json").unwrap_or_else(|e| panic!("{e}")).garment;
        for (p, q) in g.pieces.iter().zip(&back.pieces) {
            assert_eq!(
                (p.grain.x.to_bits(), p.grain.y.to_bits()),
                (q.grain.x.to_bits(), q.grain.y.to_bits()),
                "{name}/{}",
                p.name
            );
            assert_eq!(p.mirror_of, q.mirror_of);
        }
        assert_eq!(seam_roles(&g), seam_roles(&back), "{name}");
    }
}

/// The garment with every panel redrawn turned by its own angle (17° + 29° × its index) about
/// its origin, and its rotation turned back (R·Rz(−φ), appended to the intrinsic XYZ angles), so
/// that every panel sits exactly where it sat in 3D.
fn redrawn_turned(name: &str) -> String {
    let path = root().join("tests/data/garmentcode").join(format!("{name}.json"));
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{e}"));
    let mut json: serde_json::Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{e}"));
    let panels = json["pattern"]["panels"].as_object_mut().unwrap_or_else(|| panic!("panels"));
    for (k, panel) in panels.values_mut().enumerate() {
        let phi = 17.0 + 29.0 * k as f64;
        let (s, c) = phi.to_radians().sin_cos();
        for v in panel["vertices"].as_array_mut().unwrap_or_else(|| panic!("vertices")) {
            let (x, y) = (v[0].as_f64().unwrap_or(0.0), v[1].as_f64().unwrap_or(0.0));
            *v = serde_json::json!([c * x - s * y, s * x + c * y]);
        }
        let rz = panel["rotation"][2].as_f64().unwrap_or(0.0);
        panel["rotation"][2] = serde_json::json!(rz - phi);
    }
    json.to_string()
}

#[test]
fn the_grain_does_not_depend_on_how_a_panel_is_drawn() {
    // Turning a panel's drawing (and its rotation back) changes nothing in the world: the grain
    // must point the same way in 3D, the pairs and the roles must stay.
    for name in GARMENTS {
        let plain = load(name).garment;
        let turned = import_garmentcode(&redrawn_turned(name), "turned.json")
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .garment;
        for (p, q) in plain.pieces.iter().zip(&turned.pieces) {
            let world = |piece: &unseam_garment::Piece| {
                let pl = piece.placement.as_ref().unwrap_or_else(|| panic!("placement"));
                world_direction(pl, piece.grain)
            };
            let (a, b) = (world(p), world(q));
            let dot: f64 = (0..3).map(|i| a[i] * b[i]).sum();
            let off = dot.clamp(-1.0, 1.0).acos().to_degrees();
            assert!(off < 0.01, "{name}/{}: the grain moved {off}° in the world", p.name);
            assert_ne!(q.grain, p.grain, "{name}/{}: the drawing was not turned", p.name);
            assert_eq!(p.mirror_of, q.mirror_of, "{name}/{}", p.name);
        }
        assert_eq!(piece_roles(&plain), piece_roles(&turned), "{name}");
        assert_eq!(seam_roles(&plain), seam_roles(&turned), "{name}");
    }
}
