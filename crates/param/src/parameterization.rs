//! The [`Parameterization`] type and its invariant check.

use kurbo::{Point, Vec2};
use unseam_wallpaper::GroupName;

/// One piece's mesh with per-corner pattern points.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceParam {
    /// Piece name, as in the garment.
    pub name: String,
    /// Vertex positions, mm.
    pub vertices: Vec<Point>,
    /// Counter-clockwise triangles (indices into `vertices`).
    pub triangles: Vec<[u32; 3]>,
    /// Pattern point of each corner: `uv[t][c]` belongs to corner c of triangle t.
    pub uv: Vec<[Point; 3]>,
}

/// The whole garment's parameterization.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameterization {
    /// Method that produced it (`naive`, `sixfold`, `shape`, `crossfield`).
    pub method: String,
    /// Wallpaper group of the print.
    pub group: GroupName,
    /// Lattice vectors in pattern units.
    pub lattice: [Vec2; 2],
    /// Printed length of the first lattice vector, mm.
    pub tile_mm: f64,
    /// One entry per garment piece, in the garment's piece order.
    pub pieces: Vec<PieceParam>,
}

impl PieceParam {
    /// The three mm corners of triangle t.
    pub fn triangle_xy(&self, t: usize) -> [Point; 3] {
        self.triangles[t].map(|i| self.vertices[i as usize])
    }

    /// Check the invariants; the message names the piece and triangle.
    pub fn check(&self) -> Result<(), String> {
        if self.uv.len() != self.triangles.len() {
            return Err(format!(
                "piece '{}': {} triangles but {} uv triples",
                self.name,
                self.triangles.len(),
                self.uv.len()
            ));
        }
        if let Some(i) = self.vertices.iter().position(|p| !(p.x.is_finite() && p.y.is_finite())) {
            return Err(format!("piece '{}': vertex {i} is not finite", self.name));
        }
        let n = self.vertices.len() as u32;
        for (t, tri) in self.triangles.iter().enumerate() {
            if tri.iter().any(|&i| i >= n) {
                return Err(format!(
                    "piece '{}': triangle {t} has an index out of range",
                    self.name
                ));
            }
            if self.uv[t].iter().any(|p| !(p.x.is_finite() && p.y.is_finite())) {
                return Err(format!(
                    "piece '{}': triangle {t} has a non-finite pattern point",
                    self.name
                ));
            }
        }
        Ok(())
    }
}

impl Parameterization {
    /// Check every piece's invariants and the global fields.
    pub fn check(&self) -> Result<(), String> {
        if !(self.tile_mm.is_finite() && self.tile_mm > 0.0) {
            return Err(format!("tile_mm must be a positive number, got {}", self.tile_mm));
        }
        self.pieces.iter().try_for_each(PieceParam::check)
    }
}
