//! The cloth solver: extended position-based dynamics (XPBD, Macklin, Müller & Chentanez 2016,
//! "XPBD: position-based simulation of compliant constrained dynamics"), in the small-steps form
//! (Macklin et al. 2019, "Small steps in physics simulation": many substeps, one constraint
//! iteration each, the Lagrange multipliers reset every substep).
//!
//! Per substep of length h: v += s(t)·g·h, v *= 1 − k(t)·h (damping), x⁻ = x, x += v·h; then
//! one Gauss–Seidel pass over the stretch and bending constraints in a fixed order; then
//! collisions with the body proxy ([`crate::body`]); then [`SEAM_PASSES`] passes over the seam
//! constraints (last, so that a seam pressed against the body stays closed: a sewn pair moves
//! together, and the skin offset [`crate::body::SKIN_MM`] absorbs what the seams move back
//! towards the body); then v = (x − x⁻)/h. Every constraint is a distance constraint
//! C = |xᵢ − xⱼ| − L with the XPBD update Δλ = −C / (wᵢ + wⱼ + α/h²) (λ reset per substep),
//! Δxᵢ = +wᵢ·Δλ·n, Δxⱼ = −wⱼ·Δλ·n, n = (xᵢ − xⱼ)/|xᵢ − xⱼ|:
//!
//! * **stretch**: one per mesh edge, L = the flat rest length, compliance
//!   [`SolverOptions::stretch_compliance`] when longer than L and the softer
//!   [`SolverOptions::compression_compliance`] when shorter (cloth buckles rather than resists
//!   compression; a seam can ease a longer side into a shorter one);
//! * **bending**: one per interior edge between the two opposite vertices of its triangles (the
//!   cross-edge distance), L = their flat rest distance, a soft compliance
//!   [`SolverOptions::bend_compliance`]: it keeps the cloth from crumpling without making it stiff;
//! * **seams**: one per seam vertex pair, a zero-length constraint ramped in: while sewing
//!   (t < T_sew) it is the one-sided C = |xᵢ − xⱼ| − L₀·(1 − t/T_sew) (only pulls), L₀ the start
//!   gap, so the pieces are drawn together over T_sew instead of snapping; afterwards L = 0.
//!   Seams come last in each substep, so they hold best.
//!
//! Gravity s(t) is off while sewing (the pieces would fall before they are joined) and ramps
//! linearly to full over [`SolverOptions::gravity_ramp_seconds`]; damping is strong while sewing.
//! Masses are lumped: each vertex gets a third of the rest area of its triangles times the
//! fabric's areal density.
//!
//! Deterministic: one thread, constraints in a fixed order (sorted edges, seams in pair order),
//! f64 throughout; the same garment and options give bit-identical positions.

use crate::body::{Body, SKIN_MM};
use crate::error::DrapeError;
use crate::sewn::SewnGarment;
use crate::vec3::{add, dot, norm, scale, sub};

/// Gauss–Seidel passes over the seam constraints per substep (they are few and cheap; several
/// passes close seams that meet at a corner, where one pass leaves a residual).
pub const SEAM_PASSES: usize = 8;

/// Solver settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Frame length, s (progress is reported per frame).
    pub frame_seconds: f64,
    /// Substeps per frame.
    pub substeps: u32,
    /// Sewing time T_sew, s: the seams close linearly over it.
    pub sew_seconds: f64,
    /// Settling time after sewing, s (gravity ramps in at its start).
    pub settle_seconds: f64,
    /// Time for gravity to go from 0 to full after sewing, s.
    pub gravity_ramp_seconds: f64,
    /// Areal density of the fabric, kg/m² (a cotton jersey ≈ 0.15).
    pub density_kg_m2: f64,
    /// Stretch compliance α of an edge longer than at rest, m/N (0 = inextensible up to
    /// convergence).
    pub stretch_compliance: f64,
    /// Compliance α of an edge shorter than at rest, m/N: cloth gives way to compression (it
    /// buckles), which lets a seam ease a longer side into a shorter one.
    pub compression_compliance: f64,
    /// Bending (cross-edge) compliance α, m/N.
    pub bend_compliance: f64,
    /// Velocity damping while settling, 1/s.
    pub damping: f64,
    /// Velocity damping while sewing, 1/s.
    pub sew_damping: f64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            frame_seconds: 1.0 / 60.0,
            substeps: 20,
            sew_seconds: 2.0,
            settle_seconds: 2.0,
            gravity_ramp_seconds: 0.5,
            density_kg_m2: 0.15,
            stretch_compliance: 0.0,
            compression_compliance: 0.02,
            bend_compliance: 0.1,
            damping: 1.0,
            sew_damping: 8.0,
        }
    }
}

impl SolverOptions {
    /// Frames the whole simulation takes.
    pub fn frames(&self) -> u64 {
        ((self.sew_seconds + self.settle_seconds) / self.frame_seconds).ceil().max(1.0) as u64
    }

    /// Check that every number can be used.
    pub fn validate(&self) -> Result<(), DrapeError> {
        let positive = [
            ("frame length", self.frame_seconds),
            ("sewing time", self.sew_seconds),
            ("density", self.density_kg_m2),
        ];
        for (what, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(DrapeError::Options(format!("{what} must be positive, got {v}")));
            }
        }
        let non_negative = [
            ("settling time", self.settle_seconds),
            ("gravity ramp", self.gravity_ramp_seconds),
            ("stretch compliance", self.stretch_compliance),
            ("compression compliance", self.compression_compliance),
            ("bending compliance", self.bend_compliance),
            ("damping", self.damping),
            ("sewing damping", self.sew_damping),
        ];
        for (what, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(DrapeError::Options(format!("{what} must be ≥ 0, got {v}")));
            }
        }
        if self.substeps == 0 || self.substeps > 1000 {
            return Err(DrapeError::Options(format!(
                "substeps must be 1–1000, got {}",
                self.substeps
            )));
        }
        if self.frames() > 100_000 {
            return Err(DrapeError::Options("the simulation is over 100 000 frames".into()));
        }
        Ok(())
    }
}

/// What the simulation did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveStats {
    /// Frames simulated.
    pub frames: u64,
    /// Substeps (= constraint iterations) in all.
    pub substeps: u64,
    /// Simulated time, s: frames × frame length (computed, not summed, so 240 frames of 1/60 s
    /// are 4 s, not 4.0000000000002).
    pub simulated_seconds: f64,
    /// Stretch constraints.
    pub stretch_constraints: usize,
    /// Bending constraints.
    pub bend_constraints: usize,
    /// Seam constraints.
    pub seam_constraints: usize,
}

/// One distance constraint between two particles.
#[derive(Debug, Clone, Copy)]
struct Link {
    i: u32,
    j: u32,
    rest: f64,
}

/// Stretch links (one per mesh edge) and bending links (one per interior edge) of a piece,
/// particle indices offset by `base`, in sorted edge order.
fn piece_links(rest: &[[f64; 2]], triangles: &[[u32; 3]], base: u32) -> (Vec<Link>, Vec<Link>) {
    // (edge lo, edge hi, opposite vertex), sorted: the two triangles of an edge become adjacent.
    let mut half: Vec<(u32, u32, u32)> = Vec::with_capacity(triangles.len() * 3);
    for t in triangles {
        for k in 0..3 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            half.push((a.min(b), a.max(b), c));
        }
    }
    half.sort_unstable();
    let dist = |a: u32, b: u32| {
        let (p, q) = (rest[a as usize], rest[b as usize]);
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt() * 1e-3
    };
    let mut stretch = Vec::new();
    let mut bend = Vec::new();
    let mut k = 0;
    while k < half.len() {
        let (a, b, c) = half[k];
        stretch.push(Link { i: a + base, j: b + base, rest: dist(a, b) });
        let mut m = k + 1;
        while m < half.len() && half[m].0 == a && half[m].1 == b {
            m += 1;
        }
        if m - k == 2 {
            let d = half[k + 1].2;
            if c != d {
                bend.push(Link { i: c + base, j: d + base, rest: dist(c, d) });
            }
        }
        k = m;
    }
    (stretch, bend)
}

/// Simulate: sew `g`'s pieces together and let them settle on `body`, updating every piece's
/// `position`. `progress(frame, frames)` is called after every frame.
pub fn simulate(
    g: &mut SewnGarment,
    body: &Body,
    opts: &SolverOptions,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<SolveStats, DrapeError> {
    opts.validate()?;
    let mut base = Vec::with_capacity(g.pieces.len());
    let mut n = 0u32;
    for p in &g.pieces {
        base.push(n);
        n += p.position.len() as u32;
    }
    let mut x: Vec<[f64; 3]> = g.pieces.iter().flat_map(|p| p.position.iter().copied()).collect();
    let mut mass = vec![0.0; x.len()];
    let mut stretch = Vec::new();
    let mut bend = Vec::new();
    for (p, &b) in g.pieces.iter().zip(&base) {
        for t in &p.triangles {
            let [a, bb, c] = t.map(|i| p.rest[i as usize]);
            let area = 0.5
                * ((bb[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (bb[1] - a[1])).abs()
                * 1e-6;
            for &i in t {
                mass[(b + i) as usize] += opts.density_kg_m2 * area / 3.0;
            }
        }
        let (s, be) = piece_links(&p.rest, &p.triangles, b);
        stretch.extend(s);
        bend.extend(be);
    }
    let w: Vec<f64> = mass.iter().map(|&m| if m > 0.0 { 1.0 / m } else { 0.0 }).collect();
    let seams: Vec<Link> = g
        .seams
        .iter()
        .map(|s| {
            let i = base[s.a.0 as usize] + s.a.1;
            let j = base[s.b.0 as usize] + s.b.1;
            Link { i, j, rest: norm(sub(x[i as usize], x[j as usize])) }
        })
        .collect();

    let frames = opts.frames();
    let h = opts.frame_seconds / opts.substeps as f64;
    let alpha_stretch = opts.stretch_compliance / (h * h);
    let alpha_compress = opts.compression_compliance / (h * h);
    let alpha_bend = opts.bend_compliance / (h * h);
    let skin = SKIN_MM * 1e-3;
    let bounds = body.bounds(skin);
    let mut v = vec![[0.0; 3]; x.len()];
    let mut prev = x.clone();
    for frame in 0..frames {
        for sub_k in 0..opts.substeps {
            // The time at the substep's start: step count × h, not a running sum (which drifts).
            let t = (frame * opts.substeps as u64 + sub_k as u64) as f64 * h;
            let sewing = t < opts.sew_seconds;
            let gravity = if sewing {
                0.0
            } else if opts.gravity_ramp_seconds > 0.0 {
                ((t - opts.sew_seconds) / opts.gravity_ramp_seconds).min(1.0)
            } else {
                1.0
            };
            let damping = if sewing { opts.sew_damping } else { opts.damping };
            let keep = (1.0 - damping * h).max(0.0);
            for i in 0..x.len() {
                if w[i] == 0.0 {
                    continue;
                }
                v[i][1] -= 9.81 * gravity * h;
                v[i] = scale(v[i], keep);
                prev[i] = x[i];
                x[i] = add(x[i], scale(v[i], h));
            }
            for l in &stretch {
                solve_link(&mut x, &w, l, l.rest, alpha_stretch, alpha_compress);
            }
            for l in &bend {
                solve_link(&mut x, &w, l, l.rest, alpha_bend, alpha_bend);
            }
            for i in 0..x.len() {
                x[i] = body.push_out(x[i], prev[i], skin, &bounds);
            }
            let closing = if sewing { (1.0 - t / opts.sew_seconds).max(0.0) } else { 0.0 };
            // While sewing a seam only pulls (no resistance below the shrinking rest length).
            let push = if sewing { f64::INFINITY } else { 0.0 };
            for _ in 0..SEAM_PASSES {
                for l in &seams {
                    solve_link(&mut x, &w, l, l.rest * closing, 0.0, push);
                }
            }
            for i in 0..x.len() {
                v[i] = scale(sub(x[i], prev[i]), 1.0 / h);
            }
        }
        progress(frame + 1, frames);
    }
    for (p, &b) in g.pieces.iter_mut().zip(&base) {
        let k = p.position.len();
        p.position.copy_from_slice(&x[b as usize..b as usize + k]);
        if p.position.iter().any(|q| q.iter().any(|c| !c.is_finite())) {
            return Err(DrapeError::Diverged { piece: p.name.clone() });
        }
    }
    Ok(SolveStats {
        frames,
        substeps: frames * opts.substeps as u64,
        simulated_seconds: frames as f64 * opts.frame_seconds,
        stretch_constraints: stretch.len(),
        bend_constraints: bend.len(),
        seam_constraints: seams.len(),
    })
}

/// One XPBD distance-constraint projection (λ reset per substep, one iteration), with
/// compliance `alpha_long` (already divided by h²) when longer than `rest` and `alpha_short`
/// when shorter (infinite: not corrected).
#[inline]
fn solve_link(
    x: &mut [[f64; 3]],
    w: &[f64],
    l: &Link,
    rest: f64,
    alpha_long: f64,
    alpha_short: f64,
) {
    let (i, j) = (l.i as usize, l.j as usize);
    let d = sub(x[i], x[j]);
    let len = dot(d, d).sqrt();
    if len <= 1e-12 {
        return;
    }
    let c = len - rest;
    let alpha = if c > 0.0 { alpha_long } else { alpha_short };
    if alpha.is_infinite() {
        return;
    }
    let wsum = w[i] + w[j] + alpha;
    if wsum <= 0.0 {
        return;
    }
    let dl = -c / wsum;
    let n = scale(d, 1.0 / len);
    x[i] = add(x[i], scale(n, w[i] * dl));
    x[j] = sub(x[j], scale(n, w[j] * dl));
}
