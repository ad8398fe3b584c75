//! Sew the printed pieces in 3D and show the drape (see `docs/drape.md`).
//!
//! A finished run folder goes in; out come the garment sewn and settled on a body proxy
//! (`garment3d.glb`, textured with the piece prints), three CPU-rendered views (`drape.png`) and a
//! report (`drape.json`). Data flows [`run_folder`] → [`assembly`] (mesh, seam vertex pairs, uv,
//! 3D start by [`placement`]) → [`solver`] (XPBD on the [`body`] proxy) → [`measure`] →
//! [`glb`] / [`raster`] / [`report`] (with [`warnings`]); [`pipeline::drape_folder`] runs them
//! all. [`sewn`] holds the hand-off types that the viewer and the Blender path build on.

pub mod assembly;
pub mod blender;
pub mod body;
pub mod body_mesh;
pub mod error;
pub mod glb;
pub mod measure;
pub mod pipeline;
pub mod placement;
pub mod raster;
pub mod report;
pub mod run_folder;
pub mod sewn;
pub mod solver;
mod vec3;
pub mod viewer;
pub mod warnings;

pub use error::DrapeError;
pub use pipeline::{DEFAULT_SPACING_MM, Drape, DrapeOptions, drape_folder, drape_folder_with};
pub use sewn::{SeamPair, SewnGarment, SewnPiece};
