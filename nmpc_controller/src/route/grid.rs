//! A uniform grid over the obstacles (compressed rows, built once per request): which discs and
//! bridges may meet a box or a segment, so that a visibility test costs the cells a segment
//! crosses instead of every obstacle. About `4 n + 16` cells (at most three times that) for `n`
//! items, so its memory is bounded by the request's circle count.

use super::geometry::P2;

/// Items (by index) registered in the cells their bounding boxes overlap.
#[derive(Debug)]
pub struct Grid {
    origin: P2,
    cell_m: f64,
    nx: usize,
    ny: usize,
    /// `start[c]..start[c + 1]` indexes `items` for cell `c`.
    start: Vec<u32>,
    items: Vec<u32>,
    /// Per item: the query stamp that last reported it (dedupes items spanning many cells).
    seen: Vec<u32>,
    stamp: u32,
}

impl Grid {
    /// A grid holding every item `i` in the cells its box `boxes[i]` = `[xmin, xmax, ymin, ymax]`
    /// overlaps; `typical_m` is a typical item size (the cell is not made smaller).
    pub fn new(boxes: &[[f64; 4]], typical_m: f64) -> Self {
        let mut lo = [f64::INFINITY; 2];
        let mut hi = [f64::NEG_INFINITY; 2];
        for b in boxes {
            lo = [lo[0].min(b[0]), lo[1].min(b[2])];
            hi = [hi[0].max(b[1]), hi[1].max(b[3])];
        }
        if boxes.is_empty() {
            lo = [0.0, 0.0];
            hi = [1.0, 1.0];
        }
        let w = (hi[0] - lo[0]).max(1e-9);
        let h = (hi[1] - lo[1]).max(1e-9);
        let max_cells = (4 * boxes.len() + 16) as f64;
        let cell_m = typical_m
            .max((w * h / max_cells).sqrt())
            .max(w.max(h) / max_cells)
            .max(1e-9);
        let nx = ((w / cell_m).ceil() as usize).clamp(1, max_cells as usize);
        let ny = ((h / cell_m).ceil() as usize).clamp(1, max_cells as usize);
        let mut g = Self {
            origin: lo,
            cell_m,
            nx,
            ny,
            start: vec![0; nx * ny + 1],
            items: Vec::new(),
            seen: vec![0; boxes.len()],
            stamp: 0,
        };
        // Two passes: count per cell, then fill.
        for b in boxes {
            let (x0, x1, y0, y1) = g.cell_range(b);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    g.start[iy * nx + ix + 1] += 1;
                }
            }
        }
        for c in 0..nx * ny {
            g.start[c + 1] += g.start[c];
        }
        let mut fill = g.start.clone();
        g.items = vec![0; g.start[nx * ny] as usize];
        for (i, b) in boxes.iter().enumerate() {
            let (x0, x1, y0, y1) = g.cell_range(b);
            for iy in y0..=y1 {
                for ix in x0..=x1 {
                    let c = iy * nx + ix;
                    g.items[fill[c] as usize] = i as u32;
                    fill[c] += 1;
                }
            }
        }
        g
    }

    fn cell_of(&self, v: f64, o: f64, n: usize) -> usize {
        let k = ((v - o) / self.cell_m).floor();
        if k.is_nan() || k < 0.0 {
            0
        } else {
            (k as usize).min(n - 1)
        }
    }

    fn cell_range(&self, b: &[f64; 4]) -> (usize, usize, usize, usize) {
        (
            self.cell_of(b[0], self.origin[0], self.nx),
            self.cell_of(b[1], self.origin[0], self.nx),
            self.cell_of(b[2], self.origin[1], self.ny),
            self.cell_of(b[3], self.origin[1], self.ny),
        )
    }

    fn next_stamp(&mut self) {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.seen.iter_mut().for_each(|s| *s = 0);
            self.stamp = 1;
        }
    }

    fn visit_cell(&mut self, c: usize, f: &mut impl FnMut(usize) -> bool) -> bool {
        for k in self.start[c] as usize..self.start[c + 1] as usize {
            let i = self.items[k] as usize;
            if self.seen[i] != self.stamp {
                self.seen[i] = self.stamp;
                if !f(i) {
                    return false;
                }
            }
        }
        true
    }

    /// Calls `f` once for every item registered in a cell the box overlaps; stops early (and
    /// returns false) when `f` returns false.
    pub fn query_box(&mut self, b: [f64; 4], mut f: impl FnMut(usize) -> bool) -> bool {
        self.next_stamp();
        if b[1] < self.origin[0]
            || b[3] < self.origin[1]
            || b[0] > self.origin[0] + self.cell_m * self.nx as f64
            || b[2] > self.origin[1] + self.cell_m * self.ny as f64
        {
            return true;
        }
        let (x0, x1, y0, y1) = self.cell_range(&b);
        for iy in y0..=y1 {
            for ix in x0..=x1 {
                if !self.visit_cell(iy * self.nx + ix, &mut f) {
                    return false;
                }
            }
        }
        true
    }

    /// Calls `f` once for every item registered in a cell the segment `a`-`b` passes through
    /// (a superset of the items whose boxes it meets); stops early (and returns false) when `f`
    /// returns false.
    pub fn query_segment(&mut self, a: P2, b: P2, mut f: impl FnMut(usize) -> bool) -> bool {
        self.next_stamp();
        // Clip to the grid box (Liang-Barsky), slightly enlarged.
        let d = [b[0] - a[0], b[1] - a[1]];
        let pad = 1e-9 * self.cell_m;
        let lo = [self.origin[0] - pad, self.origin[1] - pad];
        let hi = [
            self.origin[0] + self.cell_m * self.nx as f64 + pad,
            self.origin[1] + self.cell_m * self.ny as f64 + pad,
        ];
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for k in 0..2 {
            if d[k] == 0.0 {
                if a[k] < lo[k] || a[k] > hi[k] {
                    return true;
                }
            } else {
                let ta = (lo[k] - a[k]) / d[k];
                let tb = (hi[k] - a[k]) / d[k];
                t0 = t0.max(ta.min(tb));
                t1 = t1.min(ta.max(tb));
            }
        }
        if t0 > t1 {
            return true;
        }
        let p = [a[0] + t0 * d[0], a[1] + t0 * d[1]];
        let mut ix = self.cell_of(p[0], self.origin[0], self.nx) as i64;
        let mut iy = self.cell_of(p[1], self.origin[1], self.ny) as i64;
        let step = |dk: f64| if dk > 0.0 { 1i64 } else { -1 };
        let (sx, sy) = (step(d[0]), step(d[1]));
        // Parameter of the next vertical / horizontal cell boundary, and the step between them.
        let boundary = |i: i64, s: i64, o: f64, ak: f64, dk: f64| -> (f64, f64) {
            if dk == 0.0 {
                return (f64::INFINITY, f64::INFINITY);
            }
            let edge = o + self.cell_m * (if s > 0 { i + 1 } else { i }) as f64;
            ((edge - ak) / dk, self.cell_m / dk.abs())
        };
        let (mut tx, dtx) = boundary(ix, sx, self.origin[0], a[0], d[0]);
        let (mut ty, dty) = boundary(iy, sy, self.origin[1], a[1], d[1]);
        let max_steps = self.nx + self.ny + 2;
        for _ in 0..max_steps {
            let c = iy as usize * self.nx + ix as usize;
            if !self.visit_cell(c, &mut f) {
                return false;
            }
            if tx.min(ty) > t1 {
                break;
            }
            if tx < ty {
                ix += sx;
                tx += dtx;
            } else {
                iy += sy;
                ty += dty;
            }
            if ix < 0 || iy < 0 || ix >= self.nx as i64 || iy >= self.ny as i64 {
                break;
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute(boxes: &[[f64; 4]], a: P2, b: P2) -> Vec<usize> {
        // items whose box the segment meets (sampled finely)
        let mut out = Vec::new();
        for (i, bx) in boxes.iter().enumerate() {
            let hit = (0..=2000).any(|k| {
                let t = k as f64 / 2000.0;
                let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                p[0] >= bx[0] && p[0] <= bx[1] && p[1] >= bx[2] && p[1] <= bx[3]
            });
            if hit {
                out.push(i);
            }
        }
        out
    }

    #[test]
    fn segment_query_finds_every_box_it_crosses() {
        let mut boxes = Vec::new();
        for i in 0..10 {
            for j in 0..7 {
                let (x, y) = (i as f64 * 0.9, j as f64 * 1.1 - 2.0);
                boxes.push([x, x + 0.3, y, y + 0.2]);
            }
        }
        let mut g = Grid::new(&boxes, 0.3);
        let segs = [
            ([-1.0, -3.0], [9.5, 5.0]),
            ([4.0, -2.5], [4.1, 5.0]),
            ([9.9, 0.05], [-0.5, 0.05]),
            ([2.0, 1.0], [2.0, 1.0]),
            ([-5.0, -5.0], [-4.0, 20.0]),
        ];
        for (a, b) in segs {
            let mut found = Vec::new();
            g.query_segment(a, b, |i| {
                found.push(i);
                true
            });
            for i in brute(&boxes, a, b) {
                assert!(found.contains(&i), "{a:?}-{b:?} misses box {i}");
            }
        }
        let mut n = 0;
        g.query_box([0.0, 1.0, -2.0, -1.0], |_| {
            n += 1;
            true
        });
        assert!(n >= 2);
    }
}
