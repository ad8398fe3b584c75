//! Independent quality metrics of a parameterization: seam continuity modulo the wallpaper
//! group (C0 in mm, C1 as a relative Jacobian jump), per-triangle distortion (scale and
//! conformal ratio from the singular values of the Jacobian), flipped triangles, coverage and
//! boundary fidelity — and the report files (JSON, HTML, seam strips, heat maps).
//!
//! Everything is computed from the [`Garment`](unseam_garment::Garment), the
//! [`Parameterization`](unseam_param::Parameterization) and the
//! [`Group`](unseam_wallpaper::Group) alone: the mesh boundary is rediscovered from the
//! triangles, seam vertices by projection onto the exact curves. A method cannot grade itself.
//! `docs/parameterization.md` defines every number.

mod arclen;
mod boundary;
mod cuts;
mod distortion;
mod fidelity;
mod grid;
pub mod integrity;
mod locate;
mod metrics;
pub mod report;
mod seam;
mod stats;
mod text;

pub use arclen::{ArcCurve, Frame};
pub use boundary::{BoundaryHit, MeshBoundary};
pub use distortion::{TriangleDistortion, count_flips, triangle_distortion};
pub use fidelity::boundary_fidelity;
pub use locate::{Located, TriangleLocator};
pub use metrics::{
    FOLDED_SEAM_FRACTION, Metrics, MetricsError, OverallMetrics, PieceMetrics, SeamMetrics,
    evaluate, try_evaluate,
};
pub use report::{Report, RunInfo, report_files, report_json};
pub use seam::{MIN_SEAM_SAMPLES, ON_SEAM_MM, SeamSample, SeamSide, measure_seam};
pub use stats::Distribution;
pub use text::{metrics_summary, metrics_table};
