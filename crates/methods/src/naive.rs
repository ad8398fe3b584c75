//! The naive baseline (being built).
