//! Mirror pairs: a left and a right piece cut as mirror images of each other.
//!
//! A pair is proposed by name and confirmed by geometry:
//! * **Names** ([`mirror_name_partner`]): split the name at `_` and `-`; a piece whose name has
//!   the word `left` or `l` (any case) is paired with the piece whose name has `right` / `r` in
//!   that place and is otherwise the same (`left_sleeve_f` ↔ `right_sleeve_f`, `pant_b_l` ↔
//!   `pant_b_r`, `collar-left` ↔ `collar-right`).
//! * **Geometry** ([`mirror_fit`]): the left piece's boundary must equal the mirror image
//!   (x → −x) of the right one's up to a rigid motion: the same number of segments, each
//!   segment's length within [`MIRROR_TOLERANCE_MM`] of its counterpart's, and after the best
//!   rigid fit (rotation and translation, least squares over 8 points per segment) no point more
//!   than [`MIRROR_TOLERANCE_MM`] from its counterpart. A name pair that fails is not a pair; the
//!   loader says why in a [`Warning::MirrorPairRejected`].
//!
//! The left piece gets `mirror_of` = the right one (GarmentCode makes its `left_*` panels by
//! mirroring the `right_*` ones; FORMAT.md §2). Invariant: each piece is in at most one pair.

use crate::error::Warning;
use crate::{Garment, Piece};
use unseam_geom::{Affine, Point, Vec2};

/// How far a mirror pair's boundaries may differ after the best rigid fit, and how much any two
/// corresponding segments' lengths may differ (mm).
pub const MIRROR_TOLERANCE_MM: f64 = 1.0;

/// At most this many starting offsets (those whose segment lengths agree) are fitted.
const MAX_FITS: usize = 64;

/// Points compared per segment.
const SAMPLES: usize = 8;

/// The name of the right-hand partner of a left-hand piece name (`left` → `right`, `l` → `r`,
/// keeping the word's case), or None when the name has no left word.
pub fn mirror_name_partner(name: &str) -> Option<String> {
    let words: Vec<&str> = name.split(['_', '-']).collect();
    let seps: Vec<char> = name.chars().filter(|c| *c == '_' || *c == '-').collect();
    let i =
        words.iter().position(|w| w.eq_ignore_ascii_case("left") || w.eq_ignore_ascii_case("l"))?;
    let w = words[i];
    let right = match w {
        "left" => "right",
        "Left" => "Right",
        "LEFT" => "RIGHT",
        "l" => "r",
        "L" => "R",
        _ => "right", // mixed case such as "lEFT"
    };
    let mut out = String::new();
    for (k, word) in words.iter().enumerate() {
        if k > 0 {
            out.push(seps[k - 1]);
        }
        out.push_str(if k == i { right } else { word });
    }
    Some(out)
}

/// The best rigid fit of one piece onto the mirror image of another.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorFit {
    /// Rotation (radians, counter-clockwise) of the fit: a point p of the other piece maps to
    /// `rotation · (−p.x, p.y) + translation` on the first.
    pub rotation: f64,
    /// Translation of the fit (mm).
    pub translation: Vec2,
    /// The largest distance between corresponding points after the fit (mm).
    pub max_deviation_mm: f64,
}

impl MirrorFit {
    /// The fit's map, other piece → first piece (a reflection).
    pub fn affine(&self) -> Affine {
        Affine::translate(self.translation) * Affine::rotate(self.rotation) * Affine::FLIP_X
    }

    /// A direction of the other piece carried onto the first (mirrored, then rotated).
    pub fn map_direction(&self, d: Vec2) -> Vec2 {
        let (s, c) = self.rotation.sin_cos();
        let m = Vec2::new(-d.x, d.y);
        Vec2::new(c * m.x - s * m.y, s * m.x + c * m.y)
    }
}

/// Why two pieces are not mirror images.
#[derive(Debug, Clone, PartialEq)]
pub enum MirrorMismatch {
    /// Different numbers of segments.
    SegmentCount(usize, usize),
    /// No way round the loops gives matching segment lengths.
    Lengths,
    /// The best fit leaves the boundaries this far apart (mm).
    Shape(f64),
}

impl std::fmt::Display for MirrorMismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MirrorMismatch::SegmentCount(a, b) => write!(f, "they have {a} and {b} segments"),
            MirrorMismatch::Lengths => write!(
                f,
                "their segment lengths differ by more than {} mm however the loops are lined up",
                crate::Mm(MIRROR_TOLERANCE_MM)
            ),
            MirrorMismatch::Shape(d) => write!(
                f,
                "after the best fit of one onto the mirror image of the other their boundaries \
                 are up to {} mm apart (more than {} mm)",
                crate::Mm(*d),
                crate::Mm(MIRROR_TOLERANCE_MM)
            ),
        }
    }
}

/// Fit `a` onto the mirror image of `b` (module rule): the fit, or why there is none.
pub fn mirror_fit(a: &Piece, b: &Piece) -> Result<MirrorFit, MirrorMismatch> {
    let n = a.boundary.len();
    if n != b.boundary.len() || n == 0 {
        return Err(MirrorMismatch::SegmentCount(n, b.boundary.len()));
    }
    // The mirror image of b, counter-clockwise again: segment j is b's n−1−j, reversed.
    let lengths_a: Vec<f64> = a.boundary.iter().map(|s| s.length()).collect();
    let lengths_b: Vec<f64> = (0..n).map(|j| b.boundary[n - 1 - j].length()).collect();
    let shifts: Vec<usize> = (0..n)
        .filter(|&k| {
            (0..n).all(|i| (lengths_a[i] - lengths_b[(i + k) % n]).abs() <= MIRROR_TOLERANCE_MM)
        })
        .take(MAX_FITS)
        .collect();
    if shifts.is_empty() {
        return Err(MirrorMismatch::Lengths);
    }
    let pa = samples(a, |i, t| a.boundary[i].curve.eval(t), 0);
    let mut best: Option<MirrorFit> = None;
    for k in shifts {
        let pb = samples(a, |i, t| mirrored_point(b, n, i, t), k);
        let fit = rigid_fit(&pa, &pb);
        if best.is_none_or(|f| fit.max_deviation_mm < f.max_deviation_mm) {
            best = Some(fit);
        }
    }
    match best {
        Some(f) if f.max_deviation_mm <= MIRROR_TOLERANCE_MM => Ok(f),
        Some(f) => Err(MirrorMismatch::Shape(f.max_deviation_mm)),
        None => Err(MirrorMismatch::Lengths),
    }
}

/// Point t of segment j of b's mirror image (counter-clockwise), *before* the x → −x flip, which
/// the fit applies.
fn mirrored_point(b: &Piece, n: usize, j: usize, t: f64) -> Point {
    b.boundary[n - 1 - j].curve.eval(1.0 - t)
}

/// [`SAMPLES`] points per segment, segment i taken from `at(i + shift)`.
fn samples(a: &Piece, at: impl Fn(usize, f64) -> Point, shift: usize) -> Vec<Point> {
    let n = a.boundary.len();
    (0..n)
        .flat_map(|i| (0..SAMPLES).map(move |s| (i, s as f64 / SAMPLES as f64)))
        .map(|(i, t)| at((i + shift) % n, t))
        .collect()
}

/// Least-squares rotation and translation taking the mirror images (x → −x) of `pb` onto `pa`,
/// and the largest remaining distance.
fn rigid_fit(pa: &[Point], pb: &[Point]) -> MirrorFit {
    let flip = |p: Point| Point::new(-p.x, p.y);
    let m = pa.len().max(1) as f64;
    let ca = pa.iter().fold(Vec2::ZERO, |s, p| s + p.to_vec2()) / m;
    let cb = pb.iter().fold(Vec2::ZERO, |s, p| s + flip(*p).to_vec2()) / m;
    let (mut dot, mut cross) = (0.0, 0.0);
    for (p, q) in pa.iter().zip(pb) {
        let (u, w) = (p.to_vec2() - ca, flip(*q).to_vec2() - cb);
        dot += w.dot(u);
        cross += w.cross(u);
    }
    let rotation = cross.atan2(dot);
    let (s, c) = rotation.sin_cos();
    let rot = |v: Vec2| Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y);
    let translation = ca - rot(cb);
    let max_deviation_mm = pa
        .iter()
        .zip(pb)
        .map(|(p, q)| (rot(flip(*q).to_vec2()) + translation - p.to_vec2()).hypot())
        .fold(0.0, f64::max);
    MirrorFit { rotation, translation, max_deviation_mm }
}

/// The mirror pairs of a garment (left index, right index), proposed by name and confirmed by
/// geometry, and a warning for every name pair the geometry refuses. `file` starts each warning.
pub fn find_mirror_pairs(g: &Garment, file: &str) -> (Vec<(usize, usize)>, Vec<Warning>) {
    let mut pairs = Vec::new();
    let mut warnings = Vec::new();
    for (li, left) in g.pieces.iter().enumerate() {
        let Some(right_name) = mirror_name_partner(&left.name) else { continue };
        let Some(ri) = g.piece_index(&right_name) else { continue };
        if ri == li || pairs.iter().any(|&(a, b)| [a, b].contains(&ri) || [a, b].contains(&li)) {
            continue;
        }
        match mirror_fit(left, &g.pieces[ri]) {
            Ok(_) => pairs.push((li, ri)),
            Err(why) => warnings.push(Warning::MirrorPairRejected {
                file: file.into(),
                left: left.name.clone(),
                right: right_name,
                problem: why.to_string(),
            }),
        }
    }
    (pairs, warnings)
}

/// Set `mirror_of` on the left piece of every confirmed pair (clearing it elsewhere); returns the
/// warnings of [`find_mirror_pairs`].
pub fn pair_mirrors(g: &mut Garment, file: &str) -> Vec<Warning> {
    let (pairs, warnings) = find_mirror_pairs(g, file);
    for p in &mut g.pieces {
        p.mirror_of = None;
    }
    for (l, r) in pairs {
        let name = g.pieces[r].name.clone();
        g.pieces[l].mirror_of = Some(name);
    }
    warnings
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Curve, Segment};
    use unseam_geom::Line;

    #[test]
    fn left_names_find_their_right_partner() {
        let cases = [
            ("left_sleeve_f", Some("right_sleeve_f")),
            ("pant_b_l", Some("pant_b_r")),
            ("collar-Left", Some("collar-Right")),
            ("L_cuff", Some("R_cuff")),
            ("right_sleeve", None),
            ("leftover", None),
            ("skirt_panel_0", None),
        ];
        for (name, want) in cases {
            assert_eq!(mirror_name_partner(name).as_deref(), want, "{name}");
        }
    }

    fn polygon(name: &str, pts: &[(f64, f64)]) -> Piece {
        let n = pts.len();
        let boundary = (0..n)
            .map(|i| {
                let (a, b) = (pts[i], pts[(i + 1) % n]);
                let line = Line::new(Point::new(a.0, a.1), Point::new(b.0, b.1));
                Segment { id: format!("s{i}"), curve: Curve::Line(line) }
            })
            .collect();
        Piece::new(name, boundary)
    }

    #[test]
    fn a_mirror_image_moved_and_turned_fits_and_a_different_shape_does_not() {
        let right = [(0.0, 0.0), (100.0, 0.0), (120.0, 200.0), (10.0, 180.0)];
        // Mirror x → −x, reverse to counter-clockwise, turn 30°, move, start elsewhere.
        let (s, c) = 30f64.to_radians().sin_cos();
        let mut left: Vec<(f64, f64)> = right
            .iter()
            .rev()
            .map(|&(x, y)| (-x, y))
            .map(|(x, y)| (c * x - s * y + 500.0, s * x + c * y - 40.0))
            .collect();
        left.rotate_left(1);
        let fit = mirror_fit(&polygon("left", &left), &polygon("right", &right))
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(fit.max_deviation_mm < 1e-9, "{fit:?}");
        assert!((fit.rotation.to_degrees() - 30.0).abs() < 1e-9, "{fit:?}");
        let g = fit.map_direction(Vec2::new(0.0, 1.0));
        assert!((g - Vec2::new(-s, c)).hypot() < 1e-12, "{g:?}");
        // A corner 3 mm off: the lengths differ by more than 1 mm.
        left[0].0 += 3.0;
        assert!(mirror_fit(&polygon("left", &left), &polygon("right", &right)).is_err());
        // The unmirrored shape is not its own mirror image.
        let same = mirror_fit(&polygon("a", &right), &polygon("b", &right));
        assert!(same.is_err(), "{same:?}");
    }
}
