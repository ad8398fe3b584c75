//! Wallpaper prints: the 17 plane symmetry groups as lattices plus isometries, tile images
//! (one rectangular repeat cell), built-in motifs, a symmetry check of a tile against a group,
//! and a filtered periodic sampler (pattern point → colour).
//!
//! Convention (pattern space): Cartesian coordinates in units of the first lattice vector; the
//! rotation centre of highest order at the origin; the square lattice (1,0),(0,1) for p4, p4m,
//! p4g; the hexagonal lattice (1,0),(½,√3/2) for p3, p3m1, p31m, p6, p6m.

mod group;
mod tile;

pub use group::{Group, GroupName, Isometry};
pub use tile::Tile;
