//! Method `shape`: texture-space shape optimisation with seam transfer functions for p4, p4m and
//! p4g prints (thesis ch. 5, after Wolff & Sorkine-Hornung 2019 turned round: the garment stays as
//! designed and the *print* is warped).
//!
//! Pipeline (each stage one file):
//! 1. pattern-space start uv = xy / tile_mm (5.4); seam sides reduced to their chords (5.2);
//! 2. [`rotation`]: exact length-weighted rotation synchronisation over the piece–seam graph
//!    (eq. 5.2, integers only on independent cycles, [`lattice_search`]);
//! 3. [`translation`]: snap each seam's relative rotation to 90°·k, then place the seam corners
//!    exactly (eq. 5.3–5.6 with a free translation per piece and integer seam translations);
//! 4. [`boundary`]: seam curves shared by both sides under the seam's [`Transfer`], other
//!    boundaries carried along;
//! 5. [`harmonic`]: one SPD Dirichlet system for the whole garment in which a seam vertex and its
//!    partner are one unknown up to the transfer (eq. 5.7), or the thesis's fixed-boundary
//!    variant ([`SeamMode::Fixed`]) for comparison;
//! 6. [`quality`]: folded triangles and corners whose convexity flipped, before and after;
//! 7. [`untangle`]: if the harmonic map folds, the foldover-free untangling energy (Garanzha et
//!    al. 2021) minimised over the same shared unknowns ([`lbfgs`]), so seams stay exact, local
//!    to the folds first, then the whole garment; the result is checked with exact predicates.
//!
//! Invariants of the result: for every used seam, uv_a(s) = T(uv_b(partner(s))) to rounding, with
//! T a symmetry of every p4/p4m/p4g print (origin on a 4-fold centre, unit square lattice); every
//! pattern triangle is counter-clockwise, or [`shape`] fails with [`ShapeError::Folded`].

// The linear algebra here is written with indices exactly as in the formulas it implements.
#![allow(clippy::needless_range_loop)]

pub mod boundary;
pub mod dense;
pub mod harmonic;
pub mod lattice_search;
pub mod lbfgs;
pub mod least_squares;
pub mod quality;
pub mod rotation;
pub mod transfer;
pub mod translation;
pub mod untangle;

pub use boundary::SeamCurve;
pub use lattice_search::{SearchBudget, Solver};
pub use rotation::RotationSync;
pub use transfer::Transfer;
pub use translation::CornerPlacement;
pub use untangle::UntangleRound;

pub use harmonic::{PieceSystem, Role, TransferSystem, vertex_uv};
use kurbo::{Point, Vec2};
pub use rotation::{RotationEdge, sync_rotations};
use std::f64::consts::{FRAC_PI_2, PI};
use std::time::Instant;
pub use translation::{SeamLink, place_corners};
use unseam_garment::{Garment, Seam};
use unseam_mesh::{GarmentMesh, MeshOptions, mesh_garment};
use unseam_param::{MethodName, Parameterization, PieceParam};
use unseam_wallpaper::{Group, GroupName};
pub use untangle::{UntanglePiece, untangle};

/// How seams enter the harmonic map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeamMode {
    /// One unknown per seam vertex pair, related by the transfer (thesis 5.5.2; default).
    #[default]
    Transfer,
    /// Seam vertices pinned at their placed positions (the thesis's comparison, Fig. 5.10).
    Fixed,
}

/// How unsewn boundaries (hems, necklines) enter the harmonic map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FreeBoundary {
    /// Pinned at the rigid shape plus interpolated corner displacements (thesis 5.5.1).
    Pinned,
    /// Natural boundary condition on the displacement from the rigid placement (default).
    #[default]
    Natural,
}

/// Options of the method (defaults: transfer seams, blended seam curves, natural free
/// boundaries, 5 mm / 28° mesh, exact search budget, untangle folds, fail on folds left).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ShapeOptions {
    /// Seam handling in the harmonic map. Default [`SeamMode::Transfer`].
    pub seams: SeamMode,
    /// Seam curve shape in pattern space. Default [`SeamCurve::Blend`].
    pub seam_curve: SeamCurve,
    /// Unsewn boundary handling. Default [`FreeBoundary::Natural`].
    pub free_boundary: FreeBoundary,
    /// Meshing options (default 5 mm, 28°).
    pub mesh: MeshOptions,
    /// Integer-search budget shared by both integer stages.
    pub budget: SearchBudget,
    /// Return a folded map instead of failing (for measuring; default false).
    pub allow_folds: bool,
}

/// A seam the method could not make continuous, and why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct UnmatchedSeam {
    /// `piece.segment` of side a.
    pub a: String,
    /// `piece.segment` of side b.
    pub b: String,
    /// Why.
    pub reason: String,
}

/// What the method did.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShapeReport {
    /// Rotation stage.
    pub rotation: RotationSync,
    /// Endpoint stage.
    pub translation: CornerPlacement,
    /// Largest corner move from its rigid placement (mm).
    pub max_corner_move_mm: f64,
    /// Corners whose convexity flipped, after boundary placement (before the harmonic map).
    pub corner_violations_boundary: usize,
    /// Corners whose convexity flipped in the final map.
    pub corner_violations_final: usize,
    /// Corners whose convexity flipped in the harmonic map (before untangling).
    pub corner_violations_harmonic: usize,
    /// Folded triangles of the harmonic solve.
    pub folds_first_solve: usize,
    /// Folded triangles in the result.
    pub folds_final: usize,
    /// Untangling regions, in order, with the folds left after each ([`untangle`]).
    pub untangle: Vec<UntangleRound>,
    /// Untangling wall time, seconds.
    pub untangle_seconds: f64,
    /// Scalar unknowns of the harmonic system.
    pub harmonic_unknowns: usize,
    /// Harmonic assembly + factorisation + solve, seconds.
    pub harmonic_seconds: f64,
    /// Seams left discontinuous (right-to-wrong seams under p4).
    pub unmatched_seams: Vec<UnmatchedSeam>,
    /// Options used.
    pub seams: SeamMode,
    /// Seam curve used.
    pub seam_curve: SeamCurve,
    /// Free boundary handling used.
    pub free_boundary: FreeBoundary,
}

/// The parameterization and the report.
#[derive(Debug, Clone)]
pub struct ShapeResult {
    /// The map.
    pub parameterization: Parameterization,
    /// What happened.
    pub report: ShapeReport,
}

/// Why the method failed.
#[derive(Debug, thiserror::Error)]
pub enum ShapeError {
    /// The group has no 4-fold rotations.
    #[error(
        "method shape needs a print with 4-fold rotations (p4, p4m, p4g), got {0}; use method \
         sixfold for p6/p6m, or naive for any group"
    )]
    UnsupportedGroup(GroupName),
    /// Bad tile size.
    #[error("tile size must be a positive number of mm, got {0}")]
    TileSize(f64),
    /// Meshing failed.
    #[error("garment '{garment}': meshing failed: {source}")]
    Mesh {
        /// Garment name.
        garment: String,
        /// The mesh error.
        source: unseam_mesh::MeshError,
    },
    /// The two sides of a seam were sampled differently.
    #[error(
        "seam {a} ↔ {b}: the sides have {na} and {nb} boundary edges; the mesher must match them"
    )]
    SeamSampling {
        /// Side a.
        a: String,
        /// Side b.
        b: String,
        /// Edges on a.
        na: usize,
        /// Edges on b.
        nb: usize,
    },
    /// Corners could not be placed consistently.
    #[error("garment '{garment}': {source}")]
    Corners {
        /// Garment name.
        garment: String,
        /// Why.
        source: translation::CornerError,
    },
    /// The harmonic system failed.
    #[error("garment '{garment}': {source}")]
    Harmonic {
        /// Garment name.
        garment: String,
        /// Why.
        source: harmonic::HarmonicError,
    },
    /// The map folds.
    #[error(
        "garment '{garment}': the pattern-space map folds {count} triangles (worst piece '{piece}': \
         {in_piece}) even after untangling; try a smaller tile (more tiles across) or a finer mesh"
    )]
    Folded {
        /// Garment name.
        garment: String,
        /// Total folded triangles.
        count: usize,
        /// Piece with the most.
        piece: String,
        /// Its count.
        in_piece: usize,
    },
    /// The parameterization breaks an invariant of `unseam-param`.
    #[error(transparent)]
    Param(#[from] unseam_param::ParamError),
}

/// Where a segment's samples sit in a piece's boundary.
struct SegmentSamples {
    /// Boundary index of the segment's start corner.
    first: usize,
    /// Number of boundary edges on the segment.
    edges: usize,
}

impl SegmentSamples {
    /// Boundary index of sample k (k = edges is the end corner).
    fn at(&self, k: usize, loop_len: usize) -> usize {
        (self.first + k) % loop_len
    }
}

fn segment_samples(mesh: &unseam_mesh::PieceMesh, n_segments: usize) -> Vec<SegmentSamples> {
    let mut out: Vec<SegmentSamples> =
        (0..n_segments).map(|_| SegmentSamples { first: 0, edges: 0 }).collect();
    for (i, b) in mesh.boundary.iter().enumerate() {
        if b.segment < n_segments {
            if b.s == 0.0 {
                out[b.segment].first = i;
            }
            out[b.segment].edges += 1;
        }
    }
    out
}

fn rotate(v: Vec2, theta: f64) -> Vec2 {
    let (s, c) = theta.sin_cos();
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// One seam the method uses.
struct UsedSeam {
    seam: Seam,
    reflect: bool,
}

/// Run the method on a garment: mesh it, then [`shape_on_mesh`].
pub fn shape(
    garment: &Garment,
    group: &Group,
    tile_mm: f64,
    opts: &ShapeOptions,
) -> Result<ShapeResult, ShapeError> {
    check_inputs(group, tile_mm)?;
    let mesh = mesh_garment(garment, &opts.mesh)
        .map_err(|source| ShapeError::Mesh { garment: garment.name.clone(), source })?;
    shape_on_mesh(garment, &mesh, group, tile_mm, opts)
}

fn check_inputs(group: &Group, tile_mm: f64) -> Result<(), ShapeError> {
    if !matches!(group.name, GroupName::P4 | GroupName::P4m | GroupName::P4g) {
        return Err(ShapeError::UnsupportedGroup(group.name));
    }
    if !(tile_mm.is_finite() && tile_mm > 0.0) {
        return Err(ShapeError::TileSize(tile_mm));
    }
    Ok(())
}

/// Run the method on a garment already meshed by [`mesh_garment`].
pub fn shape_on_mesh(
    garment: &Garment,
    mesh: &GarmentMesh,
    group: &Group,
    tile_mm: f64,
    opts: &ShapeOptions,
) -> Result<ShapeResult, ShapeError> {
    shape_with_stages(garment, mesh, group, tile_mm, opts).map(|(r, _)| r)
}

/// The inputs each stage received, so that every stage can be re-run (and benchmarked) alone:
/// [`sync_rotations`], [`place_corners`], [`TransferSystem::new`] + solve, [`untangle`].
#[derive(Debug, Clone)]
pub struct StageInputs {
    /// Pieces.
    pub n_pieces: usize,
    /// Rotation stage: one edge per used seam.
    pub rotation_edges: Vec<RotationEdge>,
    /// Endpoint stage: every corner after rotation sync (pattern units).
    pub corner_rho: Vec<Point>,
    /// Endpoint stage: the piece of every corner.
    pub corner_piece: Vec<usize>,
    /// Endpoint stage: one link per used seam.
    pub links: Vec<SeamLink>,
    /// Harmonic stage: the role of every vertex, per piece.
    pub roles: Vec<Vec<Role>>,
    /// Harmonic stage: the rigid placement of every vertex, per piece.
    pub rigid: Vec<Vec<Point>>,
    /// Harmonic stage: natural-boundary flags, per piece.
    pub neumann: Vec<Vec<bool>>,
    /// Harmonic stage: shared unknowns.
    pub n_unknowns: usize,
    /// Untangling stage: the harmonic solution (shared unknowns).
    pub harmonic_solution: Vec<Point>,
}

/// [`shape_on_mesh`], also returning what each stage received.
pub fn shape_with_stages(
    garment: &Garment,
    mesh: &GarmentMesh,
    group: &Group,
    tile_mm: f64,
    opts: &ShapeOptions,
) -> Result<(ShapeResult, StageInputs), ShapeError> {
    check_inputs(group, tile_mm)?;
    let np = garment.pieces.len();
    let samples: Vec<Vec<SegmentSamples>> = garment
        .pieces
        .iter()
        .zip(&mesh.pieces)
        .map(|(p, m)| segment_samples(m, p.boundary.len()))
        .collect();
    // (1) Pattern-space start: uv = xy / tile_mm; chords of the seam sides.
    let uv0 = |p: usize, v: usize| (mesh.pieces[p].vertices[v].to_vec2() / tile_mm).to_point();
    let corner_uv = |p: usize, seg: usize| uv0(p, samples[p][seg].first);
    let end_uv = |p: usize, seg: usize| {
        let s = &samples[p][seg];
        uv0(p, s.at(s.edges, mesh.pieces[p].boundary.len()))
    };
    let chord = |p: usize, seg: usize| end_uv(p, seg) - corner_uv(p, seg);

    let mut used = Vec::new();
    let mut unmatched = Vec::new();
    for s in &garment.seams {
        let (na, nb) =
            (samples[s.a.piece][s.a.segment].edges, samples[s.b.piece][s.b.segment].edges);
        if na != nb {
            return Err(ShapeError::SeamSampling {
                a: garment.segment_name(s.a),
                b: garment.segment_name(s.b),
                na,
                nb,
            });
        }
        if s.same_direction && group.name == GroupName::P4 {
            unmatched.push(UnmatchedSeam {
                a: garment.segment_name(s.a),
                b: garment.segment_name(s.b),
                reason:
                    "right-to-wrong seam: joining it needs a mirror, and p4 has none (use a p4m or \
                         p4g print); left discontinuous"
                        .into(),
            });
            continue;
        }
        used.push(UsedSeam { seam: *s, reflect: s.same_direction });
    }

    // (2) Rotations.
    let edges: Vec<RotationEdge> = used
        .iter()
        .map(|u| {
            let (ca, cb) =
                (chord(u.seam.a.piece, u.seam.a.segment), chord(u.seam.b.piece, u.seam.b.segment));
            let (aa, ab) = (ca.y.atan2(ca.x), cb.y.atan2(cb.x));
            let beta = if u.reflect { aa + ab } else { aa - ab };
            let la = garment.segment(u.seam.a).length();
            let lb = garment.segment(u.seam.b).length();
            RotationEdge {
                a: u.seam.a.piece,
                b: u.seam.b.piece,
                reflect: u.reflect,
                beta,
                weight: 0.5 * (la + lb),
            }
        })
        .collect();
    let rot = sync_rotations(np, &edges, opts.budget);
    let theta = rot.theta.clone();

    // (3) Corners: ρ_c = R(θ_P)·uv₀; seam transfers' linear parts snapped from the rotated chords.
    let mut corner_base = vec![0usize; np];
    let mut rho = Vec::new();
    let mut piece_of = Vec::new();
    for p in 0..np {
        corner_base[p] = rho.len();
        for seg in 0..garment.pieces[p].boundary.len() {
            rho.push(rotate(corner_uv(p, seg).to_vec2(), theta[p]).to_point());
            piece_of.push(p);
        }
    }
    let corner = |p: usize, seg: usize| corner_base[p] + seg % garment.pieces[p].boundary.len();
    let links: Vec<SeamLink> = used
        .iter()
        .map(|u| {
            let (a, b) = (u.seam.a, u.seam.b);
            let ca = rotate(chord(a.piece, a.segment), theta[a.piece]);
            let cb = rotate(chord(b.piece, b.segment), theta[b.piece]);
            let (aa, ab) = (ca.y.atan2(ca.x), cb.y.atan2(cb.x));
            let turns = if u.reflect { (aa + ab) / FRAC_PI_2 } else { (aa - ab - PI) / FRAC_PI_2 };
            let k = (turns.round() as i64).rem_euclid(4) as u8;
            let (a0, a1) = (corner(a.piece, a.segment), corner(a.piece, a.segment + 1));
            let (b0, b1) = (corner(b.piece, b.segment), corner(b.piece, b.segment + 1));
            let pairs =
                if u.seam.same_direction { [(a0, b0), (a1, b1)] } else { [(a0, b1), (a1, b0)] };
            let offset = if u.reflect && group.name == GroupName::P4g {
                Vec2::new(0.5, 0.5)
            } else {
                Vec2::ZERO
            };
            SeamLink {
                pieces: (a.piece, b.piece),
                pairs,
                linear: Transfer { quarter_turns: k, reflect: u.reflect, translation: Vec2::ZERO },
                offset,
            }
        })
        .collect();
    let placed = place_corners(&rho, &piece_of, np, &links, opts.budget)
        .map_err(|source| ShapeError::Corners { garment: garment.name.clone(), source })?;

    // Rigid placement of every vertex: R(θ)·uv₀ + τ.
    let rigid: Vec<Vec<Point>> = (0..np)
        .map(|p| {
            (0..mesh.pieces[p].vertices.len())
                .map(|v| (rotate(uv0(p, v).to_vec2(), theta[p]) + placed.piece_shift[p]).to_point())
                .collect()
        })
        .collect();
    let max_corner_move_mm = (0..rho.len())
        .map(|c| (placed.corners[c] - rho[c] - placed.piece_shift[piece_of[c]]).hypot() * tile_mm)
        .fold(0.0, f64::max);

    // (4) Boundary positions. Free segments first, then seams overwrite their vertices.
    let mut bnd: Vec<Vec<Point>> =
        (0..np).map(|p| rigid[p][..mesh.pieces[p].boundary.len()].to_vec()).collect();
    let mut on_seam: Vec<Vec<bool>> =
        (0..np).map(|p| vec![false; mesh.pieces[p].boundary.len()]).collect();
    for p in 0..np {
        let n = mesh.pieces[p].boundary.len();
        for (seg, ss) in samples[p].iter().enumerate() {
            let d0 = placed.corners[corner(p, seg)] - rigid[p][ss.first];
            let d1 = placed.corners[corner(p, seg + 1)] - rigid[p][ss.at(ss.edges, n)];
            for k in 0..ss.edges {
                let t = k as f64 / ss.edges as f64;
                let i = ss.at(k, n);
                bnd[p][i] = rigid[p][i] + d0 * (1.0 - t) + d1 * t;
            }
        }
    }
    // Twin tables: for each used seam, (piece a, boundary index on a, piece b, index on b) per sample.
    let mut twins: Vec<Vec<(usize, usize, usize, usize)>> = Vec::new();
    for (u, link) in used.iter().zip(&placed.transfers) {
        let (a, b) = (u.seam.a, u.seam.b);
        let (sa, sb) = (&samples[a.piece][a.segment], &samples[b.piece][b.segment]);
        let (la, lb) = (mesh.pieces[a.piece].boundary.len(), mesh.pieces[b.piece].boundary.len());
        let m = sa.edges;
        let pairs: Vec<(usize, usize, usize, usize)> = (0..=m)
            .map(|k| {
                let kb = if u.seam.same_direction { k } else { m - k };
                (a.piece, sa.at(k, la), b.piece, sb.at(kb, lb))
            })
            .collect();
        let side_a: Vec<Point> = pairs.iter().map(|&(pa, ia, _, _)| rigid[pa][ia]).collect();
        let side_b: Vec<Point> =
            pairs.iter().map(|&(_, _, pb, ib)| link.apply(rigid[pb][ib])).collect();
        let p0 = placed.corners[corner(a.piece, a.segment)];
        let p1 = placed.corners[corner(a.piece, a.segment + 1)];
        let curve = boundary::seam_curve(opts.seam_curve, &side_a, &side_b, p0, p1);
        let inv = link.inverse();
        for (k, &(pa, ia, pb, ib)) in pairs.iter().enumerate() {
            if k == 0 || k == m {
                continue; // corners stay exactly where the corner stage put them
            }
            bnd[pa][ia] = curve[k];
            bnd[pb][ib] = inv.apply(curve[k]);
            on_seam[pa][ia] = true;
            on_seam[pb][ib] = true;
        }
        twins.push(pairs);
    }
    for p in 0..np {
        for seg in 0..garment.pieces[p].boundary.len() {
            bnd[p][samples[p][seg].first] = placed.corners[corner(p, seg)];
        }
    }

    // (5) Harmonic map.
    let t_h = Instant::now();
    let mut roles: Vec<Vec<Role>> = Vec::with_capacity(np);
    let mut neumann: Vec<Vec<bool>> = Vec::with_capacity(np);
    let mut n_unknowns = 0usize;
    let mut fresh = || {
        n_unknowns += 1;
        n_unknowns - 1
    };
    for p in 0..np {
        let pm = &mesh.pieces[p];
        let nb = pm.boundary.len();
        let mut r = Vec::with_capacity(pm.vertices.len());
        let mut nm = vec![false; pm.vertices.len()];
        for v in 0..pm.vertices.len() {
            if v >= nb {
                r.push(Role::Unknown { index: fresh(), map: Transfer::IDENTITY });
            } else if pm.boundary[v].s == 0.0 || on_seam[p][v] {
                r.push(Role::Fixed(bnd[p][v]));
            } else if opts.free_boundary == FreeBoundary::Natural {
                r.push(Role::Unknown { index: fresh(), map: Transfer::IDENTITY });
                nm[v] = true;
            } else {
                r.push(Role::Fixed(bnd[p][v]));
            }
        }
        roles.push(r);
        neumann.push(nm);
    }
    if opts.seams == SeamMode::Transfer {
        for (pairs, link) in twins.iter().zip(&placed.transfers) {
            let inv = link.inverse();
            let m = pairs.len() - 1;
            for &(pa, ia, pb, ib) in &pairs[1..m] {
                let index = fresh();
                roles[pa][ia] = Role::Unknown { index, map: Transfer::IDENTITY };
                roles[pb][ib] = Role::Unknown { index, map: inv };
            }
        }
    }
    let systems: Vec<PieceSystem<'_>> = (0..np)
        .map(|p| PieceSystem {
            name: &garment.pieces[p].name,
            mesh: &mesh.pieces[p],
            roles: &roles[p],
            rigid: &rigid[p],
            neumann: &neumann[p],
        })
        .collect();
    let sys = TransferSystem::new(&systems, n_unknowns)
        .map_err(|source| ShapeError::Harmonic { garment: garment.name.clone(), source })?;
    let mut x = sys.solve();
    let harmonic_solution = x.clone();
    let harmonic_seconds = t_h.elapsed().as_secs_f64();

    // (6) Quality: count folds and corner flips; untangle folds keeping the seam coupling.
    let corner_violations_boundary: usize = (0..np)
        .map(|p| {
            let mut full = rigid[p].clone();
            full[..bnd[p].len()].copy_from_slice(&bnd[p]);
            quality::corner_violations(&mesh.pieces[p], &full).len()
        })
        .sum();
    let count_folds = |x: &[Point]| -> Vec<usize> {
        (0..np)
            .map(|p| quality::folded_triangles(&mesh.pieces[p], &vertex_uv(&roles[p], x)).len())
            .collect()
    };
    let folds_first_solve: usize = count_folds(&x).iter().sum();
    let corner_violations_harmonic: usize = (0..np)
        .map(|p| quality::corner_violations(&mesh.pieces[p], &vertex_uv(&roles[p], &x)).len())
        .sum();
    let t_u = Instant::now();
    let untangle_rounds = if folds_first_solve > 0 {
        let pieces: Vec<UntanglePiece<'_>> =
            (0..np).map(|p| UntanglePiece { mesh: &mesh.pieces[p], roles: &roles[p] }).collect();
        untangle(&pieces, &mut x, tile_mm)
    } else {
        Vec::new()
    };
    let untangle_seconds = t_u.elapsed().as_secs_f64();
    let folds = count_folds(&x);
    let uv: Vec<Vec<Point>> = roles.iter().map(|r| vertex_uv(r, &x)).collect();
    let folds_final: usize = folds.iter().sum();
    let corner_violations_final: usize =
        (0..np).map(|p| quality::corner_violations(&mesh.pieces[p], &uv[p]).len()).sum();
    if folds_final > 0 && !opts.allow_folds {
        let (worst, &in_piece) =
            folds.iter().enumerate().max_by_key(|(_, c)| **c).unwrap_or((0, &0));
        return Err(ShapeError::Folded {
            garment: garment.name.clone(),
            count: folds_final,
            piece: garment.pieces[worst].name.clone(),
            in_piece,
        });
    }

    let pieces = (0..np)
        .map(|p| {
            let pm = &mesh.pieces[p];
            PieceParam::new(
                garment.pieces[p].name.clone(),
                pm.vertices.clone(),
                pm.triangles.clone(),
                pm.triangles.iter().map(|t| t.map(|i| uv[p][i as usize])).collect(),
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    let parameterization =
        Parameterization::new(MethodName::Shape, group.name, group.lattice, tile_mm, pieces)?;
    let harmonic_unknowns = 2 * n_unknowns;
    let result = ShapeResult {
        parameterization,
        report: ShapeReport {
            rotation: rot,
            translation: placed,
            max_corner_move_mm,
            corner_violations_boundary,
            corner_violations_final,
            corner_violations_harmonic,
            folds_first_solve,
            folds_final,
            untangle: untangle_rounds,
            untangle_seconds,
            harmonic_unknowns,
            harmonic_seconds,
            unmatched_seams: unmatched,
            seams: opts.seams,
            seam_curve: opts.seam_curve,
            free_boundary: opts.free_boundary,
        },
    };
    let stages = StageInputs {
        n_pieces: np,
        rotation_edges: edges,
        corner_rho: rho,
        corner_piece: piece_of,
        links,
        roles,
        rigid,
        neumann,
        n_unknowns,
        harmonic_solution,
    };
    Ok((result, stages))
}
