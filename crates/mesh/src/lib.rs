//! Seam-matched boundary sampling, quality triangulation, the cotangent Laplacian and the
//! seam-aware Dirichlet solver: the stage between the garment and every mapping method.
//!
//! Data flows garment → [`sample_boundaries`] (both sides of a seam get the same samples at equal
//! normalised arclength, thesis 4.2 and 5.4) → [`mesh_garment`] (spade's constrained Delaunay
//! refinement of every piece, boundary vertices kept exactly) → methods, which solve their
//! harmonic maps with the one [`DirichletSolver`] (fixed, free and seam-shared vertices, thesis
//! 4.2.2 and 5.5; [`HarmonicSolver`] / [`harmonic_map`] are its single-mesh special case) on
//! [`cotan_laplacian`]'s weights, and triangulate fine sub-meshes with [`triangulate_polygon`],
//! [`refine_polygon`] and [`delaunay_triangles`] — spade is reached only through this crate.
//!
//! Invariants of a [`PieceMesh`]: vertices `0..boundary.len()` are the boundary samples in
//! counter-clockwise loop order, each segment's first sample has s = 0, every triangle is
//! counter-clockwise and lies inside the sampled boundary polygon.

mod delaunay;
mod dirichlet;
mod error;
mod garment_mesh;
mod harmonic;
mod laplacian;
mod lattice;
mod options;
pub mod quality;
mod sampling;
mod triangulate;

pub use delaunay::{RefinedPolygon, delaunay_triangles, refine_polygon};
pub use dirichlet::{Components, DirichletSolver, EdgeWeights, PiecePart, Role};
pub use error::MeshError;
pub use garment_mesh::{
    GarmentMesh, MAX_RESAMPLING_ROUNDS, MeshStats, PieceMesh, PieceStats, mesh_garment,
    mesh_garment_within_sagitta, piece_stats, remesh_piece_interior,
};
pub use harmonic::{HarmonicSolver, harmonic_map};
pub use laplacian::{CrossAt, cotan_laplacian};
pub use options::{Interior, MeshOptions};
pub use quality::SharpCorner;
pub use sampling::{
    BoundarySamples, BoundaryVertex, PieceSamples, boundary_edge_total, sample_boundaries,
};
pub use triangulate::triangulate_polygon;
