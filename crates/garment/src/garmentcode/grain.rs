//! The grain of an imported GarmentCode piece, from its 3D placement (FORMAT.md §5).
//!
//! The print's "up" is the world vertical (+y; the body stands along y) projected into the
//! panel's plane, in piece coordinates — so the importer's x → −x mirroring of wrong-side panels
//! ([`Placement::mirrored`](crate::Placement)) is taken into account. On a limb held away from
//! the body (a sleeve on an arm held out; [`held_out_axis`]) the grain runs along the limb
//! instead, pointing towards the shoulder. Names are a hint: a piece named as a sleeve or arm
//! follows its lengthwise seams however little it is tilted (an arm hanging nearly straight),
//! and when those cannot be read (a sleeve of three or more panels) the principal axis of its
//! area nearest to the projected vertical. A panel lying flat (projected vertical shorter than
//! [`MIN_VERTICAL`](crate::limb::MIN_VERTICAL)) keeps +y, GarmentCode's drawing "up".
//!
//! Invariant: every grain is a finite unit vector that reads back bit-identically from the
//! native format (which normalises what it reads).

use crate::limb::{
    held_out_axis, limb_axis, principal_axis_nearest, seam_partners, vertical_in_piece,
};
use crate::{DEFAULT_GRAIN, Garment};
use unseam_geom::Vec2;

/// Set every piece's grain (module rule).
pub(crate) fn derive_grains(g: &mut Garment) {
    let partners = seam_partners(g);
    let grains: Vec<Vec2> = (0..g.pieces.len())
        .map(|i| {
            let p = &g.pieces[i];
            let Some(v) = vertical_in_piece(p) else { return DEFAULT_GRAIN };
            if let Some(axis) = held_out_axis(g, &partners, i) {
                return axis;
            }
            if named_limb(&p.name) {
                return limb_axis(g, &partners, i)
                    .map_or_else(|| principal_axis_nearest(p, v), |(axis, _)| axis);
            }
            v
        })
        .collect();
    for (p, grain) in g.pieces.iter_mut().zip(grains) {
        p.grain = stable_unit(grain);
    }
}

/// A name with the word `sleeve` or `arm` (any case): a hint that the piece is a limb.
fn named_limb(name: &str) -> bool {
    name.split(['_', '-'])
        .any(|w| w.eq_ignore_ascii_case("sleeve") || w.eq_ignore_ascii_case("arm"))
}

/// A unit vector that the native reader's normalisation (divide by `hypot`) leaves unchanged,
/// with components below 1e-12 (rounding noise of the Euler angles) set to zero.
fn stable_unit(v: Vec2) -> Vec2 {
    let clean = |c: f64| if c.abs() < 1e-12 { 0.0 } else { c };
    let mut u = Vec2::new(clean(v.x), clean(v.y));
    if !(u.x.is_finite() && u.y.is_finite()) || u.hypot() < 1e-9 {
        return DEFAULT_GRAIN;
    }
    for _ in 0..8 {
        let len = u.x.hypot(u.y);
        let next = Vec2::new(u.x / len, u.y / len);
        if next == u {
            break;
        }
        u = next;
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stable_units_survive_renormalisation() {
        for k in 0..1000 {
            let a = k as f64 * 0.0123;
            let u = stable_unit(Vec2::new(3.0 * a.cos(), 3.0 * a.sin()));
            let len = u.x.hypot(u.y);
            assert_eq!(Vec2::new(u.x / len, u.y / len), u, "angle {a}");
        }
        assert_eq!(stable_unit(Vec2::new(1e-17, 1.0)), DEFAULT_GRAIN);
    }
}
