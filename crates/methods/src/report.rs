//! What a method reports besides its parameterization: one serialisable enum with a variant per
//! method (`{"method": "shape", …}` in JSON), each holding that method's own statistics.

use crate::crossfield::CrossfieldReport;
use crate::field::FieldMethodReport;
use crate::shape::ShapeReport;
use crate::sixfold::SixfoldStats;

/// A method's own report.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "method", rename_all = "snake_case")]
pub enum MethodReport {
    /// Method `naive` has nothing to report: the print is cut from yardage.
    Naive,
    /// Method `sixfold`: mesh sizes, distortion before and after each stage, timings.
    Sixfold(SixfoldStats),
    /// Method `shape`: the integer stages, folds before and after untangling, timings.
    Shape(ShapeReport),
    /// Method `crossfield`: per-piece patches, seam alignment, line groups, timings.
    Crossfield(CrossfieldReport),
    /// Method `field`: the direction field (per-piece rotation, singularities), folds, timings.
    Field(FieldMethodReport),
}
