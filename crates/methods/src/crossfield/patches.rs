//! Patches: the faces of a piece's subdivision, each checked to be four-sided (thesis 6.4: "we
//! always get quadrilateral patches from the separatrices of cross fields" — which we verify
//! rather than assume).
//!
//! A face's corners are read off its own boundary: at each vertex the turn from the arriving to
//! the leaving direction, rounded to a multiple of 90°, is the number of corners there (1 at a
//! square corner, a streamline's end on the boundary or a crossing; 0 where the boundary runs on).
//! Sectors at a +1/4 singularity turn 60° and at a −1/4 one 108°, both rounding to 1. A sharp
//! boundary tip (interior angle below 45°: the shirt_lapel collar front's 28°) turns by more than
//! 135° and counts two corners: the side between them has no length (a *degenerate side*, mapped
//! by `patch_map` onto a whole side of the rectangle).
//!
//! Invariant: a [`Patch`] has exactly four sides in counter-clockwise order, each a chain of
//! half-edges; side k ends where side k+1 starts; an empty side (degenerate, at the vertex
//! `degenerate_at[k]`) is never opposite another empty side.

use super::arrangement::{Arrangement, direction_along};

/// A four-sided face: its sides as chains of half-edges, counter-clockwise.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// Index of the face in the arrangement.
    pub face: usize,
    /// The four sides, each a chain of half-edges (empty for a degenerate side).
    pub sides: [Vec<usize>; 4],
    /// For a degenerate side, the vertex it shrinks to.
    pub degenerate_at: [Option<usize>; 4],
}

impl Patch {
    /// A half-edge that carries side k's tile count: side k's first, or, for a degenerate side,
    /// the opposite side's first.
    pub fn sizing_edge(&self, k: usize) -> usize {
        self.sides[k].first().or_else(|| self.sides[(k + 2) % 4].first()).copied().unwrap_or(0)
    }
}

/// A face that is not four-sided, for the report.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct NotQuad {
    /// Index of the face in the arrangement.
    pub face: usize,
    /// Its number of corners (the sum of the rounded turns).
    pub corners: i32,
    /// A point inside it near its first vertex, mm (for messages and pictures; serialised as
    /// `[x, y]`).
    #[serde(serialize_with = "crate::serde_point::xy")]
    pub at: unseam_geom::Point,
}

/// Number of corners at the vertex between half-edges `h_in` (arriving) and `h_out` (leaving).
pub fn corners_at(arr: &Arrangement, h_in: usize, h_out: usize) -> i32 {
    let arriving = {
        let mut p = arr.half_edge_points(h_in);
        p.reverse();
        -direction_along(&p)
    };
    let leaving = direction_along(&arr.half_edge_points(h_out));
    let turn = arriving.cross(leaving).atan2(arriving.dot(leaving));
    (turn / std::f64::consts::FRAC_PI_2).round() as i32
}

/// Split face `f` into four sides, or say why it is not a quad.
pub fn patch_of_face(arr: &Arrangement, f: usize) -> Result<Patch, NotQuad> {
    let cycle = &arr.faces[f];
    let n = cycle.len();
    let counts: Vec<i32> =
        (0..n).map(|i| corners_at(arr, cycle[(i + n - 1) % n], cycle[i])).collect();
    let total: i32 = counts.iter().sum();
    let clean = counts.iter().all(|&c| (0..=2).contains(&c));
    if total != 4 || !clean {
        let p0 = arr.vertices[arr.tail(cycle[0])].point;
        return Err(NotQuad { face: f, corners: total, at: p0 });
    }
    // Walk from a corner, cutting a side at each corner; a double corner also closes an empty
    // side there (the first vertex's extra sides come last, just before the walk returns).
    let first = counts.iter().position(|&c| c >= 1).unwrap_or(0);
    let mut sides: Vec<Vec<usize>> = vec![Vec::new()];
    let mut degenerate: Vec<Option<usize>> = vec![None];
    for i in 0..n {
        let j = (first + i) % n;
        if i > 0 && counts[j] >= 1 {
            for _ in 1..counts[j] {
                sides.push(Vec::new());
                degenerate.push(Some(arr.tail(cycle[j])));
            }
            sides.push(Vec::new());
            degenerate.push(None);
        }
        if let Some(s) = sides.last_mut() {
            s.push(cycle[j]);
        }
    }
    for _ in 1..counts[first] {
        sides.push(Vec::new());
        degenerate.push(Some(arr.tail(cycle[first])));
    }
    let bad = sides.len() != 4 || (0..2).any(|k| sides[k].is_empty() && sides[k + 2].is_empty());
    if bad {
        let p0 = arr.vertices[arr.tail(cycle[0])].point;
        return Err(NotQuad { face: f, corners: total, at: p0 });
    }
    let mut it = sides.into_iter();
    let sides: [Vec<usize>; 4] = std::array::from_fn(|_| it.next().unwrap_or_default());
    let degenerate_at = [degenerate[0], degenerate[1], degenerate[2], degenerate[3]];
    Ok(Patch { face: f, sides, degenerate_at })
}
