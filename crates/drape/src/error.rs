//! What can go wrong while draping a run folder: each error names the file or piece involved and
//! says what to do.

use std::path::PathBuf;

/// A drape that could not be made.
#[derive(Debug, thiserror::Error)]
pub enum DrapeError {
    /// A file of the run folder is missing or unreadable.
    #[error("cannot read {path}: {reason}; give the output folder of a finished `unseam run`")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A file of the run folder has unusable content.
    #[error("{path}: {reason}")]
    Content {
        /// The file.
        path: PathBuf,
        /// What is wrong and what to do.
        reason: String,
    },
    /// `garment.unseam.json` or `parameterization.json` could not be loaded; the loader's
    /// message, which names the file.
    #[error(
        "{0}; the run folder's files are damaged or from another version — run `unseam run` again"
    )]
    Load(String),
    /// A piece's 3D start cannot be used (too far from the body, not finite); the message names
    /// the piece and says what to fix.
    #[error("{0}")]
    Placement(String),
    /// The garment could not be meshed for the simulation.
    #[error("cannot mesh the garment for the drape: {0}")]
    Mesh(#[from] unseam_mesh::MeshError),
    /// An option is out of range.
    #[error("invalid drape option: {0}")]
    Options(String),
    /// The simulation produced a position that is not a finite number.
    #[error(
        "the cloth simulation diverged (piece {piece}); try a finer --drape-spacing-mm or more \
         --drape-substeps"
    )]
    Diverged {
        /// The first piece with a non-finite vertex.
        piece: String,
    },
    /// An image could not be encoded.
    #[error("cannot encode {what}: {reason}")]
    Encode {
        /// Which image.
        what: String,
        /// Why.
        reason: String,
    },
}
