//! Line groups and integer sizes (thesis 6.5): opposite sides of every patch must hold the same
//! number of tiles, and so must the two sides of every seam piece. Union–find over the
//! subdivision's edges joins them; each group gets one integer ≥ 1 from its edges' lengths and
//! `tile_mm` ([`SizeRule`]: the thesis's mean or maximum, or — the default — the integer that
//! keeps every edge's tiles closest to square in ratio); a short group may then take 0.
//!
//! Invariant of the result: no patch has both sizes 0; `tiles[piece][edge]` is equal on both
//! edges of every patch's opposite sides and on the two sides of every seam edge pair.

use super::arrangement::{Arrangement, EdgeKind};
use super::patches::Patch;
use crate::union_find::UnionFind;
use unseam_garment::{Garment, SegmentRef};

/// How a line group's integer length is chosen from its edges' lengths.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SizeRule {
    /// round(mean length / tile_mm), at least 1 (the thesis's "average").
    Mean,
    /// round(max length / tile_mm), at least 1.
    Max,
    /// The integer n ≥ 1 minimising Σ_e L_e · ln²(n · tile_mm / L_e): every edge's tiles as close
    /// to square as the group allows *in ratio*, longer edges weighing more — a group joining a
    /// 30 mm and a 300 mm edge is not sized by their mean alone. The default: on the five
    /// GarmentCode garments (p4g, 60 mm) it gives conformal p95 2.19 on average against 2.32 for
    /// `Mean` and 2.60 for `Max`, and scale medians closer to 1 on every garment.
    #[default]
    Balanced,
}

/// The integer n ≥ 1 minimising Σ L · ln²(n · tile / L) over the group's edge lengths.
fn balanced_size(lengths: &[f64], tile_mm: f64) -> u32 {
    let cost = |n: f64| -> f64 {
        lengths.iter().filter(|&&l| l > 0.0).map(|&l| l * (n * tile_mm / l).ln().powi(2)).sum()
    };
    let total: f64 = lengths.iter().filter(|&&l| l > 0.0).sum();
    if total <= 0.0 {
        return 1;
    }
    let log_mean = lengths.iter().filter(|&&l| l > 0.0).map(|&l| l * l.ln()).sum::<f64>() / total;
    let best = log_mean.exp() / tile_mm;
    let lo = best.floor().max(1.0);
    let hi = best.ceil().max(1.0);
    (if cost(lo) <= cost(hi) { lo } else { hi }) as u32
}

/// One piece's subdivision and its four-sided patches.
#[derive(Debug, Clone, PartialEq)]
pub struct PieceLayout {
    /// The subdivision.
    pub arrangement: Arrangement,
    /// Its four-sided patches.
    pub patches: Vec<Patch>,
}

/// Integer lengths of every edge, and the groups.
#[derive(Debug, Clone, PartialEq)]
pub struct Sizes {
    /// Tiles along each edge: `tiles[piece][edge]`.
    pub tiles: Vec<Vec<u32>>,
    /// Line group of each edge: `group[piece][edge]`.
    pub group: Vec<Vec<usize>>,
    /// Number of line groups.
    pub groups: usize,
    /// Tiles along each edge by the thesis's rule alone (every group ≥ 1), for comparison.
    pub tiles_thesis: Vec<Vec<u32>>,
    /// Groups collapsed to zero tiles.
    pub collapsed: usize,
}

/// Largest fraction of a piece's area that collapsed patches may cover (their print is smeared
/// along a grid line).
pub const MAX_COLLAPSED_AREA: f64 = 0.03;

/// Area of a face (a cycle of half-edges), mm².
fn face_area(arr: &Arrangement, face: &[usize]) -> f64 {
    let mut twice = 0.0;
    for &h in face {
        for w in arr.half_edge_points(h).windows(2) {
            twice += w[0].to_vec2().cross(w[1].to_vec2());
        }
    }
    0.5 * twice
}

/// Length of an edge's polyline, mm.
pub fn edge_length(arr: &Arrangement, e: usize) -> f64 {
    arr.edges[e].points.windows(2).map(|w| (w[1] - w[0]).hypot()).sum()
}

/// The boundary edge of `layout` on segment `r.segment` spanning normalised arclengths
/// (s0, s1) (in either order), if there is one.
fn boundary_edge(arr: &Arrangement, segment: usize, s0: f64, s1: f64) -> Option<usize> {
    let (lo, hi) = (s0.min(s1), s0.max(s1));
    arr.edges.iter().position(|e| {
        e.kind == EdgeKind::Boundary { segment }
            && (e.boundary_s.0 - lo).abs() < 1e-9
            && (e.boundary_s.1 - hi).abs() < 1e-9
    })
}

/// Join opposite patch sides and seam edge pairs, and size every group. Errors name the patch
/// side or seam that cannot be joined.
pub fn line_groups(
    g: &Garment,
    layouts: &[PieceLayout],
    tile_mm: f64,
    rule: SizeRule,
    collapse: bool,
) -> Result<Sizes, String> {
    let edges = GlobalEdges::new(layouts);
    let mut uf = UnionFind::new(edges.total);
    join_patch_sides(g, layouts, &edges, &mut uf)?;
    join_seam_edges(g, layouts, &edges, &mut uf)?;
    let (group, lengths) = number_groups(layouts, &edges, &mut uf);
    let agg: Vec<f64> = lengths
        .iter()
        .map(|ls| match rule {
            SizeRule::Mean => ls.iter().sum::<f64>() / ls.len() as f64,
            SizeRule::Max => ls.iter().copied().fold(0.0, f64::max),
            SizeRule::Balanced => ls.iter().sum::<f64>() / ls.len() as f64,
        })
        .collect();
    let mut size: Vec<u32> = match rule {
        SizeRule::Balanced => lengths.iter().map(|ls| balanced_size(ls, tile_mm)).collect(),
        _ => agg.iter().map(|a| ((a / tile_mm).round() as u32).max(1)).collect(),
    };
    let thesis = size.clone();
    if collapse {
        let uses = PatchUses::new(layouts, &group);
        collapse_slivers(&mut size, &agg, &lengths, &uses, tile_mm);
    }
    let tiles = group.iter().map(|gs| gs.iter().map(|&id| size[id]).collect()).collect();
    let tiles_thesis = group.iter().map(|gs| gs.iter().map(|&id| thesis[id]).collect()).collect();
    let collapsed = size.iter().filter(|&&n| n == 0).count();
    Ok(Sizes { tiles, group, groups: lengths.len(), tiles_thesis, collapsed })
}

/// Every piece's edges numbered garment-wide: piece `pi`'s edge `e` is `offset[pi] + e`.
struct GlobalEdges {
    offset: Vec<usize>,
    total: usize,
}

impl GlobalEdges {
    fn new(layouts: &[PieceLayout]) -> GlobalEdges {
        let offset: Vec<usize> = layouts
            .iter()
            .scan(0, |acc, l| {
                let o = *acc;
                *acc += l.arrangement.edges.len();
                Some(o)
            })
            .collect();
        let total: usize = layouts.iter().map(|l| l.arrangement.edges.len()).sum();
        GlobalEdges { offset, total }
    }
}

/// Opposite sides of every patch hold the same number of tiles.
fn join_patch_sides(
    g: &Garment,
    layouts: &[PieceLayout],
    edges: &GlobalEdges,
    uf: &mut UnionFind,
) -> Result<(), String> {
    let offset = &edges.offset;
    for (pi, l) in layouts.iter().enumerate() {
        for p in &l.patches {
            for (a, b) in [(0, 2), (1, 3)] {
                let (sa, sb) = (&p.sides[a], &p.sides[b]);
                if sa.len() > 1 || sb.len() > 1 {
                    return Err(format!(
                        "piece '{}': patch {} has a side made of several edges (a T-junction)",
                        g.pieces[pi].name, p.face
                    ));
                }
                // A degenerate (empty) side takes its opposite side's count: nothing to join.
                if let (Some(ea), Some(eb)) = (sa.first(), sb.first()) {
                    uf.union(offset[pi] + ea / 2, offset[pi] + eb / 2);
                }
            }
        }
    }
    Ok(())
}

/// The two sides of every seam edge pair hold the same number of tiles.
fn join_seam_edges(
    g: &Garment,
    layouts: &[PieceLayout],
    edges: &GlobalEdges,
    uf: &mut UnionFind,
) -> Result<(), String> {
    let offset = &edges.offset;
    for seam in &g.seams {
        let (a, b) = (seam.a, seam.b);
        let arr_a = &layouts[a.piece].arrangement;
        for (e, edge) in arr_a.edges.iter().enumerate() {
            if edge.kind != (EdgeKind::Boundary { segment: a.segment }) {
                continue;
            }
            let (s0, s1) = edge.boundary_s;
            if s1.is_nan() {
                return Err(format!(
                    "seam {} runs into the next segment without a vertex",
                    seam_name(g, a, b)
                ));
            }
            let arr_b = &layouts[b.piece].arrangement;
            match boundary_edge(arr_b, b.segment, seam.partner_param(s0), seam.partner_param(s1)) {
                Some(f) => uf.union(offset[a.piece] + e, offset[b.piece] + f),
                None => {
                    return Err(format!(
                        "seam {}: side a's patch edge at s = {s0:.4}..{s1:.4} has no partner on side b",
                        seam_name(g, a, b)
                    ));
                }
            }
        }
    }
    Ok(())
}

/// Group ids in first-seen order (`group[piece][edge]`) and every group's edge lengths.
fn number_groups(
    layouts: &[PieceLayout],
    edges: &GlobalEdges,
    uf: &mut UnionFind,
) -> (Vec<Vec<usize>>, Vec<Vec<f64>>) {
    let mut root_group = std::collections::BTreeMap::new();
    let mut group = Vec::with_capacity(layouts.len());
    let mut lengths: Vec<Vec<f64>> = Vec::new();
    for (pi, l) in layouts.iter().enumerate() {
        let mut gs = Vec::with_capacity(l.arrangement.edges.len());
        for e in 0..l.arrangement.edges.len() {
            let r = uf.find(edges.offset[pi] + e);
            let next = root_group.len();
            let id = *root_group.entry(r).or_insert(next);
            if id == lengths.len() {
                lengths.push(Vec::new());
            }
            lengths[id].push(edge_length(&l.arrangement, e));
            gs.push(id);
        }
        group.push(gs);
    }
    (group, lengths)
}

/// A patch's two size groups, its piece and area.
struct PatchUse {
    w: usize,
    h: usize,
    piece: usize,
    area: f64,
}

/// Every patch's use of the groups, and every piece's patch area (mm²).
struct PatchUses {
    uses: Vec<PatchUse>,
    piece_area: Vec<f64>,
}

impl PatchUses {
    fn new(layouts: &[PieceLayout], group: &[Vec<usize>]) -> PatchUses {
        let mut uses: Vec<PatchUse> = Vec::new();
        let mut piece_area = vec![0.0f64; layouts.len()];
        for (pi, l) in layouts.iter().enumerate() {
            for p in &l.patches {
                let area = face_area(&l.arrangement, &l.arrangement.faces[p.face]);
                piece_area[pi] += area;
                uses.push(PatchUse {
                    w: group[pi][p.sizing_edge(0) / 2],
                    h: group[pi][p.sizing_edge(1) / 2],
                    piece: pi,
                    area,
                });
            }
        }
        PatchUses { uses, piece_area }
    }
}

/// Beyond the thesis (ch. 7: "a quad cannot exceed the shortest patch edge"): a short group
/// (mean under half a tile, no edge over a tile) takes zero tiles, shortest first, unless that
/// would leave a patch with both sizes zero or smear more than [`MAX_COLLAPSED_AREA`] of any
/// piece. Its patches collapse onto a grid line: a sliver between two nearly parallel lines no
/// longer forces a row of squashed tiles on everything in its group.
fn collapse_slivers(
    size: &mut [u32],
    agg: &[f64],
    lengths: &[Vec<f64>],
    uses: &PatchUses,
    tile_mm: f64,
) {
    let n_pieces = uses.piece_area.len();
    let longest: Vec<f64> =
        lengths.iter().map(|ls| ls.iter().copied().fold(0.0, f64::max)).collect();
    let mut candidates: Vec<usize> =
        (0..agg.len()).filter(|&i| agg[i] < 0.5 * tile_mm && longest[i] < tile_mm).collect();
    candidates.sort_by(|&a, &b| agg[a].total_cmp(&agg[b]).then(a.cmp(&b)));
    let mut collapsed_area = vec![0.0f64; n_pieces];
    for c in candidates {
        let mut extra = vec![0.0f64; n_pieces];
        let allowed = uses.uses.iter().all(|u| {
            let other = if u.w == c {
                u.h
            } else if u.h == c {
                u.w
            } else {
                return true;
            };
            extra[u.piece] += u.area;
            other != c && size[other] > 0
        }) && (0..n_pieces).all(|pi| {
            extra[pi] == 0.0
                || collapsed_area[pi] + extra[pi] <= MAX_COLLAPSED_AREA * uses.piece_area[pi]
        });
        if allowed {
            size[c] = 0;
            for pi in 0..n_pieces {
                collapsed_area[pi] += extra[pi];
            }
        }
    }
}

fn seam_name(g: &Garment, a: SegmentRef, b: SegmentRef) -> String {
    format!("{}~{}", g.segment_name(a), g.segment_name(b))
}
