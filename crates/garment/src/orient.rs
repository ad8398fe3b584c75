//! Orient every loop counter-clockwise, the one orientation the rest of unseam relies on.
//!
//! A piece is drawn as seen from its printed side but may be traversed either way; reversing the
//! traversal (segment order reversed, each curve reversed) does not change the shape or which side
//! is printed. Seams need no change: the seam rule ("a's start meets b's end") is defined in the
//! counter-clockwise orientation, so it applies to the segments as they are after orienting.
//! The sign comes from the exact area of the curves ([`Piece::signed_area`]).

use crate::{Garment, Piece};

/// Reverse a piece's loop in place (same shape, opposite traversal). The segment that started
/// the loop becomes the last one.
pub fn reverse_loop(piece: &mut Piece) {
    piece.boundary.reverse();
    for seg in &mut piece.boundary {
        seg.curve = seg.curve.reversed();
    }
}

/// Make every piece's loop counter-clockwise; returns the names of the pieces that were reversed.
/// A piece whose area is not a positive or negative number (NaN, zero) is left alone for
/// [`validate`](crate::validate) to report.
pub fn orient(garment: &mut Garment) -> Vec<String> {
    let mut reversed = Vec::new();
    for piece in &mut garment.pieces {
        if piece.signed_area() < 0.0 {
            reverse_loop(piece);
            reversed.push(piece.name.clone());
        }
    }
    reversed
}
