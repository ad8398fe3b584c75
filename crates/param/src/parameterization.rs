//! The [`Parameterization`] and [`PieceParam`] types: built only through checking constructors,
//! read through accessors, so every value in the program satisfies the invariants of the crate
//! doc.

use crate::error::ParamError;
use crate::method_name::MethodName;
use crate::topology::{Side, Topology};
use std::sync::OnceLock;
use unseam_geom::{Linear2, Orientation, orient2d};
use unseam_geom::{Point, Vec2};
use unseam_wallpaper::{Group, GroupName, LatticeParams};

/// One piece's mesh with per-corner pattern points.
#[derive(Debug, Clone)]
pub struct PieceParam {
    name: String,
    vertices: Vec<Point>,
    triangles: Vec<[u32; 3]>,
    uv: Vec<[Point; 3]>,
    /// Computed on first use; a function of `vertices` and `triangles` only.
    topology: OnceLock<Topology>,
}

impl PartialEq for PieceParam {
    /// Equal meshes and pattern points (the cached topology follows from them).
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
            && self.vertices == other.vertices
            && self.triangles == other.triangles
            && self.uv == other.uv
    }
}

/// The whole garment's parameterization.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameterization {
    method: MethodName,
    group: GroupName,
    lattice: [Vec2; 2],
    tile_mm: f64,
    pieces: Vec<PieceParam>,
}

fn finite(p: Point) -> bool {
    p.x.is_finite() && p.y.is_finite()
}

impl PieceParam {
    /// A piece: vertex positions in mm, counter-clockwise triangles (indices into `vertices`),
    /// and the pattern point of each corner (`uv[t][c]` belongs to corner c of triangle t).
    ///
    /// Checked: one uv triple per triangle, every vertex and pattern point finite, every index
    /// in range, every triangle strictly counter-clockwise in mm (exact `orient2d`; zero-area
    /// triangles are refused too — a triangle may be degenerate in pattern space, never in mm).
    pub fn new(
        name: impl Into<String>,
        vertices: Vec<Point>,
        triangles: Vec<[u32; 3]>,
        uv: Vec<[Point; 3]>,
    ) -> Result<PieceParam, ParamError> {
        let piece =
            PieceParam { name: name.into(), vertices, triangles, uv, topology: OnceLock::new() };
        piece.check()?;
        Ok(piece)
    }

    /// The same mesh with other pattern points (checked as in [`PieceParam::new`]; the cached
    /// topology is kept, since it does not depend on them).
    pub fn with_uv(mut self, uv: Vec<[Point; 3]>) -> Result<PieceParam, ParamError> {
        self.uv = uv;
        self.check()?;
        Ok(self)
    }

    fn check(&self) -> Result<(), ParamError> {
        let piece = || self.name.clone();
        if self.uv.len() != self.triangles.len() {
            return Err(ParamError::UvCount {
                piece: piece(),
                triangles: self.triangles.len(),
                uv: self.uv.len(),
            });
        }
        if let Some(vertex) = self.vertices.iter().position(|&p| !finite(p)) {
            return Err(ParamError::NonFiniteVertex { piece: piece(), vertex });
        }
        let n = self.vertices.len();
        for (triangle, tri) in self.triangles.iter().enumerate() {
            if let Some(&index) = tri.iter().find(|&&i| i as usize >= n) {
                return Err(ParamError::IndexOutOfRange {
                    piece: piece(),
                    triangle,
                    index,
                    vertices: n,
                });
            }
            if !self.uv[triangle].iter().all(|&p| finite(p)) {
                return Err(ParamError::NonFinitePattern { piece: piece(), triangle });
            }
            let [a, b, c] = tri.map(|i| self.vertices[i as usize]);
            match orient2d(a, b, c) {
                Orientation::Left => {}
                side => {
                    return Err(ParamError::NotCounterClockwise {
                        piece: piece(),
                        triangle,
                        clockwise: side == Orientation::Right,
                    });
                }
            }
        }
        Ok(())
    }

    /// Piece name, as in the garment.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Vertex positions, mm.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// Counter-clockwise triangles (indices into [`Self::vertices`]).
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// Pattern point of each corner: `uv()[t][c]` belongs to corner c of triangle t.
    pub fn uv(&self) -> &[[Point; 3]] {
        &self.uv
    }

    /// Welded vertices, boundary edges and loops, interior adjacency (computed on first use,
    /// then shared).
    pub fn topology(&self) -> &Topology {
        self.topology.get_or_init(|| Topology::new(&self.vertices, &self.triangles))
    }

    /// The mm end points (start, end) of a triangle side.
    pub fn side_xy(&self, s: Side) -> [Point; 2] {
        let tri = self.triangles[s.triangle as usize];
        s.corners().map(|c| self.vertices[tri[c] as usize])
    }

    /// The pattern points at the start and end of a triangle side (its triangle's corners).
    pub fn side_uv(&self, s: Side) -> [Point; 2] {
        let uv = self.uv[s.triangle as usize];
        s.corners().map(|c| uv[c])
    }

    /// The three mm corners of triangle t.
    pub fn triangle_xy(&self, t: usize) -> [Point; 3] {
        self.triangles[t].map(|i| self.vertices[i as usize])
    }

    /// The three pattern points of triangle t (corner order).
    pub fn triangle_uv(&self, t: usize) -> [Point; 3] {
        self.uv[t]
    }

    /// The Jacobian d(uv)/d(xy) of triangle t in pattern units per mm, or `None` when its mm
    /// edge matrix cannot be inverted in floating point (the constructor guarantees positive
    /// exact area, but a sliver's computed determinant can still round to zero).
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
    /// outside the triangle), or `None` when [`Self::jacobian`] is.
    pub fn uv_at(&self, t: usize, p: Point) -> Option<Point> {
        let j = self.jacobian(t)?;
        let x0 = self.vertices[self.triangles[t][0] as usize];
        Some(self.uv[t][0] + j.apply(p - x0))
    }

    /// Total mesh area in mm² (sum of the triangles' signed areas, each positive).
    pub fn mesh_area(&self) -> f64 {
        (0..self.triangles.len())
            .map(|t| {
                let [a, b, c] = self.triangle_xy(t);
                0.5 * (b - a).cross(c - a)
            })
            .sum()
    }
}

impl Parameterization {
    /// The parameterization of a garment by `method`: the print's group with its lattice
    /// (pattern units; the first vector is the unit length), the printed length of the first
    /// lattice vector in mm, and one piece per garment piece in the garment's order.
    ///
    /// Checked: `tile_mm` is a positive finite number and the lattice vectors are finite (each
    /// piece was checked when it was built). Whether the lattice fits the group is asked
    /// separately, by [`Parameterization::group`].
    pub fn new(
        method: MethodName,
        group: GroupName,
        lattice: [Vec2; 2],
        tile_mm: f64,
        pieces: Vec<PieceParam>,
    ) -> Result<Parameterization, ParamError> {
        if !(tile_mm.is_finite() && tile_mm > 0.0) {
            return Err(ParamError::TileSize { tile_mm });
        }
        if !lattice.iter().all(|v| v.x.is_finite() && v.y.is_finite()) {
            return Err(ParamError::NonFiniteLattice { lattice });
        }
        Ok(Parameterization { method, group, lattice, tile_mm, pieces })
    }

    /// Method that produced it.
    pub fn method(&self) -> MethodName {
        self.method
    }

    /// Wallpaper group of the print.
    pub fn group_name(&self) -> GroupName {
        self.group
    }

    /// Lattice vectors in pattern units.
    pub fn lattice(&self) -> [Vec2; 2] {
        self.lattice
    }

    /// Printed length of the first lattice vector, mm.
    pub fn tile_mm(&self) -> f64 {
        self.tile_mm
    }

    /// One entry per garment piece, in the garment's piece order.
    pub fn pieces(&self) -> &[PieceParam] {
        &self.pieces
    }

    /// The piece parameterization with this name.
    pub fn piece(&self, name: &str) -> Option<&PieceParam> {
        self.pieces.iter().find(|p| p.name == name)
    }

    /// The wallpaper group with this parameterization's lattice: the default lattice when it
    /// matches, otherwise the lattice shape read from the second vector (rectangular when
    /// e₂ = (0, h), centred when e₂ = (½, h/2), oblique otherwise). The error says why the
    /// lattice does not fit the group.
    pub fn group(&self) -> Result<Group, ParamError> {
        let default = Group::new(self.group);
        let close = |a: Vec2, b: Vec2| (a - b).hypot() <= 1e-9;
        if close(default.lattice[0], self.lattice[0]) && close(default.lattice[1], self.lattice[1])
        {
            return Ok(default);
        }
        if !close(self.lattice[0], Vec2::new(1.0, 0.0)) {
            return Err(ParamError::FirstLatticeVector { lattice: self.lattice });
        }
        let e2 = self.lattice[1];
        let params = if e2.x.abs() <= 1e-12 {
            LatticeParams::Rectangular { height: e2.y }
        } else if (e2.x - 0.5).abs() <= 1e-12 {
            LatticeParams::Centred { height: 2.0 * e2.y }
        } else {
            LatticeParams::Oblique { e2 }
        };
        Ok(Group::with_lattice(self.group, params)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    fn unit_square() -> (Vec<Point>, Vec<[u32; 3]>, Vec<[Point; 3]>) {
        let v = vec![p(0.0, 0.0), p(10.0, 0.0), p(10.0, 10.0), p(0.0, 10.0)];
        let t = vec![[0, 1, 2], [0, 2, 3]];
        let uv = t
            .iter()
            .map(|tri: &[u32; 3]| tri.map(|i| (v[i as usize].to_vec2() / 10.0).to_point()))
            .collect();
        (v, t, uv)
    }

    #[test]
    fn a_valid_piece_is_accepted_and_read_back_through_the_accessors() {
        let (v, t, uv) = unit_square();
        let piece = PieceParam::new("front", v.clone(), t.clone(), uv).expect("valid");
        assert_eq!((piece.name(), piece.vertices(), piece.triangles()), ("front", &v[..], &t[..]));
        assert_eq!(piece.mesh_area(), 100.0);
        assert_eq!(piece.uv_at(0, p(5.0, 2.0)), Some(p(0.5, 0.2)));
    }

    #[test]
    fn each_broken_invariant_is_refused_with_the_piece_and_triangle_named() {
        let (v, t, uv) = unit_square();
        let err =
            PieceParam::new("a", v.clone(), t.clone(), uv[..1].to_vec()).expect_err("refused");
        assert_eq!(err, ParamError::UvCount { piece: "a".into(), triangles: 2, uv: 1 });

        let err = PieceParam::new("a", v.clone(), vec![[0, 1, 2], [0, 2, 4]], uv.clone());
        assert_eq!(
            err.expect_err("refused"),
            ParamError::IndexOutOfRange { piece: "a".into(), triangle: 1, index: 4, vertices: 4 }
        );

        let mut bad_v = v.clone();
        bad_v[3].y = f64::NAN;
        let err = PieceParam::new("a", bad_v, t.clone(), uv.clone()).expect_err("refused");
        assert_eq!(err, ParamError::NonFiniteVertex { piece: "a".into(), vertex: 3 });

        let mut bad_uv = uv.clone();
        bad_uv[1][2].x = f64::INFINITY;
        let err = PieceParam::new("a", v.clone(), t.clone(), bad_uv).expect_err("refused");
        assert_eq!(err, ParamError::NonFinitePattern { piece: "a".into(), triangle: 1 });

        // Triangle 1 reversed: clockwise in mm.
        let err = PieceParam::new("a", v.clone(), vec![[0, 1, 2], [0, 3, 2]], uv.clone());
        assert_eq!(
            err.expect_err("refused"),
            ParamError::NotCounterClockwise { piece: "a".into(), triangle: 1, clockwise: true }
        );
        // Three collinear corners: zero area in mm, refused too.
        let flat = vec![p(0.0, 0.0), p(1.0, 1.0), p(3.0, 3.0)];
        let err =
            PieceParam::new("a", flat, vec![[0, 1, 2]], uv[..1].to_vec()).expect_err("refused");
        assert_eq!(
            err,
            ParamError::NotCounterClockwise { piece: "a".into(), triangle: 0, clockwise: false }
        );
        assert!(err.to_string().contains("degenerate"), "{err}");
    }

    #[test]
    fn zero_area_in_pattern_space_is_allowed() {
        // A collapsed sliver: the print is smeared along a line there, but the mesh is sound.
        let (v, t, mut uv) = unit_square();
        uv[1] = [p(0.0, 0.0), p(0.5, 0.5), p(1.0, 1.0)];
        let piece = PieceParam::new("a", v, t, uv.clone()).expect("valid");
        assert!(piece.with_uv(uv[..1].to_vec()).is_err(), "with_uv checks the count");
    }

    #[test]
    fn the_garment_fields_are_checked() {
        let lattice = Group::new(GroupName::P4).lattice;
        for tile_mm in [0.0, -3.0, f64::NAN, f64::INFINITY] {
            let err =
                Parameterization::new(MethodName::Naive, GroupName::P4, lattice, tile_mm, vec![]);
            assert!(matches!(err, Err(ParamError::TileSize { .. })), "{tile_mm}: {err:?}");
        }
        let bad = [Vec2::new(1.0, 0.0), Vec2::new(f64::NAN, 1.0)];
        let err = Parameterization::new(MethodName::Shape, GroupName::P4, bad, 40.0, vec![]);
        assert!(matches!(err, Err(ParamError::NonFiniteLattice { .. })), "{err:?}");
        let ok = Parameterization::new(MethodName::Shape, GroupName::P4, lattice, 40.0, vec![]);
        assert_eq!(ok.map(|p| (p.method(), p.tile_mm())), Ok((MethodName::Shape, 40.0)));
    }
}
