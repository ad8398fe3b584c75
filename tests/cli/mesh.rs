//! Command-line tests: mesh.
