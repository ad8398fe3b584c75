//! [`ParamError`]: why a [`Parameterization`](crate::Parameterization) or a
//! [`PieceParam`](crate::PieceParam) cannot be built — each variant names the broken invariant,
//! the piece and the triangle or vertex.

use unseam_geom::Vec2;

/// A broken invariant of the parameterization.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// The pattern points are not one triple per triangle.
    #[error("piece '{piece}': {triangles} triangles but {uv} uv triples")]
    UvCount {
        /// Piece name.
        piece: String,
        /// Number of triangles.
        triangles: usize,
        /// Number of pattern-point triples.
        uv: usize,
    },
    /// A vertex position is NaN or infinite.
    #[error("piece '{piece}': vertex {vertex} is not finite")]
    NonFiniteVertex {
        /// Piece name.
        piece: String,
        /// Vertex index.
        vertex: usize,
    },
    /// A triangle refers to a vertex that does not exist.
    #[error(
        "piece '{piece}': triangle {triangle} has an index out of range (vertex {index}; the \
         piece has {vertices} vertices)"
    )]
    IndexOutOfRange {
        /// Piece name.
        piece: String,
        /// Triangle index.
        triangle: usize,
        /// The offending vertex index.
        index: u32,
        /// Number of vertices of the piece.
        vertices: usize,
    },
    /// A pattern point is NaN or infinite.
    #[error("piece '{piece}': triangle {triangle} has a non-finite pattern point")]
    NonFinitePattern {
        /// Piece name.
        piece: String,
        /// Triangle index.
        triangle: usize,
    },
    /// A triangle is clockwise or has zero area in millimetres (exact orientation test).
    #[error(
        "piece '{piece}': triangle {triangle} is {} in mm; triangles must be counter-clockwise",
        if *.clockwise { "clockwise" } else { "degenerate (zero area)" }
    )]
    NotCounterClockwise {
        /// Piece name.
        piece: String,
        /// Triangle index.
        triangle: usize,
        /// True for a clockwise triangle, false for a zero-area one.
        clockwise: bool,
    },
    /// The printed tile size is not a positive number.
    #[error("tile_mm must be a positive number, got {tile_mm}")]
    TileSize {
        /// The value given.
        tile_mm: f64,
    },
    /// A lattice vector is NaN or infinite.
    #[error("lattice {lattice:?}: the lattice vectors must be finite")]
    NonFiniteLattice {
        /// The lattice given.
        lattice: [Vec2; 2],
    },
    /// The first lattice vector is not (1, 0): pattern units are lengths of the first vector.
    #[error("lattice {lattice:?}: the first lattice vector must be (1, 0) (pattern units)")]
    FirstLatticeVector {
        /// The lattice given.
        lattice: [Vec2; 2],
    },
    /// The lattice shape does not fit the group (see
    /// [`Parameterization::group`](crate::Parameterization::group)).
    #[error(transparent)]
    GroupLattice(#[from] unseam_wallpaper::GroupError),
}
