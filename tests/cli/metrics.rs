//! Command-line tests: metrics.
