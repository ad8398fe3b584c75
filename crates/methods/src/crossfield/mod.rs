//! Method `crossfield`: cross-field guided quadrangulation with one square tile per quad
//! (thesis ch. 6), for p4, p4m and p4g prints, whose square cell has 4-fold centres at its corners.

pub mod arrangement;
pub mod continuation;
pub mod corners;
pub mod error;
pub mod field;
pub mod line_groups;
pub mod patch_map;
pub mod patches;
pub mod piece_field;
pub mod separatrix;
pub mod singularity;

use arrangement::{BoundaryNode, LineInput, build_arrangement};
use continuation::{AlignmentReport, Line, LineOrigin, align_across_seams, inward_normal};
use field::{FieldOptions, garment_cross_fields};
use line_groups::{PieceLayout, SizeRule, edge_length, line_groups};
use patches::{NotQuad, patch_of_face};
use piece_field::{PieceCrossField, StreamEnd};
use rayon::prelude::*;
use std::time::Instant;
use unseam_garment::{ARCLEN_ACCURACY_MM, Garment, SegmentRef};
use unseam_mesh::MeshOptions;
use unseam_param::Parameterization;
use unseam_wallpaper::{Group, GroupName};

/// Options of the crossfield method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrossfieldOptions {
    /// The cross field's mesh and interpolation.
    pub field: FieldOptions,
    /// Seam endpoints closer than this (mm) are snapped together; others are continued.
    pub snap_mm: f64,
    /// Rounds of continuation across seams.
    pub max_rounds: usize,
    /// How a line group's integer length is chosen.
    pub size_rule: SizeRule,
    /// Mesh spacing of the patch meshes, mm.
    pub spacing_mm: f64,
}

impl Default for CrossfieldOptions {
    fn default() -> Self {
        CrossfieldOptions {
            field: FieldOptions::default(),
            snap_mm: 20.0,
            max_rounds: 8,
            size_rule: SizeRule::Mean,
            spacing_mm: 6.0,
        }
    }
}

/// Why the crossfield method could not parameterize a garment.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LayoutError {
    /// The cross-field stages failed.
    #[error(transparent)]
    Field(#[from] error::CrossfieldError),
    /// The print's group has no square cell with 4-fold corners.
    #[error(
        "the crossfield method needs a p4, p4m or p4g print (a square tile whose corners are \
         4-fold centres); {0} has none — use --method shape or sixfold"
    )]
    Group(GroupName),
    /// The patch layout could not be completed.
    #[error("crossfield layout: {0}")]
    Layout(String),
}

/// Per-piece counts for the report.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceReport {
    /// Piece name.
    pub name: String,
    /// Interior singularities.
    pub singularities: usize,
    /// Separatrices (from singularities and reflex corners).
    pub separatrices: usize,
    /// Streamlines continued into this piece from a neighbour, or traced from seam joints.
    pub continuations: usize,
    /// Four-sided patches.
    pub patches: usize,
    /// Faces that are not four-sided.
    pub not_quads: Vec<NotQuad>,
    /// Quads (tiles): Σ w·h over the patches.
    pub quads: u64,
}

/// What the method did.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossfieldReport {
    /// One entry per piece.
    pub pieces: Vec<PieceReport>,
    /// Seam alignment.
    pub alignment: AlignmentReport,
    /// Line groups.
    pub line_groups: usize,
    /// Smallest and largest quad side, mm (edge length / its tiles).
    pub quad_side_mm: (f64, f64),
    /// Seconds per stage: field, alignment, patches, line groups, maps.
    pub timings_s: Vec<(&'static str, f64)>,
}

/// The method's result.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossfieldResult {
    /// The parameterization.
    pub parameterization: Parameterization,
    /// Counts and timings.
    pub report: CrossfieldReport,
}

/// Parameterize a garment by cross-field guided quadrangulation.
pub fn crossfield(
    g: &Garment,
    group: &Group,
    tile_mm: f64,
    opts: &CrossfieldOptions,
) -> Result<CrossfieldResult, LayoutError> {
    if !matches!(group.name, GroupName::P4 | GroupName::P4m | GroupName::P4g) {
        return Err(LayoutError::Group(group.name));
    }
    let mut timings = Vec::new();
    let t0 = Instant::now();
    let fields = garment_cross_fields(g, &opts.field)?;
    timings.push(("field", t0.elapsed().as_secs_f64()));
    let t0 = Instant::now();
    let mut lines = initial_lines(g, &fields);
    let tracer = |piece: usize, p: kurbo::Point, start: StreamEnd, dir: kurbo::Vec2| {
        separatrix::trace_streamline(g, piece, &fields[piece], p, start, dir)
    };
    let alignment =
        align_across_seams(g, &fields, &mut lines, &tracer, opts.snap_mm, opts.max_rounds);
    timings.push(("alignment", t0.elapsed().as_secs_f64()));
    let t0 = Instant::now();
    let mut layouts = Vec::with_capacity(g.pieces.len());
    let mut pieces = Vec::with_capacity(g.pieces.len());
    for (pi, piece) in g.pieces.iter().enumerate() {
        let arrangement = piece_arrangement(g, pi, &fields[pi], &lines);
        let mut patches = Vec::new();
        let mut not_quads = Vec::new();
        for f in 0..arrangement.faces.len() {
            match patch_of_face(&arrangement, f) {
                Ok(p) => patches.push(p),
                Err(n) => not_quads.push(n),
            }
        }
        pieces.push(PieceReport {
            name: piece.name.clone(),
            singularities: fields[pi].singularities.len(),
            separatrices: fields[pi].separatrices.len(),
            continuations: lines
                .iter()
                .filter(|l| l.piece == pi && l.origin != LineOrigin::Separatrix)
                .count(),
            patches: patches.len(),
            not_quads,
            quads: 0,
        });
        layouts.push(PieceLayout { arrangement, patches });
    }
    timings.push(("patches", t0.elapsed().as_secs_f64()));
    let t0 = Instant::now();
    let sizes = line_groups(g, &layouts, tile_mm, opts.size_rule).map_err(LayoutError::Layout)?;
    let steps = patch_map::edge_steps(&layouts, &sizes, opts.spacing_mm);
    timings.push(("line groups", t0.elapsed().as_secs_f64()));
    let t0 = Instant::now();
    let mesh_opts = MeshOptions::with_spacing(opts.spacing_mm);
    let params: Vec<Result<unseam_param::PieceParam, String>> = (0..g.pieces.len())
        .into_par_iter()
        .map(|pi| {
            patch_map::map_piece(
                &g.pieces[pi],
                &layouts[pi],
                &sizes.tiles[pi],
                &steps[pi],
                &mesh_opts,
            )
        })
        .collect();
    let mut out = Vec::with_capacity(params.len());
    for (pi, p) in params.into_iter().enumerate() {
        out.push(
            p.map_err(|e| LayoutError::Layout(format!("piece '{}': {e}", g.pieces[pi].name)))?,
        );
    }
    timings.push(("maps", t0.elapsed().as_secs_f64()));
    let mut side = (f64::INFINITY, 0.0f64);
    for (pi, l) in layouts.iter().enumerate() {
        let mut quads = 0u64;
        for p in &l.patches {
            quads += sizes.tiles[pi][p.sides[0][0] / 2] as u64
                * sizes.tiles[pi][p.sides[1][0] / 2] as u64;
            for s in &p.sides {
                let e = s[0] / 2;
                let q = edge_length(&l.arrangement, e) / sizes.tiles[pi][e] as f64;
                side = (side.0.min(q), side.1.max(q));
            }
        }
        pieces[pi].quads = quads;
    }
    let parameterization = Parameterization {
        method: "crossfield".into(),
        group: group.name,
        lattice: group.lattice,
        tile_mm,
        pieces: out,
    };
    Ok(CrossfieldResult {
        parameterization,
        report: CrossfieldReport {
            pieces,
            alignment,
            line_groups: sizes.groups,
            quad_side_mm: side,
            timings_s: timings,
        },
    })
}

/// Separatrices of every piece (a singularity-to-singularity separatrix traced from both ends
/// kept once), plus streamlines traced inward from every smooth segment joint that ends a seam
/// (the joint must be a patch corner on both sides of it, or the seam's tiles could not meet).
fn initial_lines(g: &Garment, fields: &[PieceCrossField]) -> Vec<Line> {
    let mut lines = Vec::new();
    for (pi, f) in fields.iter().enumerate() {
        for (k, s) in f.separatrices.iter().enumerate() {
            let duplicate = f.separatrices[..k].iter().any(|t| same_curve(s, t));
            if !duplicate {
                lines.push(Line { piece: pi, stream: s.clone(), origin: LineOrigin::Separatrix });
            }
        }
        let piece = &g.pieces[pi];
        let n = piece.boundary.len();
        for j in 0..n {
            let prev = (j + n - 1) % n;
            let on_seam = |seg: usize| g.seam_of(SegmentRef { piece: pi, segment: seg }).is_some();
            let is_corner = f.corners.iter().any(|c| c.segment == j);
            if is_corner || !(on_seam(j) || on_seam(prev)) {
                continue;
            }
            let p = piece.boundary[j].curve.start();
            let dir = inward_normal(g, SegmentRef { piece: pi, segment: j }, 0.0)
                + inward_normal(g, SegmentRef { piece: pi, segment: prev }, 1.0);
            let start = StreamEnd::Boundary { segment: j, s: 0.0 };
            if let Some(mut stream) = separatrix::trace_streamline(g, pi, f, p, start, dir) {
                stream.start = start;
                if let Some(first) = stream.points.first_mut() {
                    *first = p;
                }
                lines.push(Line { piece: pi, stream, origin: LineOrigin::Joint });
            }
        }
    }
    lines
}

/// True when two streamlines join the same two singularities along (nearly) the same path.
fn same_curve(a: &piece_field::Streamline, b: &piece_field::Streamline) -> bool {
    let ends = |s: &piece_field::Streamline| (s.start, s.end);
    let (a0, a1) = ends(a);
    let (b0, b1) = ends(b);
    if !(matches!(a1, StreamEnd::Singularity(_)) && matches!(a0, StreamEnd::Singularity(_))) {
        return false;
    }
    if !((a0 == b1 && a1 == b0) || (a0 == b0 && a1 == b1)) {
        return false;
    }
    let mid = |s: &piece_field::Streamline| s.points[s.points.len() / 2];
    let d = b.points.iter().map(|p| (*p - mid(a)).hypot()).fold(f64::INFINITY, f64::min);
    d < 2.0
}

/// The subdivision of piece `pi` by its lines.
fn piece_arrangement(
    g: &Garment,
    pi: usize,
    f: &PieceCrossField,
    lines: &[Line],
) -> arrangement::Arrangement {
    let piece = &g.pieces[pi];
    let n = piece.boundary.len();
    let node = |e: StreamEnd| -> Option<BoundaryNode> {
        match e {
            StreamEnd::Boundary { segment, s } => {
                if s >= 1.0 - continuation::END_SNAP_S {
                    Some(BoundaryNode { segment: (segment + 1) % n, s: 0.0 })
                } else if s <= continuation::END_SNAP_S {
                    Some(BoundaryNode { segment, s: 0.0 })
                } else {
                    Some(BoundaryNode { segment, s })
                }
            }
            StreamEnd::Corner(i) => {
                f.corners.get(i).map(|c| BoundaryNode { segment: c.segment, s: 0.0 })
            }
            StreamEnd::Singularity(_) => None,
        }
    };
    let mut nodes: Vec<BoundaryNode> =
        f.corners.iter().map(|c| BoundaryNode { segment: c.segment, s: 0.0 }).collect();
    for j in 0..n {
        let prev = (j + n - 1) % n;
        let on_seam = |seg: usize| g.seam_of(SegmentRef { piece: pi, segment: seg }).is_some();
        if on_seam(j) || on_seam(prev) {
            nodes.push(BoundaryNode { segment: j, s: 0.0 });
        }
    }
    if nodes.is_empty() {
        nodes.push(BoundaryNode { segment: 0, s: 0.0 });
    }
    let inputs: Vec<LineInput> = lines
        .iter()
        .filter(|l| l.piece == pi)
        .map(|l| {
            let mut points = l.stream.points.clone();
            let (start, end) = (node(l.stream.start), node(l.stream.end));
            let at = |e: StreamEnd, nd: Option<BoundaryNode>| match (e, nd) {
                (_, Some(b)) => Some(
                    piece.boundary[b.segment]
                        .curve
                        .point_at_normalized_arclen(b.s, ARCLEN_ACCURACY_MM),
                ),
                (StreamEnd::Singularity(i), None) => f.singularities.get(i).map(|s| s.point),
                _ => None,
            };
            if let (Some(p), Some(first)) = (at(l.stream.start, start), points.first_mut()) {
                *first = p;
            }
            if let (Some(p), Some(last)) = (at(l.stream.end, end), points.last_mut()) {
                *last = p;
            }
            LineInput { points, start, end }
        })
        .collect();
    let samples: Vec<usize> =
        piece.boundary.iter().map(|s| ((s.length() / 0.5).ceil() as usize).max(1)).collect();
    build_arrangement(
        n,
        &|seg, s| piece.boundary[seg].curve.point_at_normalized_arclen(s, ARCLEN_ACCURACY_MM),
        &nodes,
        &inputs,
        &|seg| samples[seg],
    )
}
