//! The one error of [`Method::run`](crate::Method::run): each method's own typed error, wrapped
//! without changing its message (every variant is transparent, so a caller that prints the
//! error or its source chain prints exactly what the method said).

use crate::crossfield::LayoutError;
use crate::naive::NaiveError;
use crate::shape::ShapeError;
use crate::sixfold::SixfoldError;

/// Why a method could not parameterize a garment.
#[derive(Debug, thiserror::Error)]
pub enum MethodError {
    /// Method `naive`.
    #[error(transparent)]
    Naive(#[from] NaiveError),
    /// Method `sixfold`.
    #[error(transparent)]
    Sixfold(#[from] SixfoldError),
    /// Method `shape`.
    #[error(transparent)]
    Shape(#[from] ShapeError),
    /// Method `crossfield`.
    #[error(transparent)]
    Crossfield(#[from] LayoutError),
}
