//! Orient every loop counter-clockwise, the one orientation the rest of unseam relies on.
//!
//! A piece is drawn as seen from its printed side but may be traversed either way; reversing the
//! traversal (segment order reversed, each curve reversed) does not change the shape or which side
//! is printed. The sign comes from the exact area of the curves ([`Piece::signed_area`]).
//!
//! Seams name segments by index ([`SegmentRef`]), so reversing a loop of n segments moves segment
//! i to n − 1 − i and every seam side on that piece is remapped the same way: a seam keeps naming
//! the segments (by id) the file named. The seam rule itself needs no change: "a's start meets
//! b's end" is defined in the counter-clockwise orientation — the one in which two pieces seen
//! from their printed sides, sewn right side to right side, run opposite ways along the seam — so
//! it applies to the segments as they are after orienting, whichever way the file drew them.

use crate::{Garment, Piece, SegmentRef};

/// Reverse a piece's loop in place (same shape, opposite traversal). The segment that started
/// the loop becomes the last one. Seams referring to the piece are *not* touched; use [`orient`]
/// (or [`remap_reversed`]) on a whole garment.
pub fn reverse_loop(piece: &mut Piece) {
    piece.boundary.reverse();
    for seg in &mut piece.boundary {
        seg.curve = seg.curve.reversed();
    }
}

/// The reference, after piece `piece` (with `len` segments) had its loop reversed.
pub fn remap_reversed(r: SegmentRef, piece: usize, len: usize) -> SegmentRef {
    if r.piece == piece && r.segment < len {
        SegmentRef { piece, segment: len - 1 - r.segment }
    } else {
        r
    }
}

/// Make every piece's loop counter-clockwise, remapping the seams' segment references; returns
/// the names of the pieces that were reversed. A piece whose area is not a positive or negative
/// number (NaN, zero) is left alone for [`validate`](crate::validate) to report.
pub fn orient(garment: &mut Garment) -> Vec<String> {
    let mut reversed = Vec::new();
    for (pi, piece) in garment.pieces.iter_mut().enumerate() {
        if piece.signed_area() < 0.0 {
            reverse_loop(piece);
            let len = piece.boundary.len();
            for seam in &mut garment.seams {
                seam.a = remap_reversed(seam.a, pi, len);
                seam.b = remap_reversed(seam.b, pi, len);
            }
            reversed.push(piece.name.clone());
        }
    }
    reversed
}
