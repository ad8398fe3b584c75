//! The parameterization — the narrow waist of the pipeline. Every method produces one; rendering,
//! export and metrics consume only it.
//!
//! Per piece: a triangle mesh in millimetres (in the normalised garment's coordinates) and, per
//! triangle *corner*, a point in pattern space (Cartesian, units of the first lattice vector).
//! Values live on corners, not vertices, because the triangle and quad methods map each element
//! onto its own tile: two triangles sharing a vertex may give it different (group-equivalent)
//! pattern points.
//!
//! Invariants (checked by [`Parameterization::check`]): triangles are counter-clockwise in mm;
//! `uv.len() == triangles.len()`; every index is in range; every number is finite.
//! The JSON form (`parameterization.json`) is a public contract, documented in `docs/format.md`.

mod io;
mod parameterization;

pub use io::{ParamIoError, read_parameterization, write_parameterization_json};
pub use parameterization::{Parameterization, PieceParam};
