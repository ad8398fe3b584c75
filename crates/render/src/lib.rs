//! rasterizer, seam allowance, layout, PNG/PDF/SVG/OBJ/glTF writers.
//!
//! (Being built: see the module docs as they land.)
