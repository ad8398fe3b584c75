//! The representation field of every piece (thesis 6.1, eq. 2.10–2.11): on a fine triangulation
//! of the piece, the complex number z = e^{4iθ} of the boundary tangent angle θ is fixed on the
//! boundary (two arms of every cross run along the boundary, so crosses meet seams at 90° on both
//! sides) and the interior is interpolated.
//!
//! Boundary values: at a sample inside a segment, z of the exact curve's tangent there. At a joint
//! between two segments the two tangents differ by the turn; there z is the midpoint (on the unit
//! circle) of the two sides' values along the jump 4·turn − 2π·valence that the corner's valence
//! implies ([`representation_jump`]), never 0 — z = 0 at corners creates spurious singularities
//! in the triangles touching them. A per-piece field is a disk, so no point where seams close a
//! loop lies inside it; those zeros of the thesis are not set here.
//!
//! Interiors, by [`FieldKind`]:
//! - `Harmonic`: re z and im z harmonic (cotangent Laplacian, two columns of one Dirichlet solve).
//! - `GinzburgLandau`: the MBO scheme for eq. 2.11 — from the harmonic field, repeat a heat step
//!   (M + τL) z' = M z (boundary fixed) and renormalise z' to unit length; τ = ε² with
//!   ε = [`GL_EPSILON_SPACINGS`] × spacing, [`GL_ITERATIONS`] rounds.
//! - `AngleBased`: when the boundary winding 4 − Σ valence is 0 (no interior singularity needed),
//!   the boundary angle φ = arg z is lifted to a real function along the boundary, φ is
//!   interpolated harmonically and z = e^{iφ}: unit everywhere, so the harmonic field's magnitude
//!   decay (which lets noise create ±1/4 pairs, e.g. on the circle skirt) cannot happen.
//!   With a non-zero winding it falls back to `Harmonic` (diagnostics say which kind was used).
//! - `Auto` (default): `AngleBased` when the winding is 0, else `Harmonic`.
//!
//! Measured on the GarmentCode garments at 5 mm (the `crossfield-field` table of `cargo tables`;
//! mirrored pieces alike; "−1@28" = a −1/4 singularity 28 mm from the boundary; separatrices all
//! end on the boundary unless noted):
//!
//! | piece | corners (valence) | harmonic | Ginzburg–Landau (MBO) | Auto |
//! |---|---|---|---|---|
//! | tshirt btorso | 6 × 1 | −1@25, −1@35; 10 sep. | −1@12, −1@23..26 | = harmonic |
//! | tshirt ftorso | 6 × 1 (neck 132°, tie) | −1@31, −1@36; 10 sep. | −1@13, −1@20..21 | = harmonic |
//! | tshirt sleeves | 4 × 1 | none | none | angle-based, none |
//! | pants pant_b | 9 × 1, 2 × −2 (dart tips) | −1@28; 5 + 2 × 3 sep. | −1@13..15 | = harmonic |
//! | pants pant_f | 5 × 1 | −1@18; 5 sep. | −1@9..10 | = harmonic |
//! | circle_skirt halves | 4 × 1 | +1@253 ×2, −1@134 ×2; 14 sep. (2 joining singularities) | same, ±10 mm | angle-based, none |
//! | skirt_8_panels gores | 4 × 1 (hem 53°, ties) | none | none | angle-based, none |
//! | shirt_lapel btorso | 6 × 1 | −1@26, −1@38..39 | −1@12..13, −1@27 | = harmonic |
//! | shirt_lapel ftorso | 5 × 1 | −1@33..34 | −1@12..13 | = harmonic |
//! | shirt_lapel collar_front | 1, 1, 2 (cusp) | none | none | angle-based, none |
//! | waistbands, collar_back | 4 × 1 | none | none | angle-based, none |
//!
//! Same counts either way (Poincaré–Hopf fixes the sum), but MBO pulls every singularity 10–20 mm
//! towards the boundary, where its separatrices cut thin patches; so `Auto` uses the harmonic
//! field where singularities are needed, and the angle-based field (no singularity, no magnitude
//! decay; on the circle skirt it removes the four ±1/4 the harmonic field places) where none is.
//!
//! Invariants of the result: one z per mesh vertex, |z| = 1 on the boundary; the mesh is
//! [`unseam_mesh::mesh_garment`]'s, so seam samples match across pieces.

use super::corners::{piece_corners, representation_jump, unit_tangent};
use super::error::CrossfieldError;
use super::piece_field::{FieldDiagnostics, FieldKind, PieceCrossField, PieceField};
use super::separatrix::trace_separatrices;
use super::singularity::find_singularities;
use faer::Mat;
use faer::Side;
use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use rayon::prelude::*;
use std::f64::consts::PI;
use unseam_garment::{ARCLEN_ACCURACY_MM, Garment};
use unseam_geom::Vec2;
use unseam_mesh::{HarmonicSolver, MeshOptions, PieceMesh, mesh_garment};

/// MBO/Ginzburg–Landau: ε in units of the field spacing (τ = ε²).
pub const GL_EPSILON_SPACINGS: f64 = 2.0;
/// MBO/Ginzburg–Landau: number of diffuse-and-renormalise rounds.
pub const GL_ITERATIONS: usize = 20;

/// How to compute the garment's cross fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldOptions {
    /// Boundary spacing and triangle size of the field mesh (mm). Default 5.
    pub spacing_mm: f64,
    /// Interior interpolation. Default [`FieldKind::Auto`].
    pub kind: FieldKind,
}

impl Default for FieldOptions {
    fn default() -> Self {
        FieldOptions { spacing_mm: 5.0, kind: FieldKind::Auto }
    }
}

impl FieldOptions {
    /// Check that the options can be used (a positive finite spacing).
    pub fn validate(&self) -> Result<(), CrossfieldError> {
        if !(self.spacing_mm.is_finite() && self.spacing_mm > 0.0) {
            return Err(CrossfieldError::InvalidOptions(format!(
                "the field spacing must be a positive number of mm, got {}",
                self.spacing_mm
            )));
        }
        Ok(())
    }
}

/// Field on every piece of the garment (pieces meshed by unseam_mesh::mesh_garment so seam
/// samples match), with corners, singularities and traced separatrices; in garment piece order.
pub fn garment_cross_fields(
    garment: &Garment,
    opts: &FieldOptions,
) -> Result<Vec<PieceCrossField>, CrossfieldError> {
    opts.validate()?;
    let mesh = mesh_garment(garment, &MeshOptions::with_spacing(opts.spacing_mm))?;
    mesh.pieces
        .par_iter()
        .enumerate()
        .map(|(pi, m)| piece_cross_field(garment, pi, m, opts))
        .collect()
}

/// The cross field, corners, singularities and separatrices of piece `pi` on its mesh `mesh`.
pub fn piece_cross_field(
    garment: &Garment,
    pi: usize,
    mesh: &PieceMesh,
    opts: &FieldOptions,
) -> Result<PieceCrossField, CrossfieldError> {
    opts.validate()?;
    let piece = garment.pieces.get(pi).ok_or_else(|| {
        CrossfieldError::InvalidOptions(format!(
            "piece index {pi} out of range: the garment has {} pieces",
            garment.pieces.len()
        ))
    })?;
    let corners = piece_corners(piece)?;
    let (field, kind, boundary_winding) = piece_field(garment, pi, mesh, opts)?;
    let found = find_singularities(&field, &corners, opts.spacing_mm);
    let mut pcf = PieceCrossField {
        field,
        corners,
        singularities: found.singularities,
        separatrices: Vec::new(),
        diagnostics: FieldDiagnostics {
            kind: Some(kind),
            boundary_winding,
            cancelled_pairs: found.cancelled_pairs,
            corner_singularities_omitted: found.corner_omitted,
            ..FieldDiagnostics::default()
        },
    };
    let traced = trace_separatrices(garment, pi, &pcf);
    pcf.separatrices = traced.streamlines;
    pcf.diagnostics.fallback_directions = traced.fallback_directions;
    pcf.diagnostics.unfinished_separatrices = traced.unfinished;
    Ok(pcf)
}

/// Boundary values of one piece: the representation angle ψ at every boundary vertex and the
/// increment of arg z along every boundary edge (edge k runs from vertex k to k + 1).
struct BoundaryAngles {
    psi: Vec<f64>,
    increment: Vec<f64>,
}

fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(2.0 * PI);
    if r > PI { r - 2.0 * PI } else { r }
}

fn boundary_angles(
    garment: &Garment,
    pi: usize,
    mesh: &PieceMesh,
) -> Result<BoundaryAngles, CrossfieldError> {
    let piece = &garment.pieces[pi];
    let ns = piece.boundary.len();
    let lens: Vec<f64> = piece.boundary.iter().map(|s| s.length()).collect();
    let degenerate = |s: usize| CrossfieldError::DegenerateSegment {
        piece: piece.name.clone(),
        segment: piece.boundary[s].id.clone(),
    };
    let nb = mesh.boundary.len();
    // Per boundary vertex: ψ and, at joints, the half jump δ/2 (ψ = arg z of the incoming side + δ/2).
    let mut psi = Vec::with_capacity(nb);
    let mut half_jump = Vec::with_capacity(nb);
    for b in &mesh.boundary {
        let seg = b.segment;
        if seg >= ns {
            return Err(CrossfieldError::Solve {
                piece: piece.name.clone(),
                reason: format!("boundary vertex {} on segment {seg} of {ns}", b.vertex),
            });
        }
        let curve = &piece.boundary[seg].curve;
        if b.s <= 0.0 {
            let prev = (seg + ns - 1) % ns;
            let t_in =
                unit_tangent(&piece.boundary[prev].curve, 1.0).ok_or_else(|| degenerate(prev))?;
            let t_out = unit_tangent(curve, 0.0).ok_or_else(|| degenerate(seg))?;
            let turn = t_in.cross(t_out).atan2(t_in.dot(t_out));
            let d = 0.5 * representation_jump(turn);
            psi.push(4.0 * t_in.y.atan2(t_in.x) + d);
            half_jump.push(d);
        } else {
            let t = curve.param_at_arclen(b.s * lens[seg], ARCLEN_ACCURACY_MM);
            let tan = unit_tangent(curve, t).ok_or_else(|| degenerate(seg))?;
            psi.push(4.0 * tan.y.atan2(tan.x));
            half_jump.push(0.0);
        }
    }
    let increment = (0..nb)
        .map(|k| {
            let j = (k + 1) % nb;
            let from = psi[k] + half_jump[k];
            let to = psi[j] - half_jump[j];
            half_jump[k] + wrap(to - from) + half_jump[j]
        })
        .collect();
    Ok(BoundaryAngles { psi, increment })
}

/// The representation field of piece `pi` on its mesh: z per vertex, the kind actually used and
/// the boundary winding 4 − Σ valence.
pub fn piece_field(
    garment: &Garment,
    pi: usize,
    mesh: &PieceMesh,
    opts: &FieldOptions,
) -> Result<(PieceField, FieldKind, i32), CrossfieldError> {
    let piece = garment.pieces.get(pi).ok_or_else(|| {
        CrossfieldError::InvalidOptions(format!(
            "piece index {pi} out of range: the garment has {} pieces",
            garment.pieces.len()
        ))
    })?;
    let solve_err = |e: unseam_mesh::MeshError| CrossfieldError::Solve {
        piece: piece.name.clone(),
        reason: e.to_string(),
    };
    let angles = boundary_angles(garment, pi, mesh)?;
    let winding = (angles.increment.iter().sum::<f64>() / (2.0 * PI)).round() as i32;
    let nb = mesh.boundary.len() as u32;
    let fixed: Vec<u32> = (0..nb).collect();
    let solver = HarmonicSolver::new(&mesh.vertices, &mesh.triangles, &fixed).map_err(solve_err)?;
    let kind = match opts.kind {
        FieldKind::Auto | FieldKind::AngleBased if winding == 0 => FieldKind::AngleBased,
        FieldKind::Auto | FieldKind::AngleBased => FieldKind::Harmonic,
        k => k,
    };
    let z = match kind {
        FieldKind::AngleBased => {
            let mut phi = Vec::with_capacity(angles.psi.len());
            let mut acc = angles.psi.first().copied().unwrap_or(0.0);
            for k in 0..angles.psi.len() {
                phi.push(acc);
                acc += angles.increment[k];
            }
            let phi = solver.solve_scalar(&phi).map_err(solve_err)?;
            phi.iter().map(|&a| Vec2::new(a.cos(), a.sin())).collect()
        }
        _ => {
            let re: Vec<f64> = angles.psi.iter().map(|a| a.cos()).collect();
            let im: Vec<f64> = angles.psi.iter().map(|a| a.sin()).collect();
            let cols = solver.solve_columns(&[&re, &im]).map_err(solve_err)?;
            let mut z: Vec<Vec2> =
                cols[0].iter().zip(&cols[1]).map(|(&x, &y)| Vec2::new(x, y)).collect();
            if kind == FieldKind::GinzburgLandau {
                let eps = GL_EPSILON_SPACINGS * opts.spacing_mm;
                z = mbo(mesh, z, eps * eps).map_err(|reason| CrossfieldError::Solve {
                    piece: piece.name.clone(),
                    reason,
                })?;
            }
            z
        }
    };
    let field = PieceField {
        vertices: mesh.vertices.clone(),
        triangles: mesh.triangles.clone(),
        boundary: mesh.boundary.clone(),
        z,
    };
    Ok((field, kind, winding))
}

/// The MBO scheme for the Ginzburg–Landau energy (eq. 2.11): repeat a heat step of time τ with
/// the boundary vertices (`0..boundary.len()`) fixed, then renormalise the interior to |z| = 1.
fn mbo(mesh: &PieceMesh, mut z: Vec<Vec2>, tau: f64) -> Result<Vec<Vec2>, String> {
    let n = mesh.vertices.len();
    let nb = mesh.boundary.len();
    let m = n - nb;
    if m == 0 {
        return Ok(z);
    }
    let mut mass = vec![0.0; n];
    let mut entries = Vec::new();
    let mut coupling = Vec::new(); // (free row, fixed vertex, τ L_if)
    for t in &mesh.triangles {
        let p = t.map(|i| mesh.vertices[i as usize]);
        let double_area = (p[1] - p[0]).cross(p[2] - p[0]).abs();
        if double_area <= 0.0 {
            return Err("a triangle of the field mesh has zero area".into());
        }
        for k in 0..3 {
            mass[t[k] as usize] += double_area / 6.0;
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            let w = 0.5 * (p[i] - p[k]).dot(p[j] - p[k]) / double_area;
            let (a, b) = (t[i] as usize, t[j] as usize);
            for (u, v) in [(a, b), (b, a)] {
                if u < nb {
                    continue;
                }
                entries.push(Triplet::new(u - nb, u - nb, tau * w));
                if v < nb {
                    coupling.push((u - nb, v, -tau * w));
                } else {
                    entries.push(Triplet::new(u - nb, v - nb, -tau * w));
                }
            }
        }
    }
    for (i, &m_i) in mass.iter().enumerate().skip(nb) {
        entries.push(Triplet::new(i - nb, i - nb, m_i));
    }
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(m, m, &entries)
        .map_err(|e| format!("cannot assemble the heat step: {e:?}"))?;
    let llt = a.sp_cholesky(Side::Lower).map_err(|e| format!("heat step factorisation: {e}"))?;
    for _ in 0..GL_ITERATIONS {
        let mut rhs = Mat::<f64>::zeros(m, 2);
        for i in nb..n {
            rhs[(i - nb, 0)] = mass[i] * z[i].x;
            rhs[(i - nb, 1)] = mass[i] * z[i].y;
        }
        for &(row, v, l) in &coupling {
            rhs[(row, 0)] -= l * z[v].x;
            rhs[(row, 1)] -= l * z[v].y;
        }
        llt.solve_in_place(rhs.as_mut());
        for i in nb..n {
            let w = Vec2::new(rhs[(i - nb, 0)], rhs[(i - nb, 1)]);
            let r = w.hypot();
            z[i] = if r > 1e-12 { w / r } else { w };
        }
    }
    Ok(z)
}
