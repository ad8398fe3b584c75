//! The hand-off types of the cross-field stages (thesis 6.1–6.3): a piece's field on its mesh,
//! its boundary corners, singularities and traced streamlines. Plain data; the stages that fill
//! them live in `field`, `singularity` and `separatrix`. [`FieldKind`] is here, not in `field`,
//! because the diagnostics record which kind a piece's field was computed with: every stage
//! reads these types and none of them reads a stage.
//!
//! Invariants: `z` has one value per mesh vertex; `corners` are in boundary loop order; every
//! [`StreamEnd::Singularity`]/[`StreamEnd::Corner`] index is valid; a streamline's first and last
//! points are exactly its ends' positions (a boundary end lies on the exact curve).

use unseam_geom::{Point, Vec2};
use unseam_mesh::BoundaryVertex;

/// A cross field on one piece's triangle mesh, in the power representation: at each vertex the
/// complex number z = r·e^{4iθ} (stored as (re, im)), θ the angle of one of the cross's arms.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceField {
    /// Mesh vertices, mm.
    pub vertices: Vec<Point>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
    /// Boundary vertices in counter-clockwise loop order, with their segment and arclength.
    pub boundary: Vec<BoundaryVertex>,
    /// Representation value per vertex.
    pub z: Vec<Vec2>,
}

impl PieceField {
    /// True when the invariants hold: one z per vertex, every triangle and boundary record names
    /// an existing vertex. The field stages return nothing (no singularity, no streamline) for a
    /// field that fails this, instead of indexing out of range.
    pub fn is_consistent(&self) -> bool {
        let n = self.vertices.len();
        self.z.len() == n
            && self.triangles.iter().all(|t| t.iter().all(|&i| (i as usize) < n))
            && self.boundary.iter().all(|b| (b.vertex as usize) < n)
    }
}

/// A boundary corner: a joint between two segments where the boundary turns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Corner {
    /// Index of the segment that starts at this corner.
    pub segment: usize,
    /// Position, mm.
    pub point: Point,
    /// Turning angle of the boundary (CCW positive), degrees: +90 at a square convex corner,
    /// −90 at a reflex one.
    pub turn_deg: f64,
    /// round(turn / 90°): 1 = an ordinary convex patch corner, 0 = smooth (not a corner),
    /// −1 = reflex (two separatrices leave it), 2 = a cusp.
    pub valence: i32,
    /// True when the turn is within 10° of a 45° + k·90° tie, where the valence is fragile.
    pub tie: bool,
}

/// An interior singularity of the field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Singularity {
    /// Position, mm.
    pub point: Point,
    /// Triangle that contains it.
    pub triangle: u32,
    /// Index in quarters: −1 for a −1/4 singularity (5 separatrices), +1 for +1/4 (3).
    pub index_quarters: i32,
}

/// Where a streamline starts or ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StreamEnd {
    /// At interior singularity `i` of the piece.
    Singularity(usize),
    /// At boundary corner `i` of the piece.
    Corner(usize),
    /// On the boundary, on segment `segment` at normalised arclength `s` ∈ [0, 1].
    Boundary {
        /// Segment index in the piece's boundary.
        segment: usize,
        /// Normalised arclength on that segment.
        s: f64,
    },
}

/// A traced streamline of the cross field (a separatrix when it starts at a singularity or a
/// reflex corner), as a polyline in piece coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Streamline {
    /// Polyline points, mm, from `start` to `end`.
    pub points: Vec<Point>,
    /// Where it starts.
    pub start: StreamEnd,
    /// Where it ends.
    pub end: StreamEnd,
}

/// Everything the cross field tells about one piece.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceCrossField {
    /// The field on the piece's mesh.
    pub field: PieceField,
    /// Boundary corners (joints with valence ≠ 0), in loop order.
    pub corners: Vec<Corner>,
    /// Interior singularities.
    pub singularities: Vec<Singularity>,
    /// Separatrices from every singularity and reflex corner, traced to the boundary or a
    /// singularity.
    pub separatrices: Vec<Streamline>,
    /// What the field computation decided and what it had to work around.
    pub diagnostics: FieldDiagnostics,
}

/// Which interpolation fills a piece's interior.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// Harmonic re z and im z.
    Harmonic,
    /// Ginzburg–Landau (eq. 2.11) by the MBO scheme.
    GinzburgLandau,
    /// Harmonic angle, z = e^{iφ}, where the boundary winding is 0 (else `Harmonic`).
    AngleBased,
    /// `AngleBased` where the winding is 0, else `Harmonic`.
    Auto,
}

/// What the cross-field stages of one piece decided and where they fell back.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FieldDiagnostics {
    /// The field actually computed (`Auto` resolved to a concrete kind).
    pub kind: Option<FieldKind>,
    /// Winding number of z around the piece boundary: 4 − Σ corner valences.
    pub boundary_winding: i32,
    /// Singularities whose separatrix directions did not come out of eq. 6.7 with the expected
    /// count (3 or 5) and were spread evenly around the best root instead.
    pub fallback_directions: Vec<usize>,
    /// Number of ±1/4 pairs cancelled as noise in near-zero-magnitude regions.
    pub cancelled_pairs: usize,
    /// Number of singular triangles dropped because they touch a corner (the corner's own).
    pub corner_singularities_omitted: usize,
    /// Separatrices that hit the length limit without reaching the boundary or a singularity
    /// (not in `separatrices`).
    pub unfinished_separatrices: usize,
}
