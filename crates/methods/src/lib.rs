//! parameterization methods: naive, sixfold, shape, crossfield.
//!
//! (Being built: see the module docs as they land.)
