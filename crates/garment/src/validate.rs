//! Check a garment against the model's invariants (see the crate docs) and collect warnings.
//!
//! Errors, in the order they are looked for: no pieces, more than [`MAX_PIECES`]; piece names
//! (`[A-Za-z0-9_-]+`, unique); per piece: no segments, more than [`MAX_SEGMENTS_PER_PIECE`],
//! segment ids (rule, unique), placement numbers (finite, within [`MAX_PLACEMENT_MM`] and
//! [`MAX_ROTATION_DEG`]); more than [`MAX_SEGMENTS`] in the garment; per piece again:
//! non-finite coordinates, points farther than [`MAX_COORDINATE_MM`] from the origin, a size
//! outside [`MIN_PIECE_SIZE_MM`]..[`MAX_PIECE_SIZE_MM`] (both name `units`: a file in the wrong
//! units is the usual cause), zero-length segments and segments shorter than [`MIN_SEGMENT_MM`],
//! consecutive segments that do not meet *exactly* (loaders build loops whose joints
//! are the same point, so any gap is a real one), a boundary that crosses or touches itself,
//! no enclosed area, a clockwise loop; per seam: a side joined to itself, a segment in two seams.
//! With the ranges checked first, every derived length and area is finite.
//!
//! Cost: linear in the segments (the crossing test follows each curve by a bounded number of
//! chords and sweeps them, see [`crate::crossing`]); the caps bound the whole.
//! (Seams naming unknown pieces or segments are caught by the readers, which resolve names into
//! [`SegmentRef`]s; here an out-of-range reference is reported the same way.)
//!
//! Warnings: seams whose sides differ in length by more than [`SEAM_MISMATCH_WARN`] (ease and
//! gathers make this normal — sides correspond by normalised arclength), segments shorter than
//! [`TINY_SEGMENT_MM`].

use crate::crossing::find_crossing;
use crate::error::{At, GarmentError, Mm, Num, SeamLabel, Warning};
use crate::names::{is_valid_name, quoted_list, segment_list};
use crate::{Curve, Garment, Piece, Seam, SegmentRef};
use std::collections::{BTreeMap, BTreeSet};
use unseam_geom::Point;

/// Relative seam length difference |a − b| / max(a, b) above which a warning is given.
pub const SEAM_MISMATCH_WARN: f64 = 0.01;

/// Segments shorter than this (mm) get a warning.
pub const TINY_SEGMENT_MM: f64 = 1.0;

/// Smallest |area| (mm²) a piece may enclose.
pub const MIN_AREA_MM2: f64 = 1e-6;

/// Most pieces a garment may have.
pub const MAX_PIECES: usize = 1_000;

/// Most segments one piece may have.
pub const MAX_SEGMENTS_PER_PIECE: usize = 10_000;

/// Most segments a garment may have in all.
pub const MAX_SEGMENTS: usize = 100_000;

/// Farthest any point (end or control point) may lie from the origin, mm (100 m).
pub const MAX_COORDINATE_MM: f64 = 100_000.0;

/// Largest side of a piece's bounding box, mm (10 m: wider than any fabric roll).
pub const MAX_PIECE_SIZE_MM: f64 = 10_000.0;

/// Smallest larger side of a piece's bounding box, mm.
pub const MIN_PIECE_SIZE_MM: f64 = 1.0;

/// Shortest segment, mm (1 µm; shorter ones are an artefact of the drawing).
pub const MIN_SEGMENT_MM: f64 = 0.001;

/// Largest magnitude of a placement translation, mm (100 km: only to keep the numbers sane —
/// how far a piece may sit from the body is the drape's concern).
pub const MAX_PLACEMENT_MM: f64 = 1e8;

/// Largest magnitude of a placement rotation angle, degrees.
pub const MAX_ROTATION_DEG: f64 = 3600.0;

/// Validate a garment built in code; messages name the garment as `garment '<name>'`.
pub fn validate(garment: &Garment) -> Result<Vec<Warning>, GarmentError> {
    validate_as(garment, &format!("garment '{}'", garment.name))
}

/// Validate a garment read from `file` (the name messages start with).
pub fn validate_as(garment: &Garment, file: &str) -> Result<Vec<Warning>, GarmentError> {
    validate_in(garment, file, "mm")
}

/// [`validate_as`], naming in size errors what the file's coordinates were read as.
pub(crate) fn validate_in(
    garment: &Garment,
    file: &str,
    units: &str,
) -> Result<Vec<Warning>, GarmentError> {
    check_names(garment, file)?;
    let mut warnings = Vec::new();
    for piece in &garment.pieces {
        check_geometry(piece, file, units)?;
        check_loop(piece, file)?;
        for seg in &piece.boundary {
            let length = seg.length();
            if length < TINY_SEGMENT_MM {
                warnings.push(Warning::TinySegment {
                    file: file.to_string(),
                    piece: piece.name.clone(),
                    segment: seg.id.clone(),
                    length,
                });
            }
        }
    }
    check_seams(garment, file, &mut warnings)?;
    Ok(warnings)
}

/// Counts, names and placements: everything a reader must know is right before it resolves
/// seam references by name (so a duplicated piece is reported before a seam that names it).
pub(crate) fn check_names(garment: &Garment, file: &str) -> Result<(), GarmentError> {
    let f = || file.to_string();
    if garment.pieces.is_empty() {
        return Err(GarmentError::NoPieces { file: f() });
    }
    let too_many = |what: String, count, items, limit, hint| GarmentError::TooMany {
        file: f(),
        what,
        count,
        items,
        limit,
        hint,
    };
    if garment.pieces.len() > MAX_PIECES {
        let hint = "split the file into several garments";
        return Err(too_many(
            "the garment".into(),
            garment.pieces.len(),
            "pieces",
            MAX_PIECES,
            hint,
        ));
    }
    let mut names = BTreeSet::new();
    let mut total = 0usize;
    for piece in &garment.pieces {
        if !is_valid_name(&piece.name) {
            return Err(GarmentError::BadName {
                file: f(),
                what: "piece name".into(),
                name: short_name(&piece.name),
            });
        }
        if !names.insert(piece.name.as_str()) {
            return Err(GarmentError::DuplicatePiece { file: f(), piece: piece.name.clone() });
        }
        let pn = || piece.name.clone();
        if piece.boundary.is_empty() {
            return Err(GarmentError::EmptyPiece { file: f(), piece: pn() });
        }
        if piece.boundary.len() > MAX_SEGMENTS_PER_PIECE {
            let hint = "merge short segments: a segment may be a long curve";
            let what = format!("piece '{}'", piece.name);
            return Err(too_many(
                what,
                piece.boundary.len(),
                "segments",
                MAX_SEGMENTS_PER_PIECE,
                hint,
            ));
        }
        total += piece.boundary.len();
        let mut ids = BTreeSet::new();
        for seg in &piece.boundary {
            if !is_valid_name(&seg.id) {
                return Err(GarmentError::BadName {
                    file: f(),
                    what: format!("piece '{}', segment id", piece.name),
                    name: short_name(&seg.id),
                });
            }
            if !ids.insert(seg.id.as_str()) {
                return Err(GarmentError::DuplicateSegment {
                    file: f(),
                    piece: pn(),
                    segment: seg.id.clone(),
                });
            }
        }
        check_placement(piece, file)?;
    }
    if total > MAX_SEGMENTS {
        let hint = "merge short segments: a segment may be a long curve";
        return Err(too_many("the garment".into(), total, "segments", MAX_SEGMENTS, hint));
    }
    Ok(())
}

/// A name for a message: at most 60 characters (then `…`).
fn short_name(name: &str) -> String {
    if name.chars().count() > 60 {
        name.chars().take(60).chain("…".chars()).collect()
    } else {
        name.to_string()
    }
}

/// Placement numbers: finite, translations within [`MAX_PLACEMENT_MM`], angles within
/// [`MAX_ROTATION_DEG`].
fn check_placement(piece: &Piece, file: &str) -> Result<(), GarmentError> {
    let Some(p) = &piece.placement else { return Ok(()) };
    let fields = p
        .translation_mm
        .iter()
        .enumerate()
        .map(|(i, &v)| (format!("translation_mm[{i}]"), v, MAX_PLACEMENT_MM, "mm"))
        .chain(
            p.rotation_deg
                .iter()
                .enumerate()
                .map(|(i, &v)| (format!("rotation_deg[{i}]"), v, MAX_ROTATION_DEG, "°")),
        );
    for (field, value, limit, unit) in fields {
        if !(value.is_finite() && value.abs() <= limit) {
            return Err(GarmentError::BadPlacement {
                file: file.into(),
                piece: piece.name.clone(),
                field,
                value: Num(value),
                limit: format!("±{} {unit}", Mm(limit)),
            });
        }
    }
    Ok(())
}

/// Every point finite and within range, the piece's size sane, no segment (almost) empty.
fn check_geometry(piece: &Piece, file: &str, units: &str) -> Result<(), GarmentError> {
    let f = || file.to_string();
    let pn = || piece.name.clone();
    let (mut lo, mut hi) = (Point::new(f64::MAX, f64::MAX), Point::new(f64::MIN, f64::MIN));
    for seg in &piece.boundary {
        let points = control_points(&seg.curve);
        if !points.iter().all(|p| p.is_finite()) {
            return Err(GarmentError::NonFinite {
                file: f(),
                piece: pn(),
                segment: seg.id.clone(),
            });
        }
        for p in points {
            if p.x.abs() > MAX_COORDINATE_MM || p.y.abs() > MAX_COORDINATE_MM {
                return Err(GarmentError::CoordinateOutOfRange {
                    file: f(),
                    piece: pn(),
                    segment: seg.id.clone(),
                    at: At(p),
                    limit: Mm(MAX_COORDINATE_MM),
                });
            }
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
    }
    let size = (hi.x - lo.x).max(hi.y - lo.y);
    if !(MIN_PIECE_SIZE_MM..=MAX_PIECE_SIZE_MM).contains(&size) {
        return Err(GarmentError::PieceSize {
            file: f(),
            piece: pn(),
            size: Num(size),
            min: Mm(MIN_PIECE_SIZE_MM),
            max: Mm(MAX_PIECE_SIZE_MM),
            units: units.to_string(),
        });
    }
    for seg in &piece.boundary {
        let degenerate = match seg.curve {
            Curve::Line(l) => l.p0 == l.p1,
            Curve::Cubic(c) => c.p0 == c.p1 && c.p1 == c.p2 && c.p2 == c.p3,
        };
        if degenerate {
            return Err(GarmentError::ZeroLength {
                file: f(),
                piece: pn(),
                segment: seg.id.clone(),
                at: At(seg.curve.start()),
            });
        }
        let length = seg.curve.arclen(MIN_SEGMENT_MM * 1e-3);
        if length.is_nan() || length < MIN_SEGMENT_MM {
            return Err(GarmentError::SegmentTooShort {
                file: f(),
                piece: pn(),
                segment: seg.id.clone(),
                length: Mm(length),
                min: Mm(MIN_SEGMENT_MM),
            });
        }
    }
    Ok(())
}

/// End and control points of a curve.
fn control_points(curve: &Curve) -> Vec<Point> {
    match curve {
        Curve::Line(l) => vec![l.p0, l.p1],
        Curve::Cubic(c) => vec![c.p0, c.p1, c.p2, c.p3],
    }
}

/// Joints exact, no self-crossing, positive counter-clockwise area.
fn check_loop(piece: &Piece, file: &str) -> Result<(), GarmentError> {
    let f = || file.to_string();
    let pn = || piece.name.clone();
    let n = piece.boundary.len();
    for (i, seg) in piece.boundary.iter().enumerate() {
        let next = &piece.boundary[(i + 1) % n];
        let (end, start) = (seg.curve.end(), next.curve.start());
        if end != start {
            return Err(GarmentError::OpenLoop {
                file: f(),
                piece: pn(),
                segment: seg.id.clone(),
                next: next.id.clone(),
                ends: Box::new([At(end), At(start)]),
            });
        }
    }
    if let Some(c) = find_crossing(piece) {
        return Err(GarmentError::SelfIntersection {
            file: f(),
            piece: pn(),
            first: piece.boundary[c.first].id.clone(),
            second: piece.boundary[c.second].id.clone(),
            at: At(c.at),
        });
    }
    let area = piece.signed_area();
    if area.abs() < MIN_AREA_MM2 {
        return Err(GarmentError::ZeroArea { file: f(), piece: pn(), area: Mm(area) });
    }
    if area < 0.0 {
        return Err(GarmentError::Clockwise { file: f(), piece: pn() });
    }
    Ok(())
}

/// Seam checks: references in range, no segment sewn to itself or into two seams; length warnings.
fn check_seams(
    garment: &Garment,
    file: &str,
    warnings: &mut Vec<Warning>,
) -> Result<(), GarmentError> {
    let f = || file.to_string();
    let mut used: BTreeMap<SegmentRef, usize> = BTreeMap::new();
    for (k, seam) in garment.seams.iter().enumerate() {
        let label = || SeamLabel::seams(k);
        for r in [seam.a, seam.b] {
            check_ref(garment, r, file, label())?;
        }
        if seam.a == seam.b {
            return Err(GarmentError::SeamToItself {
                file: f(),
                seam: label(),
                piece: garment.pieces[seam.a.piece].name.clone(),
                segment: garment.segment(seam.a).id.clone(),
            });
        }
        for r in [seam.a, seam.b] {
            if let Some(&first) = used.get(&r) {
                return Err(GarmentError::SegmentInTwoSeams {
                    file: f(),
                    piece: garment.pieces[r.piece].name.clone(),
                    segment: garment.segment(r).id.clone(),
                    first: SeamLabel::seams(first),
                    second: label(),
                });
            }
            used.insert(r, k);
        }
        if let Some(w) = length_mismatch(garment, seam, file) {
            warnings.push(w);
        }
    }
    Ok(())
}

fn check_ref(
    garment: &Garment,
    r: SegmentRef,
    file: &str,
    seam: SeamLabel,
) -> Result<(), GarmentError> {
    let Some(piece) = garment.pieces.get(r.piece) else {
        return Err(GarmentError::UnknownPiece {
            file: file.into(),
            seam,
            piece: format!("#{}", r.piece),
            known: quoted_list(garment.pieces.iter().map(|p| p.name.as_str())),
        });
    };
    if r.segment >= piece.boundary.len() {
        return Err(GarmentError::UnknownSegment {
            file: file.into(),
            seam,
            piece: piece.name.clone(),
            segment: format!("#{}", r.segment),
            known: segment_list(piece),
        });
    }
    Ok(())
}

/// The warning for a seam whose sides differ by more than [`SEAM_MISMATCH_WARN`], if they do.
fn length_mismatch(garment: &Garment, seam: &Seam, file: &str) -> Option<Warning> {
    let (la, lb) = (garment.segment(seam.a).length(), garment.segment(seam.b).length());
    let rel = (la - lb).abs() / la.max(lb);
    (rel > SEAM_MISMATCH_WARN).then(|| Warning::SeamLengthMismatch {
        file: file.into(),
        a: garment.segment_name(seam.a),
        b: garment.segment_name(seam.b),
        length_a: la,
        length_b: lb,
        percent: 100.0 * rel,
    })
}
