//! Parameterization methods. Each method is one module that returns the common
//! [`Parameterization`](unseam_param::Parameterization):
//! - [`naive`]: pieces cut from ordinary printed yardage (the baseline; no continuity);
//! - [`sixfold`]: p6/p6m through a seam-matched triangulation (thesis ch. 4);
//! - [`shape`]: texture-space shape optimisation with seam transfer functions (thesis ch. 5).

pub mod crossfield;
pub mod naive;
pub mod shape;
pub mod sixfold;
