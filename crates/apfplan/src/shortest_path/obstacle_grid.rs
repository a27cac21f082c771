//! A uniform grid over the workspace holding, in each cell, the obstacles whose bounding box
//! inflated by the robot radius meets it: the exact segment and point tests of the tangent
//! graph ([`super::tangent_graph`]) look only at the obstacles in the cells a segment crosses
//! (Amanatides–Woo traversal) instead of at all of them.

use crate::geometry::{distance_segment_shape, Shape, Vec2};
use crate::world::World;

pub(crate) struct ObstacleGrid<'a> {
    shapes: &'a [Shape],
    lo: Vec2,
    cell: f64,
    nx: usize,
    ny: usize,
    /// Obstacle indices of cell (i, j) in `items[start[i + nx j] .. start[i + nx j + 1]]`.
    start: Vec<u32>,
    items: Vec<u32>,
    /// The inflation the cells were built for.
    reach: f64,
    /// The workspace box a disc centre must stay in (bounds shrunk by the radius).
    inner: (Vec2, Vec2),
    stamp: Vec<u32>,
    tick: u32,
}

impl<'a> ObstacleGrid<'a> {
    /// The grid of `world`'s obstacles (at rest) for discs of radius up to `reach`.
    pub(crate) fn new(world: &'a World, reach: f64) -> Self {
        let shapes = &world.obstacles[..];
        let (lo, hi) = (world.lo, world.hi);
        let size = hi - lo;
        let n = shapes.len().max(1) as f64;
        // About two obstacles per cell, at least the robot's diameter.
        let cell = (size.x * size.y / n * 2.0).sqrt().max(2.0 * reach).max(1e-9 * world.diagonal().max(1.0));
        let (nx, ny) = (((size.x / cell).ceil() as usize).clamp(1, 512), ((size.y / cell).ceil() as usize).clamp(1, 512));
        let cell = (size.x / nx as f64).max(size.y / ny as f64);
        let range = |s: &Shape| {
            let (a, b) = s.aabb();
            let f = |v: f64, o: f64, m: usize| (((v - o) / cell).floor().max(0.0) as usize).min(m - 1);
            (f(a.x - reach, lo.x, nx), f(b.x + reach, lo.x, nx), f(a.y - reach, lo.y, ny), f(b.y + reach, lo.y, ny))
        };
        let mut count = vec![0u32; nx * ny + 1];
        for s in shapes {
            let (i0, i1, j0, j1) = range(s);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    count[i + nx * j + 1] += 1;
                }
            }
        }
        for k in 1..count.len() {
            count[k] += count[k - 1];
        }
        let mut fill = count.clone();
        let mut items = vec![0u32; count[nx * ny] as usize];
        for (o, s) in shapes.iter().enumerate() {
            let (i0, i1, j0, j1) = range(s);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let k = i + nx * j;
                    items[fill[k] as usize] = o as u32;
                    fill[k] += 1;
                }
            }
        }
        let inner = (lo + Vec2::new(reach, reach), hi - Vec2::new(reach, reach));
        ObstacleGrid { shapes, lo, cell, nx, ny, start: count, items, reach, inner, stamp: vec![0; shapes.len()], tick: 0 }
    }

    fn cell_of(&self, p: Vec2) -> (usize, usize) {
        let i = (((p.x - self.lo.x) / self.cell).floor().max(0.0) as usize).min(self.nx - 1);
        let j = (((p.y - self.lo.y) / self.cell).floor().max(0.0) as usize).min(self.ny - 1);
        (i, j)
    }

    fn cell_items(&self, i: usize, j: usize) -> &[u32] {
        let k = i + self.nx * j;
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }

    fn inside(&self, p: Vec2) -> bool {
        let (a, b) = self.inner;
        p.x > a.x && p.x < b.x && p.y > a.y && p.y < b.y
    }

    /// Whether a disc of radius `r` (at most the grid's reach) at `p` is clear of every
    /// obstacle and inside the workspace.
    pub(crate) fn point_clear(&self, p: Vec2, r: f64) -> bool {
        debug_assert!(r <= self.reach * (1.0 + 1e-12));
        if !self.inside(p) {
            return false;
        }
        let (i, j) = self.cell_of(p);
        self.cell_items(i, j).iter().all(|&o| self.shapes[o as usize].distance(p).0 > r)
    }

    /// Whether a disc of radius `r` (at most the grid's reach) moving from `a` to `b` in a
    /// straight line touches nothing: the exact segment–shape distance against every
    /// obstacle in the cells the segment crosses, and the workspace box.
    pub(crate) fn segment_clear(&mut self, a: Vec2, b: Vec2, r: f64) -> bool {
        debug_assert!(r <= self.reach * (1.0 + 1e-12));
        if !self.inside(a) || !self.inside(b) {
            return false;
        }
        self.tick = self.tick.wrapping_add(1);
        if self.tick == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.tick = 1;
        }
        let (mut i, mut j) = self.cell_of(a);
        let (ib, jb) = self.cell_of(b);
        let d = b - a;
        let (si, sj) = (if d.x > 0.0 { 1i64 } else { -1 }, if d.y > 0.0 { 1i64 } else { -1 });
        let next = |k: usize, s: i64, o: f64| o + (k as f64 + if s > 0 { 1.0 } else { 0.0 }) * self.cell;
        let mut tx = if d.x != 0.0 { (next(i, si, self.lo.x) - a.x) / d.x } else { f64::INFINITY };
        let mut ty = if d.y != 0.0 { (next(j, sj, self.lo.y) - a.y) / d.y } else { f64::INFINITY };
        let (dx, dy) = (if d.x != 0.0 { self.cell / d.x.abs() } else { f64::INFINITY }, if d.y != 0.0 { self.cell / d.y.abs() } else { f64::INFINITY });
        // At most every cell of the bounding rectangle of the two end cells.
        let budget = (i.abs_diff(ib) + j.abs_diff(jb) + 1) * 2 + 2;
        for _ in 0..budget {
            let k = i + self.nx * j;
            for idx in self.start[k] as usize..self.start[k + 1] as usize {
                let o = self.items[idx] as usize;
                if self.stamp[o] == self.tick {
                    continue;
                }
                self.stamp[o] = self.tick;
                if distance_segment_shape(a, b, &self.shapes[o]) <= r {
                    return false;
                }
            }
            if i == ib && j == jb {
                return true;
            }
            if tx < ty {
                if (si < 0 && i == 0) || (si > 0 && i + 1 >= self.nx) {
                    break;
                }
                i = (i as i64 + si) as usize;
                tx += dx;
            } else {
                if (sj < 0 && j == 0) || (sj > 0 && j + 1 >= self.ny) {
                    break;
                }
                j = (j as i64 + sj) as usize;
                ty += dy;
            }
        }
        // The traversal lost its way (rounding at a corner): test every obstacle.
        self.shapes.iter().all(|s| distance_segment_shape(a, b, s) > r)
    }
}
