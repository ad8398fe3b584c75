//! Continuity of the print *inside* a piece, across mesh edges where the two triangles carry
//! different pattern points for the vertices they share (cuts: sixfold's per-triangle tiles,
//! crossfield's patch boundaries). Computed from the parameterization alone: the interior edges
//! are those of the piece's [`Topology`](unseam_param::Topology).
//!
//! For an interior edge (v0, v1) with triangles t and t′: the element g of the group that best
//! aligns t′'s pattern point with t's at a generic point of the edge (fraction 0.2917 from v0, so
//! it does not sit on a rotation centre or mirror, where the best element is ambiguous) is chosen
//! by `Group::nearest_element`; the mismatch is max over v0, v1 of |uv_t(v) − g(uv_t′(v))|, in mm
//! of printed fabric (× tile_mm). Since both maps are affine along the edge, the mismatch along
//! the whole edge is at most the larger of its two end values.

use unseam_param::PieceParam;
use unseam_wallpaper::Group;

/// Cut figures of one piece.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CutContinuity {
    /// Interior edges whose two triangles carry different pattern points.
    pub cut_edges: usize,
    /// Largest mismatch modulo the group across those edges, mm.
    pub c0_max_mm: f64,
}

/// Measure the cuts of one piece.
pub fn cut_continuity(piece: &PieceParam, group: &Group, tile_mm: f64) -> CutContinuity {
    let mut out = CutContinuity::default();
    for edge in piece.topology().interior() {
        let ([t0, t1], [c0, c1]) = (edge.triangles, edge.corners);
        let (uv0, uv1) = (piece.uv()[t0 as usize], piece.uv()[t1 as usize]);
        let (u0, u1) = (uv0[c0[0] as usize], uv0[c0[1] as usize]);
        let (w0, w1) = (uv1[c1[0] as usize], uv1[c1[1] as usize]);
        if (u0 - w0).hypot() < 1e-12 && (u1 - w1).hypot() < 1e-12 {
            continue;
        }
        out.cut_edges += 1;
        let t = 0.2917;
        let (g, _) = group.nearest_element(u0.lerp(u1, t), w0.lerp(w1, t));
        let d = (u0 - g.apply(w0)).hypot().max((u1 - g.apply(w1)).hypot()) * tile_mm;
        out.c0_max_mm = out.c0_max_mm.max(d);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use unseam_geom::Point;
    use unseam_wallpaper::GroupName;

    fn two_triangles(uv2: [Point; 3]) -> PieceParam {
        PieceParam::new(
            "p",
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(0.0, 1.0),
                Point::new(1.0, 1.0),
            ],
            vec![[0, 1, 2], [1, 3, 2]],
            vec![[Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(0.0, 1.0)], uv2],
        )
        .expect("valid")
    }

    #[test]
    fn a_quarter_turn_about_a_lattice_point_is_continuous_under_p4_and_a_shift_is_not() {
        let g = Group::new(GroupName::P4);
        // Triangle 2's pattern points rotated by 90° about the origin: same print.
        let rot = |p: Point| Point::new(-p.y, p.x);
        let same = two_triangles(
            [Point::new(1.0, 0.0), Point::new(1.0, 1.0), Point::new(0.0, 1.0)].map(rot),
        );
        let c = cut_continuity(&same, &g, 60.0);
        assert_eq!(c.cut_edges, 1);
        assert!(c.c0_max_mm < 1e-9, "{c:?}");
        // Shifted by a fifth of a tile: 12 mm off.
        let shift = |p: Point| Point::new(p.x + 0.2, p.y);
        let off = two_triangles(
            [Point::new(1.0, 0.0), Point::new(1.0, 1.0), Point::new(0.0, 1.0)].map(shift),
        );
        let c = cut_continuity(&off, &g, 60.0);
        assert!((c.c0_max_mm - 12.0).abs() < 1e-9, "{c:?}");
    }
}
