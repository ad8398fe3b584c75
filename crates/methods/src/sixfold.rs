//! Method `sixfold` (being built).
