//! The body proxy the garment settles on: a standing figure made of tapered capsules and a floor.
//!
//! A tapered capsule (a round cone) is the convex hull of a sphere of radius ra around a and one of
//! radius rb around b; its distance and outward normal are exact ([`Capsule::contact`]) — the
//! normal of a tapered side leans along the axis, which is what holds a waistband up on the
//! hips. A vertex closer than [`SKIN_MM`] to the surface is moved along the outward normal onto
//! the surface grown by that thickness, and its tangential motion
//! over the substep is cut by Coulomb friction (Macklin et al. 2014, "Unified particle physics",
//! §6.1: static below μs·depth, otherwise reduced by μk·depth).
//!
//! The figure ([`Body::standard`]) is fixed, not fitted to the garment: a body about 1.7 m tall
//! standing at the origin with its feet on y = 0, facing +z, its left side at +x, arms 45° down,
//! legs slightly apart — the frame and pose of GarmentCode's placements (the tshirt's sleeves sit
//! at 45.5°, its neck point at y 1414, the waistbands at 1048–1095 mm, 843 mm long). The torso is
//! two columns of tapered capsules side by side (x = ±d), so it is wider than deep; its levels
//! (y, d, r) in mm, girth 2πr + 4d: hip bottom (860, 60, 118: 981), hips (960, 65, 125: 1045),
//! waist (1070, 45, 105: 840, the waistbands' length, so they sit there and the hips hold them),
//! chest (1230, 55, 112: 924), top (1300, 50, 90). Then a shoulder capsule across y 1320
//! (x ±120, r 50; its top stays below the tshirt's shoulder seam), the neck (r 52, y 1380–1560),
//! a head sphere (y 1640, r 95); upper arms from (±165, 1320), 290 mm at 45° (r 48 → 40),
//! forearms 260 mm (r 38 → 30); thighs from (±95, 880) to (±120, 480) (r 75 → 50), shins to
//! (±145, 90) (r 46 → 34). [`Body::standard_for`] leaves the arms out for a garment that starts
//! below the chest. Positions are in metres like the solver.

use crate::vec3::{add, dot, norm, scale, sub};

/// Thickness kept between cloth and skin (and floor), mm.
pub const SKIN_MM: f64 = 4.0;
/// Static friction coefficient of cloth on the body.
pub const FRICTION_STATIC: f64 = 0.6;
/// Kinetic friction coefficient of cloth on the body.
pub const FRICTION_KINETIC: f64 = 0.4;

/// A garment whose pieces all start below this height (m) is draped without the arms.
pub const ARMS_FROM_M: f64 = 1.15;

/// One tapered capsule, metres.
#[derive(Debug, Clone, PartialEq)]
pub struct Capsule {
    /// Body part (e.g. `torso_l`, `upper_arm_r`).
    pub name: String,
    /// Axis start.
    pub a: [f64; 3],
    /// Axis end.
    pub b: [f64; 3],
    /// Radius at `a`.
    pub ra: f64,
    /// Radius at `b`.
    pub rb: f64,
}

/// The contact of a point with a capsule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Signed distance from the surface (negative inside), metres.
    pub distance: f64,
    /// Outward unit normal of the surface at the closest point.
    pub normal: [f64; 3],
}

impl Capsule {
    fn new(name: &str, a_mm: [f64; 3], b_mm: [f64; 3], ra_mm: f64, rb_mm: f64) -> Capsule {
        Capsule {
            name: name.to_string(),
            a: scale(a_mm, 1e-3),
            b: scale(b_mm, 1e-3),
            ra: ra_mm * 1e-3,
            rb: rb_mm * 1e-3,
        }
    }

    /// Where `p` is relative to the surface; `None` exactly on the axis (no normal).
    ///
    /// Exact for the round cone: in the half-plane (s along the axis from a, q from the axis)
    /// the side is the line tangent to both end circles, with outward normal (sin β, cos β),
    /// sin β = (ra − rb)/|b − a|; a point whose foot on that line lies before a's tangent point
    /// is nearest to sphere a, after b's to sphere b, otherwise to the side.
    pub fn contact(&self, p: [f64; 3]) -> Option<Contact> {
        let ab = sub(self.b, self.a);
        let len = norm(ab);
        let ap = sub(p, self.a);
        let sphere = |centre: [f64; 3], r: f64| {
            let d = sub(p, centre);
            let dn = norm(d);
            (dn > 0.0).then(|| Contact { distance: dn - r, normal: scale(d, 1.0 / dn) })
        };
        if len <= (self.ra - self.rb).abs() {
            // One end sphere holds the other (or a plain sphere).
            return if self.ra >= self.rb {
                sphere(self.a, self.ra)
            } else {
                sphere(self.b, self.rb)
            };
        }
        let e = scale(ab, 1.0 / len);
        let s = dot(ap, e);
        let radial = sub(ap, scale(e, s));
        let q = norm(radial);
        let sin_b = (self.ra - self.rb) / len;
        let cos_b = (1.0 - sin_b * sin_b).sqrt();
        // Foot on the side line, measured from a's tangent point along (cos β, −sin β).
        let u = (s - self.ra * sin_b) * cos_b - (q - self.ra * cos_b) * sin_b;
        if u <= 0.0 {
            return sphere(self.a, self.ra);
        }
        if u >= len * cos_b {
            return sphere(self.b, self.rb);
        }
        if q <= 0.0 {
            return None;
        }
        let r_hat = scale(radial, 1.0 / q);
        Some(Contact {
            distance: s * sin_b + q * cos_b - self.ra,
            normal: add(scale(e, sin_b), scale(r_hat, cos_b)),
        })
    }

    /// Axis-aligned bounding box grown by `margin`: (min, max).
    pub fn bounds(&self, margin: f64) -> ([f64; 3], [f64; 3]) {
        let r = self.ra.max(self.rb) + margin;
        let mut lo = [0.0; 3];
        let mut hi = [0.0; 3];
        for c in 0..3 {
            lo[c] = self.a[c].min(self.b[c]) - r;
            hi[c] = self.a[c].max(self.b[c]) + r;
        }
        (lo, hi)
    }
}

/// The body proxy: capsules and the floor y = `floor_y`.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// The capsules.
    pub capsules: Vec<Capsule>,
    /// Height of the floor, metres.
    pub floor_y: f64,
}

impl Body {
    /// The standard figure (see the module documentation).
    pub fn standard() -> Body {
        let mut capsules = Vec::new();
        // Torso levels: (y, half-separation d, radius r), mm.
        let levels = [
            (860.0, 60.0, 118.0),
            (960.0, 65.0, 125.0),
            (1070.0, 45.0, 105.0),
            (1230.0, 55.0, 112.0),
            (1300.0, 50.0, 90.0),
        ];
        for (side, s) in [("l", 1.0), ("r", -1.0)] {
            for (k, w) in levels.windows(2).enumerate() {
                let (y0, d0, r0) = w[0];
                let (y1, d1, r1) = w[1];
                capsules.push(Capsule::new(
                    &format!("torso{k}_{side}"),
                    [s * d0, y0, 0.0],
                    [s * d1, y1, 0.0],
                    r0,
                    r1,
                ));
            }
        }
        capsules.push(Capsule::new(
            "shoulders",
            [-120.0, 1320.0, 0.0],
            [120.0, 1320.0, 0.0],
            50.0,
            50.0,
        ));
        capsules.push(Capsule::new("neck", [0.0, 1380.0, -10.0], [0.0, 1560.0, -10.0], 52.0, 52.0));
        capsules.push(Capsule::new("head", [0.0, 1640.0, 0.0], [0.0, 1640.0, 0.0], 95.0, 95.0));
        let down = std::f64::consts::FRAC_1_SQRT_2;
        for (side, s) in [("l", 1.0), ("r", -1.0)] {
            let shoulder = [s * 165.0, 1320.0, 0.0];
            let elbow = add(shoulder, [s * 290.0 * down, -290.0 * down, 0.0]);
            let wrist = add(elbow, [s * 260.0 * down, -260.0 * down, 0.0]);
            capsules.push(Capsule::new(&format!("upper_arm_{side}"), shoulder, elbow, 48.0, 40.0));
            capsules.push(Capsule::new(&format!("forearm_{side}"), elbow, wrist, 38.0, 30.0));
            let hip = [s * 95.0, 880.0, 0.0];
            let knee = [s * 120.0, 480.0, 0.0];
            let ankle = [s * 145.0, 90.0, 0.0];
            capsules.push(Capsule::new(&format!("thigh_{side}"), hip, knee, 75.0, 50.0));
            capsules.push(Capsule::new(&format!("shin_{side}"), knee, ankle, 46.0, 34.0));
        }
        Body { capsules, floor_y: 0.0 }
    }

    /// The standard figure for a garment whose pieces start no higher than `garment_top_m`: for
    /// a garment below the chest (top under [`ARMS_FROM_M`] — trousers, skirts) the arms are
    /// left out, since they hang at 45° through the hips' sides where such a garment's pieces are
    /// drawn in and sewn.
    pub fn standard_for(garment_top_m: f64) -> Body {
        let mut body = Body::standard();
        if garment_top_m < ARMS_FROM_M {
            body.capsules.retain(|c| !c.name.contains("arm"));
        }
        body
    }

    /// Move `p` out of every capsule and above the floor (surfaces grown by `skin`), with friction
    /// against the motion from `prev`. Capsules are visited in their fixed order.
    pub fn push_out(
        &self,
        p: [f64; 3],
        prev: [f64; 3],
        skin: f64,
        bounds: &[([f64; 3], [f64; 3])],
    ) -> [f64; 3] {
        let mut p = p;
        for (cap, (lo, hi)) in self.capsules.iter().zip(bounds) {
            if (0..3).any(|c| p[c] < lo[c] || p[c] > hi[c]) {
                continue;
            }
            let Some(k) = cap.contact(p) else { continue };
            let depth = skin - k.distance;
            if depth <= 0.0 {
                continue;
            }
            p = add(p, scale(k.normal, depth));
            p = friction(p, prev, k.normal, depth);
        }
        let floor = self.floor_y + skin;
        if p[1] < floor {
            let depth = floor - p[1];
            p[1] = floor;
            p = friction(p, prev, [0.0, 1.0, 0.0], depth);
        }
        p
    }

    /// Bounding boxes of the capsules grown by `margin`, for [`Body::push_out`].
    pub fn bounds(&self, margin: f64) -> Vec<([f64; 3], [f64; 3])> {
        self.capsules.iter().map(|c| c.bounds(margin)).collect()
    }
}

/// Coulomb friction on the tangential part of the motion prev → p after a contact of `depth`.
fn friction(p: [f64; 3], prev: [f64; 3], normal: [f64; 3], depth: f64) -> [f64; 3] {
    let motion = sub(p, prev);
    let tangential = sub(motion, scale(normal, dot(motion, normal)));
    let t = norm(tangential);
    if t <= 0.0 {
        return p;
    }
    if t < FRICTION_STATIC * depth {
        sub(p, tangential)
    } else {
        let k = (FRICTION_KINETIC * depth / t).min(1.0);
        sub(p, scale(tangential, k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_inside_are_pushed_onto_the_skin() {
        let body = Body::standard();
        let bounds = body.bounds(0.01);
        let skin = SKIN_MM * 1e-3;
        // Inside the chest, at the front.
        let p = [0.0, 1.25, 0.05];
        let q = body.push_out(p, p, skin, &bounds);
        for c in &body.capsules {
            if let Some(k) = c.contact(q) {
                assert!(k.distance > skin - 1e-9, "{} still penetrated by {}", c.name, k.distance);
            }
        }
        assert!(q[2] > 0.05 && q[0].abs() < 0.05, "pushed out through the front: {q:?}");
    }

    #[test]
    fn waist_is_narrower_than_hips_and_chest() {
        let body = Body::standard();
        let half_width = |y: f64| {
            // Scan along +x at height y for the outermost surface.
            let bounds = body.bounds(0.0);
            let mut x = 0.4;
            while x > 0.0 {
                let p = [x, y, 0.0];
                let inside = body.capsules.iter().zip(&bounds).any(|(c, _)| {
                    c.contact(p).is_some_and(|k| k.distance < 0.0) && !c.name.contains("arm")
                });
                if inside {
                    return x;
                }
                x -= 0.001;
            }
            0.0
        };
        let (hip, waist, chest) = (half_width(0.96), half_width(1.07), half_width(1.23));
        assert!(waist + 0.005 < hip && waist + 0.005 < chest, "{hip} {waist} {chest}");
    }
}
