//! The whole sewing pattern.

use crate::piece::Piece;
use crate::seam::{Seam, SegmentRef};
use crate::segment::Segment;

/// A sewing pattern: pieces and the seams between their segments.
#[derive(Debug, Clone, PartialEq)]
pub struct Garment {
    /// Name (from the file).
    pub name: String,
    /// The pieces.
    pub pieces: Vec<Piece>,
    /// The seams.
    pub seams: Vec<Seam>,
}

impl Garment {
    /// The segment a reference names. Panics only on a reference not made from this garment
    /// (references are produced by the loaders, which check them).
    pub fn segment(&self, r: SegmentRef) -> &Segment {
        &self.pieces[r.piece].boundary[r.segment]
    }

    /// Index of the piece with this name.
    pub fn piece_index(&self, name: &str) -> Option<usize> {
        self.pieces.iter().position(|p| p.name == name)
    }

    /// The seam a segment belongs to, and whether it is the seam's `b` side.
    pub fn seam_of(&self, r: SegmentRef) -> Option<(usize, bool)> {
        self.seams.iter().enumerate().find_map(|(i, s)| {
            if s.a == r {
                Some((i, false))
            } else if s.b == r {
                Some((i, true))
            } else {
                None
            }
        })
    }

    /// `piece.segment` display name of a segment reference.
    pub fn segment_name(&self, r: SegmentRef) -> String {
        format!("{}.{}", self.pieces[r.piece].name, self.pieces[r.piece].boundary[r.segment].id)
    }
}
