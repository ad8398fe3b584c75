//! The [`Parameterization`] type and its invariant check.

use kurbo::{Point, Vec2};
use unseam_geom::Linear2;
use unseam_wallpaper::{Group, GroupName, LatticeParams};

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

    /// The three pattern points of triangle t (corner order).
    pub fn triangle_uv(&self, t: usize) -> [Point; 3] {
        self.uv[t]
    }

    /// The Jacobian d(uv)/d(xy) of triangle t in pattern units per mm, or `None` for a triangle
    /// with zero area in mm.
    ///
    /// The map is affine on each triangle: with edge matrices E_xy = [x1 − x0, x2 − x0] and
    /// E_uv = [u1 − u0, u2 − u0] (columns), J·E_xy = E_uv, so J = E_uv·E_xy⁻¹.
    pub fn jacobian(&self, t: usize) -> Option<Linear2> {
        let [x0, x1, x2] = self.triangle_xy(t);
        let [u0, u1, u2] = self.uv[t];
        let exy = Linear2 { col_x: x1 - x0, col_y: x2 - x0 };
        let euv = Linear2 { col_x: u1 - u0, col_y: u2 - u0 };
        Some(euv.compose(&exy.inverse()?))
    }

    /// The pattern point at mm point `p` under triangle t's affine map (extrapolated when `p` is
    /// outside the triangle), or `None` for a triangle with zero area in mm.
    pub fn uv_at(&self, t: usize, p: Point) -> Option<Point> {
        let j = self.jacobian(t)?;
        let x0 = self.vertices[self.triangles[t][0] as usize];
        Some(self.uv[t][0] + j.apply(p - x0))
    }

    /// Total mesh area in mm² (sum of the triangles' signed areas; positive for CCW triangles).
    pub fn mesh_area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.triangle_xy(t);
                0.5 * (b - a).cross(c - a)
            })
            .sum()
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
    /// The piece parameterization with this name.
    pub fn piece(&self, name: &str) -> Option<&PieceParam> {
        self.pieces.iter().find(|p| p.name == name)
    }

    /// The wallpaper group with this parameterization's lattice: the default lattice when it
    /// matches, otherwise the lattice shape read from the second vector (rectangular when
    /// e₂ = (0, h), centred when e₂ = (½, h/2), oblique otherwise). The message says why the
    /// lattice does not fit the group.
    pub fn group(&self) -> Result<Group, String> {
        let default = Group::new(self.group);
        let close = |a: Vec2, b: Vec2| (a - b).hypot() <= 1e-9;
        if close(default.lattice[0], self.lattice[0]) && close(default.lattice[1], self.lattice[1])
        {
            return Ok(default);
        }
        if !close(self.lattice[0], Vec2::new(1.0, 0.0)) {
            return Err(format!(
                "lattice {:?}: the first lattice vector must be (1, 0) (pattern units)",
                self.lattice
            ));
        }
        let e2 = self.lattice[1];
        let params = if e2.x.abs() <= 1e-12 {
            LatticeParams::Rectangular { height: e2.y }
        } else if (e2.x - 0.5).abs() <= 1e-12 {
            LatticeParams::Centred { height: 2.0 * e2.y }
        } else {
            LatticeParams::Oblique { e2 }
        };
        Group::with_lattice(self.group, params).map_err(|e| e.to_string())
    }

    /// Check every piece's invariants and the global fields.
    pub fn check(&self) -> Result<(), String> {
        if !(self.tile_mm.is_finite() && self.tile_mm > 0.0) {
            return Err(format!("tile_mm must be a positive number, got {}", self.tile_mm));
        }
        self.pieces.iter().try_for_each(PieceParam::check)
    }
}
