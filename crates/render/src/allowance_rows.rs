//! The seam-allowance lookup of a whole pixel row at once: for every pixel centre of the row that
//! no triangle covers, the nearest boundary edge within the reach — the same answer as
//! [`BoundaryEdges::nearest`] per pixel, computed edge by edge instead of pixel by pixel.
//!
//! Only the gaps of the row — the runs of pixels no triangle covers — are visited. Each
//! candidate edge (the edges listed for the grid row of cells the pixel row lies in) visits
//! only the x-range where the row crosses its capsule — the points within the reach of the
//! segment, a convex set, so its trace on a line is one interval: the union of the traces of the
//! two end discs and of the band between them. A pixel therefore costs the few edges really near
//! it, with no cell lookup and no per-pixel list, and the inner loop runs over contiguous memory.
//! This is a scan-line form of a distance transform restricted to the reach; no crate offers a
//! nearest-*segment* transform with the edge index and parameter the allowance needs, hence the
//! hand-written loop.
//!
//! Exactness: per pixel the arithmetic (t = clamp((p − a)·d · (1/|d|²), 0, 1), dist² = |p −
//! lerp(a, b, t)|²) and the tie rule (the first candidate within the reach is accepted, later ones only
//! when strictly nearer; candidates in increasing edge order, so ties keep the lowest index) are
//! those of `nearest`, and the intervals are computed for the reach plus one pixel, so every edge
//! within the reach visits the pixel: the result is bit-identical to `nearest` (tested on every
//! tshirt piece).

use crate::allowance::BoundaryEdges;
use unseam_canvas::{ceil_i64, floor_i64};
use unseam_geom::Point;

/// No edge within the reach (or the pixel is covered by a triangle).
pub(crate) const NONE: u32 = u32::MAX;

/// The nearest boundary edge of one pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Best {
    /// Index of the nearest edge, or [`NONE`].
    pub edge: u32,
    /// Parameter of the nearest point on that edge, in [0, 1].
    pub t: f64,
    /// Squared distance to it, pixels².
    pub dist_sq: f64,
}

/// The nearest boundary edge of every pixel of one row.
#[derive(Debug, Clone)]
pub(crate) struct RowNearest {
    /// Per pixel of the row.
    pub best: Vec<Best>,
}

impl RowNearest {
    /// Scratch for rows `w` pixels wide.
    pub fn new(w: usize) -> RowNearest {
        RowNearest { best: vec![Best { edge: NONE, t: 0.0, dist_sq: 0.0 }; w] }
    }

    /// Fill in the row of pixel centres at height `py` for the pixels of `gaps` (sorted,
    /// disjoint half-open runs `lo .. hi` that no triangle covers); the other pixels are left
    /// untouched and must not be read.
    pub fn scan(&mut self, boundary: &BoundaryEdges, py: f64, gaps: &[(usize, usize)]) {
        let w = self.best.len();
        let reach = boundary.reach_px;
        let reach_sq = reach * reach;
        for &(lo, hi) in gaps {
            self.best[lo..hi].fill(Best { edge: NONE, t: 0.0, dist_sq: reach_sq });
        }
        if w == 0 || gaps.is_empty() || py < 0.0 || boundary.row_edges.is_empty() {
            return;
        }
        let cy = ((py / boundary.cell_px) as usize).min(boundary.row_edges.len() - 1);
        for &k in &boundary.row_edges[cy] {
            let e = &boundary.edges[k as usize];
            let Some((lo, hi)) = capsule_trace(e.a, e.b, py, reach + 1.0) else {
                continue;
            };
            // Pixels whose centre i + ½ lies in [lo, hi].
            let i0 = ceil_i64(lo - 0.5).max(0);
            let i1 = floor_i64(hi - 0.5).min(w as i64 - 1);
            if i1 < i0 {
                continue;
            }
            let (i0, i1) = (i0 as usize, i1 as usize + 1);
            let d = e.b - e.a;
            let inv_len_sq = 1.0 / d.hypot2();
            // The gaps overlapping i0 .. i1: skip those ending before i0.
            let first = gaps.partition_point(|g| g.1 <= i0);
            for &(g0, g1) in gaps[first..].iter().take_while(|g| g.0 < i1) {
                let (a, b) = (g0.max(i0), g1.min(i1));
                for (i, best) in (a..).zip(&mut self.best[a..b]) {
                    let p = Point::new(i as f64 + 0.5, py);
                    let t = ((p - e.a).dot(d) * inv_len_sq).clamp(0.0, 1.0);
                    let dist_sq = (p - e.a.lerp(e.b, t)).hypot2();
                    if dist_sq < best.dist_sq || (best.edge == NONE && dist_sq <= best.dist_sq) {
                        *best = Best { edge: k, t, dist_sq };
                    }
                }
            }
        }
    }
}

/// The x-interval where the line y = `py` meets the capsule of radius `r` about segment a–b, or
/// None if it misses it.
fn capsule_trace(a: Point, b: Point, py: f64, r: f64) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in [a, b] {
        let dy = py - c.y;
        if dy.abs() <= r {
            let half = (r * r - dy * dy).sqrt();
            lo = lo.min(c.x - half);
            hi = hi.max(c.x + half);
        }
    }
    // The band: 0 ≤ (p − a)·d ≤ |d|² and |(p − a) × d| ≤ r·|d|, each linear in x along the row.
    let d = b - a;
    let len_sq = d.hypot2();
    let oy = py - a.y;
    let band = slab(d.x, oy * d.y, 0.0, len_sq)
        .zip(slab(d.y, -oy * d.x, -r * len_sq.sqrt(), r * len_sq.sqrt()))
        .map(|((l1, h1), (l2, h2))| (l1.max(l2), h1.min(h2)))
        .filter(|(l, h)| l <= h);
    if let Some((l, h)) = band {
        lo = lo.min(a.x + l);
        hi = hi.max(a.x + h);
    }
    (lo <= hi).then_some((lo, hi))
}

/// The offsets u = x − a.x with lo ≤ s·u + c ≤ hi (all of them when s = 0 and c is in range).
fn slab(s: f64, c: f64, lo: f64, hi: f64) -> Option<(f64, f64)> {
    if s == 0.0 {
        return (lo <= c && c <= hi).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let (u1, u2) = ((lo - c) / s, (hi - c) / s);
    Some((u1.min(u2), u1.max(u2)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::prepared::{RasterOptions, prepare_piece};

    #[test]
    fn capsule_trace_of_a_horizontal_and_a_slanted_edge() {
        let (a, b) = (Point::new(10.0, 10.0), Point::new(30.0, 10.0));
        // Through the axis: the whole segment plus r on both ends.
        assert_eq!(capsule_trace(a, b, 10.0, 5.0), Some((5.0, 35.0)));
        // 3 above: the band spans the segment, the end discs add 4.
        assert_eq!(capsule_trace(a, b, 13.0, 5.0), Some((6.0, 34.0)));
        assert_eq!(capsule_trace(a, b, 15.5, 5.0), None);
        let (lo, hi) =
            capsule_trace(Point::new(0.0, 0.0), Point::new(10.0, 10.0), 5.0, 1.0).expect("hit");
        let s2 = 2f64.sqrt();
        assert!((lo - (5.0 - s2)).abs() < 1e-12 && (hi - (5.0 + s2)).abs() < 1e-12);
    }

    /// Every pixel of every tshirt piece at 100 dpi gets exactly the per-pixel query's answer.
    #[test]
    fn row_scan_equals_the_per_pixel_query_on_the_tshirt() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/data/garmentcode/tshirt.json");
        let g = unseam_garment::load_garment(&path).expect("tshirt loads").garment;
        let mesh =
            unseam_mesh::mesh_garment(&g, &unseam_mesh::MeshOptions::default()).expect("mesh");
        let group = unseam_wallpaper::Group::new(unseam_wallpaper::GroupName::P6m);
        let param = unseam_methods::stages::naive(&g, &mesh, &group, 60.0).expect("naive");
        let opts = RasterOptions { dpi: 100.0, ..RasterOptions::default() };
        let mut allowance_px = 0;
        for (gp, pp) in g.pieces.iter().zip(param.pieces()) {
            let p = prepare_piece(pp, gp.bounding_box(), &opts).expect("prepared");
            let w = p.frame.width_px as usize;
            let mut row = RowNearest::new(w);
            // Gaps of 6 pixels between covered ones, to check that only gaps are visited.
            let gaps: Vec<(usize, usize)> =
                (0..w.div_ceil(7)).map(|g| (7 * g, (7 * g + 6).min(w))).collect();
            for j in 0..p.frame.height_px {
                let py = j as f64 + 0.5;
                row.best.fill(Best { edge: 7, t: 0.5, dist_sq: -1.0 });
                row.scan(&p.boundary, py, &gaps);
                for (i, &b) in row.best.iter().enumerate() {
                    if i % 7 == 6 {
                        assert_eq!(b.dist_sq, -1.0, "covered pixel ({i}, {j}) written");
                        continue;
                    }
                    let want = p.boundary.nearest(Point::new(i as f64 + 0.5, py));
                    let got = (b.edge != NONE).then(|| crate::Nearest {
                        edge: b.edge,
                        t: b.t,
                        dist: b.dist_sq.sqrt(),
                    });
                    assert_eq!(got, want, "piece {} pixel ({i}, {j})", p.name);
                    allowance_px += got.is_some() as usize;
                }
            }
        }
        assert!(allowance_px > 100_000, "only {allowance_px} pixels near a boundary");
    }
}
