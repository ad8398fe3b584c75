//! The parameterization — the narrow waist of the pipeline. Every method produces one; rendering,
//! export and metrics consume only it.
//!
//! Per piece: a triangle mesh in millimetres (in the normalised garment's coordinates) and, per
//! triangle *corner*, a point in pattern space (Cartesian, units of the first lattice vector).
//! Values live on corners, not vertices, because the triangle and quad methods map each element
//! onto its own tile: two triangles sharing a vertex may give it different (group-equivalent)
//! pattern points.
//!
//! Invariants, checked by the only constructors ([`Parameterization::new`], [`PieceParam::new`],
//! [`PieceParam::with_uv`]) and therefore true of every value: `uv.len() == triangles.len()`;
//! every index is in range; every number is finite; `tile_mm > 0`; every triangle is strictly
//! counter-clockwise in mm (exact orientation predicate — a triangle may be degenerate in pattern
//! space, as crossfield's collapsed slivers are, but never in mm). A typed [`ParamError`] names
//! the broken invariant, the piece and the triangle.
//!
//! Besides the values: the [`MethodName`] that produced them; one [`Topology`] per piece
//! (welded vertices, boundary loops, edge adjacency — the outline every consumer uses instead of
//! rebuilding it); the [`PieceFrame`] of each piece image in a run folder (its pixel grid, shared
//! by the renderer that writes the images and the drape that reads them back). The JSON form
//! (`parameterization.json`) is a public contract, documented in `docs/format.md`.

mod error;
mod frame;
mod io;
mod method_name;
mod parameterization;
mod topology;

pub use error::ParamError;
pub use frame::{MM_PER_INCH, PieceFrame};
pub use io::{ParamIoError, read_parameterization, write_parameterization_json};
pub use method_name::{MethodName, UnknownMethod};
pub use parameterization::{Parameterization, PieceParam};
pub use topology::{InteriorEdge, Side, Topology};
