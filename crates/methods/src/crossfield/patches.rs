//! Patches: the faces of a piece's subdivision, each checked to be four-sided (thesis 6.4: "we
//! always get quadrilateral patches from the separatrices of cross fields" — which we verify
//! rather than assume).
//!
//! A face's corners are read off its own boundary: at each vertex the turn from the arriving to
//! the leaving direction, rounded to a multiple of 90°, is the number of corners there (1 at a
//! square corner, a streamline's end on the boundary or a crossing; 0 where the boundary runs on).
//! Sectors at a +1/4 singularity turn 60° and at a −1/4 one 108°, both rounding to 1.
//!
//! Invariant: a [`Patch`] has exactly four sides, each a non-empty chain of half-edges, in
//! counter-clockwise order; side k ends where side k+1 starts.

use super::arrangement::{Arrangement, direction_along};

/// A four-sided face: its sides as chains of half-edges, counter-clockwise.
#[derive(Debug, Clone, PartialEq)]
pub struct Patch {
    /// Index of the face in the arrangement.
    pub face: usize,
    /// The four sides, each a chain of half-edges.
    pub sides: [Vec<usize>; 4],
}

/// A face that is not four-sided, for the report.
#[derive(Debug, Clone, PartialEq)]
pub struct NotQuad {
    /// Index of the face in the arrangement.
    pub face: usize,
    /// Its number of corners (the sum of the rounded turns).
    pub corners: i32,
    /// A point inside it near its first vertex, mm (for messages and pictures).
    pub at: kurbo::Point,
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
    let clean = counts.iter().all(|&c| c == 0 || c == 1);
    if total != 4 || !clean {
        let p0 = arr.vertices[arr.tail(cycle[0])].point;
        return Err(NotQuad { face: f, corners: total, at: p0 });
    }
    // Rotate so the cycle starts at a corner, then cut at each corner.
    let first = counts.iter().position(|&c| c == 1).unwrap_or(0);
    let mut sides: [Vec<usize>; 4] = Default::default();
    let mut k = 0usize;
    for i in 0..n {
        let j = (first + i) % n;
        if i > 0 && counts[j] == 1 {
            k += 1;
        }
        sides[k.min(3)].push(cycle[j]);
    }
    Ok(Patch { face: f, sides })
}
