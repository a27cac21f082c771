//! The distance field of an occupancy grid: exact distances to the union of occupied cells at
//! the points of a lattice (the cell corners, refined `s` times), bilinear interpolation
//! between them for a continuous field with an analytic gradient, and exact queries
//! (clearance, swept disc) that use the lattice only to prune.
//!
//! Why the lattice distances are exact: the nearest point of an axis-aligned box to a point
//! `p` is `clamp(p, lo, hi)`, a lattice point when `p` and the box corners are lattice
//! points. So the distance from a lattice point to the union of occupied cells is its
//! distance to the nearest lattice point lying in a closed occupied cell — an integer
//! Euclidean distance transform of the lattice ([`super::squared_edt`]).

use super::distance_transform::{squared_edt, UNREACHED};
use super::OccupancyGrid;
use crate::geometry::{distance_point_aabb, distance_segment_aabb, Vec2};

/// Largest lattice (points) for the 2× refined one (maps up to about 512 × 512 cells);
/// larger maps use the cell corners, so the transform of a 1024 × 1024 map stays well under
/// 100 ms (docs/performance.md).
const REFINED_LIMIT: usize = 1_100_000;

/// An occupancy grid with its distance field.
#[derive(Clone, PartialEq)]
pub struct DistanceMap {
    grid: OccupancyGrid,
    /// Lattice points per cell side (1: cell corners; 2: corners, edge midpoints, centres).
    s: usize,
    /// Lattice size: `s·width + 1` × `s·height + 1`.
    lw: usize,
    lh: usize,
    /// Squared distances in lattice units, row-major, row 0 at the bottom.
    sq: Vec<u32>,
    any: bool,
}

impl core::fmt::Debug for DistanceMap {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "DistanceMap({:?}, lattice {}x{})", self.grid, self.lw, self.lh)
    }
}

impl DistanceMap {
    /// The field of `grid`, on the 2× refined lattice (spacing half a cell: a one-cell
    /// corridor keeps a positive distance on its centre line) when it stays under 1.1 million
    /// points, on the cell corners otherwise. Linear time; 4 bytes per lattice point.
    pub fn new(grid: OccupancyGrid) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let refined = (2 * w + 1) * (2 * h + 1) <= REFINED_LIMIT && w.max(h) <= 16_384;
        Self::with_subdivisions(grid, if refined { 2 } else { 1 })
    }

    /// The field on a lattice with `s` points per cell side (1 or 2).
    pub fn with_subdivisions(grid: OccupancyGrid, s: usize) -> Self {
        let s = s.clamp(1, 2);
        let (w, h) = (grid.width(), grid.height());
        let (lw, lh) = (s * w + 1, s * h + 1);
        let any = grid.cells().iter().any(|&o| o);
        // Lattice point (I, J) is at grid coordinates (I/s, J/s); it lies in the closed cells
        // i = floor(I/s) and, on a cell boundary, i − 1 (likewise j).
        let cells = grid.cells();
        let sq = squared_edt(lw, lh, |li, lj| {
            let (ci, cj) = (li / s, lj / s);
            let on_x = li % s == 0;
            let on_y = lj % s == 0;
            let xs = [Some(ci), if on_x && ci > 0 { Some(ci - 1) } else { None }];
            let ys = [Some(cj), if on_y && cj > 0 { Some(cj - 1) } else { None }];
            for y in ys.into_iter().flatten() {
                if y >= h {
                    continue;
                }
                for x in xs.into_iter().flatten() {
                    if x < w && cells[y * w + x] {
                        return true;
                    }
                }
            }
            false
        });
        DistanceMap { grid, s, lw, lh, sq, any }
    }

    pub fn grid(&self) -> &OccupancyGrid {
        &self.grid
    }

    /// Lattice points per cell side.
    pub fn subdivisions(&self) -> usize {
        self.s
    }

    /// Whether any cell is occupied.
    pub fn has_obstacles(&self) -> bool {
        self.any
    }

    /// Bytes held by the field and the grid.
    pub fn memory_bytes(&self) -> usize {
        self.sq.len() * 4 + self.grid.cells().len()
    }

    /// Exact distance (in cells) of lattice point (I, J) to the occupied cells.
    #[inline]
    fn lattice(&self, i: usize, j: usize) -> f64 {
        let v = self.sq[j * self.lw + i];
        if v == UNREACHED {
            f64::INFINITY
        } else {
            (v as f64).sqrt() / self.s as f64
        }
    }

    /// The exact distance (world units) at every lattice point, row-major from the bottom,
    /// with the lattice size: for pictures of the field.
    pub fn lattice_distances(&self) -> (usize, usize, Vec<f64>) {
        let res = self.grid.resolution();
        let v = (0..self.lh).flat_map(|j| (0..self.lw).map(move |i| (i, j))).map(|(i, j)| self.lattice(i, j) * res).collect();
        (self.lw, self.lh, v)
    }

    /// Interpolated distance (cells) and its gradient at grid coordinates `g`. Outside the
    /// lattice: the value at the nearest lattice boundary point plus the distance to it.
    fn interpolate(&self, g: Vec2) -> (f64, Vec2) {
        if !self.any {
            return (f64::INFINITY, Vec2::ZERO);
        }
        let s = self.s as f64;
        let l = g * s;
        let (mx, my) = ((self.lw - 1) as f64, (self.lh - 1) as f64);
        let c = Vec2::new(l.x.clamp(0.0, mx), l.y.clamp(0.0, my));
        let i0 = (c.x.floor() as usize).min(self.lw - 2);
        let j0 = (c.y.floor() as usize).min(self.lh - 2);
        let (fx, fy) = (c.x - i0 as f64, c.y - j0 as f64);
        let d00 = self.lattice(i0, j0);
        let d10 = self.lattice(i0 + 1, j0);
        let d01 = self.lattice(i0, j0 + 1);
        let d11 = self.lattice(i0 + 1, j0 + 1);
        let d = (1.0 - fy) * ((1.0 - fx) * d00 + fx * d10) + fy * ((1.0 - fx) * d01 + fx * d11);
        // Per cell (not lattice) unit: d/dg = d/dl · s.
        let mut gx = ((1.0 - fy) * (d10 - d00) + fy * (d11 - d01)) * s;
        let mut gy = ((1.0 - fx) * (d01 - d00) + fx * (d11 - d10)) * s;
        let out = (l - c) * (1.0 / s);
        let e = out.norm();
        if e > 0.0 {
            if l.x != c.x {
                gx = 0.0;
            }
            if l.y != c.y {
                gy = 0.0;
            }
            return (d + e, Vec2::new(gx, gy) + out * (1.0 / e));
        }
        (d, Vec2::new(gx, gy))
    }

    /// The continuous field: interpolated distance to the occupied cells (world units) at
    /// `p` and its analytic gradient (world frame). Within `resolution·√2/(2s)` of the exact
    /// distance (bilinear weights have variance ≤ 1/2 lattice spacing² and the distance is
    /// 1-Lipschitz); +∞ for a grid with nothing occupied.
    #[inline]
    pub fn distance(&self, p: Vec2) -> (f64, Vec2) {
        let (d, g) = self.interpolate(self.grid.to_grid(p));
        (d * self.grid.resolution(), self.grid.rotate_to_world(g))
    }

    /// The nearest lattice point to grid coordinates `g` (clamped to the lattice), its exact
    /// distance and its distance from `g`, in cells.
    #[inline]
    fn anchor(&self, g: Vec2) -> (f64, f64) {
        let s = self.s as f64;
        let l = g * s;
        let i = l.x.round().clamp(0.0, (self.lw - 1) as f64);
        let j = l.y.round().clamp(0.0, (self.lh - 1) as f64);
        let dv = self.lattice(i as usize, j as usize);
        (dv, l.distance(Vec2::new(i, j)) / s)
    }

    /// A lower bound of the exact distance (world units) at `p`, in O(1).
    #[inline]
    pub fn lower_bound(&self, p: Vec2) -> f64 {
        if !self.any {
            return f64::INFINITY;
        }
        let (dv, delta) = self.anchor(self.grid.to_grid(p));
        (dv - delta).max(0.0) * self.grid.resolution()
    }

    /// Exact distance (world units) from `p` to the union of the occupied cells (0 inside
    /// one). Only the occupied cells in the ring `[D − δ, D + δ]` around `p` are examined (D:
    /// exact distance of the nearest lattice point, δ: its distance from `p`), so the cost
    /// depends on the distance, not on the number of occupied cells.
    pub fn exact_distance(&self, p: Vec2) -> f64 {
        if !self.any {
            return f64::INFINITY;
        }
        let g = self.grid.to_grid(p);
        let (dv, delta) = self.anchor(g);
        let margin = 1e-9 * (1.0 + dv + delta);
        let hi = dv + delta + margin;
        let lo = (dv - delta - margin).max(0.0);
        let (w, h) = (self.grid.width() as i64, self.grid.height() as i64);
        let cells = self.grid.cells();
        let mut best = f64::INFINITY;
        let j_lo = ((g.y - hi).floor() as i64 - 1).max(0);
        let j_hi = ((g.y + hi).floor() as i64).min(h - 1);
        for j in j_lo..=j_hi {
            let (y0, y1) = (j as f64, j as f64 + 1.0);
            let dy = (y0 - g.y).max(g.y - y1).max(0.0);
            if dy > hi {
                continue;
            }
            let outer = (hi * hi - dy * dy).max(0.0).sqrt();
            let inner = if lo > dy { (lo * lo - dy * dy).sqrt() } else { 0.0 };
            let first = ((g.x - outer - 1.0).ceil() as i64).max(0);
            let last = ((g.x + outer).floor() as i64).min(w - 1);
            // Cells closer than `inner` in x are closer than D − δ: free, skipped.
            let (gap_lo, gap_hi) = if inner > 0.0 { ((g.x - inner - 1.0).floor() as i64 + 1, (g.x + inner).ceil() as i64 - 1) } else { (1, 0) };
            let row = &cells[(j * w) as usize..((j + 1) * w) as usize];
            let mut i = first;
            while i <= last {
                if i >= gap_lo && i <= gap_hi {
                    i = gap_hi + 1;
                    continue;
                }
                if row[i as usize] {
                    let x0 = i as f64;
                    let dx = (x0 - g.x).max(g.x - (x0 + 1.0)).max(0.0);
                    best = best.min(dx.hypot(dy));
                }
                i += 1;
            }
        }
        if !best.is_finite() {
            best = dv + delta; // unreachable in exact arithmetic; an upper bound anyway
        }
        best * self.grid.resolution()
    }

    /// The occupied cells within `reach` (cells) of the segment `a`–`b` (grid coordinates),
    /// and perhaps a few more, with their exact distance to the segment (cells). Row by row,
    /// only the cells within `reach` (and a cell for rounding) of the part of the segment
    /// within `reach` of the row: a band along the segment, not its whole bounding box (a
    /// long diagonal line of sight on a large map).
    fn cells_near_segment(&self, a: Vec2, b: Vec2, reach: f64, mut visit: impl FnMut(Vec2, Vec2, f64)) {
        let (w, h) = (self.grid.width() as i64, self.grid.height() as i64);
        let i0 = ((a.x.min(b.x) - reach).floor() as i64 - 1).max(0);
        let i1 = ((a.x.max(b.x) + reach).floor() as i64).min(w - 1);
        let j0 = ((a.y.min(b.y) - reach).floor() as i64 - 1).max(0);
        let j1 = ((a.y.max(b.y) + reach).floor() as i64).min(h - 1);
        let cells = self.grid.cells();
        let dy = b.y - a.y;
        for j in j0..=j1 {
            // The x range of the segment's points with y in [j − reach, j + 1 + reach]: a cell
            // of this row within `reach` of the segment is within `reach` of one of them.
            let (lo_x, hi_x) = if dy.abs() > 1e-12 {
                let t0 = ((j as f64 - reach - a.y) / dy).clamp(0.0, 1.0);
                let t1 = ((j as f64 + 1.0 + reach - a.y) / dy).clamp(0.0, 1.0);
                let (x0, x1) = (a.x + (b.x - a.x) * t0, a.x + (b.x - a.x) * t1);
                (x0.min(x1), x0.max(x1))
            } else {
                (a.x.min(b.x), a.x.max(b.x))
            };
            let first = ((lo_x - reach).floor() as i64 - 1).max(i0);
            let last = ((hi_x + reach).floor() as i64 + 1).min(i1);
            for i in first..=last {
                if cells[(j * w + i) as usize] {
                    let lo = Vec2::new(i as f64, j as f64);
                    let hi = lo + Vec2::new(1.0, 1.0);
                    visit(lo, hi, distance_segment_aabb(a, b, lo, hi));
                }
            }
        }
    }

    /// Exact least distance (world units) from the segment `a`–`b` to the occupied cells.
    pub fn segment_distance(&self, a: Vec2, b: Vec2) -> f64 {
        if !self.any {
            return f64::INFINITY;
        }
        let (ga, gb) = (self.grid.to_grid(a), self.grid.to_grid(b));
        let mut best = self.exact_distance(a).min(self.exact_distance(b)) / self.grid.resolution();
        let reach = best;
        if reach > 0.0 {
            self.cells_near_segment(ga, gb, reach, |_, _, d| best = best.min(d));
        }
        best * self.grid.resolution()
    }

    /// The swept-disc test of a step: whether a disc of radius `r` moving from `a` to `b`
    /// touches an occupied cell, as `(least distance − r, fraction τ of the step at the first
    /// contact)`. Exact (segment–box distances); pruned by the 1-Lipschitz bound at `a`.
    pub fn swept_contact(&self, a: Vec2, b: Vec2, r: f64) -> Option<(f64, f64)> {
        if !self.any {
            return None;
        }
        let res = self.grid.resolution();
        let len = a.distance(b);
        if self.lower_bound(a) - len > r {
            return None;
        }
        let (ga, gb) = (self.grid.to_grid(a), self.grid.to_grid(b));
        let rr = r / res;
        let mut best = f64::INFINITY;
        let mut touching: Vec<(Vec2, Vec2)> = Vec::new();
        self.cells_near_segment(ga, gb, rr, |lo, hi, d| {
            best = best.min(d);
            if d <= rr {
                touching.push((lo, hi));
            }
        });
        if touching.is_empty() {
            return None;
        }
        let touches = |tau: f64| {
            let e = ga + (gb - ga) * tau;
            touching.iter().any(|&(lo, hi)| distance_segment_aabb(ga, e, lo, hi) <= rr)
        };
        let tau = if touching.iter().any(|&(lo, hi)| distance_point_aabb(ga, lo, hi) <= rr) {
            0.0
        } else {
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if touches(mid) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            hi
        };
        Some((best * res - r, tau))
    }
}
