//! The sewing pattern: pieces (closed loops of line and cubic Bézier segments) and the seams that
//! sew pairs of whole segments together; the native `*.unseam.json` format, importers, validation.
//!
//! Invariants of a [`Garment`] that has passed [`validate`](crate::validate) (every loader runs it):
//! coordinates are millimetres with y up; every piece is drawn as seen from the printed (right)
//! side of the fabric and its boundary loop runs counter-clockwise; consecutive segments meet
//! exactly (the end point of one *is* the start point of the next); a seam joins two distinct whole
//! segments and no segment is in two seams. In that orientation a seam joins `a`'s start to `b`'s
//! end: `a(s)` meets `b(1 − s)` with `s` normalised arclength, unless `same_direction` is set
//! (a right-to-wrong seam, `a(s)` meets `b(s)`).

mod garment;
mod piece;
mod seam;
mod segment;

pub use garment::Garment;
pub use piece::{Piece, Placement};
pub use seam::{Seam, SegmentRef};
pub use segment::{Curve, Segment};
