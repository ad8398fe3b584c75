//! The affine maps of the rasterizer: [`UvMap`], pixel coordinates → pattern point, and
//! [`RasterTriangle`], a triangle in pixel coordinates with its map.
//!
//! Within a triangle, barycentric interpolation of the corner pattern points is the affine map
//! u(p) = origin + p.x·dx + p.y·dy; both the triangles ([`crate::prepared`]) and the seam
//! allowance's edge extensions ([`crate::allowance`]) are such maps.

use kurbo::{Point, Vec2};

/// Affine map from pixel coordinates to pattern space: u(p) = origin + p.x·dx + p.y·dy.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UvMap {
    /// Pattern point of pixel coordinate (0, 0).
    pub origin: Point,
    /// Pattern step of one pixel to the right.
    pub dx: Vec2,
    /// Pattern step of one pixel down.
    pub dy: Vec2,
}

impl UvMap {
    /// Pattern point at pixel coordinate `p`.
    #[inline]
    pub fn at(&self, p: Point) -> Point {
        self.origin + self.dx * p.x + self.dy * p.y
    }

    /// The map (1 − t)·self + t·other (maps form a vector space; used to blend two extensions).
    pub fn lerp(&self, other: &UvMap, t: f64) -> UvMap {
        UvMap {
            origin: self.origin.lerp(other.origin, t),
            dx: self.dx.lerp(other.dx, t),
            dy: self.dy.lerp(other.dy, t),
        }
    }

    /// The map interpolating pattern points `uv` at pixel corners `c`, or None when the triangle
    /// has no area in pixels.
    pub fn from_triangle(c: [Point; 3], uv: [Point; 3]) -> Option<UvMap> {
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
        Some(UvMap { origin, dx, dy })
    }
}

/// One triangle in pixel coordinates, corners ordered so that (c1 − c0) × (c2 − c0) > 0.
#[derive(Debug, Clone, Copy)]
pub struct RasterTriangle {
    /// Corners, pixels.
    pub corners: [Point; 3],
    /// Pixel → pattern map.
    pub map: UvMap,
}
