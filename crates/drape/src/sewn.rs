//! The sewn garment: every piece's mesh in its flat rest shape and in 3D, with the seam vertex
//! pairs that sewing joins. The hand-off between assembly, simulation, export and the Blender path.
//!
//! Invariants: `rest`, `position` and `uv` have one entry per vertex; triangles are
//! counter-clockwise in `rest` (the piece seen from its printed side); every [`SeamPair`] names
//! vertices that exist.

/// One piece, ready to sew.
#[derive(Debug, Clone, PartialEq)]
pub struct SewnPiece {
    /// Piece name, as in the garment.
    pub name: String,
    /// The piece's print, relative to the run's output directory (e.g. `pieces/front.png`).
    pub texture_png: String,
    /// Flat rest positions, mm (the piece as cut).
    pub rest: Vec<[f64; 2]>,
    /// Current 3D positions, metres (y up, the body faces +z).
    pub position: Vec<[f64; 3]>,
    /// Texture coordinates into `texture_png` (glTF convention: origin top-left, v down).
    pub uv: Vec<[f32; 2]>,
    /// Counter-clockwise triangles (indices into the vertex lists).
    pub triangles: Vec<[u32; 3]>,
}

/// Two vertices sewn together: (piece index, vertex index) on each side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SeamPair {
    /// Side a: (piece, vertex).
    pub a: (u32, u32),
    /// Side b: (piece, vertex).
    pub b: (u32, u32),
}

/// The whole garment to sew.
#[derive(Debug, Clone, PartialEq)]
pub struct SewnGarment {
    /// One entry per garment piece, in the garment's piece order.
    pub pieces: Vec<SewnPiece>,
    /// Every pair of seam vertices that sewing joins.
    pub seams: Vec<SeamPair>,
}
