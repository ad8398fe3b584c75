//! A piece: one flat fabric shape, drawn as seen from its printed side.

use crate::segment::Segment;
use unseam_geom::{Point, Vec2};

/// Where a piece sat in 3D in the source file (GarmentCode keeps a rough placement around the
/// body for its cloth simulator). Kept for a 3D preview; never used for 2D mapping.
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// World position of the piece's local origin, mm (y up, the body faces +z).
    pub translation_mm: [f64; 3],
    /// Euler angles in degrees, intrinsic XYZ: R = Rx·Ry·Rz.
    pub rotation_deg: [f64; 3],
    /// True when the importer mirrored the piece (x → −x in piece coordinates) to show it from
    /// its printed side; world = R · (−x, y, 0) + translation then reproduces the source placement.
    pub mirrored: bool,
}

/// One fabric piece: a closed counter-clockwise loop of segments.
#[derive(Debug, Clone, PartialEq)]
pub struct Piece {
    /// Name, unique within the garment, matching `[A-Za-z0-9_-]+`.
    pub name: String,
    /// The boundary loop; segment i ends where segment i+1 starts, the last ends at the first's start.
    pub boundary: Vec<Segment>,
    /// 3D placement from the source file, if it had one.
    pub placement: Option<Placement>,
    /// The grain: the unit direction, in piece coordinates, the print's "up" should follow on
    /// this piece (native `grain`, default +y; GarmentCode import derives it from the 3D placement).
    pub grain: Vec2,
    /// This piece is the mirror image of the named one (a left and right piece): a designer
    /// expects the print on both to be mirror images too.
    pub mirror_of: Option<String>,
}

/// The default grain, +y: the print's "up" along the piece's y axis.
pub const DEFAULT_GRAIN: Vec2 = Vec2::new(0.0, 1.0);

impl Piece {
    /// A piece on the default grain (+y), mirroring nothing, with no 3D placement.
    pub fn new(name: impl Into<String>, boundary: Vec<Segment>) -> Piece {
        Piece {
            name: name.into(),
            boundary,
            placement: None,
            grain: DEFAULT_GRAIN,
            mirror_of: None,
        }
    }

    /// The grain's angle against +y, radians, counter-clockwise positive (0 = the default grain).
    pub fn grain_angle(&self) -> f64 {
        // Angle from +y to the grain: atan2 of (−x, y).
        (-self.grain.x).atan2(self.grain.y)
    }

    /// Index of the segment with this id.
    pub fn segment_index(&self, id: &str) -> Option<usize> {
        self.boundary.iter().position(|s| s.id == id)
    }

    /// Signed area enclosed by the exact boundary curves (mm², positive when counter-clockwise).
    pub fn signed_area(&self) -> f64 {
        // Green's theorem: A = ½∮(x dy − y dx). For a cubic Bézier the integrand is a polynomial
        // of degree 5 in t, so 4-point Gauss–Legendre (exact to degree 7) integrates it exactly.
        const GL: [(f64, f64); 4] = [
            (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
            (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
            (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
            (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
        ];
        let mut area = 0.0;
        for seg in &self.boundary {
            for (x, w) in GL {
                let t = 0.5 * (x + 1.0);
                let p = seg.curve.eval(t);
                let d = seg.curve.deriv(t);
                area += 0.5 * w * 0.5 * (p.x * d.y - p.y * d.x);
            }
        }
        area
    }

    /// Exact enclosed area (mm²).
    pub fn area(&self) -> f64 {
        self.signed_area().abs()
    }

    /// Total boundary length (mm).
    pub fn perimeter(&self) -> f64 {
        self.boundary.iter().map(Segment::length).sum()
    }

    /// Axis-aligned bounding box of the exact curves: (min, max).
    pub fn bounding_box(&self) -> (Point, Point) {
        use unseam_geom::Shape;
        let mut rect: Option<unseam_geom::Rect> = None;
        for seg in &self.boundary {
            let r = match seg.curve {
                crate::Curve::Line(l) => l.bounding_box(),
                crate::Curve::Cubic(c) => unseam_geom::ParamCurveExtrema::bounding_box(&c),
            };
            rect = Some(rect.map_or(r, |a| a.union(r)));
        }
        let r = rect.unwrap_or_default();
        (Point::new(r.x0, r.y0), Point::new(r.x1, r.y1))
    }
}
