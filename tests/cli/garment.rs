//! Command-line tests: garment.
