//! The affine maps of the rasterizer: [`triangle_map`], pixel coordinates → pattern point of one
//! triangle, and [`RasterTriangle`], a triangle in pixel coordinates with its map.
//!
//! Within a triangle, barycentric interpolation of the corner pattern points is the affine map
//! u(p) = origin + p.x·dx + p.y·dy, held as an [`Affine`] (the one affine type, from
//! `unseam-geom`) and evaluated in that order by [`AffineColumns::apply_translation_first`]; both
//! the triangles ([`crate::prepared`]) and the seam allowance's edge extensions
//! ([`crate::allowance`]) are such maps.

use unseam_geom::Point;
use unseam_geom::{Affine, AffineColumns};

/// The pixel → pattern map interpolating pattern points `uv` at pixel corners `c` (columns: the
/// pattern step of one pixel to the right and one pixel down; translation: the pattern point of
/// pixel coordinate (0, 0)), or None when the triangle has no area in pixels.
pub fn triangle_map(c: [Point; 3], uv: [Point; 3]) -> Option<Affine> {
    // Solve L·(c1 − c0) = uv1 − uv0, L·(c2 − c0) = uv2 − uv0 for the 2×2 map L = U·M⁻¹,
    // M = [c1 − c0 | c2 − c0]; then origin = uv0 − L·c0.
    let (e1, e2) = (c[1] - c[0], c[2] - c[0]);
    let det = e1.x * e2.y - e2.x * e1.y;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let (f1, f2) = (uv[1] - uv[0], uv[2] - uv[0]);
    // M⁻¹ = [[e2.y, −e2.x], [−e1.y, e1.x]] / det; L's columns are L·(1,0) and L·(0,1).
    let dx = (f1 * e2.y - f2 * e1.y) / det;
    let dy = (f2 * e1.x - f1 * e2.x) / det;
    let origin = uv[0] - dx * c[0].x - dy * c[0].y;
    Some(Affine::from_columns(dx, dy, origin.to_vec2()))
}

/// One triangle in pixel coordinates, corners ordered so that (c1 − c0) × (c2 − c0) > 0.
#[derive(Debug, Clone, Copy)]
pub struct RasterTriangle {
    /// Corners, pixels.
    pub corners: [Point; 3],
    /// Pixel → pattern map ([`triangle_map`]; evaluated as
    /// [`AffineColumns::apply_translation_first`]).
    pub map: Affine,
}
