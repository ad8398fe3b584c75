//! Geometry shared by every stage of unseam: points, curves and affine maps (from `kurbo`, with
//! the column view of [`AffineColumns`]), exact orientation predicates (from `robust`), 2×2
//! linear maps and their singular values, polygons.
//!
//! Units are whatever the caller uses (millimetres for garments, lattice units for pattern space);
//! nothing here scales. Exact predicates are used for every combinatorial decision (orientation,
//! segment crossing); floating-point quantities (areas, singular values) say their tolerance.

mod affine;
mod linear;
mod polygon;
mod predicates;

pub use affine::AffineColumns;
pub use kurbo::{
    Affine, CubicBez, Line, ParamCurve, ParamCurveArclen, ParamCurveDeriv, ParamCurveExtrema,
    ParamCurveNearest, Point, Rect, Shape, Vec2,
};
pub use linear::{Linear2, SingularValues};
pub use polygon::{point_in_polygon, polygon_signed_area};
pub use predicates::{Orientation, orient2d, segments_cross};
