//! A uniform grid over axis-aligned boxes, for nearest-edge and point-in-triangle queries.
//!
//! Items (mesh edges or triangles) are binned into every cell their bounding box overlaps;
//! the cell size is chosen from the mean item size so that a cell holds O(1) items on a
//! quality mesh. Queries therefore cost O(1) expected instead of a scan over all items.
//! (A hand-written grid, because the metrics must not reuse the method's or the mesher's
//! spatial structures — independence — and a grid is twenty lines; no kd-tree crate is needed.)

use unseam_geom::{Point, Rect};

/// Items binned by the cells of a uniform grid.
#[derive(Debug, Clone)]
pub struct Grid {
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    /// `start[c]..start[c + 1]` indexes `items` for cell c (compressed rows).
    start: Vec<usize>,
    items: Vec<u32>,
}

impl Grid {
    /// Bin items given by their bounding boxes.
    pub fn new(boxes: &[Rect]) -> Grid {
        let mut bounds: Option<Rect> = None;
        let mut size_sum = 0.0;
        for b in boxes {
            bounds = Some(bounds.map_or(*b, |r| r.union(*b)));
            size_sum += b.width().max(b.height());
        }
        let bounds = bounds.unwrap_or_default();
        let mean = if boxes.is_empty() { 1.0 } else { size_sum / boxes.len() as f64 };
        let extent = bounds.width().max(bounds.height()).max(1e-9);
        // At least the mean item size, and at most ~2√n cells along the longer side, so the
        // grid has O(n) cells whatever the items' sizes.
        let cell = mean.max(extent / (2.0 * (boxes.len() as f64).sqrt() + 1.0)).max(1e-9);
        let nx = ((bounds.width() / cell).floor() as usize + 1).max(1);
        let ny = ((bounds.height() / cell).floor() as usize + 1).max(1);
        let mut grid = Grid {
            origin: bounds.origin(),
            cell,
            nx,
            ny,
            start: vec![0; nx * ny + 1],
            items: vec![],
        };
        // Two passes (count, then fill) give the compressed rows without per-cell vectors.
        for b in boxes {
            let (x0, y0, x1, y1) = grid.cell_range(b);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    grid.start[y * nx + x + 1] += 1;
                }
            }
        }
        for c in 0..nx * ny {
            grid.start[c + 1] += grid.start[c];
        }
        let mut fill = grid.start.clone();
        grid.items = vec![0; grid.start[nx * ny]];
        for (i, b) in boxes.iter().enumerate() {
            let (x0, y0, x1, y1) = grid.cell_range(b);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = y * nx + x;
                    grid.items[fill[c]] = i as u32;
                    fill[c] += 1;
                }
            }
        }
        grid
    }

    fn cell_of(&self, p: Point) -> (usize, usize) {
        let fx = ((p.x - self.origin.x) / self.cell).floor();
        let fy = ((p.y - self.origin.y) / self.cell).floor();
        // Clamping puts an outside point into the nearest boundary cell; NaN goes to cell 0.
        let cx = if fx.is_nan() { 0.0 } else { fx.clamp(0.0, (self.nx - 1) as f64) };
        let cy = if fy.is_nan() { 0.0 } else { fy.clamp(0.0, (self.ny - 1) as f64) };
        (cx as usize, cy as usize)
    }

    fn cell_range(&self, b: &Rect) -> (usize, usize, usize, usize) {
        let (x0, y0) = self.cell_of(Point::new(b.x0, b.y0));
        let (x1, y1) = self.cell_of(Point::new(b.x1, b.y1));
        (x0, y0, x1, y1)
    }

    /// Items in the cell containing `p` (or the nearest cell when `p` is outside).
    pub fn at(&self, p: Point) -> &[u32] {
        let (x, y) = self.cell_of(p);
        let c = y * self.nx + x;
        &self.items[self.start[c]..self.start[c + 1]]
    }

    /// The item minimising `dist(item)` (a Euclidean distance from `p` to the item), with that
    /// distance; ties go to the lowest item index, so the answer is deterministic.
    ///
    /// Rings of cells around p's cell are searched outwards. Every point of a cell in ring
    /// k + 1 is at least k·cell from p (p lies in its own cell, or — when outside the grid —
    /// is farther from every grid point than its projection onto the grid, which lies in its
    /// cell), so the search stops once the best distance is ≤ k·cell.
    pub fn nearest(&self, p: Point, mut dist: impl FnMut(u32) -> f64) -> Option<(u32, f64)> {
        let (cx, cy) = self.cell_of(p);
        let mut best: Option<(u32, f64)> = None;
        let max_ring = self.nx.max(self.ny);
        for k in 0..=max_ring {
            let (x0, x1) = (cx.saturating_sub(k), (cx + k).min(self.nx - 1));
            let (y0, y1) = (cy.saturating_sub(k), (cy + k).min(self.ny - 1));
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let on_ring = x.abs_diff(cx) == k || y.abs_diff(cy) == k;
                    if !on_ring {
                        continue;
                    }
                    let c = y * self.nx + x;
                    for &i in &self.items[self.start[c]..self.start[c + 1]] {
                        let d = dist(i);
                        let better = match best {
                            None => true,
                            Some((bi, bd)) => d < bd || (d == bd && i < bi),
                        };
                        if better {
                            best = Some((i, d));
                        }
                    }
                }
            }
            if let Some((_, d)) = best {
                if d <= k as f64 * self.cell {
                    break;
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_matches_a_scan() {
        let pts: Vec<Point> = (0..200)
            .map(|i| Point::new((i * 37 % 101) as f64, (i * 53 % 89) as f64 * 0.7))
            .collect();
        let boxes: Vec<Rect> = pts.iter().map(|p| Rect::from_points(*p, *p)).collect();
        let grid = Grid::new(&boxes);
        for q in [Point::new(3.3, 4.4), Point::new(-50.0, 20.0), Point::new(60.0, 500.0)] {
            let (i, d) = grid.nearest(q, |i| (pts[i as usize] - q).hypot()).unwrap_or((0, -1.0));
            let scan = pts.iter().map(|p| (*p - q).hypot()).fold(f64::INFINITY, f64::min);
            assert_eq!(d, scan, "query {q:?} found item {i}");
        }
    }
}
