//! GarmentCode circle-arc edges and their cubic Bézier approximation.
//!
//! An arc edge is SVG's `A r r 0 large_arc sweep E` with sweep = `right` in the panel's y-up
//! frame (FORMAT.md §3, checked there against pygarment to 1.6e-14 cm):
//! c = |E − S|, h = √(r² − c²/4), n_L the left unit normal of S→E,
//! centre = (S + E)/2 + s·h·n_L with s = +1 if right ≠ large_arc else −1,
//! θ = 2·asin(c / 2r) (2π − θ for a large arc), signed sweep +θ if right else −θ.
//!
//! A piece of angle φ becomes the cubic with control arms k·r, k = 4/3·tan(φ/4) (the standard
//! choice that puts the cubic's midpoint on the circle; its radial error is one-signed and of
//! order r·φ⁶). An arc is cut into the fewest equal-angle pieces whose measured radial error is
//! within [`ARC_TOLERANCE_MM`]; equal angles mean equal arclength, so the cut points are at equal
//! normalised arclength of both the arc and its approximation.

use unseam_geom::{CubicBez, ParamCurve, Point, Vec2};

/// Largest distance (mm) between an arc and its cubic approximation.
pub const ARC_TOLERANCE_MM: f64 = 0.01;

/// Radial error is measured at this many parameter steps per cubic piece; the count is chosen
/// against 0.9 × the tolerance so the error between samples stays within it.
const ERROR_SAMPLES: usize = 128;

/// A circular arc in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircleArc {
    /// Start point (exact, the edge's start vertex).
    pub start: Point,
    /// End point (exact, the edge's end vertex).
    pub end: Point,
    /// Centre.
    pub center: Point,
    /// Radius.
    pub radius: f64,
    /// Angle of the start point about the centre (radians).
    pub start_angle: f64,
    /// Signed sweep (radians, counter-clockwise positive).
    pub sweep: f64,
}

impl CircleArc {
    /// The arc from `start` to `end` with GarmentCode's `[radius, large_arc, right]`; `None` when
    /// the chord is zero or longer than the diameter (beyond rounding).
    pub fn from_garmentcode(
        start: Point,
        end: Point,
        radius: f64,
        large: bool,
        right: bool,
    ) -> Option<Self> {
        let d = end - start;
        let c = d.hypot();
        if !(c > 0.0 && radius.is_finite() && radius > 0.0) || c > 2.0 * radius * (1.0 + 1e-9) {
            return None;
        }
        let half = (0.5 * c / radius).min(1.0);
        let h = (radius * radius - 0.25 * c * c).max(0.0).sqrt();
        let n_left = Vec2::new(-d.y, d.x) / c;
        let s = if right != large { 1.0 } else { -1.0 };
        let center = start.midpoint(end) + n_left * (s * h);
        let mut theta = 2.0 * half.asin();
        if large {
            theta = 2.0 * std::f64::consts::PI - theta;
        }
        let sweep = if right { theta } else { -theta };
        let sv = start - center;
        Some(CircleArc { start, end, center, radius, start_angle: sv.y.atan2(sv.x), sweep })
    }

    /// Arc length (exact).
    pub fn length(&self) -> f64 {
        self.radius * self.sweep.abs()
    }

    fn point_at_angle(&self, a: f64) -> Point {
        self.center + Vec2::new(a.cos(), a.sin()) * self.radius
    }

    /// The arc as `n` cubics of equal angle; the first starts exactly at `start`, the last ends
    /// exactly at `end`, each starts exactly where the previous ends.
    pub fn cubics(&self, n: usize) -> Vec<CubicBez> {
        let n = n.max(1);
        let phi = self.sweep / n as f64;
        let k = 4.0 / 3.0 * (phi / 4.0).tan() * self.radius;
        let mut out = Vec::with_capacity(n);
        let mut p0 = self.start;
        for i in 0..n {
            let a0 = self.start_angle + phi * i as f64;
            let a1 = a0 + phi;
            let p3 = if i + 1 == n { self.end } else { self.point_at_angle(a1) };
            let t0 = Vec2::new(-a0.sin(), a0.cos());
            let t1 = Vec2::new(-a1.sin(), a1.cos());
            out.push(CubicBez::new(p0, p0 + t0 * k, p3 - t1 * k, p3));
            p0 = p3;
        }
        out
    }

    /// Largest |distance to the centre − radius| of the cubic over `samples` parameter steps.
    pub fn radial_error(&self, cubic: &CubicBez, samples: usize) -> f64 {
        (0..=samples)
            .map(|i| {
                let p = cubic.eval(i as f64 / samples as f64);
                ((p - self.center).hypot() - self.radius).abs()
            })
            .fold(0.0, f64::max)
    }

    /// The fewest equal-angle pieces whose cubics stay within `tolerance` (mm) of the circle.
    pub fn pieces_for_tolerance(&self, tolerance: f64) -> usize {
        (1..=64)
            .find(|&n| {
                self.cubics(n)
                    .iter()
                    .all(|c| self.radial_error(c, ERROR_SAMPLES) <= 0.9 * tolerance)
            })
            .unwrap_or(64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FORMAT.md §8: circle_skirt skirt_front edge 3 (cm).
    #[test]
    fn worked_example_from_the_format_notes() {
        let arc = CircleArc::from_garmentcode(
            Point::new(32.534, 0.0),
            Point::new(-0.534, 0.0),
            17.896_188_186_297_707,
            false,
            false,
        );
        let Some(arc) = arc else { panic!("arc not built") };
        assert!((arc.center - Point::new(16.0, 6.849)).hypot() < 2e-3, "{:?}", arc.center);
        assert!((arc.sweep.to_degrees() + 135.0).abs() < 0.01);
        assert!((arc.length() - 42.1669).abs() < 1e-3);
        let two = arc.cubics(2);
        assert!((two[0].p3 - Point::new(16.0, -11.048)).hypot() < 2e-3);
        assert!((two[0].p1 - Point::new(29.764, -6.687)).hypot() < 2e-3);
        assert_eq!(two[1].p3, Point::new(-0.534, 0.0));
    }

    #[test]
    fn approximation_meets_the_tolerance_densely() {
        // A 75 cm radius, 135° arc in mm, like the circle skirt's hem.
        let r = 754.954;
        let arc = CircleArc::from_garmentcode(
            Point::new(857.49, -220.42),
            Point::new(-537.49, -220.42),
            r,
            false,
            true,
        );
        let Some(arc) = arc else { panic!("arc not built") };
        let n = arc.pieces_for_tolerance(ARC_TOLERANCE_MM);
        assert!(n > 1);
        for c in arc.cubics(n) {
            assert!(arc.radial_error(&c, 20_000) <= ARC_TOLERANCE_MM);
        }
        // One piece fewer would not do.
        let worst = arc.cubics(n - 1).iter().map(|c| arc.radial_error(c, 2000)).fold(0.0, f64::max);
        assert!(worst > 0.9 * ARC_TOLERANCE_MM);
    }
}
