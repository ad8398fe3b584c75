//! Why method `sixfold` could not run: a group without the equilateral tile (with the methods
//! that apply instead), unusable inputs, meshing, or a curved boundary it could not follow.

use unseam_mesh::MeshError;
use unseam_wallpaper::GroupName;

/// Why the method could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SixfoldError {
    /// The print's group has no equilateral tile with 6-fold corners.
    #[error(
        "method sixfold needs a print with sixfold rotations (p6 or p6m), not {group}: {reason}; \
         use {alternatives}"
    )]
    Group {
        /// The refused group.
        group: GroupName,
        /// Why the triangle tile does not exist.
        reason: &'static str,
        /// Methods that apply to the group.
        alternatives: &'static str,
    },
    /// The tile size is not a positive number.
    #[error("tile size must be a positive number of mm, got {0}")]
    TileSize(f64),
    /// An option is out of range.
    #[error("invalid sixfold option: {0}")]
    Options(String),
    /// Meshing failed.
    #[error(transparent)]
    Mesh(#[from] MeshError),
    /// A curved boundary leaves its triangle even with denser boundary sampling.
    #[error(
        "piece '{piece}', segment '{segment}': the curve leaves its triangle even with \
         {samples} samples per segment; use a smaller tile or --min-samples"
    )]
    CurveLeavesTriangle {
        /// Piece name.
        piece: String,
        /// Segment id.
        segment: String,
        /// Samples per segment at the last attempt.
        samples: usize,
    },
    /// A fine patch could not be built.
    #[error("piece '{piece}', segment '{segment}': curved-boundary patch failed: {reason}")]
    Patch {
        /// Piece name.
        piece: String,
        /// Segment id.
        segment: String,
        /// What went wrong.
        reason: String,
    },
    /// The assembled parameterization breaks an invariant of `unseam-param`.
    #[error(transparent)]
    Param(#[from] unseam_param::ParamError),
}
