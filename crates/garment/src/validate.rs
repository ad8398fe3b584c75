//! Check a garment against the model's invariants (see the crate docs) and collect warnings.
//!
//! Errors, in the order they are looked for: no pieces; piece names (`[A-Za-z0-9_-]+`, unique);
//! per piece: no segments, segment ids (rule, unique), non-finite coordinates, zero-length
//! segments, consecutive segments that do not meet *exactly* (loaders build loops whose joints
//! are the same point, so any gap is a real one), a boundary that crosses or touches itself,
//! no enclosed area, a clockwise loop; per seam: a side joined to itself, a segment in two seams.
//! (Seams naming unknown pieces or segments are caught by the readers, which resolve names into
//! [`SegmentRef`]s; here an out-of-range reference is reported the same way.)
//!
//! Warnings: seams whose sides differ in length by more than [`SEAM_MISMATCH_WARN`] (ease and
//! gathers make this normal — sides correspond by normalised arclength), segments shorter than
//! [`TINY_SEGMENT_MM`].

use crate::crossing::find_crossing;
use crate::error::{At, GarmentError, Mm, SeamLabel, Warning};
use crate::names::{is_valid_name, quoted_list, segment_list};
use crate::{Curve, Garment, Seam, SegmentRef};
use std::collections::{BTreeMap, BTreeSet};

/// Relative seam length difference |a − b| / max(a, b) above which a warning is given.
pub const SEAM_MISMATCH_WARN: f64 = 0.01;

/// Segments shorter than this (mm) get a warning.
pub const TINY_SEGMENT_MM: f64 = 1.0;

/// Smallest |area| (mm²) a piece may enclose.
pub const MIN_AREA_MM2: f64 = 1e-6;

/// Validate a garment built in code; messages name the garment as `garment '<name>'`.
pub fn validate(garment: &Garment) -> Result<Vec<Warning>, GarmentError> {
    validate_as(garment, &format!("garment '{}'", garment.name))
}

/// Validate a garment read from `file` (the name messages start with).
pub fn validate_as(garment: &Garment, file: &str) -> Result<Vec<Warning>, GarmentError> {
    let f = || file.to_string();
    if garment.pieces.is_empty() {
        return Err(GarmentError::NoPieces { file: f() });
    }
    let mut names = BTreeSet::new();
    for piece in &garment.pieces {
        if !is_valid_name(&piece.name) {
            return Err(GarmentError::BadName {
                file: f(),
                what: "piece name".into(),
                name: piece.name.clone(),
            });
        }
        if !names.insert(piece.name.as_str()) {
            return Err(GarmentError::DuplicatePiece { file: f(), piece: piece.name.clone() });
        }
    }
    let mut warnings = Vec::new();
    for piece in &garment.pieces {
        let pn = || piece.name.clone();
        if piece.boundary.is_empty() {
            return Err(GarmentError::EmptyPiece { file: f(), piece: pn() });
        }
        let mut ids = BTreeSet::new();
        for seg in &piece.boundary {
            if !is_valid_name(&seg.id) {
                return Err(GarmentError::BadName {
                    file: f(),
                    what: format!("piece '{}', segment id", piece.name),
                    name: seg.id.clone(),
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
        for seg in &piece.boundary {
            let finite = match seg.curve {
                Curve::Line(l) => [l.p0, l.p1].iter().all(|p| p.is_finite()),
                Curve::Cubic(c) => [c.p0, c.p1, c.p2, c.p3].iter().all(|p| p.is_finite()),
            };
            if !finite {
                return Err(GarmentError::NonFinite {
                    file: f(),
                    piece: pn(),
                    segment: seg.id.clone(),
                });
            }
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
        }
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
        for seg in &piece.boundary {
            let length = seg.length();
            if length < TINY_SEGMENT_MM {
                warnings.push(Warning::TinySegment {
                    file: f(),
                    piece: pn(),
                    segment: seg.id.clone(),
                    length,
                });
            }
        }
    }
    check_seams(garment, file, &mut warnings)?;
    Ok(warnings)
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
