//! seam-matched boundary sampling, quality triangulation, Laplacian, solvers.
//!
//! (Being built: see the module docs as they land.)
