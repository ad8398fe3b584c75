//! Everything that can go wrong while computing a garment's cross fields (thesis 6.1–6.3), as
//! one typed error naming the piece (and segment) involved and what to do about it.

use thiserror::Error;
use unseam_mesh::MeshError;

/// An error of the cross-field stages.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CrossfieldError {
    /// The options cannot be used.
    #[error("invalid cross-field options: {0}")]
    InvalidOptions(String),
    /// Meshing the garment for the field failed.
    #[error("meshing the garment for the cross field failed: {0}")]
    Mesh(#[from] MeshError),
    /// The linear solve of a piece's field failed.
    #[error(
        "piece '{piece}': solving the cross field failed ({reason}); try another field spacing \
         (--spacing-mm) or check the piece's mesh"
    )]
    Solve {
        /// Piece name.
        piece: String,
        /// What the solver said.
        reason: String,
    },
    /// A boundary segment has no usable tangent (zero length or all control points coincident).
    #[error(
        "piece '{piece}', segment '{segment}': the curve has no tangent direction (zero length); \
         remove the degenerate segment from the pattern"
    )]
    DegenerateSegment {
        /// Piece name.
        piece: String,
        /// Segment id.
        segment: String,
    },
}
