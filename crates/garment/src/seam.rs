//! A seam: two whole segments sewn together, corresponding by normalised arclength.

/// A segment named by piece index and segment index within that piece.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SegmentRef {
    /// Index into [`Garment::pieces`](crate::Garment::pieces).
    pub piece: usize,
    /// Index into that piece's boundary.
    pub segment: usize,
}

/// Two segments sewn together.
///
/// With both pieces counter-clockwise as seen from the printed side, `a`'s start meets `b`'s end:
/// the point of `a` at normalised arclength s meets the point of `b` at 1 − s. With
/// `same_direction` (a right-to-wrong seam) a(s) meets b(s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Seam {
    /// First side.
    pub a: SegmentRef,
    /// Second side.
    pub b: SegmentRef,
    /// True for a right-to-wrong seam (a(s) meets b(s)).
    pub same_direction: bool,
}

impl Seam {
    /// The normalised arclength on `b` that meets normalised arclength `s` on `a`.
    pub fn partner_param(&self, s: f64) -> f64 {
        if self.same_direction { s } else { 1.0 - s }
    }
}
