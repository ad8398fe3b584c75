//! Method `shape` (being built).
