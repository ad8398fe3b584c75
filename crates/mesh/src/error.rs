//! Everything that can go wrong while sampling, triangulating or solving on a mesh, as one typed
//! error naming the piece and segments involved and what to do about it.

use thiserror::Error;

/// An error of the meshing stage.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeshError {
    /// The options cannot be used.
    #[error("invalid mesh options: {0}")]
    InvalidOptions(String),
    /// A segment of the garment has a length that cannot be sampled.
    #[error(
        "piece '{piece}', segment '{segment}': length {length_mm} mm cannot be sampled \
         (the garment should have been rejected by validation)"
    )]
    BadSegment {
        /// Piece name.
        piece: String,
        /// Segment id.
        segment: String,
        /// Its measured length.
        length_mm: f64,
    },
    /// The sampled boundary of a piece crosses itself even after refining the sampling around the
    /// crossing (two parts of the boundary closer than the sampling can separate).
    #[error(
        "piece '{piece}': the sampled boundary crosses itself between segments '{segment_a}' and \
         '{segment_b}' even at {samples} samples; use a smaller --spacing-mm or move the curves apart"
    )]
    BoundaryCrossing {
        /// Piece name.
        piece: String,
        /// One segment involved.
        segment_a: String,
        /// The other segment involved.
        segment_b: String,
        /// Samples on the piece at the last attempt.
        samples: usize,
    },
    /// Two boundary samples of a piece landed on the same point.
    #[error(
        "piece '{piece}': two boundary samples coincide (near segment '{segment}'); the boundary touches itself"
    )]
    CoincidentSamples {
        /// Piece name.
        piece: String,
        /// A segment at the coincidence.
        segment: String,
    },
    /// The triangulator failed.
    #[error("piece '{piece}': triangulation failed: {reason}")]
    Triangulation {
        /// Piece name (or `polygon` for [`triangulate_polygon`](crate::triangulate_polygon)).
        piece: String,
        /// What the triangulator said.
        reason: String,
    },
    /// A polygon handed to [`refine_polygon`](crate::refine_polygon) is not simple.
    #[error("the polygon is not simple: {0}")]
    PolygonNotSimple(String),
    /// A triangle of a mesh handed to the Laplacian has zero or non-finite area.
    #[error(
        "triangle {triangle} ({a}, {b}, {c}) is degenerate (area {area}); the mesh cannot carry a Laplacian"
    )]
    DegenerateTriangle {
        /// Triangle index.
        triangle: usize,
        /// Its vertex indices.
        a: u32,
        /// Second vertex.
        b: u32,
        /// Third vertex.
        c: u32,
        /// Its signed area.
        area: f64,
    },
    /// A triangle or fixed value names a vertex that does not exist.
    #[error("vertex index {index} is out of range (the mesh has {len} vertices)")]
    VertexOutOfRange {
        /// The index.
        index: u32,
        /// Number of vertices.
        len: usize,
    },
    /// The same vertex is fixed twice.
    #[error("vertex {0} is fixed twice")]
    FixedTwice(u32),
    /// The number of fixed values given does not match the solver's fixed vertices.
    #[error("expected {expected} fixed values, got {got}")]
    FixedValueCount {
        /// How many the solver was built for.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A fixed value is not finite.
    #[error("the value fixed at vertex {0} is not finite")]
    NonFiniteValue(u32),
    /// A role names an unknown that does not exist.
    #[error("unknown {index} is out of range (the system has {len} unknowns)")]
    UnknownOutOfRange {
        /// The index.
        index: usize,
        /// Number of unknowns.
        len: usize,
    },
    /// A seam transfer's linear part is not orthogonal, so the energy seen through it would not
    /// be the energy of its unknown.
    #[error(
        "the transfer with coefficients {0:?} is not an isometry (rotation or reflection plus a \
         translation)"
    )]
    TransferNotIsometry([f64; 6]),
    /// Something only the joint (x, y) layout of the solver can carry was asked of the separate
    /// one.
    #[error("{0} needs the joint layout of the Dirichlet solver (Components::Joint)")]
    NeedsJoint(String),
    /// A load was put on a fixed vertex.
    #[error("vertex {0} is fixed and cannot carry a load")]
    LoadOnFixed(u32),
    /// A fixed slot's value is not finite.
    #[error("the value of fixed slot {0} is not finite")]
    NonFiniteSlot(usize),
    /// The interior system is singular: some free vertices are not connected to any fixed vertex.
    #[error(
        "the harmonic system is singular: {0}; every connected part of the mesh needs at least one fixed vertex"
    )]
    Singular(String),
}
