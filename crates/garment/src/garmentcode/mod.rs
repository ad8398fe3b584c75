//! Import a GarmentCode (pygarment) specification JSON (format notes: FORMAT.md next to the test
//! garments) into a [`Garment`].
//!
//! The mapping, in the order it is done:
//! * units: coordinates, translations and arc radii × 1000 / `units_in_meter` (cm → mm);
//! * panels are taken in name order (the file's key order changes from run to run) and become
//!   pieces of the same name; edge i becomes segment `e<i>` — or, when it has to be cut into n
//!   parts (below), segments `e<i>a`, `e<i>b`, … (`e<i>_<k>` beyond 26 parts);
//! * lines stay lines, quadratics are raised to cubics exactly, cubics are kept; circle arcs
//!   become one cubic when that is within [`ARC_TOLERANCE_MM`] of the circle, otherwise n
//!   equal-angle cubics. Since a seam joins whole segments, the stitch partner of a cut edge is
//!   cut into the same n parts at equal normalised arclength, and the seam becomes n seams
//!   pairing part k of one side with part n−1−k of the other (part k for `right_wrong`);
//! * a panel whose loop is clockwise is stored as seen from the wrong side (FORMAT.md §4):
//!   it is mirrored x → −x, which makes it counter-clockwise *and* seen from the printed side.
//!   The loop order and each edge's direction are kept, so GarmentCode's stitch rule — sides run
//!   opposite ways (a's start meets b's end), the same way for `right_wrong` — is unchanged and is
//!   exactly unseam's seam rule. The placement records `mirrored` so that
//!   world = R · (−x, y, 0) + translation still reproduces the source's 3D position;
//! * stitches become seams with the smaller segment reference as `a` (the rule is symmetric),
//!   sorted, so the result does not depend on the file's stitch order either;
//! * after validation, each piece's grain is derived from its placement ([`grain`]: the world
//!   vertical in the panel's plane, along the limb on a limb held out), and left/right pairs
//!   whose shapes are mirror images get `mirror_of` on the left piece ([`crate::mirror`]; a name
//!   pair whose shapes differ is a warning).

mod arc;
mod edge;
mod grain;
mod schema;

pub use arc::{ARC_TOLERANCE_MM, CircleArc};
pub use edge::EdgeShape;

use crate::error::{GarmentError, SeamLabel};
use crate::load::{Loaded, finish};
use crate::names::quoted_list;
use crate::{Garment, Piece, Placement, Seam, Segment, SegmentRef};
use edge::{quadratic_to_cubic, rel_to_abs};
use schema::{GcEdge, GcFile};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;
use unseam_geom::{Affine, CubicBez, Line, Point};

/// One side of a stitch: (panel index in name order, edge index).
type EdgeKey = (usize, usize);

/// A decoded stitch.
struct Stitch {
    a: EdgeKey,
    b: EdgeKey,
    right_wrong: bool,
}

/// Import a GarmentCode specification: convert, mirror wrong-side panels, orient, validate.
/// `source_name` starts every message and gives the garment its name (the file stem, without a
/// `_specification` suffix).
pub fn import_garmentcode(text: &str, source_name: &str) -> Result<Loaded, GarmentError> {
    let file = source_name;
    let json: GcFile =
        serde_json::from_str(text).map_err(|e| GarmentError::json(file, text, &e))?;
    let units_in_meter = units_in_meter(&json, file)?;
    let scale = 1000.0 / units_in_meter;
    let names: Vec<&String> = json.pattern.panels.keys().collect();
    check_counts(&json, file)?;
    let shapes = edge_shapes(&json, scale, file)?;
    let stitches = json
        .pattern
        .stitches
        .iter()
        .enumerate()
        .map(|(k, s)| decode_stitch(s, k, &names, &shapes, file))
        .collect::<Result<Vec<_>, _>>()?;
    check_stitch_uses(&stitches, &names, file)?;
    let parts = edge_parts(&shapes, &stitches);
    let (pieces, first) = build_pieces(&json, &shapes, &parts, scale);
    let seams = build_seams(&stitches, &parts, &first);
    let garment = Garment { name: garment_name(file), pieces, seams };
    let units = format!(
        "\"units_in_meter\": {} ({} mm each)",
        crate::error::Num(units_in_meter),
        crate::error::Num(scale)
    );
    let mut loaded = finish(garment, file, &units)?;
    grain::derive_grains(&mut loaded.garment);
    let pair_warnings = crate::mirror::pair_mirrors(&mut loaded.garment, file);
    loaded.warnings.extend(pair_warnings);
    Ok(loaded)
}

/// `properties.units_in_meter` (default 100: centimetres), refused unless positive and finite,
/// and the old absolute-curvature templates refused.
fn units_in_meter(json: &GcFile, file: &str) -> Result<f64, GarmentError> {
    let units_in_meter = json.properties.units_in_meter.unwrap_or(100.0);
    if !(units_in_meter.is_finite() && units_in_meter > 0.0) {
        return Err(GarmentError::BadUnitsInMeter {
            file: file.into(),
            value: crate::error::Num(units_in_meter),
        });
    }
    if json.properties.curvature_coords.as_deref() == Some("absolute") {
        return Err(GarmentError::Unsupported {
            file: file.into(),
            problem: "\"curvature_coords\": \"absolute\" (old GarmentCode templates) is not read; \
                      re-export the pattern with a current GarmentCode (relative curvature)"
                .into(),
        });
    }
    Ok(units_in_meter)
}

/// Edge geometry in mm, panel-local coordinates as stored, panels in name order.
fn edge_shapes(json: &GcFile, scale: f64, file: &str) -> Result<Vec<Vec<EdgeShape>>, GarmentError> {
    let mut shapes: Vec<Vec<EdgeShape>> = Vec::with_capacity(json.pattern.panels.len());
    for (name, panel) in &json.pattern.panels {
        let verts: Vec<Point> =
            panel.vertices.iter().map(|v| Point::new(v[0] * scale, v[1] * scale)).collect();
        let edges = panel
            .edges
            .iter()
            .enumerate()
            .map(|(i, e)| decode_edge(e, &verts, scale, file, name, i))
            .collect::<Result<Vec<_>, _>>()?;
        shapes.push(edges);
    }

    Ok(shapes)
}

/// No stitch sews an edge to itself, and no edge is in two stitches.
fn check_stitch_uses(
    stitches: &[Stitch],
    names: &[&String],
    file: &str,
) -> Result<(), GarmentError> {
    let mut stitch_of: BTreeMap<EdgeKey, usize> = BTreeMap::new();
    for (k, s) in stitches.iter().enumerate() {
        if s.a == s.b {
            return Err(GarmentError::SeamToItself {
                file: file.into(),
                seam: SeamLabel::stitches(k),
                piece: names[s.a.0].clone(),
                segment: format!("e{}", s.a.1),
            });
        }
        for key in [s.a, s.b] {
            if let Some(&first) = stitch_of.get(&key) {
                return Err(GarmentError::SegmentInTwoSeams {
                    file: file.into(),
                    piece: names[key.0].clone(),
                    segment: format!("e{}", key.1),
                    first: SeamLabel::stitches(first),
                    second: SeamLabel::stitches(k),
                });
            }
            stitch_of.insert(key, k);
        }
    }
    Ok(())
}

/// How many parts each edge becomes: its own need, or its partner's if larger.
fn edge_parts(shapes: &[Vec<EdgeShape>], stitches: &[Stitch]) -> Vec<Vec<usize>> {
    let mut parts: Vec<Vec<usize>> =
        shapes.iter().map(|p| p.iter().map(|e| e.min_parts(ARC_TOLERANCE_MM)).collect()).collect();
    for s in stitches {
        let n = parts[s.a.0][s.a.1].max(parts[s.b.0][s.b.1]);
        parts[s.a.0][s.a.1] = n;
        parts[s.b.0][s.b.1] = n;
    }
    parts
}

/// The pieces (counter-clockwise, mirrored where stored from the wrong side) and `first[p][e]`,
/// the index of edge e's first segment in piece p.
fn build_pieces(
    json: &GcFile,
    shapes: &[Vec<EdgeShape>],
    parts: &[Vec<usize>],
    scale: f64,
) -> (Vec<Piece>, Vec<Vec<usize>>) {
    let mut pieces = Vec::with_capacity(shapes.len());
    let mut first: Vec<Vec<usize>> = Vec::with_capacity(shapes.len());
    for (p, (name, panel)) in json.pattern.panels.iter().enumerate() {
        let mut boundary = Vec::new();
        let mut firsts = Vec::with_capacity(shapes[p].len());
        for (e, shape) in shapes[p].iter().enumerate() {
            firsts.push(boundary.len());
            let n = parts[p][e];
            for (k, curve) in shape.parts(n).into_iter().enumerate() {
                boundary.push(Segment { id: part_id(e, k, n), curve });
            }
        }
        let mut piece = Piece {
            name: name.clone(),
            boundary,
            placement: Some(Placement {
                translation_mm: panel.translation.map(|t| t * scale),
                rotation_deg: panel.rotation,
                mirrored: false,
            }),
            grain: crate::DEFAULT_GRAIN,
            mirror_of: None,
        };
        if piece.signed_area() < 0.0 {
            mirror(&mut piece);
        }
        pieces.push(piece);
        first.push(firsts);
    }
    (pieces, first)
}

/// One seam per part of every stitch, in segment order.
fn build_seams(stitches: &[Stitch], parts: &[Vec<usize>], first: &[Vec<usize>]) -> Vec<Seam> {
    let mut seams = Vec::new();
    for s in stitches {
        let n = parts[s.a.0][s.a.1];
        for k in 0..n {
            let kb = if s.right_wrong { k } else { n - 1 - k };
            let a = SegmentRef { piece: s.a.0, segment: first[s.a.0][s.a.1] + k };
            let b = SegmentRef { piece: s.b.0, segment: first[s.b.0][s.b.1] + kb };
            seams.push(Seam {
                a: a.min(b),
                b: a.max(b),
                same_direction: s.right_wrong,
                matching: crate::SeamMatch::Must,
            });
        }
    }
    seams.sort_by_key(|s| (s.a, s.b));
    seams
}

/// The caps of [`validate`](crate::validate) on panels and edges, before any geometry is built
/// (an arc may become up to 64 segments, its partner as many).
fn check_counts(json: &GcFile, file: &str) -> Result<(), GarmentError> {
    use crate::validate::{MAX_PIECES, MAX_SEGMENTS, MAX_SEGMENTS_PER_PIECE};
    let too_many = |what: String, count, items, limit| GarmentError::TooMany {
        file: file.into(),
        what,
        count,
        items,
        limit,
        hint: "split the pattern into several garments",
    };
    let panels = &json.pattern.panels;
    if panels.len() > MAX_PIECES {
        return Err(too_many("the pattern".into(), panels.len(), "panels", MAX_PIECES));
    }
    let mut total = 0usize;
    for (name, panel) in panels {
        if panel.edges.len() > MAX_SEGMENTS_PER_PIECE {
            let what = format!("panel '{name}'");
            return Err(too_many(what, panel.edges.len(), "edges", MAX_SEGMENTS_PER_PIECE));
        }
        total += panel.edges.len();
    }
    if total > MAX_SEGMENTS {
        return Err(too_many("the pattern".into(), total, "edges", MAX_SEGMENTS));
    }
    Ok(())
}

/// A JSON value for a message: at most 80 characters (then `…`).
fn short_json(v: &Value) -> String {
    let s = v.to_string();
    if s.chars().count() > 80 { s.chars().take(80).chain("…".chars()).collect() } else { s }
}

/// Mirror a piece x → −x in its own coordinates (seen from the other side of the fabric).
fn mirror(piece: &mut Piece) {
    for seg in &mut piece.boundary {
        seg.curve = seg.curve.transformed(Affine::FLIP_X);
    }
    if let Some(p) = &mut piece.placement {
        p.mirrored = true;
    }
}

/// Segment id of part k of n of edge e.
fn part_id(e: usize, k: usize, n: usize) -> String {
    match n {
        1 => format!("e{e}"),
        2..=26 => format!("e{e}{}", char::from(b'a' + k as u8)),
        _ => format!("e{e}_{k}"),
    }
}

/// The garment's name: the file stem, without GarmentCode's `_specification` suffix.
fn garment_name(source_name: &str) -> String {
    let stem = Path::new(source_name).file_stem().map(|s| s.to_string_lossy().into_owned());
    let stem = stem.unwrap_or_else(|| source_name.to_string());
    stem.strip_suffix("_specification").map(str::to_string).unwrap_or(stem)
}

/// Decode one edge into mm geometry.
fn decode_edge(
    edge: &GcEdge,
    verts: &[Point],
    scale: f64,
    file: &str,
    panel: &str,
    index: usize,
) -> Result<EdgeShape, GarmentError> {
    let bad = |problem: String| GarmentError::Malformed {
        file: file.into(),
        piece: panel.into(),
        segment: format!("e{index}"),
        problem,
    };
    let vertex = |i: usize| {
        verts.get(i).copied().ok_or_else(|| {
            bad(format!(
                "edge {index} ends at vertex {i}, but the panel has {} vertices; fix \"endpoints\"",
                verts.len()
            ))
        })
    };
    let (s, e) = (vertex(edge.endpoints[0])?, vertex(edge.endpoints[1])?);
    let uv = |v: &Value| -> Option<(f64, f64)> {
        let a = v.as_array()?;
        match a.as_slice() {
            [u, v] => Some((u.as_f64()?, v.as_f64()?)),
            _ => None,
        }
    };
    let Some(curv) = &edge.curvature else {
        return Ok(EdgeShape::Line(Line::new(s, e)));
    };
    if curv.is_array() {
        // Legacy: `"curvature": [u, v]` is a quadratic with one control point.
        let (u, v) =
            uv(curv).ok_or_else(|| bad(format!("curvature {} is not [u, v]", short_json(curv))))?;
        return Ok(EdgeShape::Cubic(quadratic_to_cubic(s, rel_to_abs(s, e, u, v), e)));
    }
    let kind = curv.get("type").and_then(Value::as_str).unwrap_or("");
    let params: &[Value] = curv.get("params").and_then(Value::as_array).map_or(&[], Vec::as_slice);
    let shape_error = || {
        bad(format!(
            "curvature {} is not a GarmentCode curve; expected {{\"type\": \"quadratic\" | \
             \"cubic\" | \"circle\", \"params\": …}} as described in FORMAT.md §3",
            short_json(curv)
        ))
    };
    match (kind, params) {
        ("quadratic", [q]) => {
            let (u, v) = uv(q).ok_or_else(shape_error)?;
            Ok(EdgeShape::Cubic(quadratic_to_cubic(s, rel_to_abs(s, e, u, v), e)))
        }
        ("cubic", [c1, c2]) => {
            let (u1, v1) = uv(c1).ok_or_else(shape_error)?;
            let (u2, v2) = uv(c2).ok_or_else(shape_error)?;
            Ok(EdgeShape::Cubic(CubicBez::new(
                s,
                rel_to_abs(s, e, u1, v1),
                rel_to_abs(s, e, u2, v2),
                e,
            )))
        }
        ("circle", [r, large, right]) => {
            let flag = |v: &Value| v.as_bool().or_else(|| v.as_f64().map(|x| x != 0.0));
            let (Some(r), Some(large), Some(right)) = (r.as_f64(), flag(large), flag(right)) else {
                return Err(shape_error());
            };
            let radius = r * scale;
            CircleArc::from_garmentcode(s, e, radius, large, right).map(EdgeShape::Arc).ok_or_else(
                || {
                    bad(format!(
                        "the circle arc's radius {} mm cannot span its chord of {} mm; the radius \
                     must be at least half the chord",
                        crate::Mm(radius),
                        crate::Mm((e - s).hypot())
                    ))
                },
            )
        }
        _ => Err(shape_error()),
    }
}

/// Decode one stitch: two `{"panel", "edge"}` sides and an optional `"right_wrong"`.
fn decode_stitch(
    raw: &[Value],
    k: usize,
    names: &[&String],
    shapes: &[Vec<EdgeShape>],
    file: &str,
) -> Result<Stitch, GarmentError> {
    let seam = || SeamLabel::stitches(k);
    let bad =
        |problem: String| GarmentError::BadStitch { file: file.into(), seam: seam(), problem };
    if raw.len() < 2 || raw.len() > 3 {
        return Err(bad(format!(
            "a stitch has two sides (and optionally \"right_wrong\"), this one has {} elements",
            raw.len()
        )));
    }
    let right_wrong = match raw.get(2) {
        None => false,
        Some(Value::String(s)) if s == "right_wrong" => true,
        Some(other) => {
            return Err(bad(format!(
                "the third element {} is not \"right_wrong\"; a stitch is [side, side] or \
                 [side, side, \"right_wrong\"]",
                short_json(other)
            )));
        }
    };
    let side = |v: &Value| -> Result<EdgeKey, GarmentError> {
        let (Some(panel), Some(edge)) =
            (v.get("panel").and_then(Value::as_str), v.get("edge").and_then(Value::as_u64))
        else {
            return Err(bad(format!(
                "side {} is not {{\"panel\": name, \"edge\": index}}",
                short_json(v)
            )));
        };
        let Some(p) = names.iter().position(|n| n.as_str() == panel) else {
            return Err(GarmentError::UnknownPiece {
                file: file.into(),
                seam: seam(),
                piece: panel.into(),
                known: quoted_list(names.iter().map(|n| n.as_str())),
            });
        };
        let e = usize::try_from(edge).unwrap_or(usize::MAX);
        if e >= shapes[p].len() {
            let ids: Vec<String> = (0..shapes[p].len()).map(|i| format!("e{i}")).collect();
            return Err(GarmentError::UnknownSegment {
                file: file.into(),
                seam: seam(),
                piece: panel.into(),
                segment: format!("e{edge}"),
                known: quoted_list(ids.iter().map(String::as_str)),
            });
        }
        Ok((p, e))
    };
    Ok(Stitch { a: side(&raw[0])?, b: side(&raw[1])?, right_wrong })
}
