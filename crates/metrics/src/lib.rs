//! independent quality metrics: seam continuity, distortion, flips, coverage.
//!
//! (Being built: see the module docs as they land.)
