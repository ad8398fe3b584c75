//! Continuity of the print across one seam: C0 (position, mm) and C1 (Jacobian jump), modulo
//! the wallpaper group.
//!
//! Sampling: s = i/(n−1), i = 0..n (n ≥ 200), plus the s of every mesh boundary vertex lying on
//! either side of the seam (found by projecting the boundary vertices onto the exact curves, so
//! the mesher's own records are not trusted). At each s, side a's point is a(s) on the exact
//! curve and side b's is b(partner(s)); each is located on its piece's mesh boundary
//! ([`MeshBoundary::locate`]), giving pattern points uv_a, uv_b and the owning triangles.
//!
//! **C0**: with g the group element nearest to aligning them (`Group::nearest_element`),
//! c0 = |uv_a − g(uv_b)| × tile_mm, in mm of printed fabric.
//!
//! **C1** (derivation). Sewing maps a neighbourhood of the seam on a to one on b; to first
//! order it is the linear map M with M·t_a = σ·t_b and M·n_a = −n_b, where t is the unit tangent
//! in the direction of increasing s, n = t turned +90° is the inward normal (loops are CCW),
//! σ = −1 for an ordinary seam (a runs against b) and +1 for `same_direction`: moving along a
//! moves along b (backwards unless same_direction), and stepping inwards on a is stepping
//! outwards on b. Continuing b's print across the seam onto a's side therefore gives the pattern
//! map g∘uv_b∘M, whose Jacobian is G·J_b·M (G the linear part of g). Expressed in a's seam frame
//! F = [t_a n_a] (orthonormal), the two sides are
//!   A = J_a·F = [J_a t_a, J_a n_a],   B = G·J_b·M·F = [σ G J_b t_b, −G J_b n_b],
//! and c1 = ‖A − B‖_F / (½(‖A‖_F + ‖B‖_F)) — 0 for a print continuous to first order, 2 for
//! opposite directions. ‖A‖_F = ‖J_a‖_F because F is orthogonal; the ratio is scale-free.
//!
//! The best-aligning element is ambiguous when uv_a sits on a rotation centre or a mirror
//! (several elements give the same distance there, only one the right derivative). So the
//! candidates are g from the seam point itself and from two probe points extrapolated a small
//! step (1/20 tile) inside a along each side's affine map; among the candidates that align the
//! positions within 1% of a tile of the best, the one with the smallest c1 is used.
//!
//! **Fold**: C0 cannot see a print *reflected* at the seam (a mirror line of the group lying on
//! the seam gives c0 = 0 although the motif folds back). With the chosen element g, sewing
//! continues b's print onto a's side along B's normal column −G J_b n_b; the print folds when that
//! column lies on the other side of the seam tangent J_a t_a than a's own inward column J_a n_a,
//! i.e. when cross(J_a t_a, J_a n_a) and cross(J_a t_a, −G J_b n_b) have opposite signs — for
//! every candidate element that aligns the positions (one non-folding candidate clears it).

use crate::arclen::ArcCurve;
use crate::boundary::MeshBoundary;
use unseam_garment::{Garment, Seam};
use unseam_geom::Linear2;
use unseam_geom::Point;
use unseam_param::PieceParam;
use unseam_wallpaper::Group;

/// Minimum number of evenly spaced samples per seam.
pub const MIN_SEAM_SAMPLES: usize = 201;

/// A mesh boundary vertex within this distance (mm) of a seam's curve lies on the seam.
pub const ON_SEAM_MM: f64 = 1e-3;

/// One side of a seam: the piece's parameterization and its boundary.
#[derive(Debug, Clone, Copy)]
pub struct SeamSide<'a> {
    /// The piece's parameterization.
    pub param: &'a PieceParam,
    /// Its mesh boundary.
    pub boundary: &'a MeshBoundary,
}

/// The measurements at one normalised arclength s of side a.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeamSample {
    /// Normalised arclength on side a.
    pub s: f64,
    /// Position mismatch modulo the group, mm.
    pub c0_mm: f64,
    /// Relative Jacobian jump.
    pub c1: f64,
    /// Distance from the exact curve point to the mesh boundary, mm (the larger of both sides).
    pub fidelity_mm: f64,
    /// The print folds back across the seam here (see the module doc).
    pub folded: bool,
}

/// Linear part of an isometry.
fn linear(g: &unseam_wallpaper::Isometry) -> Linear2 {
    Linear2 { col_x: g.col_x(), col_y: g.col_y() }
}

fn frobenius(c0: unseam_geom::Vec2, c1: unseam_geom::Vec2) -> f64 {
    (c0.hypot2() + c1.hypot2()).sqrt()
}

/// The s values at which to measure a seam: the even samples plus the mesh vertices on it.
pub(crate) fn sample_params(
    seam: &Seam,
    ca: &ArcCurve,
    cb: &ArcCurve,
    a: SeamSide,
    b: SeamSide,
) -> Vec<f64> {
    let n = MIN_SEAM_SAMPLES;
    let mut s: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
    for (curve, side, is_b) in [(ca, a, false), (cb, b, true)] {
        let bbox = curve.bounding_box().inflate(ON_SEAM_MM, ON_SEAM_MM);
        for p in side.boundary.vertex_points() {
            if !bbox.contains(p) {
                continue;
            }
            let (sv, d) = curve.nearest_s(p);
            if d <= ON_SEAM_MM {
                // partner_param is an involution, so it also maps b's s back to a's.
                s.push(if is_b { seam.partner_param(sv) } else { sv });
            }
        }
    }
    s.sort_by(f64::total_cmp);
    s.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
    s
}

/// Measure one seam. `None` when a side's mesh has no boundary or a located triangle is
/// degenerate in mm (no Jacobian).
pub fn measure_seam(
    garment: &Garment,
    seam: &Seam,
    a: SeamSide,
    b: SeamSide,
    group: &Group,
    tile_mm: f64,
) -> Option<Vec<SeamSample>> {
    let ca = ArcCurve::new(garment.segment(seam.a).curve);
    let cb = ArcCurve::new(garment.segment(seam.b).curve);
    let sigma = if seam.same_direction { 1.0 } else { -1.0 };
    let probe_mm = tile_mm / 20.0;
    let mut out = Vec::new();
    for s in sample_params(seam, &ca, &cb, a, b) {
        let fa = ca.frame(s);
        let fb = cb.frame(seam.partner_param(s));
        let ha = a.boundary.locate(a.param, fa.point)?;
        let hb = b.boundary.locate(b.param, fb.point)?;
        let ja = a.param.jacobian(ha.triangle)?;
        let jb = b.param.jacobian(hb.triangle)?;
        let (g0, d0) = group.nearest_element(ha.uv, hb.uv);
        // A = J_a F; and the b-side directions that sewing matches to t_a and n_a.
        let (a_t, a_n) = (ja.apply(fa.tangent), ja.apply(fa.inward));
        let (b_t, b_n) = (jb.apply(fb.tangent * sigma), jb.apply(-fb.inward));
        let jump = |g: &unseam_wallpaper::Isometry| {
            let gl = linear(g);
            let (bt, bn) = (gl.apply(b_t), gl.apply(b_n));
            let scale = 0.5 * (frobenius(a_t, a_n) + frobenius(bt, bn));
            if scale > 0.0 { frobenius(a_t - bt, a_n - bn) / scale } else { 0.0 }
        };
        // A side whose map is degenerate here (a collapsed patch: its print is a smear with no
        // orientation) cannot show a fold.
        let flat = |t: unseam_geom::Vec2, n: unseam_geom::Vec2| {
            t.cross(n).abs() <= 1e-9 * t.hypot() * n.hypot()
        };
        let judged = !flat(a_t, a_n) && !flat(b_t, b_n);
        let folds = |g: &unseam_wallpaper::Isometry| {
            let bn = linear(g).apply(b_n);
            judged && a_t.cross(a_n) * a_t.cross(bn) < 0.0
        };
        let mut c1 = jump(&g0);
        // Folded only when every element that aligns the positions folds.
        let mut folded = folds(&g0);
        for (alpha, beta) in [(0.0, 1.0), (0.6, 0.8)] {
            // The same small step in a's seam frame, taken on each side's affine map.
            let pa: Point = ha.uv + (a_t * alpha + a_n * beta) * probe_mm;
            let pb: Point = hb.uv + (b_t * alpha + b_n * beta) * probe_mm;
            let (g, _) = group.nearest_element(pa, pb);
            if (ha.uv - g.apply(hb.uv)).hypot() <= d0 + 0.01 {
                c1 = c1.min(jump(&g));
                folded &= folds(&g);
            }
        }
        out.push(SeamSample {
            s,
            c0_mm: d0 * tile_mm,
            c1,
            fidelity_mm: ha.distance_mm.max(hb.distance_mm),
            folded,
        });
    }
    Some(out)
}
